/*
 * Trajectory files: imufreq's own CSV, OpenRocket CSV exports, RocketPy export_data.
 *
 * A simple line reader rather than libcsv: all three formats are plain numeric tables
 * without quoting, and the formats differ in their comment lines (OpenRocket's events,
 * numpy's "# " header), which a line reader sees directly.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "imufreq/atmosphere.h"
#include "imufreq/trajectory.h"
#include "readall.h"
#include "trajectory_check.h"

/* Read cap: /dev/zero or a runaway FIFO ends with an error, and memory stays bounded
 * (the parse needs about 16 bytes per input byte at worst: line table plus columns).
 * A point-mass trajectory to the ground at --dt 0.001 is well under it. */
#define TRAJ_MAX_BYTES ((size_t)128 << 20)
#define TRAJ_MAX_COLS 512
#define TRAJ_QUOTE_MAX 40        /* bytes of an offending field quoted in a message */
#define ROCKETPY_SOLUTION_COLS 14 /* t, x, y, z, vx, vy, vz, e0-e3, w1-w3 */
#define RAIR 287.053   /* J/(kg K): USSA76 gas constant over molar mass */
/* OpenRocket: CN_alpha = CN / alpha only where |alpha| exceeds this (imufreq-rocket(5)). */
#define CN_MIN_AOA_RAD (IMUFREQ_TRAJ_CN_MIN_AOA_DEG * 3.14159265358979323846 / 180.0)

/* ---- allocation ---- */

static double *nan_array(size_t n)
{
	double *a = malloc(n * sizeof *a);
	if (a)
		for (size_t i = 0; i < n; i++)
			a[i] = NAN;
	return a;
}

void imufreq_trajectory_free(struct imufreq_trajectory *t)
{
	if (t == NULL)
		return;
	double *cols[] = {t->time_s, t->alt_m, t->v_mps, t->mach, t->qbar_pa, t->rho_kgm3,
	                  t->p_rad_s, t->mass_kg, t->ix_kgm2, t->iy_kgm2, t->x_cg_m, t->x_cp_m,
	                  t->cn_alpha, t->north_m, t->east_m, t->vz_mps, t->thrust_n, t->drag_n};
	for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
		free(cols[i]);
	free(t);
}

int imufreq_trajectory_alloc(struct imufreq_trajectory **out, size_t n, unsigned cols,
                             struct imufreq_error *err)
{
	*out = NULL;
	if (n > IMUFREQ_TRAJ_MAX_POINTS)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "trajectory: more than %u points",
		                         IMUFREQ_TRAJ_MAX_POINTS);
	struct imufreq_trajectory *t = calloc(1, sizeof *t);
	if (t == NULL)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "trajectory: out of memory");
	size_t m = n ? n : 1;
	t->n = n;
	t->s_ref_m2 = NAN;
	int ok = 1;
#define ALLOC(f) ok = ok && (t->f = nan_array(m)) != NULL
	ALLOC(time_s);
	ALLOC(alt_m);
	ALLOC(v_mps);
	ALLOC(mach);
	ALLOC(qbar_pa);
	ALLOC(rho_kgm3);
	if (cols & IMUFREQ_TRAJ_COL_P)
		ALLOC(p_rad_s);
	if (cols & IMUFREQ_TRAJ_COL_MASS) {
		ALLOC(mass_kg);
		ALLOC(ix_kgm2);
		ALLOC(iy_kgm2);
		ALLOC(x_cg_m);
	}
	if (cols & IMUFREQ_TRAJ_COL_X_CP)
		ALLOC(x_cp_m);
	if (cols & IMUFREQ_TRAJ_COL_CN_ALPHA)
		ALLOC(cn_alpha);
	if (cols & IMUFREQ_TRAJ_COL_POSITION) {
		ALLOC(north_m);
		ALLOC(east_m);
		ALLOC(vz_mps);
	}
	if (cols & IMUFREQ_TRAJ_COL_FORCES) {
		ALLOC(thrust_n);
		ALLOC(drag_n);
	}
#undef ALLOC
	if (!ok) {
		imufreq_trajectory_free(t);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "trajectory: out of memory");
	}
	*out = t;
	return IMUFREQ_OK;
}

double imufreq_trajectory_event_time(const struct imufreq_trajectory *t, int kind)
{
	for (size_t i = 0; i < t->n_events; i++)
		if (t->events[i].kind == kind)
			return t->events[i].t_s;
	return NAN;
}

void imufreq_trajectory_add_event(struct imufreq_trajectory *t, int kind, double t_s,
                                  const char *name)
{
	if (t->n_events >= IMUFREQ_TRAJ_MAX_EVENTS)
		return;
	struct imufreq_traj_event *e = &t->events[t->n_events++];
	e->kind = kind;
	e->t_s = t_s;
	snprintf(e->name, sizeof e->name, "%s", name);
}

static void add_note(struct imufreq_trajectory *t, const char *fmt, ...)
{
	size_t used = strlen(t->notes);
	if (used + 3 >= sizeof t->notes)
		return;
	if (used) {
		memcpy(t->notes + used, "; ", 3);
		used += 2;
	}
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(t->notes + used, sizeof t->notes - used, fmt, ap);
	va_end(ap);
}

/* ---- events: names shared by all formats ---- */

/* ---- units ---- */

enum qty { Q_NONE, Q_TIME, Q_LENGTH, Q_SPEED, Q_ANGLE, Q_RATE, Q_MASS, Q_INERTIA,
           Q_PRESSURE, Q_TEMPERATURE, Q_AREA, Q_DENSITY, Q_FORCE };

static const char *qty_name(enum qty q)
{
	static const char *n[] = {"dimensionless", "time", "length", "speed", "angle",
	                          "angular rate", "mass", "moment of inertia", "pressure",
	                          "temperature", "area", "density", "force"};
	return n[q];
}

struct unit {
	enum qty q;
	const char *sym;
	double scale, offset; /* SI = value * scale + offset */
};

#define DEG (3.14159265358979323846 / 180.0)
#define LB 0.45359237
#define FT 0.3048
#define IN 0.0254
static const struct unit units[] = {
	{Q_NONE, "", 1, 0},
	{Q_TIME, "s", 1, 0}, {Q_TIME, "ms", 1e-3, 0}, {Q_TIME, "min", 60, 0},
	{Q_LENGTH, "m", 1, 0}, {Q_LENGTH, "cm", 1e-2, 0}, {Q_LENGTH, "mm", 1e-3, 0},
	{Q_LENGTH, "km", 1e3, 0}, {Q_LENGTH, "ft", FT, 0}, {Q_LENGTH, "in", IN, 0},
	{Q_LENGTH, "yd", 0.9144, 0}, {Q_LENGTH, "mi", 1609.344, 0},
	{Q_LENGTH, "nmi", 1852, 0},
	{Q_SPEED, "m/s", 1, 0}, {Q_SPEED, "km/h", 1 / 3.6, 0}, {Q_SPEED, "ft/s", FT, 0},
	{Q_SPEED, "mph", 1609.344 / 3600, 0}, {Q_SPEED, "kt", 1852.0 / 3600, 0},
	{Q_SPEED, "cm/s", 1e-2, 0},
	{Q_ANGLE, "\xc2\xb0", DEG, 0}, {Q_ANGLE, "deg", DEG, 0}, {Q_ANGLE, "rad", 1, 0},
	{Q_ANGLE, "arcmin", DEG / 60, 0},
	{Q_RATE, "\xc2\xb0/s", DEG, 0}, {Q_RATE, "deg/s", DEG, 0}, {Q_RATE, "rad/s", 1, 0},
	{Q_RATE, "r/s", 2 * 3.14159265358979323846, 0}, {Q_RATE, "rps", 2 * 3.14159265358979323846, 0},
	{Q_RATE, "rpm", 2 * 3.14159265358979323846 / 60, 0},
	{Q_MASS, "kg", 1, 0}, {Q_MASS, "g", 1e-3, 0}, {Q_MASS, "lb", LB, 0},
	{Q_MASS, "lbm", LB, 0}, {Q_MASS, "oz", LB / 16, 0},
	{Q_INERTIA, "kg\xc2\xb7m\xc2\xb2", 1, 0}, {Q_INERTIA, "kg*m^2", 1, 0},
	{Q_INERTIA, "kg m^2", 1, 0}, {Q_INERTIA, "kg\xc2\xb7" "cm\xc2\xb2", 1e-4, 0},
	{Q_INERTIA, "g\xc2\xb7" "cm\xc2\xb2", 1e-7, 0},
	{Q_INERTIA, "lb\xc2\xb7" "ft\xc2\xb2", LB * FT * FT, 0},
	{Q_INERTIA, "lbm\xc2\xb7" "ft\xc2\xb2", LB * FT * FT, 0},
	{Q_INERTIA, "lb\xc2\xb7in\xc2\xb2", LB * IN * IN, 0},
	{Q_INERTIA, "lbm\xc2\xb7in\xc2\xb2", LB * IN * IN, 0},
	{Q_INERTIA, "oz\xc2\xb7in\xc2\xb2", LB / 16 * IN * IN, 0},
	{Q_PRESSURE, "Pa", 1, 0}, {Q_PRESSURE, "hPa", 100, 0}, {Q_PRESSURE, "mbar", 100, 0},
	{Q_PRESSURE, "kPa", 1e3, 0}, {Q_PRESSURE, "bar", 1e5, 0},
	{Q_PRESSURE, "atm", 101325, 0}, {Q_PRESSURE, "mmHg", 133.322387415, 0},
	{Q_PRESSURE, "inHg", 3386.389, 0}, {Q_PRESSURE, "psi", 6894.757293168, 0},
	{Q_TEMPERATURE, "K", 1, 0}, {Q_TEMPERATURE, "\xc2\xb0" "C", 1, 273.15},
	{Q_TEMPERATURE, "\xc2\xb0" "F", 5.0 / 9.0, 273.15 - 32 * 5.0 / 9.0},
	{Q_AREA, "m\xc2\xb2", 1, 0}, {Q_AREA, "cm\xc2\xb2", 1e-4, 0},
	{Q_AREA, "mm\xc2\xb2", 1e-6, 0}, {Q_AREA, "in\xc2\xb2", IN * IN, 0},
	{Q_AREA, "ft\xc2\xb2", FT * FT, 0}, {Q_AREA, "m^2", 1, 0},
	{Q_DENSITY, "kg/m\xc2\xb3", 1, 0}, {Q_DENSITY, "kg/m^3", 1, 0},
	{Q_DENSITY, "g/cm\xc2\xb3", 1e3, 0},
	{Q_FORCE, "N", 1, 0}, {Q_FORCE, "kN", 1e3, 0}, {Q_FORCE, "lbf", 4.4482216152605, 0},
};

/* ---- line and field handling ---- */

/* memmem is a GNU extension; this is the portable few lines. */
static int contains(const char *s, size_t n, const char *needle)
{
	size_t k = strlen(needle);
	for (size_t i = 0; i + k <= n; i++)
		if (memcmp(s + i, needle, k) == 0)
			return 1;
	return 0;
}

struct line {
	const char *s;
	size_t len;
	long no;
};

struct col {
	int idx;          /* field index, -1 when absent */
	double scale, offset;
};

struct ctx {
	const char *name;
	struct imufreq_error *err;
};

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int fail(const struct ctx *c, long line, const char *fmt, ...)
{
	char msg[IMUFREQ_ERROR_MSG_MAX];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (line > 0)
		return imufreq_error_set(c->err, IMUFREQ_EFORMAT, "%s:%ld: %s", c->name, line, msg);
	return imufreq_error_set(c->err, IMUFREQ_EFORMAT, "%s: %s", c->name, msg);
}

/* Split s[0..len) at sep into at most max fields (trimmed); returns the field count. */
static size_t split(const char *s, size_t len, char sep, const char **f, size_t *fl, size_t max)
{
	size_t n = 0;
	size_t i = 0;
	for (;;) {
		size_t j = i;
		while (j < len && s[j] != sep)
			j++;
		size_t a = i, b = j;
		while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r'))
			a++;
		while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r'))
			b--;
		if (n < max) {
			f[n] = s + a;
			fl[n] = b - a;
		}
		n++;
		if (j >= len)
			break;
		i = j + 1;
	}
	return n;
}

/* Fields of a whitespace-separated row (RocketPy allows neither, but be lenient). */
static int parse_field(const char *s, size_t n, double *v)
{
	char buf[80];
	if (n == 0) {
		*v = NAN;
		return 0;
	}
	if (n >= sizeof buf)
		return -1;
	memcpy(buf, s, n);
	buf[n] = '\0';
	char *end;
	errno = 0;
	double x = strtod(buf, &end);
	if (*end != '\0' || (errno == ERANGE && fabs(x) > 1.0))
		return -1;
	*v = x;
	return 0;
}

/* "Name (unit)" -> name and unit (last parenthesised group), zero-width spaces dropped. */
static void name_unit(const char *f, size_t n, char *name, size_t ncap, char *unit, size_t ucap)
{
	size_t un = 0, nn = n;
	unit[0] = '\0';
	if (n > 0 && f[n - 1] == ')') {
		size_t open = n - 1;
		int depth = 0;
		while (open > 0) {
			if (f[open] == ')')
				depth++;
			else if (f[open] == '(' && --depth == 0)
				break;
			open--;
		}
		if (f[open] == '(') {
			for (size_t i = open + 1; i + 1 < n && un + 1 < ucap; i++) {
				/* U+200B ZERO WIDTH SPACE (OpenRocket's "no unit") is E2 80 8B. */
				if ((unsigned char)f[i] == 0xe2 && i + 2 < n &&
				    (unsigned char)f[i + 1] == 0x80 && (unsigned char)f[i + 2] == 0x8b) {
					i += 2;
					continue;
				}
				if (f[i] != ' ')
					unit[un++] = f[i];
			}
			unit[un] = '\0';
			nn = open;
		}
	}
	while (nn > 0 && f[nn - 1] == ' ')
		nn--;
	size_t k = 0;
	for (size_t i = 0; i < nn && k + 1 < ncap; i++)
		name[k++] = f[i];
	name[k] = '\0';
}

static int lookup_unit(const struct ctx *c, long line, const char *colname, const char *unit,
                       enum qty q, struct col *out)
{
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
		if (units[i].q == q && strcmp(units[i].sym, unit) == 0) {
			out->scale = units[i].scale;
			out->offset = units[i].offset;
			return IMUFREQ_OK;
		}
	return fail(c, line, "column \"%s\": unknown %s unit \"%s\"", colname, qty_name(q), unit);
}

/* A column of the source, by name (case-insensitive) and the quantity it holds. */
struct want {
	const char *name;
	enum qty q;
	struct col *dst;
};

static int map_columns(const struct ctx *c, long line, const char **f, const size_t *fl,
                       size_t nf, const struct want *w, size_t nw)
{
	char name[128], unit[64];
	for (size_t k = 0; k < nw; k++)
		w[k].dst->idx = -1;
	for (size_t i = 0; i < nf; i++) {
		name_unit(f[i], fl[i], name, sizeof name, unit, sizeof unit);
		for (size_t k = 0; k < nw; k++) {
			if (strcasecmp(name, w[k].name) != 0 || w[k].dst->idx >= 0)
				continue;
			int st = lookup_unit(c, line, name, unit, w[k].q, w[k].dst);
			if (st)
				return st;
			w[k].dst->idx = (int)i;
		}
	}
	return IMUFREQ_OK;
}

static double get(const struct col *c, const double *row)
{
	if (c->idx < 0)
		return NAN;
	return row[c->idx] * c->scale + c->offset;
}

/* ---- the formats ---- */

enum fmt { F_IMUFREQ, F_OPENROCKET, F_ROCKETPY };

struct cols {
	struct col ground; /* RocketPy speed over ground */
	struct col t, alt, alt_agl, v, mach, qbar, rho, p, mass, ix, iy, xcg, xcp, cn, north,
	    east, vz, vx, vy, thrust, drag, press, temp, sos, cnf, aoa, aref;
};

static const char rocketpy_default_header[] =
	"Time (s),X (m),Y (m),Z (m),E0,E1,E2,E3,W1 (rad/s),W2 (rad/s),W3 (rad/s)";

/* Fill the derived columns (density, Mach, qbar) where the source left them NaN. */
static void derive(struct imufreq_trajectory *t, const double *press, const double *temp,
                   const double *sos, int *used_atm)
{
	for (size_t i = 0; i < t->n; i++) {
		struct imufreq_atm a;
		int need_atm = isnan(t->rho_kgm3[i]) || (isnan(t->mach[i]) && isnan(sos[i]));
		if (need_atm && isfinite(t->alt_m[i])) {
			imufreq_atmosphere(t->alt_m[i], &a);
		} else {
			a.rho_kgm3 = NAN;
			a.a_mps = NAN;
		}
		if (isnan(t->rho_kgm3[i])) {
			if (isfinite(press[i]) && isfinite(temp[i]) && temp[i] > 0)
				t->rho_kgm3[i] = press[i] / (RAIR * temp[i]);
			else {
				t->rho_kgm3[i] = a.rho_kgm3;
				*used_atm = 1;
			}
		}
		if (isnan(t->v_mps[i]) && isfinite(t->mach[i]) && isfinite(sos[i]))
			t->v_mps[i] = t->mach[i] * sos[i];
		if (isnan(t->mach[i])) {
			double s = isfinite(sos[i]) ? sos[i] : a.a_mps;
			if (!isfinite(sos[i]))
				*used_atm = 1;
			t->mach[i] = t->v_mps[i] / s;
		}
		if (isnan(t->qbar_pa[i]))
			t->qbar_pa[i] = 0.5 * t->rho_kgm3[i] * t->v_mps[i] * t->v_mps[i];
	}
}

static int parse_or_event(const char *s, size_t len, struct imufreq_trajectory *t)
{
	/* "# Event LIFTOFF occurred at t=0.054 seconds" */
	char buf[160];
	if (len >= sizeof buf)
		return 0;
	memcpy(buf, s, len);
	buf[len] = '\0';
	/* The name lies between the two; " occurred" is looked for after "Event ", since
	 * the two may share the space ("Event occurred at ...": a negative name length). */
	const char *e = strstr(buf, "Event ");
	const char *at = e ? strstr(e + 6, " occurred at t=") : NULL;
	if (!at)
		return 0;
	char name[32];
	size_t nl = (size_t)(at - (e + 6));
	if (nl >= sizeof name)
		nl = sizeof name - 1;
	memcpy(name, e + 6, nl);
	name[nl] = '\0';
	char *end;
	double ts = strtod(at + 15, &end);
	if (end == at + 15)
		return 0;
	for (char *p = name; *p; p++)
		if (*p >= 'A' && *p <= 'Z')
			*p = (char)(*p - 'A' + 'a');
	imufreq_trajectory_add_event(t, imufreq_trajectory_event_kind(name), ts, name);
	return 1;
}

/* Everything the steps of imufreq_trajectory_parse share. */
struct tparse {
	struct ctx c;
	const char *text;
	size_t len;
	double site_altitude_m;
	struct line *lines; /* non-blank lines */
	size_t nlines;
	const char **f;     /* fields of the line being read (TRAJ_MAX_COLS) */
	size_t *fl;
	double *row;
	const char **hf;    /* fields of the header, for messages */
	size_t *hfl, nhf;
	size_t hdr, first_data; /* header line, first data line (nlines: none) */
	int has_or_events;
	enum fmt fmt;
	const char *hs;     /* the header without its comment mark */
	size_t hl;
	char sep;
	size_t nh, expect_fields;
	struct cols k;
	int rocketpy_solution, rocketpy_ground;
	struct imufreq_trajectory *t;
	double *press, *temp, *sos; /* per row, for derive() */
	size_t n_same_time;
};

/* The non-blank lines, trailing blanks and CR cut. */
static int split_lines(struct tparse *P)
{
	size_t cap = 0;
	const char *p = P->text, *end = P->text + P->len;
	long no = 0;
	while (p < end) {
		const char *eol = memchr(p, '\n', (size_t)(end - p));
		const char *le = eol ? eol : end;
		no++;
		if (P->nlines == cap) {
			size_t nc = cap ? cap * 2 : 1024;
			struct line *nl = realloc(P->lines, nc * sizeof *nl);
			if (nl == NULL)
				return imufreq_error_set(P->c.err, IMUFREQ_ENOMEM, "%s: out of memory",
				                         P->c.name);
			P->lines = nl;
			cap = nc;
		}
		size_t ll = (size_t)(le - p);
		while (ll > 0 && (p[ll - 1] == '\r' || p[ll - 1] == ' '))
			ll--;
		/* Blank lines are skipped everywhere below: not storing them keeps a file of
		 * newlines from costing 24 bytes per byte. */
		if (ll > 0)
			P->lines[P->nlines++] = (struct line){p, ll, no};
		p = eol ? eol + 1 : end;
	}
	return IMUFREQ_OK;
}

/* The header line ("time_s,..." or a "# Time (...)" comment) and the first data line. */
static int find_header(struct tparse *P)
{
	size_t nlines = P->nlines;
	P->hdr = P->first_data = nlines;
	P->fmt = F_IMUFREQ;
	for (size_t i = 0; i < nlines; i++) {
		const struct line *l = &P->lines[i];
		if (l->len == 0)
			continue;
		if (l->s[0] == '#' || l->s[0] == '%') {
			if (l->len > 8 && contains(l->s, l->len, "Event ") &&
			    contains(l->s, l->len, " occurred at t="))
				P->has_or_events = 1;
			const char *q = l->s + 1;
			size_t ql = l->len - 1;
			while (ql && *q == ' ') {
				q++;
				ql--;
			}
			if (ql >= 4 && strncasecmp(q, "Time", 4) == 0 && memchr(q, '(', ql))
				P->hdr = i;
			continue;
		}
		if (l->len >= 6 && strncmp(l->s, "time_s", 6) == 0 && P->hdr == nlines) {
			P->hdr = i;
			P->fmt = F_IMUFREQ;
			P->first_data = i + 1;
			break;
		}
		P->first_data = i;
		break;
	}
	if (P->hdr == nlines)
		return fail(&P->c, 0, "not a trajectory: no \"time_s,...\" header (imufreq), "
		            "\"# Time (s),...\" header (OpenRocket, RocketPy)");
	return IMUFREQ_OK;
}

/* The format from the header, its separator, and its fields. */
static int split_header(struct tparse *P)
{
	const struct line *H = &P->lines[P->hdr];
	const char *hs = H->s;
	size_t hl = H->len;
	if (hs[0] == '#' || hs[0] == '%') {
		hs++;
		hl--;
		while (hl && *hs == ' ') {
			hs++;
			hl--;
		}
		P->fmt = (P->has_or_events || contains(hs, hl, "Total velocity") ||
		          contains(hs, hl, "Altitude (")) ? F_OPENROCKET : F_ROCKETPY;
	}
	P->hs = hs;
	P->hl = hl;
	P->sep = ',';
	if (P->fmt == F_OPENROCKET && !memchr(hs, ',', hl))
		P->sep = memchr(hs, ';', hl) ? ';' : '\t';
	P->nh = split(hs, hl, P->sep, P->f, P->fl, TRAJ_MAX_COLS);
	if (P->nh > TRAJ_MAX_COLS)
		return imufreq_error_set(P->c.err, IMUFREQ_ELIMIT, "%s:%ld: more than %d columns",
		                         P->c.name, H->no, TRAJ_MAX_COLS);
	memset(&P->k, 0, sizeof P->k);
	P->expect_fields = P->nh;
	P->hf = malloc(TRAJ_MAX_COLS * sizeof *P->hf);
	P->hfl = malloc(TRAJ_MAX_COLS * sizeof *P->hfl);
	if (!P->hf || !P->hfl)
		return imufreq_error_set(P->c.err, IMUFREQ_ENOMEM, "%s: out of memory", P->c.name);
	P->nhf = split(hs, hl, P->fmt == F_ROCKETPY ? ',' : P->sep, P->hf, P->hfl, TRAJ_MAX_COLS);
	return IMUFREQ_OK;
}

static int map_imufreq(struct tparse *P)
{
	struct cols *k = &P->k;
	long no = P->lines[P->hdr].no;
	struct want w[] = {
		{"time_s", Q_NONE, &k->t}, {"alt_m", Q_NONE, &k->alt}, {"v_mps", Q_NONE, &k->v},
		{"mach", Q_NONE, &k->mach}, {"qbar_pa", Q_NONE, &k->qbar},
		{"rho_kgm3", Q_NONE, &k->rho}, {"p_rad_s", Q_NONE, &k->p},
		{"mass_kg", Q_NONE, &k->mass}, {"ix_kgm2", Q_NONE, &k->ix},
		{"iy_kgm2", Q_NONE, &k->iy}, {"x_cg_m", Q_NONE, &k->xcg},
		{"x_cp_m", Q_NONE, &k->xcp}, {"cn_alpha", Q_NONE, &k->cn},
		{"north_m", Q_NONE, &k->north}, {"east_m", Q_NONE, &k->east},
		{"vz_mps", Q_NONE, &k->vz}, {"thrust_n", Q_NONE, &k->thrust},
		{"drag_n", Q_NONE, &k->drag},
	};
	int st = map_columns(&P->c, no, P->f, P->fl, P->nh, w, sizeof w / sizeof w[0]);
	if (st)
		return st;
	k->alt_agl.idx = k->press.idx = k->temp.idx = k->sos.idx = k->cnf.idx = k->aoa.idx = -1;
	k->vx.idx = k->vy.idx = k->aref.idx = -1;
	if (k->alt.idx < 0 || k->v.idx < 0)
		return fail(&P->c, no, "imufreq trajectory needs the columns time_s, alt_m and "
		            "v_mps");
	return IMUFREQ_OK;
}

static int map_openrocket(struct tparse *P)
{
	struct cols *k = &P->k;
	long no = P->lines[P->hdr].no;
	struct want w[] = {
		{"Time", Q_TIME, &k->t}, {"Altitude", Q_LENGTH, &k->alt_agl},
		{"Total velocity", Q_SPEED, &k->v}, {"Mach number", Q_NONE, &k->mach},
		{"Roll rate", Q_RATE, &k->p}, {"Mass", Q_MASS, &k->mass},
		{"Rotational moment of inertia", Q_INERTIA, &k->ix},
		{"Longitudinal moment of inertia", Q_INERTIA, &k->iy},
		{"CG location", Q_LENGTH, &k->xcg}, {"CP location", Q_LENGTH, &k->xcp},
		{"Position North of launch", Q_LENGTH, &k->north},
		{"Position East of launch", Q_LENGTH, &k->east},
		{"Vertical velocity", Q_SPEED, &k->vz}, {"Thrust", Q_FORCE, &k->thrust},
		{"Drag force", Q_FORCE, &k->drag}, {"Air pressure", Q_PRESSURE, &k->press},
		{"Air temperature", Q_TEMPERATURE, &k->temp},
		{"Speed of sound", Q_SPEED, &k->sos},
		{"Normal force coefficient", Q_NONE, &k->cnf},
		{"Angle of attack", Q_ANGLE, &k->aoa}, {"Reference area", Q_AREA, &k->aref},
	};
	int st = map_columns(&P->c, no, P->f, P->fl, P->nh, w, sizeof w / sizeof w[0]);
	if (st)
		return st;
	k->alt.idx = k->qbar.idx = k->rho.idx = k->cn.idx = k->vx.idx = k->vy.idx = -1;
	if (k->t.idx < 0 || k->alt_agl.idx < 0 || (k->v.idx < 0 && k->mach.idx < 0))
		return fail(&P->c, no, "OpenRocket export needs the columns Time, Altitude and "
		            "Total velocity or Mach number");
	return IMUFREQ_OK;
}

/* RocketPy's default export: Flight.solution's 14 columns at fixed places. */
static void rocketpy_solution_columns(struct cols *k)
{
	k->t = (struct col){0, 1, 0};
	k->alt = (struct col){3, 1, 0};
	k->east = (struct col){1, 1, 0};
	k->north = (struct col){2, 1, 0};
	k->vx = (struct col){4, 1, 0};
	k->vy = (struct col){5, 1, 0};
	k->vz = (struct col){6, 1, 0};
	k->p = (struct col){13, 1, 0};
	k->v.idx = k->mach.idx = k->qbar.idx = k->rho.idx = k->alt_agl.idx = -1;
	k->mass.idx = k->ix.idx = k->iy.idx = k->xcg.idx = k->xcp.idx = k->cn.idx = -1;
	k->thrust.idx = k->drag.idx = k->press.idx = k->temp.idx = k->sos.idx = -1;
	k->cnf.idx = k->aoa.idx = k->aref.idx = -1;
}

/* RocketPy export_data with named columns, after the header split at commas. */
static int map_rocketpy_named(struct tparse *P, size_t firstn)
{
	struct cols *k = &P->k;
	long no = P->lines[P->hdr].no;
	P->nh = split(P->hs, P->hl, ',', P->f, P->fl, TRAJ_MAX_COLS);
	struct want w[] = {
		{"Time", Q_TIME, &k->t}, {"Z", Q_LENGTH, &k->alt},
		{"Altitude AGL", Q_LENGTH, &k->alt_agl}, {"X", Q_LENGTH, &k->east},
		{"Y", Q_LENGTH, &k->north}, {"Vx", Q_SPEED, &k->vx}, {"Vy", Q_SPEED, &k->vy},
		{"Vz", Q_SPEED, &k->vz}, {"Free Stream Speed", Q_SPEED, &k->v},
		{"Speed - Velocity Magnitude", Q_SPEED, &k->ground},
		{"Mach Number", Q_NONE, &k->mach}, {"Density", Q_DENSITY, &k->rho},
		{"Dynamic Pressure", Q_PRESSURE, &k->qbar}, {"W3", Q_RATE, &k->p},
		{"\xcf\x89" "3", Q_RATE, &k->p}, {"Pressure", Q_PRESSURE, &k->press},
		{"Speed of Sound", Q_SPEED, &k->sos},
		{"Angle of Attack", Q_ANGLE, &k->aoa},
	};
	int st = map_columns(&P->c, no, P->f, P->fl, P->nh, w, sizeof w / sizeof w[0]);
	if (st)
		return st;
	/* Ground speed when no free-stream speed is exported. */
	int used_ground = k->v.idx < 0 && k->ground.idx >= 0;
	if (used_ground)
		k->v = k->ground;
	P->rocketpy_ground = used_ground || (k->v.idx < 0);
	k->mass.idx = k->ix.idx = k->iy.idx = k->xcg.idx = k->xcp.idx = k->cn.idx = -1;
	k->thrust.idx = k->drag.idx = k->temp.idx = k->cnf.idx = k->aref.idx = -1;
	if (P->first_data < P->nlines && firstn != P->nh)
		return fail(&P->c, P->lines[P->first_data].no,
		            "%zu fields but the header names %zu columns (RocketPy's "
		            "default export writes 14 solution columns under an 11-name "
		            "header; this file matches neither)", firstn, P->nh);
	if (k->t.idx < 0 || (k->alt.idx < 0 && k->alt_agl.idx < 0) ||
	    (k->v.idx < 0 && k->vx.idx < 0 && k->mach.idx < 0))
		return fail(&P->c, no, "RocketPy export needs time, z (or altitude) and a "
		            "speed (free_stream_speed, speed, or vx/vy/vz)");
	return IMUFREQ_OK;
}

/*
 * RocketPy: the default export_data writes Flight.solution (14 columns: t, x, y, z, vx,
 * vy, vz, e0-e3, w1-w3) under a header that names only 11 (it omits the velocities).
 * Detected by that exact header and 14-field rows.
 */
static int map_rocketpy(struct tparse *P)
{
	size_t firstn = 0;
	if (P->first_data < P->nlines)
		firstn = split(P->lines[P->first_data].s, P->lines[P->first_data].len, ',', P->f,
		               P->fl, TRAJ_MAX_COLS);
	int default_hdr = P->hl == strlen(rocketpy_default_header) &&
	                  memcmp(P->hs, rocketpy_default_header, P->hl) == 0;
	if (!(default_hdr && firstn == ROCKETPY_SOLUTION_COLS))
		return map_rocketpy_named(P, firstn);
	P->rocketpy_solution = 1;
	P->expect_fields = ROCKETPY_SOLUTION_COLS;
	rocketpy_solution_columns(&P->k);
	return IMUFREQ_OK;
}

/* The trajectory with the optional columns the source has, and the per-row scratch. */
static int alloc_result(struct tparse *P)
{
	const struct cols *k = &P->k;
	size_t nrows = 0;
	for (size_t i = P->hdr + 1; i < P->nlines; i++)
		if (P->lines[i].len > 0 && P->lines[i].s[0] != '#' && P->lines[i].s[0] != '%')
			nrows++;
	if (nrows == 0)
		return imufreq_error_set(P->c.err, IMUFREQ_ENODATA, "%s: no data rows", P->c.name);
	unsigned want_cols = 0;
	if (k->p.idx >= 0)
		want_cols |= IMUFREQ_TRAJ_COL_P;
	if (k->mass.idx >= 0 || k->ix.idx >= 0 || k->iy.idx >= 0 || k->xcg.idx >= 0)
		want_cols |= IMUFREQ_TRAJ_COL_MASS;
	if (k->xcp.idx >= 0)
		want_cols |= IMUFREQ_TRAJ_COL_X_CP;
	if (k->cn.idx >= 0 || (k->cnf.idx >= 0 && k->aoa.idx >= 0))
		want_cols |= IMUFREQ_TRAJ_COL_CN_ALPHA;
	if (k->north.idx >= 0 || k->east.idx >= 0 || k->vz.idx >= 0)
		want_cols |= IMUFREQ_TRAJ_COL_POSITION;
	if (k->thrust.idx >= 0 || k->drag.idx >= 0)
		want_cols |= IMUFREQ_TRAJ_COL_FORCES;
	int st = imufreq_trajectory_alloc(&P->t, nrows, want_cols, P->c.err);
	if (st)
		return imufreq_error_prefix(P->c.err, "%s: ", P->c.name);
	P->t->source = P->fmt == F_IMUFREQ ? IMUFREQ_TRAJ_IMUFREQ
	               : P->fmt == F_OPENROCKET ? IMUFREQ_TRAJ_OPENROCKET
	                                        : IMUFREQ_TRAJ_ROCKETPY;
	P->press = nan_array(nrows);
	P->temp = nan_array(nrows);
	P->sos = nan_array(nrows);
	if (!P->press || !P->temp || !P->sos)
		return imufreq_error_set(P->c.err, IMUFREQ_ENOMEM, "%s: out of memory", P->c.name);
	return IMUFREQ_OK;
}

/* Comment lines: OpenRocket's events, imufreq's "# event NAME TIME_S". */
static int read_events(struct tparse *P)
{
	for (size_t i = 0; i < P->nlines; i++) {
		const struct line *l = &P->lines[i];
		if (l->len < 2 || (l->s[0] != '#' && l->s[0] != '%'))
			continue;
		if (P->fmt == F_OPENROCKET) {
			parse_or_event(l->s, l->len, P->t);
		} else if (P->fmt == F_IMUFREQ && l->len > 8 && strncmp(l->s, "# event ", 8) == 0) {
			char buf[128], ename[32];
			size_t n = l->len < sizeof buf ? l->len : sizeof buf - 1;
			memcpy(buf, l->s, n);
			buf[n] = '\0';
			double ts;
			if (sscanf(buf + 8, "%31s %lf", ename, &ts) != 2 || !isfinite(ts))
				return fail(&P->c, l->no, "expected \"# event NAME TIME_S\"");
			imufreq_trajectory_add_event(P->t, imufreq_trajectory_event_kind(ename), ts, ename);
		}
	}
	return IMUFREQ_OK;
}

/* The numbers of data line l into P->row, with the column's name in messages. */
static int parse_row(struct tparse *P, const struct line *l)
{
	size_t n = split(l->s, l->len, P->sep, P->f, P->fl, TRAJ_MAX_COLS);
	if (n != P->expect_fields)
		return fail(&P->c, l->no, "%zu fields, the header has %zu", n, P->expect_fields);
	for (size_t j = 0; j < n; j++)
		if (parse_field(P->f[j], P->fl[j], &P->row[j]) != 0) {
			char nm[128], un[64];
			if (j < P->nhf && !P->rocketpy_solution)
				name_unit(P->hf[j], P->hfl[j], nm, sizeof nm, un, sizeof un);
			else
				snprintf(nm, sizeof nm, "column %zu", j + 1);
			return fail(&P->c, l->no, "%s: \"%.*s\" is not a number", nm,
			            (int)(P->fl[j] > TRAJ_QUOTE_MAX ? TRAJ_QUOTE_MAX : P->fl[j]), P->f[j]);
		}
	return IMUFREQ_OK;
}

/* The optional columns of row r (present in t when the source has them). */
static void store_optional(struct tparse *P, size_t r)
{
	struct imufreq_trajectory *t = P->t;
	const struct cols *k = &P->k;
	const double *row = P->row;
	if (t->p_rad_s)
		t->p_rad_s[r] = get(&k->p, row);
	if (t->mass_kg) {
		t->mass_kg[r] = get(&k->mass, row);
		t->ix_kgm2[r] = get(&k->ix, row);
		t->iy_kgm2[r] = get(&k->iy, row);
		t->x_cg_m[r] = get(&k->xcg, row);
	}
	if (t->x_cp_m)
		t->x_cp_m[r] = get(&k->xcp, row);
	if (t->cn_alpha) {
		if (k->cn.idx >= 0) {
			t->cn_alpha[r] = get(&k->cn, row);
		} else {
			double a = get(&k->aoa, row), cn = get(&k->cnf, row);
			t->cn_alpha[r] = fabs(a) > CN_MIN_AOA_RAD ? cn / a : (double)NAN;
		}
	}
	if (t->north_m) {
		t->north_m[r] = get(&k->north, row);
		t->east_m[r] = get(&k->east, row);
		t->vz_mps[r] = get(&k->vz, row);
	}
	if (t->thrust_n) {
		t->thrust_n[r] = get(&k->thrust, row);
		t->drag_n[r] = get(&k->drag, row);
	}
	if (P->fmt == F_OPENROCKET && k->aref.idx >= 0 && isnan(t->s_ref_m2)) {
		double a = get(&k->aref, row);
		if (isfinite(a) && a > 0)
			t->s_ref_m2 = a;
	}
}

/* Data line l into row r: time (finite, never backwards), then every column. */
static int read_row(struct tparse *P, const struct line *l, size_t r)
{
	struct imufreq_trajectory *t = P->t;
	const struct cols *k = &P->k;
	const double *row = P->row;
	int st = parse_row(P, l);
	if (st)
		return st;
	double tt = get(&k->t, row);
	if (!isfinite(tt))
		return fail(&P->c, l->no, "time is not a finite number");
	if (r > 0 && tt < t->time_s[r - 1])
		return fail(&P->c, l->no, "time %.9g goes backwards (previous %.9g)", tt,
		            t->time_s[r - 1]);
	/* OpenRocket prints 5 significant digits, so late rows can share a time. */
	if (r > 0 && tt == t->time_s[r - 1])
		P->n_same_time++;
	t->time_s[r] = tt;
	double alt = get(&k->alt, row);
	if (isnan(alt) && k->alt_agl.idx >= 0)
		alt = get(&k->alt_agl, row) + P->site_altitude_m;
	t->alt_m[r] = alt;
	t->v_mps[r] = get(&k->v, row);
	if (k->vx.idx >= 0 && isnan(t->v_mps[r]))
		t->v_mps[r] = sqrt(pow(get(&k->vx, row), 2) + pow(get(&k->vy, row), 2) +
		                   pow(get(&k->vz, row), 2));
	t->mach[r] = get(&k->mach, row);
	t->qbar_pa[r] = get(&k->qbar, row);
	t->rho_kgm3[r] = get(&k->rho, row);
	P->press[r] = get(&k->press, row);
	P->temp[r] = get(&k->temp, row);
	P->sos[r] = get(&k->sos, row);
	store_optional(P, r);
	return trajectory_check_row(t, r, P->c.name, l->no, P->c.err);
}

static int read_rows(struct tparse *P)
{
	size_t r = 0;
	for (size_t i = P->hdr + 1; i < P->nlines; i++) {
		const struct line *l = &P->lines[i];
		if (l->len == 0 || l->s[0] == '#' || l->s[0] == '%')
			continue;
		int st = read_row(P, l, r);
		if (st)
			return st;
		r++;
	}
	return IMUFREQ_OK;
}

/* What the format's columns imply for the others, and the notes that say so. */
static void finish(struct tparse *P)
{
	struct imufreq_trajectory *t = P->t;
	const struct cols *k = &P->k;
	double site_altitude_m = P->site_altitude_m;
	/* OpenRocket: airspeed from Mach and speed of sound (Total velocity is over ground). */
	if (P->fmt == F_OPENROCKET && k->mach.idx >= 0 && k->sos.idx >= 0) {
		for (size_t i = 0; i < t->n; i++)
			if (isfinite(t->mach[i]) && isfinite(P->sos[i]))
				t->v_mps[i] = t->mach[i] * P->sos[i];
		add_note(t, "airspeed = Mach number x speed of sound (Total velocity is over ground)");
	}
	if (P->n_same_time)
		add_note(t, "%zu rows repeat the previous row's time (printed precision)",
		         P->n_same_time);
	/* A last row without end of line is kept; a cut inside its last field cannot be told
	 * from a writer that omits the final newline, so the user is told. */
	const struct line *last = &P->lines[P->nlines - 1];
	if (P->len > 0 && P->text[P->len - 1] != '\n' && last->s[0] != '#' && last->s[0] != '%')
		add_note(t, "line %ld has no end of line: kept, but if the file was cut there its "
		         "last value may be short", last->no);
	int used_atm = 0;
	derive(t, P->press, P->temp, P->sos, &used_atm);
	if (P->fmt == F_OPENROCKET) {
		if (k->press.idx >= 0 && k->temp.idx >= 0)
			add_note(t, "density = air pressure / (R air temperature) from the export");
		if (site_altitude_m != 0)
			add_note(t, "altitude above the site + %g m", site_altitude_m);
		double ign = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_IGNITION);
		t->t_ignition_s = isfinite(ign) ? ign : 0.0;
		if (t->cn_alpha && k->cn.idx < 0)
			add_note(t, "CN_alpha estimated as normal force coefficient / angle of attack "
			         "where |alpha| > %g deg (reference area %s)",
			         IMUFREQ_TRAJ_CN_MIN_AOA_DEG, isfinite(t->s_ref_m2) ? "from the export" : "unknown");
	}
	if (P->fmt == F_ROCKETPY) {
		if (P->rocketpy_solution)
			add_note(t, "RocketPy default export: the header names 11 columns but rows have "
			         "14; read as Flight.solution (t, x, y, z, vx, vy, vz, e0-e3, w1-w3)");
		if (P->rocketpy_ground || P->rocketpy_solution)
			add_note(t, "airspeed = speed over ground (the export has no free-stream speed)");
		if (k->alt.idx < 0 && site_altitude_m != 0)
			add_note(t, "altitude AGL + %g m", site_altitude_m);
	}
	if (used_atm)
		add_note(t, "density and/or speed of sound from USSA76 at the altitude");
}

int imufreq_trajectory_parse(struct imufreq_trajectory **out, const char *text, size_t len,
                             const char *name, double site_altitude_m,
                             struct imufreq_error *err)
{
	*out = NULL;
	struct tparse P;
	memset(&P, 0, sizeof P);
	P.c = (struct ctx){name ? name : "trajectory", err};
	P.text = text;
	P.len = len;
	P.site_altitude_m = site_altitude_m;
	int st = split_lines(&P);
	if (st) {
		free(P.lines);
		return st;
	}
	P.f = malloc(TRAJ_MAX_COLS * sizeof *P.f);
	P.fl = malloc(TRAJ_MAX_COLS * sizeof *P.fl);
	P.row = malloc(TRAJ_MAX_COLS * sizeof *P.row);
	if (!P.f || !P.fl || !P.row) {
		st = imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", P.c.name);
		goto done;
	}
	if ((st = find_header(&P)) || (st = split_header(&P)))
		goto done;
	if (P.fmt == F_IMUFREQ)
		st = map_imufreq(&P);
	else if (P.fmt == F_OPENROCKET)
		st = map_openrocket(&P);
	else
		st = map_rocketpy(&P);
	if (st || (st = alloc_result(&P)) || (st = read_events(&P)) || (st = read_rows(&P)))
		goto done;
	finish(&P);
	*out = P.t;
	P.t = NULL;
	st = IMUFREQ_OK;
done:
	free(P.hf);
	free(P.hfl);
	imufreq_trajectory_free(P.t);
	free(P.press);
	free(P.temp);
	free(P.sos);
	free(P.f);
	free(P.fl);
	free(P.row);
	free(P.lines);
	return st;
}

int imufreq_trajectory_read(struct imufreq_trajectory **out, const char *path,
                            double site_altitude_m, struct imufreq_error *err)
{
	*out = NULL;
	int is_stdin = strcmp(path, "-") == 0;
	FILE *fp = is_stdin ? stdin : fopen(path, "rb");
	if (fp == NULL)
		return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot open: %s", path,
		                         strerror(errno));
	char *buf = NULL;
	size_t len = 0;
	int st = imufreq_read_all_fd(fileno(fp), path, NULL, 0, TRAJ_MAX_BYTES, &buf, &len, err);
	if (st)
		goto done;
	st = imufreq_trajectory_parse(out, buf ? buf : "", len, is_stdin ? "stdin" : path,
	                              site_altitude_m, err);
done:
	free(buf);
	if (!is_stdin)
		fclose(fp);
	return st;
}
