/*
 * compare_report.c: what imufreq_compare_run hands on: the report struct, the overlay
 * CSV with its extra columns and the compare figure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "compare_internal.h"
#include "imufreq/plot.h"
#include "imufreq/theory.h"
#include "imufreq/trajectory.h"

static char *copy_string(const char *s)
{
	if (!s)
		return NULL;
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (d)
		memcpy(d, s, n);
	return d;
}

/* The sentence saying which measured line is compared with which theory quantity. */
static void compared_text(const struct imufreq_compare_options *o,
                          struct imufreq_comparison *c)
{
	const struct imufreq_analysis *a = &c->analysis;
	if (o->quantity >= 0)
		snprintf(c->compared, sizeof c->compared,
		         "every frame: the %s line vs %s (--quantity)",
		         a->complex_signal ? "non-rolling-frame line turning with the spin" :
		         "body-frame", imufreq_compare_quantity_name(c->report.quantity));
	else if (a->complex_signal)
		snprintf(c->compared, sizeof c->compared,
		         "per frame, from the measured line's label (non-rolling frame): the line "
		         "turning with the spin (nutation) vs omega_spin; the line against it "
		         "(precession) vs omega_anti and sqrt(-omega_1 omega_2) vs omega_n in "
		         "more_comparisons; a line within %.3g Hz of the roll rate (a body-fixed "
		         "trim, forced at p) is not compared (%zu frames); frames with |p| <= %.3g "
		         "rad/s: the stronger of the +-omega lines vs omega",
		         0.5 / o->analyze.window_s, c->n_roll_line, o->analyze.roll_threshold_rad_s);
	else
		snprintf(c->compared, sizeof c->compared,
		         "per frame (body frame): frames with |p| <= %.3g rad/s: the line vs omega; "
		         "rolling frames: the line taken as the fast mode seen from the body, "
		         "|omega_spin - p| (one real line cannot tell the two modes apart; "
		         "--signal complex or rates can)", o->analyze.roll_threshold_rad_s);
}

int imufreq_compare_fill_report(const struct imufreq_compare_options *o,
                                struct imufreq_comparison *c, struct imufreq_error *err)
{
	struct imufreq_compare_report *rep = &c->report;
	const struct imufreq_analysis *a = &c->analysis;
	c->log_name = copy_string(o->log_path ? o->log_path : imufreq_series_source(c->log));
	c->rocket_name = copy_string(o->rocket_path);
	c->trajectory_name = copy_string(o->trajectory);
	if (!c->log_name || (o->rocket_path && !c->rocket_name) || !c->trajectory_name)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	rep->log = c->log_name;
	rep->rocket = c->rocket_name;
	rep->trajectory = c->trajectory_name;
	rep->signal = imufreq_signal_name(a->signal);
	rep->frame = a->complex_signal ? "non-rolling" : "body";
	rep->freq = &c->freq;
	rep->quantity_per_frame = o->quantity < 0;
	compared_text(o, c);
	rep->compared = c->compared;
	c->more_info[0] = (struct imufreq_compare_more){
		"precession", "the non-rolling-frame line turning against the spin",
		IMUFREQ_Q_OMEGA_ANTI, &c->more[0]};
	c->more_info[1] = (struct imufreq_compare_more){
		"omega_n", "sqrt(-omega_1 omega_2) from the two lines, independent of theory",
		IMUFREQ_Q_OMEGA_N, &c->more[1]};
	rep->more = c->more_info;
	double win_s = (double)a->window_len / a->prep.rate_hz;
	snprintf(c->excluded_reason, sizeof c->excluded_reason,
	         "%zu frames whose window holds a detected disturbance (forced response)%s; %zu "
	         "with fewer than %g periods in the %.3g s window", c->n_transient,
	         o->keep_transients ? ": kept (--keep-transients)" : "", c->n_few_cycles,
	         o->min_cycles, win_s);
	rep->n_excluded = (o->keep_transients ? 0 : c->n_transient) + c->n_few_cycles;
	rep->excluded_reason = c->excluded_reason;
	rep->res_params = o->res;
	rep->res_pcrit = &c->res_pcrit;
	rep->res_pitch = &c->res_pitch;
	rep->with_frames = 1;
	return IMUFREQ_OK;
}

static const char *base_name(const char *path)
{
	const char *b = strrchr(path, '/');
	return b ? b + 1 : path;
}

/* Theory's omega_1 and omega_2 (signed, Hz) on the frames, into w1 and w2. */
static int signed_modes(const struct imufreq_comparison *c, double *w1, double *w2,
                        struct imufreq_error *err)
{
	const struct imufreq_trajectory *tr = c->trajectory;
	size_t nt = tr->n, nf = c->freq.n;
	double *buf = malloc((2 * nt + nf + 1) * sizeof *buf);
	if (!buf)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	double *o1 = buf, *o2 = buf + nt, *tq = buf + 2 * nt;
	for (size_t k = 0; k < nt; k++) {
		o1[k] = c->theory[k].sp.omega_1 / (2 * M_PI);
		o2[k] = c->theory[k].sp.omega_2 / (2 * M_PI);
	}
	for (size_t i = 0; i < nf; i++)
		tq[i] = imufreq_compare_to_traj(&c->report.align, c->t_s[i]);
	int rc = imufreq_compare_resample(tr->time_s, o1, nt, tq, w1, nf, err);
	if (!rc)
		rc = imufreq_compare_resample(tr->time_s, o2, nt, tq, w2, nf, err);
	free(buf);
	return rc;
}

int imufreq_compare_plot(struct imufreq_plot **fig, const struct imufreq_comparison *c,
                         struct imufreq_error *err)
{
	*fig = NULL;
	const struct imufreq_compare_report *rep = &c->report;
	struct imufreq_plot_flight f;
	struct imufreq_plot_store st;
	char title[256];
	snprintf(title, sizeof title, "%s: measured vs theory (trajectory: %s)",
	         base_name(imufreq_series_source(c->log)), base_name(rep->trajectory));
	int rc = imufreq_plot_from_analysis(&f, &st, &c->analysis, &c->analyze, title, err);
	if (rc)
		return rc;
	size_t nf = c->freq.n;
	size_t nr = c->res_pcrit.n_intervals;
	double *buf = malloc((5 * nf + 2 * nr + 1) * sizeof *buf);
	if (!buf) {
		imufreq_plot_store_release(&st);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	/* The measured curve is the compared line of each frame (not every ridge). */
	double *th = buf, *mf = buf + nf, *ms = buf + 2 * nf;
	for (size_t i = 0; i < nf; i++) {
		th[i] = c->freq.frames[i].theory;
		mf[i] = c->freq.frames[i].measured;
		ms[i] = c->freq.frames[i].sigma;
	}
	f.freq_hz = mf;
	f.sigma_hz = ms;
	f.theory_hz = th;
	char tl[96];
	snprintf(tl, sizeof tl, "theory %s/2pi%s", imufreq_compare_quantity_name(rep->quantity),
	         rep->quantity_per_frame ? " (per frame)" : "");
	f.theory_label = tl;
	f.mach = c->mach;
	f.pcrit_rad_s = c->p_crit_rad_s;
	f.sim_freq_hz = c->sim_freq_hz;
	/* Theory's modes at their signed frequencies where the spectrogram is two-sided. */
	if (c->analysis.complex_signal && c->trajectory && c->theory && nf == c->n_frames) {
		f.theory_signed_hz[0] = buf + 3 * nf;
		f.theory_signed_hz[1] = buf + 4 * nf;
		rc = signed_modes(c, buf + 3 * nf, buf + 4 * nf, err);
	}
	/* The verdict the report gives: |p| against theory's p_crit. */
	double *r0 = buf + 5 * nf, *r1 = r0 + nr;
	for (size_t k = 0; k < nr; k++) {
		r0[k] = c->res_pcrit.intervals[k].t_start;
		r1[k] = c->res_pcrit.intervals[k].t_end;
	}
	char verdict[192];
	snprintf(verdict, sizeof verdict, "roll rate vs p_crit (shaded within %g %%): %s",
	         100 * rep->res_params.band, c->res_pcrit.verdict_text);
	f.n_res = nr;
	f.res_t0_s = r0;
	f.res_t1_s = r1;
	f.verdict = verdict;
	if (!rc)
		rc = imufreq_plot_flight(fig, &f, err);
	imufreq_plot_store_release(&st);
	free(buf);
	return rc;
}
