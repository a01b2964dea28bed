/*
 * RASP .eng reader. Hand-written because the format is line-based free text with
 * comments, which neither cJSON nor libcsv parses; see imufreq/eng.h for the layout.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imufreq/eng.h"
#include "rocket_file.h"

#define ENG_MAX_BYTES (16u << 20)

void imufreq_eng_free(struct imufreq_eng *e)
{
	if (e == NULL)
		return;
	free(e->t_s);
	free(e->f_n);
	free(e);
}

/* Next whitespace-separated token in [*p, end); returns its length, 0 at end. */
static size_t token(const char **p, const char *end, const char **start)
{
	const char *s = *p;
	while (s < end && (*s == ' ' || *s == '\t' || *s == '\r'))
		s++;
	const char *t = s;
	while (t < end && *t != ' ' && *t != '\t' && *t != '\r')
		t++;
	*start = s;
	*p = t;
	return (size_t)(t - s);
}

static int parse_num(const char *s, size_t n, double *out)
{
	char buf[64];
	if (n == 0 || n >= sizeof buf)
		return -1;
	memcpy(buf, s, n);
	buf[n] = '\0';
	char *endp;
	errno = 0;
	double v = strtod(buf, &endp);
	if (*endp != '\0' || errno == ERANGE || !isfinite(v))
		return -1;
	*out = v;
	return 0;
}

static void copy_tok(char *dst, size_t cap, const char *s, size_t n)
{
	if (n >= cap)
		n = cap - 1;
	memcpy(dst, s, n);
	dst[n] = '\0';
}

static int push(struct imufreq_eng *e, size_t *cap, double t, double f)
{
	if (e->n == *cap) {
		size_t nc = *cap ? *cap * 2 : 32;
		double *nt = realloc(e->t_s, nc * sizeof *nt);
		if (nt == NULL)
			return -1;
		e->t_s = nt;
		double *nf = realloc(e->f_n, nc * sizeof *nf);
		if (nf == NULL)
			return -1;
		e->f_n = nf;
		*cap = nc;
	}
	e->t_s[e->n] = t;
	e->f_n[e->n] = f;
	e->n++;
	return 0;
}

/* A line holds at most this many fields that matter (the header has ENG_HEADER_FIELDS). */
#define ENG_MAX_FIELDS 8
#define ENG_HEADER_FIELDS 7
/* Bytes of an offending field quoted in a message. */
#define ENG_QUOTE_MAX 40

/* One line cut into whitespace-separated fields (comments after ';' removed). */
struct eng_line {
	const char *tok[ENG_MAX_FIELDS];
	size_t tl[ENG_MAX_FIELDS];
	size_t nt; /* fields found, possibly more than ENG_MAX_FIELDS */
};

static void split_fields(const char *cur, const char *le, struct eng_line *l)
{
	const char *semi = memchr(cur, ';', (size_t)(le - cur));
	if (semi)
		le = semi;
	l->nt = 0;
	for (;;) {
		const char *s;
		size_t n = token(&cur, le, &s);
		if (n == 0)
			break;
		if (l->nt < ENG_MAX_FIELDS) {
			l->tok[l->nt] = s;
			l->tl[l->nt] = n;
		}
		l->nt++;
	}
}

static int quote_len(size_t n)
{
	return (int)(n > ENG_QUOTE_MAX ? ENG_QUOTE_MAX : n);
}

/* The motor header: name diameter_mm length_mm delays propellant_kg total_kg manufacturer. */
static int parse_header(struct imufreq_eng *e, const struct eng_line *l, const char *name,
                        long line, struct imufreq_error *err)
{
	if (l->nt != ENG_HEADER_FIELDS)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld: header needs 7 fields (name diameter_mm "
		                         "length_mm delays propellant_kg total_kg "
		                         "manufacturer), found %zu", name, line, l->nt);
	static const char *what[] = {"diameter_mm", "length_mm", "propellant_kg", "total_kg"};
	double *dst[] = {&e->diameter_mm, &e->length_mm, &e->propellant_kg, &e->total_kg};
	const size_t idx[] = {1, 2, 4, 5};
	for (int k = 0; k < 4; k++)
		if (parse_num(l->tok[idx[k]], l->tl[idx[k]], dst[k]) != 0 || *dst[k] < 0)
			return imufreq_error_set(err, IMUFREQ_EFORMAT,
			                         "%s:%ld: header %s \"%.*s\" is not a "
			                         "non-negative number", name, line, what[k],
			                         quote_len(l->tl[idx[k]]), l->tok[idx[k]]);
	copy_tok(e->name, sizeof e->name, l->tok[0], l->tl[0]);
	copy_tok(e->delays, sizeof e->delays, l->tok[3], l->tl[3]);
	copy_tok(e->manufacturer, sizeof e->manufacturer, l->tok[6], l->tl[6]);
	return IMUFREQ_OK;
}

/*
 * One "time_s thrust_n" point. *stop is set at a second motor's header (only the first
 * motor is read); cut says the line had no end of line.
 */
static int parse_point(struct imufreq_eng *e, size_t *cap, const struct eng_line *l, int cut,
                       const char *name, long line, int *stop, struct imufreq_error *err)
{
	double t, f;
	if (l->nt == ENG_HEADER_FIELDS && parse_num(l->tok[0], l->tl[0], &t) != 0 && e->n > 1) {
		*stop = 1;
		return IMUFREQ_OK;
	}
	if (l->nt != 2)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld: expected \"time_s thrust_n\", found %zu fields",
		                         name, line, l->nt);
	if (parse_num(l->tok[0], l->tl[0], &t) != 0 || parse_num(l->tok[1], l->tl[1], &f) != 0) {
		int bad = parse_num(l->tok[0], l->tl[0], &t) != 0 ? 0 : 1;
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s:%ld: %s \"%.*s\" is not a number",
		                         name, line, bad == 0 ? "time" : "thrust",
		                         quote_len(l->tl[bad]), l->tok[bad]);
	}
	if (f < 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s:%ld: thrust %g is negative", name,
		                         line, f);
	if (t == 0 && e->n == 1) {
		e->f_n[0] = f; /* an explicit first point at t = 0 replaces the implicit one */
		return IMUFREQ_OK;
	}
	if (!(t > e->t_s[e->n - 1]))
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld: time %g does not increase (previous %g)", name, line,
		                         t, e->t_s[e->n - 1]);
	if (e->n >= IMUFREQ_ENG_MAX_POINTS)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "%s:%ld: more than %d points", name,
		                         line, IMUFREQ_ENG_MAX_POINTS);
	if (push(e, cap, t, f) != 0)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
	/* A last point without end of line whose thrust is not the burnout 0: the file
	 * was most likely cut inside it (its number may be short), so it is refused. */
	if (cut && f > 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld: last point (thrust %g N) has no end of line "
		                         "and the curve does not end at 0 N: file cut?",
		                         name, line, f);
	return IMUFREQ_OK;
}

/* What a whole curve needs: a header, a thrust point, some impulse. */
static int check_curve(const struct imufreq_eng *e, int have_header, const char *name,
                       long line, struct imufreq_error *err)
{
	if (!have_header)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "%s: no motor header line", name);
	if (e->n < 2)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "%s:%ld: no thrust points after the "
		                         "header", name, line);
	if (!(imufreq_eng_total_impulse(e) > 0))
		return imufreq_error_set(err, IMUFREQ_ENODATA, "%s: total impulse is zero", name);
	return IMUFREQ_OK;
}

int imufreq_eng_parse(struct imufreq_eng **out, const char *text, size_t len, const char *name,
                      struct imufreq_error *err)
{
	*out = NULL;
	struct imufreq_eng *e = calloc(1, sizeof *e);
	size_t cap = 0;
	if (e == NULL)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
	int have_header = 0, stop = 0;
	long line = 0;
	const char *p = text, *end = text + len;
	int status = IMUFREQ_OK;
	while (p < end && !stop) {
		const char *eol = memchr(p, '\n', (size_t)(end - p));
		const char *le = eol ? eol : end;
		line++;
		const char *cur = p;
		p = eol ? eol + 1 : end;
		struct eng_line l;
		split_fields(cur, le, &l);
		if (l.nt == 0)
			continue;
		if (have_header) {
			status = parse_point(e, &cap, &l, eol == NULL, name, line, &stop, err);
		} else if (!(status = parse_header(e, &l, name, line, err))) {
			have_header = 1;
			if (push(e, &cap, 0.0, 0.0) != 0)
				status = imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
		}
		if (status)
			goto fail;
	}
	if ((status = check_curve(e, have_header, name, line, err)))
		goto fail;
	*out = e;
	return IMUFREQ_OK;
fail:
	imufreq_eng_free(e);
	return status;
}

int imufreq_eng_read(struct imufreq_eng **out, const char *path, struct imufreq_error *err)
{
	*out = NULL;
	char *buf = NULL;
	size_t len = 0;
	int status = rocket_read_file(path, ENG_MAX_BYTES, &buf, &len, err);
	if (!status)
		status = imufreq_eng_parse(out, buf ? buf : "", len, path, err);
	free(buf);
	return status;
}

double imufreq_eng_total_impulse(const struct imufreq_eng *e)
{
	double s = 0;
	for (size_t i = 1; i < e->n; i++)
		s += 0.5 * (e->f_n[i] + e->f_n[i - 1]) * (e->t_s[i] - e->t_s[i - 1]);
	return s;
}
