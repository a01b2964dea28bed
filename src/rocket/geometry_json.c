/*
 * geometry_json.c: the rocket file's "geometry" object (schema in imufreq-rocket(5)).
 * Every error names the JSON path; unknown keys are errors so that a misspelt key
 * ("root_cord_m") is not silently replaced by a default. The checks of the values against
 * each other (fins on the body, diameters that join) are aero's
 * imufreq_aero_geometry_check(), made before any coefficient is computed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "geometry_json.h"

/* "notes": a string or an array of strings, allowed in every object (as in the rest of the
 * rocket file) and ignored. */
static int check_notes(const cJSON *n, const char *path, struct imufreq_error *err)
{
	if (cJSON_IsString(n))
		return IMUFREQ_OK;
	if (cJSON_IsArray(n)) {
		for (const cJSON *e = n->child; e; e = e->next)
			if (!cJSON_IsString(e))
				return imufreq_error_set(err, IMUFREQ_EFORMAT,
				                         "%s.notes: expected strings", path);
		return IMUFREQ_OK;
	}
	return imufreq_error_set(err, IMUFREQ_EFORMAT,
	                         "%s.notes: expected a string or an array of strings", path);
}

/* Reject keys of obj that are not in the NULL-terminated list (or "notes"). */
static int only_keys(const cJSON *obj, const char *path, const char *const *keys,
                     struct imufreq_error *err)
{
	for (const cJSON *it = obj->child; it; it = it->next) {
		if (it->string && strcmp(it->string, "notes") == 0 && it == cJSON_GetObjectItemCaseSensitive(obj, "notes")) {
			int rc = check_notes(it, path, err);
			if (rc)
				return rc;
			continue;
		}
		for (const cJSON *prev = obj->child; prev != it; prev = prev->next)
			if (prev->string && it->string && strcmp(prev->string, it->string) == 0)
				return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: duplicate key",
				                         path, it->string);
		int known = 0;
		for (const char *const *k = keys; *k; k++)
			if (it->string && strcmp(it->string, *k) == 0)
				known = 1;
		if (!known)
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: unknown key", path,
			                         it->string ? it->string : "?");
	}
	return IMUFREQ_OK;
}

static int need_object(const cJSON *n, const char *path, struct imufreq_error *err)
{
	if (!cJSON_IsObject(n))
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: expected an object", path);
	return IMUFREQ_OK;
}

/* A number member; *out untouched when absent and not required. */
static int get_number(const cJSON *obj, const char *path, const char *key, int required,
                      double *out, struct imufreq_error *err)
{
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v) {
		if (required)
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: missing", path, key);
		return IMUFREQ_OK;
	}
	if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble))
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: expected a finite number", path, key);
	*out = v->valuedouble;
	return IMUFREQ_OK;
}

static int get_string(const cJSON *obj, const char *path, const char *key, int required,
                      const char **out, struct imufreq_error *err)
{
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v) {
		if (required)
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: missing", path, key);
		return IMUFREQ_OK;
	}
	if (!cJSON_IsString(v) || !v->valuestring)
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.%s: expected a string", path, key);
	*out = v->valuestring;
	return IMUFREQ_OK;
}

static int parse_nose(const cJSON *n, const char *path, struct imufreq_aero_nose *nose,
                      struct imufreq_error *err)
{
	static const char *const keys[] = {"shape", "length_m", "diameter_m", "power", "haack_c",
	                                   NULL};
	int rc;
	const char *shape = NULL;
	if ((rc = need_object(n, path, err)) || (rc = only_keys(n, path, keys, err)) ||
	    (rc = get_string(n, path, "shape", 1, &shape, err)) ||
	    (rc = get_number(n, path, "length_m", 1, &nose->length_m, err)) ||
	    (rc = get_number(n, path, "diameter_m", 1, &nose->diameter_m, err)))
		return rc;
	static const struct { const char *name; enum imufreq_aero_nose_shape s; } shapes[] = {
		{"cone", IMUFREQ_AERO_NOSE_CONE},       {"ogive", IMUFREQ_AERO_NOSE_OGIVE},
		{"ellipsoid", IMUFREQ_AERO_NOSE_ELLIPSOID}, {"power", IMUFREQ_AERO_NOSE_POWER},
		{"haack", IMUFREQ_AERO_NOSE_HAACK},     {"von_karman", IMUFREQ_AERO_NOSE_HAACK},
	};
	size_t i;
	for (i = 0; i < sizeof shapes / sizeof shapes[0]; i++)
		if (strcmp(shape, shapes[i].name) == 0)
			break;
	if (i == sizeof shapes / sizeof shapes[0])
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.shape: \"%s\" is not one of cone, ogive, ellipsoid, "
		                         "power, haack, von_karman", path, shape);
	nose->shape = shapes[i].s;
	const cJSON *pw = cJSON_GetObjectItemCaseSensitive(n, "power");
	const cJSON *hc = cJSON_GetObjectItemCaseSensitive(n, "haack_c");
	if (pw && nose->shape != IMUFREQ_AERO_NOSE_POWER)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.power: only for the \"power\" shape", path);
	if (hc && (nose->shape != IMUFREQ_AERO_NOSE_HAACK || strcmp(shape, "von_karman") == 0))
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.haack_c: only for the \"haack\" shape", path);
	nose->param = nose->shape == IMUFREQ_AERO_NOSE_POWER ? 0.5 : 0.0;
	if ((rc = get_number(n, path, "power", 0, &nose->param, err)) ||
	    (rc = get_number(n, path, "haack_c", 0, &nose->param, err)))
		return rc;
	return IMUFREQ_OK;
}

static int parse_body(const cJSON *n, const char *path, double d_prev,
                      struct imufreq_aero_body *b, struct imufreq_error *err)
{
	static const char *const tube_keys[] = {"type", "length_m", "diameter_m", NULL};
	static const char *const tr_keys[] = {"type", "length_m", "aft_diameter_m", NULL};
	int rc;
	const char *type = NULL;
	if ((rc = need_object(n, path, err)) || (rc = get_string(n, path, "type", 1, &type, err)))
		return rc;
	if (strcmp(type, "tube") == 0) {
		b->kind = IMUFREQ_AERO_TUBE;
		if ((rc = only_keys(n, path, tube_keys, err)) ||
		    (rc = get_number(n, path, "diameter_m", 1, &b->d_aft_m, err)))
			return rc;
	} else if (strcmp(type, "transition") == 0 || strcmp(type, "boattail") == 0) {
		b->kind = IMUFREQ_AERO_TRANSITION;
		if ((rc = only_keys(n, path, tr_keys, err)) ||
		    (rc = get_number(n, path, "aft_diameter_m", 1, &b->d_aft_m, err)))
			return rc;
		if (type[0] == 'b' && !(b->d_aft_m < d_prev))
			return imufreq_error_set(err, IMUFREQ_EFORMAT,
			                         "%s.aft_diameter_m: a boattail must narrow (%g m after "
			                         "%g m)", path, b->d_aft_m, d_prev);
	} else {
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.type: \"%s\" is not one of tube, transition, boattail",
		                         path, type);
	}
	return get_number(n, path, "length_m", 1, &b->length_m, err);
}

static int parse_fins(const cJSON *n, const char *path, struct imufreq_aero_fins *f,
                      struct imufreq_error *err)
{
	static const char *const keys[] = {"count", "root_chord_m", "tip_chord_m", "span_m",
	                                   "sweep_m", "sweep_deg", "thickness_m", "section",
	                                   "cant_deg", "x_le_m", NULL};
	int rc;
	double count = 0, sweep_deg = NAN, cant_deg = 0.0;
	const char *section = "flat";
	f->sweep_m = NAN;
	if ((rc = need_object(n, path, err)) || (rc = only_keys(n, path, keys, err)) ||
	    (rc = get_number(n, path, "count", 1, &count, err)) ||
	    (rc = get_number(n, path, "root_chord_m", 1, &f->root_chord_m, err)) ||
	    (rc = get_number(n, path, "tip_chord_m", 1, &f->tip_chord_m, err)) ||
	    (rc = get_number(n, path, "span_m", 1, &f->span_m, err)) ||
	    (rc = get_number(n, path, "sweep_m", 0, &f->sweep_m, err)) ||
	    (rc = get_number(n, path, "sweep_deg", 0, &sweep_deg, err)) ||
	    (rc = get_number(n, path, "thickness_m", 1, &f->thickness_m, err)) ||
	    (rc = get_string(n, path, "section", 0, &section, err)) ||
	    (rc = get_number(n, path, "cant_deg", 0, &cant_deg, err)) ||
	    (rc = get_number(n, path, "x_le_m", 1, &f->x_le_m, err)))
		return rc;
	if (count != floor(count) || count < 1 || count > 16)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.count: must be a whole number 1 to 16 (got %g)", path,
		                         count);
	f->count = (int)count;
	if (isfinite(f->sweep_m) && isfinite(sweep_deg))
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s: give sweep_m or sweep_deg, not both", path);
	if (isfinite(sweep_deg)) {
		if (!(fabs(sweep_deg) < 80.0))
			return imufreq_error_set(err, IMUFREQ_EFORMAT,
			                         "%s.sweep_deg: must be within +-80 deg (got %g)", path,
			                         sweep_deg);
		f->sweep_m = f->span_m * tan(sweep_deg * M_PI / 180.0);
	}
	if (!isfinite(f->sweep_m))
		f->sweep_m = 0.0;
	static const struct { const char *name; enum imufreq_aero_fin_section s; } secs[] = {
		{"flat", IMUFREQ_AERO_FIN_FLAT},
		{"rounded", IMUFREQ_AERO_FIN_ROUNDED},
		{"wedge", IMUFREQ_AERO_FIN_WEDGE},
		{"double_wedge", IMUFREQ_AERO_FIN_DOUBLE_WEDGE},
	};
	size_t i;
	for (i = 0; i < sizeof secs / sizeof secs[0]; i++)
		if (strcmp(section, secs[i].name) == 0)
			break;
	if (i == sizeof secs / sizeof secs[0])
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.section: \"%s\" is not one of flat, rounded, wedge, "
		                         "double_wedge", path, section);
	f->section = secs[i].s;
	f->cant_rad = cant_deg * M_PI / 180.0;
	return IMUFREQ_OK;
}

static int parse(const cJSON *node, const char *path, struct imufreq_aero_geometry *g,
                 struct imufreq_error *err)
{
	static const char *const keys[] = {"nose", "body", "fins", "nozzle_exit_diameter_m",
	                                   "roughness_m", "base_drag", "supersonic_fins", NULL};
	char sub[256];
	int rc;
	if ((rc = need_object(node, path, err)) || (rc = only_keys(node, path, keys, err)))
		return rc;
	const cJSON *nose = cJSON_GetObjectItemCaseSensitive(node, "nose");
	if (!nose)
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.nose: missing", path);
	snprintf(sub, sizeof sub, "%s.nose", path);
	if ((rc = parse_nose(nose, sub, &g->nose, err)))
		return rc;

	const cJSON *body = cJSON_GetObjectItemCaseSensitive(node, "body");
	if (body) {
		if (!cJSON_IsArray(body))
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.body: expected an array", path);
		int nb = cJSON_GetArraySize(body);
		if (nb > IMUFREQ_AERO_MAX_BODY)
			return imufreq_error_set(err, IMUFREQ_ELIMIT,
			                         "%s.body: %d sections, at most %d", path, nb,
			                         IMUFREQ_AERO_MAX_BODY);
		double d_prev = g->nose.diameter_m;
		int i = 0;
		for (const cJSON *it = body->child; it; it = it->next, i++) {
			snprintf(sub, sizeof sub, "%s.body[%d]", path, i);
			if ((rc = parse_body(it, sub, d_prev, &g->body[i], err)))
				return rc;
			d_prev = g->body[i].d_aft_m;
		}
		g->n_body = (size_t)nb;
	}

	const cJSON *fins = cJSON_GetObjectItemCaseSensitive(node, "fins");
	if (fins) {
		if (!cJSON_IsArray(fins))
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s.fins: expected an array", path);
		int nf = cJSON_GetArraySize(fins);
		if (nf > IMUFREQ_AERO_MAX_FINS)
			return imufreq_error_set(err, IMUFREQ_ELIMIT,
			                         "%s.fins: %d fin sets, at most %d", path, nf,
			                         IMUFREQ_AERO_MAX_FINS);
		int i = 0;
		for (const cJSON *it = fins->child; it; it = it->next, i++) {
			snprintf(sub, sizeof sub, "%s.fins[%d]", path, i);
			if ((rc = parse_fins(it, sub, &g->fins[i], err)))
				return rc;
		}
		g->n_fins = (size_t)nf;
	}

	if ((rc = get_number(node, path, "nozzle_exit_diameter_m", 0, &g->nozzle_exit_d_m, err)) ||
	    (rc = get_number(node, path, "roughness_m", 0, &g->roughness_m, err)))
		return rc;
	const char *base = "mcdrag", *sfins = "busemann";
	if ((rc = get_string(node, path, "base_drag", 0, &base, err)) ||
	    (rc = get_string(node, path, "supersonic_fins", 0, &sfins, err)))
		return rc;
	if (strcmp(base, "paper") == 0)
		g->models |= IMUFREQ_AERO_BASE_PAPER;
	else if (strcmp(base, "mcdrag") != 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.base_drag: \"%s\" is not one of mcdrag, paper", path, base);
	if (strcmp(sfins, "linear") == 0)
		g->models |= IMUFREQ_AERO_FINS_LINEAR;
	else if (strcmp(sfins, "busemann") != 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s.supersonic_fins: \"%s\" is not one of busemann, linear",
		                         path, sfins);
	return IMUFREQ_OK;
}

void imufreq_aero_geometry_init(struct imufreq_aero_geometry *g)
{
	memset(g, 0, sizeof *g);
	g->nose.shape = IMUFREQ_AERO_NOSE_OGIVE;
}

int rocket_geometry_from_json(const cJSON *node, const char *path,
                              struct imufreq_aero_geometry *out, struct imufreq_error *err)
{
	imufreq_aero_geometry_init(out);
	return parse(node, path ? path : "geometry", out, err);
}
