/*
 * report_theory.c: the outputs of `imufreq theory` (imufreq-report(5), "theory table"):
 * the table as CSV or JSON, and the terminal summary.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/report.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "jsonw.h"
#include "report_internal.h"


/* Percent in the summary's band wording. */
#define PERCENT 100.0

static const char *phase_name(int ph)
{
	static const char *const n[] = {"pad", "rail", "boost", "coast", "descent"};
	return ph >= 0 && ph < (int)(sizeof n / sizeof n[0]) ? n[ph] : "?";
}

static const char *source_name(int s)
{
	switch (s) {
	case IMUFREQ_TRAJ_IMUFREQ: return "imufreq";
	case IMUFREQ_TRAJ_OPENROCKET: return "openrocket";
	case IMUFREQ_TRAJ_ROCKETPY: return "rocketpy";
	case IMUFREQ_TRAJ_POINT_MASS: return "point-mass";
	default: return "unknown";
	}
}

/* The table's columns: name and the value at a point. */
struct column {
	const char *name;
	double (*get)(const struct imufreq_theory_point *p);
};

#define GETTER(nm, expr) \
	static double get_##nm(const struct imufreq_theory_point *p) { return (expr); }
GETTER(time, p->t_s)
GETTER(alt, p->alt_m)
GETTER(mach, p->in.mach)
GETTER(v, p->in.v_mps)
GETTER(qbar, p->sp.qbar_pa)
GETTER(rho, p->in.rho_kgm3)
GETTER(p, p->in.p_rad_s)
GETTER(mass, p->in.mass_kg)
GETTER(ix, p->in.ix_kgm2)
GETTER(iy, p->in.iy_kgm2)
GETTER(xcg, p->in.x_cg_m)
GETTER(xcp, p->in.x_cp_m)
GETTER(sm, p->sp.static_margin_cal)
GETTER(cn, p->in.cn_alpha)
GETTER(cma, p->sp.cm_alpha)
GETTER(cmq, p->in.cm_q)
GETTER(cmad, p->in.cm_alphadot)
GETTER(na, p->sp.n_alpha)
GETTER(ma, p->sp.m_alpha)
GETTER(mq, p->sp.m_q)
GETTER(mad, p->sp.m_alphadot)
GETTER(wn, p->sp.omega_n)
GETTER(fn, p->sp.omega_n / (2 * M_PI))
GETTER(zeta, p->sp.zeta)
GETTER(w, p->sp.omega)
GETTER(wr, p->sp.omega_r)
GETTER(w1, p->sp.omega_1)
GETTER(w2, p->sp.omega_2)
GETTER(w1b, p->sp.omega_1_body)
GETTER(w2b, p->sp.omega_2_body)
GETTER(pc, p->sp.p_crit)
GETTER(pch, p->sp.p_crit / (2 * M_PI))

static const struct column columns[] = {
	{"time_s", get_time}, {"alt_m", get_alt}, {"mach", get_mach}, {"v_mps", get_v},
	{"qbar_pa", get_qbar}, {"rho_kgm3", get_rho}, {"p_rad_s", get_p}, {"mass_kg", get_mass},
	{"ix_kgm2", get_ix}, {"iy_kgm2", get_iy}, {"x_cg_m", get_xcg}, {"x_cp_m", get_xcp},
	{"static_margin_cal", get_sm}, {"cn_alpha", get_cn}, {"cm_alpha", get_cma},
	{"cm_q", get_cmq}, {"cm_alphadot", get_cmad}, {"n_alpha_mps2", get_na},
	{"m_alpha_s2", get_ma}, {"m_q_s", get_mq}, {"m_alphadot_s", get_mad},
	{"omega_n_rad_s", get_wn}, {"f_n_hz", get_fn}, {"zeta", get_zeta},
	{"omega_rad_s", get_w}, {"omega_r_rad_s", get_wr}, {"omega_1_rad_s", get_w1},
	{"omega_2_rad_s", get_w2}, {"omega_1_body_rad_s", get_w1b},
	{"omega_2_body_rad_s", get_w2b}, {"p_crit_rad_s", get_pc}, {"p_crit_hz", get_pch},
};
#define NCOL (sizeof columns / sizeof columns[0])

/* ---- CSV ---- */

static void put_num(FILE *fp, double v)
{
	if (isnan(v))
		fputs("NaN", fp);
	else
		fprintf(fp, "%.10g", v);
}

int imufreq_report_theory_csv(FILE *fp, const struct imufreq_theory_run_result *r,
                              struct imufreq_error *err)
{
	const struct imufreq_theory_point *p = r->points;
	fputs("phase", fp);
	for (size_t j = 0; j < NCOL; j++)
		fprintf(fp, ",%s", columns[j].name);
	fputs(",undefined\n", fp);
	for (size_t i = 0; i < r->trajectory->n && !ferror(fp); i++) {
		fputs(phase_name(p[i].phase), fp);
		for (size_t j = 0; j < NCOL; j++) {
			fputc(',', fp);
			put_num(fp, columns[j].get(&p[i]));
		}
		/* Reasons are fixed strings without quotes; quoted because they hold commas. */
		if (p[i].sp.undefined_reason)
			fprintf(fp, ",\"%s\"\n", p[i].sp.undefined_reason);
		else
			fputs(",\n", fp);
	}
	if (ferror(fp))
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot write the table: %s",
		                         errno ? strerror(errno) : "write error");
	return IMUFREQ_OK;
}

/* ---- JSON ---- */

static int sources_json(cJSON *o, unsigned s)
{
	static const struct {
		unsigned bit;
		const char *what;
	} b[] = {
		{IMUFREQ_SRC_MASS_TRAJ, "mass properties from the trajectory"},
		{IMUFREQ_SRC_MASS_ROCKET, "mass properties from the rocket file"},
		{IMUFREQ_SRC_CN_TRAJ, "cn_alpha from the trajectory"},
		{IMUFREQ_SRC_CN_ROCKET, "cn_alpha from the rocket file"},
		{IMUFREQ_SRC_XCP_TRAJ, "x_cp from the trajectory"},
		{IMUFREQ_SRC_XCP_ROCKET, "x_cp from the rocket file"},
		{IMUFREQ_SRC_CMAD_ZERO, "cm_alphadot not given: taken as 0"},
		{IMUFREQ_SRC_P_FIXED, "roll rate from --roll-rate"},
		{IMUFREQ_SRC_P_TRAJ, "roll rate from the trajectory"},
	};
	cJSON *a = cJSON_AddArrayToObject(o, "input_sources");
	JSON_TRYP(a);
	for (size_t i = 0; i < sizeof b / sizeof b[0]; i++)
		if (s & b[i].bit)
			JSON_TRY(imufreq_report_append_string(a, b[i].what));
	return IMUFREQ_OK;
}

static int windows_json(cJSON *o, const struct imufreq_theory_summary *s)
{
	cJSON *w = cJSON_AddArrayToObject(o, "resonance_windows");
	JSON_TRYP(w);
	for (size_t i = 0; i < s->n_windows; i++) {
		cJSON *e = imufreq_report_append_object(w);
		JSON_TRYP(e);
		JSON_TRYP(cJSON_AddNumberToObject(e, "t0_s", s->windows[i].t0_s));
		JSON_TRYP(cJSON_AddNumberToObject(e, "t1_s", s->windows[i].t1_s));
		JSON_TRYP(cJSON_AddNumberToObject(e, "closest_p_over_p_crit", s->windows[i].closest_ratio));
	}
	return IMUFREQ_OK;
}

static int summary_json(cJSON *root, const struct imufreq_theory_summary *s, double band)
{
	cJSON *o = cJSON_AddObjectToObject(root, "summary");
	JSON_TRYP(o);
	JSON_TRY(report_add_nullable(o, "f_n_boost_min_hz", s->f_boost_min_hz));
	JSON_TRY(report_add_nullable(o, "f_n_boost_max_hz", s->f_boost_max_hz));
	JSON_TRY(report_add_nullable(o, "f_n_coast_min_hz", s->f_coast_min_hz));
	JSON_TRY(report_add_nullable(o, "f_n_coast_max_hz", s->f_coast_max_hz));
	JSON_TRY(report_add_nullable(o, "zeta_min", s->zeta_min));
	JSON_TRY(report_add_nullable(o, "zeta_min_time_s", s->t_zeta_min));
	JSON_TRY(report_add_nullable(o, "mach_max", s->mach_max));
	JSON_TRY(report_add_nullable(o, "mach_max_time_s", s->t_mach_max));
	JSON_TRY(report_add_nullable(o, "alt_max_m", s->alt_max_m));
	JSON_TRY(report_add_nullable(o, "qbar_max_pa", s->qbar_max_pa));
	JSON_TRY(imufreq_report_add_count(o, "points", s->n_points));
	JSON_TRY(imufreq_report_add_count(o, "points_undefined", s->n_undefined));
	JSON_TRY(report_add_string_or_null(o, "first_undefined_reason", s->first_reason));
	JSON_TRYP(cJSON_AddNumberToObject(o, "resonance_band", band));
	JSON_TRY(windows_json(o, s));
	JSON_TRY(imufreq_report_add_count(o, "resonance_windows_dropped", s->n_windows_dropped));
	return sources_json(o, s->sources);
}

static int trajectory_json(cJSON *root, const char *name, const struct imufreq_trajectory *t)
{
	cJSON *tr = cJSON_AddObjectToObject(root, "trajectory");
	JSON_TRYP(tr);
	JSON_TRYP(cJSON_AddStringToObject(tr, "source", source_name(t->source)));
	JSON_TRY(report_add_string_or_null(tr, "file", name));
	JSON_TRYP(cJSON_AddNumberToObject(tr, "t_ignition_s", t->t_ignition_s));
	JSON_TRYP(cJSON_AddStringToObject(tr, "notes", t->notes));
	cJSON *ev = cJSON_AddArrayToObject(tr, "events");
	JSON_TRYP(ev);
	for (size_t i = 0; i < t->n_events; i++) {
		cJSON *e = imufreq_report_append_object(ev);
		JSON_TRYP(e);
		JSON_TRYP(cJSON_AddStringToObject(e, "name", t->events[i].name));
		JSON_TRYP(cJSON_AddNumberToObject(e, "t_s", t->events[i].t_s));
	}
	return IMUFREQ_OK;
}

/* The table column by column: one array per column, points in order. */
static int points_json(cJSON *root, const struct imufreq_theory_point *p, size_t n)
{
	cJSON *pts = cJSON_AddObjectToObject(root, "points");
	JSON_TRYP(pts);
	cJSON *ph = cJSON_AddArrayToObject(pts, "phase");
	JSON_TRYP(ph);
	for (size_t i = 0; i < n; i++)
		JSON_TRY(imufreq_report_append_string(ph, phase_name(p[i].phase)));
	for (size_t j = 0; j < NCOL; j++) {
		cJSON *a = cJSON_AddArrayToObject(pts, columns[j].name);
		JSON_TRYP(a);
		for (size_t i = 0; i < n; i++)
			JSON_TRY(imufreq_report_append_number(a, columns[j].get(&p[i])));
	}
	cJSON *u = cJSON_AddArrayToObject(pts, "undefined");
	JSON_TRYP(u);
	for (size_t i = 0; i < n; i++)
		JSON_TRY(report_append_item(u, p[i].sp.undefined_reason
		                                   ? cJSON_CreateString(p[i].sp.undefined_reason)
		                                   : cJSON_CreateNull()));
	return IMUFREQ_OK;
}

static int theory_json(cJSON *root, const struct imufreq_theory_run_options *o,
                       const struct imufreq_theory_run_result *r)
{
	JSON_TRYP(cJSON_AddStringToObject(root, "imufreq", imufreq_version()));
	JSON_TRYP(cJSON_AddStringToObject(root, "command", "theory"));
	cJSON *ro = cJSON_AddObjectToObject(root, "rocket");
	JSON_TRYP(ro);
	JSON_TRYP(cJSON_AddStringToObject(ro, "file", o->rocket_name ? o->rocket_name : ""));
	JSON_TRYP(cJSON_AddStringToObject(ro, "name", imufreq_rocket_name(o->rocket)));
	JSON_TRY(trajectory_json(root, o->trajectory_name, r->trajectory));
	JSON_TRY(summary_json(root, &r->summary, o->band));
	return points_json(root, r->points, r->summary.n_points);
}

int imufreq_report_theory_json(char **text, const struct imufreq_theory_run_options *o,
                               const struct imufreq_theory_run_result *r,
                               struct imufreq_error *err)
{
	*text = NULL;
	cJSON *root = cJSON_CreateObject();
	int rc = root ? theory_json(root, o, r) : IMUFREQ_ENOMEM;
	if (rc)
		imufreq_error_set(err, rc, "out of memory building the theory report");
	else
		rc = json_text_compact(root, text, err);
	cJSON_Delete(root);
	return rc;
}

/* ---- terminal summary ---- */

static void print_windows(FILE *fp, const struct imufreq_theory_summary *s, double band)
{
	if (s->n_windows == 0) {
		fprintf(fp, "roll rate never within %.0f %% of p_crit\n", band * PERCENT);
		return;
	}
	fprintf(fp, "roll rate within %.0f %% of p_crit:", band * PERCENT);
	for (size_t i = 0; i < s->n_windows; i++)
		fprintf(fp, "%s %.2f-%.2f s (closest |p|/p_crit %.3f)", i ? "," : "",
		        s->windows[i].t0_s, s->windows[i].t1_s, s->windows[i].closest_ratio);
	if (s->n_windows_dropped)
		fprintf(fp, " and %zu more", s->n_windows_dropped);
	fputc('\n', fp);
}

static void print_range(FILE *fp, const char *phase, double lo, double hi)
{
	if (isfinite(lo))
		fprintf(fp, "%s: natural frequency %.3f to %.3f Hz\n", phase, lo, hi);
	else
		fprintf(fp, "%s: natural frequency undefined\n", phase);
}

int imufreq_report_theory_summary(FILE *fp, const struct imufreq_theory_run_options *o,
                                  const struct imufreq_theory_run_result *r)
{
	const struct imufreq_trajectory *t = r->trajectory;
	const struct imufreq_theory_summary *s = &r->summary;
	const char *name = imufreq_rocket_name(o->rocket);
	double ta = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE);
	fprintf(fp, "rocket: %s\n", name[0] ? name : "(unnamed)");
	fprintf(fp, "trajectory: %s, %zu points; apogee %.0f m", source_name(t->source), t->n,
	        s->alt_max_m);
	if (isfinite(ta))
		fprintf(fp, " at %.2f s", ta);
	fprintf(fp, "; max Mach %.3f at %.2f s\n", s->mach_max, s->t_mach_max);
	if (t->notes[0])
		fprintf(fp, "trajectory notes: %s\n", t->notes);
	print_range(fp, "boost", s->f_boost_min_hz, s->f_boost_max_hz);
	print_range(fp, "coast", s->f_coast_min_hz, s->f_coast_max_hz);
	if (isfinite(s->zeta_min))
		fprintf(fp, "minimum damping ratio %.4f at %.2f s\n", s->zeta_min, s->t_zeta_min);
	else
		fprintf(fp, "damping ratio undefined\n");
	if (s->n_undefined)
		fprintf(fp, "%zu boost/coast points undefined (first reason: %s)\n", s->n_undefined,
		        s->first_reason ? s->first_reason : "?");
	print_windows(fp, s, o->band);
	return ferror(fp) ? IMUFREQ_EIO : IMUFREQ_OK;
}
