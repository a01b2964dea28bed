/*
 * compare.c: alignment, resampling, per-frame and per-phase statistics, the quantities
 * and the CSV and JSON report of `imufreq compare` (the roll-resonance intervals are
 * imufreq_resonance_find's, src/analyze/resonance.c).
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <cjson/cJSON.h>

#include "imufreq/compare.h"
#include "imufreq/theory.h"
#include "jsonw.h"
#include "median.h"

int imufreq_compare_align(double log_liftoff_s, double traj_liftoff_s, double user_offset_s,
                          struct imufreq_compare_alignment *a, struct imufreq_error *err)
{
	if (!isfinite(log_liftoff_s))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "compare: the log has no lift-off time");
	if (!isfinite(traj_liftoff_s))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "compare: the trajectory has no lift-off time");
	a->log_liftoff_s = log_liftoff_s;
	a->traj_liftoff_s = traj_liftoff_s;
	a->explicit_offset = !isnan(user_offset_s);
	a->offset_s = a->explicit_offset ? user_offset_s : 0.0;
	if (!isfinite(a->offset_s))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "compare: offset %g is not finite",
		                         user_offset_s);
	return IMUFREQ_OK;
}

double imufreq_compare_to_traj(const struct imufreq_compare_alignment *a, double t)
{
	return t + a->traj_liftoff_s + a->offset_s;
}

double imufreq_compare_from_log(const struct imufreq_compare_alignment *a, double t_log)
{
	return t_log - a->log_liftoff_s;
}

int imufreq_compare_resample(const double *x, const double *y, size_t n, const double *xq,
                             double *yq, size_t m, struct imufreq_error *err)
{
	/*
	 * gsl_interp wants finite y and strictly increasing x: keep the samples that have
	 * both (trajectory exports repeat a time at events; the first row is kept).
	 */
	double *xs = malloc((n ? n : 1) * sizeof *xs), *ys = malloc((n ? n : 1) * sizeof *ys);
	if (!xs || !ys) {
		free(xs);
		free(ys);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	size_t k = 0;
	for (size_t i = 0; i < n; i++)
		if (isfinite(x[i]) && isfinite(y[i]) && (k == 0 || x[i] > xs[k - 1])) {
			xs[k] = x[i];
			ys[k] = y[i];
			k++;
		}
	int rc = IMUFREQ_OK;
	if (k < 2) {
		rc = imufreq_error_set(err, IMUFREQ_ENODATA,
		                       "compare: %zu usable samples to interpolate (need 2)", k);
		goto out;
	}
	gsl_interp *ip = gsl_interp_alloc(gsl_interp_linear, k);
	gsl_interp_accel *acc = gsl_interp_accel_alloc();
	if (!ip || !acc) {
		gsl_interp_free(ip);
		gsl_interp_accel_free(acc);
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	int st = gsl_interp_init(ip, xs, ys, k);
	if (st) {
		rc = imufreq_error_set(err, IMUFREQ_ENUMERIC, "compare: gsl_interp_init: %s",
		                       gsl_strerror(st));
	} else {
		for (size_t j = 0; j < m; j++) {
			double v;
			if (!(xq[j] >= xs[0] && xq[j] <= xs[k - 1]) ||
			    gsl_interp_eval_e(ip, xs, ys, xq[j], acc, &v))
				v = NAN;
			yq[j] = v;
		}
	}
	gsl_interp_free(ip);
	gsl_interp_accel_free(acc);
out:
	free(xs);
	free(ys);
	return rc;
}

static const char *const phase_names[IMUFREQ_COMPARE_PHASE_COUNT] = {"pad", "boost", "coast",
                                                             "after"};

const char *imufreq_compare_phase_name(enum imufreq_compare_phase ph)
{
	return (unsigned)ph < IMUFREQ_COMPARE_PHASE_COUNT ? phase_names[ph] : "unknown";
}

enum imufreq_compare_phase imufreq_compare_phase_of(double t, double burnout_s, double end_s)
{
	if (t < 0)
		return IMUFREQ_COMPARE_PHASE_PAD;
	if (t < burnout_s)
		return IMUFREQ_COMPARE_PHASE_BOOST;
	if (isfinite(end_s) && t >= end_s)
		return IMUFREQ_COMPARE_PHASE_AFTER;
	return IMUFREQ_COMPARE_PHASE_COAST;
}

/* Running sums for one phase; correlation by the two-pass formula at the end. */
struct acc {
	size_t n, ns;
	double sd, sd2, md, sr, sr2, mr, ss, ss2, ms;
	double t0, t1;
};

static void acc_add(struct acc *a, const struct imufreq_compare_frame *f)
{
	if (a->n == 0)
		a->t0 = f->t;
	a->t1 = f->t;
	a->n++;
	a->sd += f->diff;
	a->sd2 += f->diff * f->diff;
	if (fabs(f->diff) > a->md)
		a->md = fabs(f->diff);
	a->sr += f->rel;
	a->sr2 += f->rel * f->rel;
	if (fabs(f->rel) > a->mr)
		a->mr = fabs(f->rel);
	if (isfinite(f->sigmas)) {
		a->ns++;
		a->ss += f->sigmas;
		a->ss2 += f->sigmas * f->sigmas;
		if (fabs(f->sigmas) > a->ms)
			a->ms = fabs(f->sigmas);
	}
}

static int counted(const struct imufreq_compare_frame *f, int which)
{
	if (!f->counted)
		return 0;
	if (which < 0)
		return f->phase == IMUFREQ_COMPARE_PHASE_BOOST || f->phase == IMUFREQ_COMPARE_PHASE_COAST;
	return (int)f->phase == which;
}

/* rel (or |rel| when abs) of the frames counted in `which`, NaN for the others. */
struct rel_ctx {
	const struct imufreq_compare_frame *fr;
	int which, abs;
};

static double counted_rel(const void *ctx, size_t i)
{
	const struct rel_ctx *c = ctx;
	if (!counted(&c->fr[i], c->which))
		return NAN;
	return c->abs ? fabs(c->fr[i].rel) : c->fr[i].rel;
}

/* Medians of rel and |rel| (median.h), and the fraction within agree_rel. ENOMEM. */
static int robust(struct imufreq_compare_stats *s, const struct imufreq_compare_frame *fr,
                  size_t n, int which, double agree_rel)
{
	size_t k = 0, within = 0;
	for (size_t i = 0; i < n; i++)
		if (counted(&fr[i], which)) {
			k++;
			within += fabs(fr[i].rel) <= agree_rel;
		}
	s->agree_rel = agree_rel;
	s->median_rel = s->median_abs_rel = s->frac_within = NAN;
	if (k == 0)
		return IMUFREQ_OK;
	struct rel_ctx c = {fr, which, 0};
	if (imufreq_median_of(counted_rel, &c, 0, n, &s->median_rel, NULL))
		return IMUFREQ_ENOMEM;
	c.abs = 1;
	if (imufreq_median_of(counted_rel, &c, 0, n, &s->median_abs_rel, NULL))
		return IMUFREQ_ENOMEM;
	s->frac_within = (double)within / (double)k;
	return IMUFREQ_OK;
}

static void finish(struct imufreq_compare_stats *s, const struct acc *a,
                   const struct imufreq_compare_frame *fr, size_t n, int which)
{
	memset(s, 0, sizeof *s);
	s->n = a->n;
	s->n_sigma = a->ns;
	double nn = (double)a->n, ns = (double)a->ns;
	s->mean_diff = a->n ? a->sd / nn : (double)NAN;
	s->rms_diff = a->n ? sqrt(a->sd2 / nn) : (double)NAN;
	s->max_abs_diff = a->n ? a->md : (double)NAN;
	s->mean_rel = a->n ? a->sr / nn : (double)NAN;
	s->rms_rel = a->n ? sqrt(a->sr2 / nn) : (double)NAN;
	s->max_abs_rel = a->n ? a->mr : (double)NAN;
	s->mean_sigmas = a->ns ? a->ss / ns : (double)NAN;
	s->rms_sigmas = a->ns ? sqrt(a->ss2 / ns) : (double)NAN;
	s->max_abs_sigmas = a->ns ? a->ms : (double)NAN;
	s->t_first = a->n ? a->t0 : (double)NAN;
	s->t_last = a->n ? a->t1 : (double)NAN;
	s->correlation = NAN;
	if (a->n < 3)
		return;
	/* Pearson r, two passes (means first) to avoid cancellation. */
	double mm = 0, mt = 0;
	for (size_t i = 0; i < n; i++)
		if (counted(&fr[i], which)) {
			mm += fr[i].measured;
			mt += fr[i].theory;
		}
	mm /= nn;
	mt /= nn;
	double sxy = 0, sxx = 0, syy = 0;
	for (size_t i = 0; i < n; i++)
		if (counted(&fr[i], which)) {
			double dx = fr[i].measured - mm, dy = fr[i].theory - mt;
			sxy += dx * dy;
			sxx += dx * dx;
			syy += dy * dy;
		}
	if (sxx > 0 && syy > 0)
		s->correlation = sxy / sqrt(sxx * syy);
}

int imufreq_compare_frames(const double *t, const double *measured, const double *sigma,
                           const double *theory, const unsigned char *use, size_t n,
                           double burnout_s, double end_s, double agree_rel,
                           struct imufreq_compare_result *out, struct imufreq_error *err)
{
	memset(out, 0, sizeof *out);
	if (isnan(agree_rel))
		agree_rel = IMUFREQ_COMPARE_AGREE_DEFAULT;
	if (!(agree_rel > 0) || !isfinite(agree_rel))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "compare: tolerance %g must be > 0",
		                         agree_rel);
	if (!isfinite(burnout_s) || burnout_s < 0)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "compare: burnout time %g is not valid",
		                         burnout_s);
	if (n > SIZE_MAX / sizeof *out->frames)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "compare: %zu frames", n);
	out->frames = calloc(n ? n : 1, sizeof *out->frames);
	if (!out->frames)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	out->n = n;
	for (size_t i = 0; i < n; i++) {
		struct imufreq_compare_frame *f = &out->frames[i];
		f->t = t[i];
		f->measured = measured[i];
		f->sigma = sigma ? sigma[i] : (double)NAN;
		f->theory = theory[i];
		f->phase = imufreq_compare_phase_of(t[i], burnout_s, end_s);
		f->diff = f->rel = f->sigmas = NAN;
		f->quantity = -1;
		f->mode = f->why_not = NULL;
		if (isfinite(f->measured) && isfinite(f->theory) && isfinite(f->t)) {
			f->diff = f->measured - f->theory;
			if (f->theory != 0)
				f->rel = f->diff / f->theory;
			if (isfinite(f->sigma) && f->sigma > 0)
				f->sigmas = f->diff / f->sigma;
		}
		f->counted = isfinite(f->diff) && isfinite(f->rel) && (!use || use[i]);
	}
	for (int which = -1; which < IMUFREQ_COMPARE_PHASE_COUNT; which++) {
		struct acc a;
		memset(&a, 0, sizeof a);
		for (size_t i = 0; i < n; i++)
			if (counted(&out->frames[i], which))
				acc_add(&a, &out->frames[i]);
		struct imufreq_compare_stats *st = which < 0 ? &out->all : &out->phase[which];
		finish(st, &a, out->frames, n, which);
		if (robust(st, out->frames, n, which, agree_rel)) {
			imufreq_compare_result_release(out);
			return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		}
	}
	return IMUFREQ_OK;
}

void imufreq_compare_result_release(struct imufreq_compare_result *r)
{
	if (!r)
		return;
	free(r->frames);
	memset(r, 0, sizeof *r);
}

/* ---- like with like ---- */

static const char *const q_names[IMUFREQ_Q_COUNT] = {
	"omega", "omega_1", "omega_2", "omega_1_body", "omega_2_body", "omega_spin", "omega_anti",
	"omega_spin_body", "omega_anti_body", "omega_n"};
static const char *const q_texts[IMUFREQ_Q_COUNT] = {
	"damped short-period frequency omega = omega_n sqrt(1 - zeta^2) (non-rolling rocket)",
	"fast (nutation) mode omega_1 in the non-rolling frame",
	"slow (precession) mode |omega_2| in the non-rolling frame",
	"fast mode as the body-fixed IMU sees it, |omega_1 - p|",
	"slow mode as the body-fixed IMU sees it, |omega_2 - p|",
	"non-rolling-frame mode turning with the spin (fast, nutation): omega_1 for p >= 0, "
	"|omega_2| for p < 0",
	"non-rolling-frame mode turning against the spin (slow, precession): |omega_2| for "
	"p >= 0, omega_1 for p < 0",
	"mode turning with the spin as the body-fixed IMU sees it, |omega_spin - p|",
	"mode turning against the spin as the body-fixed IMU sees it, |omega_anti| + |p|",
	"undamped natural frequency omega_n",
};

const char *imufreq_compare_quantity_name(enum imufreq_compare_quantity q)
{
	return (unsigned)q < IMUFREQ_Q_COUNT ? q_names[q] : "unknown";
}

const char *imufreq_compare_quantity_text(enum imufreq_compare_quantity q)
{
	return (unsigned)q < IMUFREQ_Q_COUNT ? q_texts[q] : "unknown";
}

int imufreq_compare_quantity_from_name(const char *name)
{
	for (int q = 0; q < IMUFREQ_Q_COUNT; q++)
		if (strcmp(name, q_names[q]) == 0)
			return q;
	return -1;
}

double imufreq_compare_theory_value(const struct imufreq_sp_result *r,
                                    enum imufreq_compare_quantity q)
{
	switch (q) {
	case IMUFREQ_Q_OMEGA:
		return r->omega;
	case IMUFREQ_Q_OMEGA_1:
		return fabs(r->omega_1);
	case IMUFREQ_Q_OMEGA_2:
		return fabs(r->omega_2);
	case IMUFREQ_Q_OMEGA_1_BODY:
		return fabs(r->omega_1_body);
	case IMUFREQ_Q_OMEGA_2_BODY:
		return fabs(r->omega_2_body);
	case IMUFREQ_Q_OMEGA_SPIN:
		/* P = p Ix/Iy carries the sign of p. */
		return r->gyro_p < 0 ? fabs(r->omega_2) : fabs(r->omega_1);
	case IMUFREQ_Q_OMEGA_ANTI:
		return r->gyro_p < 0 ? fabs(r->omega_1) : fabs(r->omega_2);
	case IMUFREQ_Q_OMEGA_SPIN_BODY:
		return r->gyro_p < 0 ? fabs(r->omega_2_body) : fabs(r->omega_1_body);
	case IMUFREQ_Q_OMEGA_ANTI_BODY:
		return r->gyro_p < 0 ? fabs(r->omega_1_body) : fabs(r->omega_2_body);
	case IMUFREQ_Q_OMEGA_N:
		return r->omega_n;
	}
	return NAN;
}

/* ---- JSON report ---- */

/*
 * A number, or null with a sibling "<key>_reason" saying why (the convention of every
 * imufreq report, imufreq/report.h).
 */
static int jnum_r(cJSON *o, const char *key, double v, const char *reason)
{
	return imufreq_report_add_number(o, key, v, reason) ? -1 : 0;
}

static int jnum(cJSON *o, const char *key, double v)
{
	return jnum_r(o, key, v, "not defined");
}

static int jstr(cJSON *o, const char *key, const char *v)
{
	return imufreq_report_add_string(o, key, v, "not defined") ? -1 : 0;
}

static int jint(cJSON *o, const char *key, double v)
{
	return cJSON_AddNumberToObject(o, key, v) ? 0 : -1;
}

static cJSON *stats_json(const struct imufreq_compare_stats *s)
{
	cJSON *o = cJSON_CreateObject();
	if (!o)
		return NULL;
	const char *none = "no frame of this phase has both a measurement and theory";
	const char *nsig = s->n ? "no compared frame has a sigma" : none;
	const char *ncor = s->n ? "fewer than 3 frames, or measured or theory constant" : none;
	int bad = jint(o, "n_frames", (double)s->n) || jnum_r(o, "t_first_s", s->t_first, none) ||
	          jnum_r(o, "t_last_s", s->t_last, none) ||
	          jnum_r(o, "mean_diff_hz", s->mean_diff, none) ||
	          jnum_r(o, "rms_diff_hz", s->rms_diff, none) ||
	          jnum_r(o, "max_abs_diff_hz", s->max_abs_diff, none) ||
	          jnum_r(o, "mean_rel", s->mean_rel, none) || jnum_r(o, "rms_rel", s->rms_rel, none) ||
	          jnum_r(o, "max_abs_rel", s->max_abs_rel, none) ||
	          jint(o, "n_with_sigma", (double)s->n_sigma) ||
	          jnum_r(o, "mean_sigmas", s->mean_sigmas, nsig) ||
	          jnum_r(o, "rms_sigmas", s->rms_sigmas, nsig) ||
	          jnum_r(o, "max_abs_sigmas", s->max_abs_sigmas, nsig) ||
	          jnum_r(o, "correlation", s->correlation, ncor) ||
	          jnum_r(o, "median_rel", s->median_rel, none) ||
	          jnum_r(o, "median_abs_rel", s->median_abs_rel, none) ||
	          jnum(o, "agree_rel", s->agree_rel) ||
	          jnum_r(o, "frac_within", s->frac_within, none);
	if (bad) {
		cJSON_Delete(o);
		return NULL;
	}
	return o;
}

static const char *dir_name(int d)
{
	return d == 1 ? "rising" : d == -1 ? "falling" : d == 2 ? "several" : "none";
}

static cJSON *resonance_json(const struct imufreq_resonance_result *r,
                             const struct imufreq_resonance_params *par, const char *against)
{
	cJSON *o = cJSON_CreateObject();
	if (!o)
		return NULL;
	int bad = jstr(o, "against", against) || jnum(o, "band_rel", par->band) ||
	          jnum(o, "dwell_s", par->dwell_s) ||
	          jstr(o, "verdict", imufreq_resonance_verdict_name(r->verdict)) ||
	          jstr(o, "verdict_text", r->verdict_text) || jnum_r(o, "verdict_t_s", r->verdict_t, "no approach") ||
	          jint(o, "n_crossings", (double)r->n_crossings) ||
	          jnum_r(o, "first_crossing_t_s", r->first_cross_t, "no crossing") ||
	          jstr(o, "first_crossing", r->n_crossings ? dir_name(r->first_cross_dir) : NULL) ||
	          jnum(o, "closest_t_s", r->closest_t) || jnum(o, "closest_rel_dev", r->closest_dev) ||
	          jnum(o, "longest_s", r->longest_s) || jnum(o, "total_near_s", r->total_near_s);
	cJSON *iv = bad ? NULL : cJSON_AddArrayToObject(o, "intervals");
	bad = bad || !iv;
	for (size_t k = 0; k < r->n_intervals && !bad; k++) {
		const struct imufreq_resonance_interval *v = &r->intervals[k];
		cJSON *e = cJSON_CreateObject();
		if (!e || !cJSON_AddItemToArray(iv, e)) {
			cJSON_Delete(e);
			bad = 1;
			break;
		}
		bad = jnum(e, "t_start_s", v->t_start) || jnum(e, "t_end_s", v->t_end) ||
		      jnum(e, "duration_s", v->duration) || jnum(e, "t_closest_s", v->t_closest) ||
		      jnum(e, "min_rel_dev", v->min_dev) || jstr(e, "crossing", dir_name(v->crossing)) ||
		      jnum_r(e, "t_cross_s", v->t_cross, "no crossing in this interval");
	}
	if (bad) {
		cJSON_Delete(o);
		return NULL;
	}
	return o;
}

static int add_obj(cJSON *parent, const char *key, cJSON *child)
{
	if (!child)
		return -1;
	if (!cJSON_AddItemToObject(parent, key, child)) {
		cJSON_Delete(child);
		return -1;
	}
	return 0;
}

/* The report as a cJSON tree (*out owned by the caller, cJSON_Delete). */
static int report_tree(const struct imufreq_compare_report *r, cJSON **out,
                       struct imufreq_error *err)
{
	*out = NULL;
	if (!r->freq)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "compare: report without frames");
	/* Every object is attached to root as soon as it exists: one delete on failure. */
	cJSON *root = cJSON_CreateObject();
	if (!root)
		goto fail;
	if (jstr(root, "schema", IMUFREQ_REPORT_COMPARE_SCHEMA) ||
	    jstr(root, "imufreq_version", imufreq_version()) ||
	    jstr(root, "time_base", "seconds since lift-off of the log"))
		goto fail;
	cJSON *in = cJSON_AddObjectToObject(root, "inputs");
	if (!in || jstr(in, "log", r->log) || jstr(in, "rocket", r->rocket) ||
	    jstr(in, "trajectory", r->trajectory))
		goto fail;
	cJSON *al = cJSON_AddObjectToObject(root, "alignment");
	if (!al || jnum(al, "log_liftoff_s", r->align.log_liftoff_s) ||
	    jnum(al, "trajectory_liftoff_s", r->align.traj_liftoff_s) ||
	    jnum(al, "offset_s", r->align.offset_s) ||
	    jstr(al, "offset_source", r->align.explicit_offset ? "option" : "none") ||
	    jstr(al, "rule", "t = t_log - log_liftoff_s; "
	                     "t_trajectory = t + trajectory_liftoff_s + offset_s"))
		goto fail;
	cJSON *cmp = cJSON_AddObjectToObject(root, "comparison");
	if (!cmp || jstr(cmp, "measured_signal", r->signal) ||
	    jstr(cmp, "measured_frame", r->frame) ||
	    jstr(cmp, "theory_quantity", r->quantity_per_frame ? "per_frame" :
	         imufreq_compare_quantity_name(r->quantity)) ||
	    jstr(cmp, "theory_quantity_text", r->quantity_per_frame ?
	         "chosen per frame from the measured line's label (frames[].compared)" :
	         imufreq_compare_quantity_text(r->quantity)) ||
	    jstr(cmp, "compared", r->compared ? r->compared :
	         imufreq_compare_quantity_text(r->quantity)) ||
	    jstr(cmp, "unit", "Hz") || jstr(cmp, "difference", "measured - theory") ||
	    jint(cmp, "n_frames_excluded", (double)r->n_excluded) ||
	    jstr(cmp, "excluded_reason", r->excluded_reason))
		goto fail;
	cJSON *ph = cJSON_AddObjectToObject(root, "phases");
	cJSON *lim = ph ? cJSON_AddObjectToObject(ph, "limits") : NULL;
	if (!lim || jnum(lim, "burnout_s", r->burnout_s) || jnum(lim, "end_s", r->end_s) ||
	    jstr(lim, "end_event", r->end_event) ||
	    add_obj(ph, "flight", stats_json(&r->freq->all)) ||
	    add_obj(ph, "boost", stats_json(&r->freq->phase[IMUFREQ_COMPARE_PHASE_BOOST])) ||
	    add_obj(ph, "coast", stats_json(&r->freq->phase[IMUFREQ_COMPARE_PHASE_COAST])))
		goto fail;
	cJSON *more = cJSON_AddArrayToObject(root, "more_comparisons");
	if (!more)
		goto fail;
	for (size_t k = 0; k < r->n_more; k++) {
		const struct imufreq_compare_more *m = &r->more[k];
		cJSON *e = cJSON_CreateObject();
		if (!e || !cJSON_AddItemToArray(more, e)) {
			cJSON_Delete(e);
			goto fail;
		}
		cJSON *mp = cJSON_AddObjectToObject(e, "phases");
		if (jstr(e, "name", m->name) || jstr(e, "measured", m->measured) ||
		    jstr(e, "theory_quantity", imufreq_compare_quantity_name(m->quantity)) ||
		    jstr(e, "theory_quantity_text", imufreq_compare_quantity_text(m->quantity)) ||
		    !mp || add_obj(mp, "flight", stats_json(&m->res->all)) ||
		    add_obj(mp, "boost", stats_json(&m->res->phase[IMUFREQ_COMPARE_PHASE_BOOST])) ||
		    add_obj(mp, "coast", stats_json(&m->res->phase[IMUFREQ_COMPARE_PHASE_COAST])))
			goto fail;
	}
	cJSON *res = cJSON_AddObjectToObject(root, "resonance");
	if (!res)
		goto fail;
	if (r->res_pcrit && add_obj(res, "vs_p_crit",
	                            resonance_json(r->res_pcrit, &r->res_params, "p_crit")))
		goto fail;
	if (r->res_pitch &&
	    add_obj(res, "vs_pitch_frequency",
	            resonance_json(r->res_pitch, &r->res_params, "measured pitch frequency")))
		goto fail;
	if (r->with_frames) {
		cJSON *fr = cJSON_AddArrayToObject(root, "frames");
		if (!fr)
			goto fail;
		for (size_t i = 0; i < r->freq->n; i++) {
			const struct imufreq_compare_frame *f = &r->freq->frames[i];
			cJSON *e = cJSON_CreateObject();
			if (!e || !cJSON_AddItemToArray(fr, e)) {
				cJSON_Delete(e);
				goto fail;
			}
			const char *why = !isfinite(f->measured) && f->why_not ? f->why_not :
			                  !isfinite(f->measured) ? "no measurement in this frame" :
			                  !isfinite(f->theory) ? "no theory at this time" :
			                  "theory is 0";
			if (jnum(e, "t_s", f->t) || jstr(e, "phase", imufreq_compare_phase_name(f->phase)) ||
			    jstr(e, "mode", f->mode ? f->mode : "none") ||
			    (f->quantity >= 0 ? jstr(e, "compared", imufreq_compare_quantity_name(
			                                 (enum imufreq_compare_quantity)f->quantity)) :
			     (!cJSON_AddNullToObject(e, "compared") ||
			      jstr(e, "compared_reason", f->why_not ? f->why_not :
			           "not on the tracked ridge, or below the SNR threshold"))) ||
			    jnum_r(e, "measured_hz", f->measured, f->why_not ? f->why_not :
			           "not on the tracked ridge, or below the SNR threshold") ||
			    jnum_r(e, "sigma_hz", f->sigma, "no measurement in this frame") ||
			    jnum_r(e, "theory_hz", f->theory,
			           "outside the trajectory, or theory undefined there") ||
			    jnum_r(e, "diff_hz", f->diff, why) || jnum_r(e, "rel_diff", f->rel, why) ||
			    jnum_r(e, "diff_sigmas", f->sigmas,
			           isfinite(f->diff) ? "no sigma in this frame" : why) ||
			    !cJSON_AddBoolToObject(e, "counted", f->counted))
				goto fail;
		}
	}
	*out = root;
	return IMUFREQ_OK;
fail:
	cJSON_Delete(root);
	return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
}

int imufreq_compare_json(const struct imufreq_compare_report *r, char **text,
                         struct imufreq_error *err)
{
	*text = NULL;
	cJSON *root;
	int rc = report_tree(r, &root, err);
	if (rc)
		return rc;
	rc = json_text(root, text, err);
	cJSON_Delete(root);
	return rc;
}
