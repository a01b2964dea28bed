/*
 * rocket_check.c: a rocket file's numbers must describe a possible rocket. A thrust of
 * 1e300 N or a mass of 1e-300 kg is positive and finite, so the parser took it, and
 * simulate then flew it to "apogee 0.000 m at -3.0000 s" with exit status 0 (issue 19).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rocket_check.h"

/*
 * Bounds far beyond any sounding rocket and still finite: products of them (thrust over
 * mass, qbar S l over an inertia) stay finite. A micro motor holds 0.8 g of propellant,
 * a Saturn V weighed 2.9e6 kg with 3.5e7 N of thrust; positions and lengths are metres
 * along a rocket or a launch site's altitude.
 */
#define MASS_MIN_KG 1e-4
#define MASS_MAX_KG 1e7
#define FORCE_MAX_N 1e8
#define INERTIA_MIN_KGM2 1e-12
#define INERTIA_MAX_KGM2 1e10
#define LENGTH_MAX_M 1e5
/* Points at which the thrust curve is sampled (besides its total impulse). */
#define THRUST_SAMPLES 4096
/* Longest JSON path kept for a message. */
#define PATH_MAX_LEN 256

struct range {
	const char *suffix, *unit;
	double lo, hi;   /* lo < 0: |v| <= hi */
	int zero_ok;     /* 0 is allowed too (a part without mass) */
};

static const struct range ranges[] = {
	{"_kgm2", "kg m^2", INERTIA_MIN_KGM2, INERTIA_MAX_KGM2, 1},
	{"_kg", "kg", MASS_MIN_KG, MASS_MAX_KG, 1},
	{"_n", "N", 0, FORCE_MAX_N, 0},
	{"_m", "m", -1, LENGTH_MAX_M, 0},
};

static int ends_with(const char *s, const char *suffix)
{
	size_t n = strlen(s), k = strlen(suffix);
	return n >= k && strcmp(s + n - k, suffix) == 0;
}

static int in_range(double v, const struct range *g)
{
	if (g->lo < 0)
		return fabs(v) <= g->hi;
	return (v >= g->lo && v <= g->hi) || (g->zero_ok && v == 0);
}

static int bad(struct imufreq_error *err, const char *name, const char *path, double v,
               const struct range *g)
{
	if (g->lo < 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s: %s: %g %s is not physical (-%g to %g %s)", name, path,
		                         v, g->unit, g->hi, g->hi, g->unit);
	return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: %s: %g %s is not physical (%s%g to "
	                         "%g %s)", name, path, v, g->unit, g->zero_ok && g->lo > 0 ? "0 or " : "",
	                         g->lo, g->hi, g->unit);
}

static int walk(const cJSON *obj, const char *path, const char *name,
                struct imufreq_error *err);

/* The objects inside array arr (at path): a table of rows, e.g. mass.table. */
static int walk_array(const cJSON *arr, const char *path, const char *name,
                      struct imufreq_error *err)
{
	int i = 0, st = IMUFREQ_OK;
	for (const cJSON *e = arr->child; e && !st; e = e->next, i++) {
		char q[PATH_MAX_LEN + 16];
		snprintf(q, sizeof q, "%s[%d]", path, i);
		if (cJSON_IsObject(e))
			st = walk(e, q, name, err);
	}
	return st;
}

/* Every number under the object obj (at path) whose key names a unit, in its range. */
static int walk(const cJSON *obj, const char *path, const char *name,
                struct imufreq_error *err)
{
	for (const cJSON *k = obj->child; k; k = k->next) {
		char p[PATH_MAX_LEN];
		snprintf(p, sizeof p, "%s%s%s", path, path[0] ? "." : "", k->string);
		int st = IMUFREQ_OK;
		if (cJSON_IsObject(k))
			st = walk(k, p, name, err);
		else if (cJSON_IsArray(k))
			st = walk_array(k, p, name, err);
		if (st)
			return st;
		if (!cJSON_IsNumber(k))
			continue;
		for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
			if (ends_with(k->string, ranges[i].suffix)) {
				if (!in_range(k->valuedouble, &ranges[i]))
					return bad(err, name, p, k->valuedouble, &ranges[i]);
				break;
			}
	}
	return IMUFREQ_OK;
}

int rocket_check_ranges(const struct imufreq_rocket *r, const char *name,
                        struct imufreq_error *err)
{
	const struct range thrust = {"", "N", 0, FORCE_MAX_N, 0};
	const struct range mass = {"", "kg", MASS_MIN_KG, MASS_MAX_KG, 0};
	const struct range inertia = {"", "kg m^2", INERTIA_MIN_KGM2, INERTIA_MAX_KGM2, 0};
	unsigned has = imufreq_rocket_has(r);
	double tb = imufreq_rocket_burn_time(r);
	if ((has & IMUFREQ_ROCKET_MOTOR) && isfinite(tb) && tb > 0) {
		for (int i = 0; i < THRUST_SAMPLES; i++) {
			double f = imufreq_rocket_thrust(r, tb * i / THRUST_SAMPLES);
			if (!in_range(f, &thrust))
				return bad(err, name, "motor (thrust)", f, &thrust);
		}
		double total = imufreq_rocket_total_impulse(r);
		if (!(total <= FORCE_MAX_N * tb))
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: motor: total impulse %g N s "
			                         "over %g s is not physical (a mean thrust above %g N)",
			                         name, total, tb, FORCE_MAX_N);
	}
	if (!(has & IMUFREQ_ROCKET_MASS))
		return IMUFREQ_OK;
	double ts[2] = {0, isfinite(tb) ? tb : 0};
	for (int i = 0; i < 2; i++) {
		struct imufreq_mass_props mp;
		imufreq_rocket_mass(r, ts[i], &mp);
		const char *when = i ? "mass at burnout" : "mass at lift-off";
		if (!in_range(mp.mass_kg, &mass))
			return bad(err, name, when, mp.mass_kg, &mass);
		if (!in_range(mp.ix_kgm2, &inertia))
			return bad(err, name, i ? "ix at burnout" : "ix at lift-off", mp.ix_kgm2, &inertia);
		if (!in_range(mp.iy_kgm2, &inertia))
			return bad(err, name, i ? "iy at burnout" : "iy at lift-off", mp.iy_kgm2, &inertia);
	}
	return IMUFREQ_OK;
}

int rocket_check_json(const cJSON *root, const char *name, struct imufreq_error *err)
{
	return cJSON_IsObject(root) ? walk(root, "", name, err) : IMUFREQ_OK;
}
