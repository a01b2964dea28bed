/*
 * test_compare.c: alignment, resampling, per-phase statistics and roll-resonance
 * verdicts on constructed inputs whose answers are known in closed form.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>

#include <cjson/cJSON.h>

#include <unistd.h>

#include "imufreq/aero.h"
#include "imufreq/compare.h"
#include "imufreq/log.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "lib_vs_cli.h"
#include "tap.h"

#define N 2001

static double t[N], p[N], ref[N];

static void test_align(void)
{
	struct imufreq_compare_alignment a;
	struct imufreq_error err = {0};
	tap_ok(imufreq_compare_align(103.25, 0.4, NAN, &a, &err) == 0 && !a.explicit_offset &&
	       a.offset_s == 0, "alignment without offset");
	tap_close(imufreq_compare_to_traj(&a, imufreq_compare_from_log(&a, 105.5)), 2.65, 0,
	          1e-12, "log 105.5 s -> trajectory 2.65 s");
	imufreq_compare_align(103.25, 0.4, -0.125, &a, &err);
	tap_ok(a.explicit_offset, "explicit offset recorded");
	tap_close(imufreq_compare_to_traj(&a, 2.25), 2.525, 0, 1e-12, "offset shifts the trajectory");
	tap_ok(imufreq_compare_align(NAN, 0, NAN, &a, &err) == IMUFREQ_EINVAL &&
	       strstr(err.msg, "log"), "missing log lift-off: %s", err.msg);
}

static void test_resample(void)
{
	double x[5] = {0, 1, 2, 3, 4}, y[5] = {1, 3, NAN, 7, 9};
	double q[5] = {0.5, 2.5, 4.0, 4.5, -0.1}, v[5];
	struct imufreq_error err = {0};
	int rc = imufreq_compare_resample(x, y, 5, q, v, 5, &err);
	tap_ok(rc == 0, "resample runs (%s)", err.msg);
	tap_close(v[0], 2.0, 0, 1e-12, "linear at 0.5");
	tap_close(v[1], 6.0, 0, 1e-12, "NaN sample skipped: 2.5 interpolates 1..3");
	tap_close(v[2], 9.0, 0, 1e-12, "last point");
	tap_ok(isnan(v[3]) && isnan(v[4]), "no extrapolation outside the data");
	double xb[4] = {0, 2, 2, 1}, yb[4] = {0, 4, 100, 100}, qb[1] = {1.5}, vb[1];
	vb[0] = NAN; /* the message reads it: the call must come first (argument order) */
	rc = imufreq_compare_resample(xb, yb, 4, qb, vb, 1, &err);
	tap_ok(rc == 0 && vb[0] == 3.0,
	       "a repeated or backward time is dropped (first row kept): %g", vb[0]);
	double yn[3] = {NAN, 1, NAN};
	tap_ok(imufreq_compare_resample(x, yn, 3, q, v, 1, &err) == IMUFREQ_ENODATA,
	       "one usable sample is ENODATA: %s", err.msg);
}

static void test_frames(void)
{
	/*
	 * Frames every 0.1 s from -0.5 to 9.5 s; theory f = 10 + 0.5 t; measured differs by
	 * +/-0.2 alternately (mean 0, RMS 0.2) in coast and by exactly +3 % in boost, sigma 0.1.
	 */
	enum { M = 101 };
	double tt[M], me[M], sg[M], th[M];
	for (int i = 0; i < M; i++) {
		tt[i] = -0.5 + 0.1 * i;
		th[i] = 10 + 0.5 * tt[i];
		sg[i] = 0.1;
		if (tt[i] < 2.0 - 1e-9)
			me[i] = th[i] * 1.03;
		else
			me[i] = th[i] + (i % 2 ? 0.2 : -0.2);
	}
	me[60] = NAN; /* one frame without an estimate (t = 5.5 s, coast) */
	struct imufreq_compare_result r;
	struct imufreq_error err = {0};
	int rc = imufreq_compare_frames(tt, me, sg, th, NULL, M, 2.0 - 1e-9, 9.0 - 1e-9, NAN, &r,
	                                &err);
	tap_ok(rc == 0 && r.n == M, "compare frames (%s)", err.msg);
	if (rc)
		return;
	const struct imufreq_compare_stats *b = &r.phase[IMUFREQ_COMPARE_PHASE_BOOST];
	const struct imufreq_compare_stats *c = &r.phase[IMUFREQ_COMPARE_PHASE_COAST];
	tap_ok(r.phase[IMUFREQ_COMPARE_PHASE_PAD].n == 5, "5 pad frames (got %zu)",
	       r.phase[IMUFREQ_COMPARE_PHASE_PAD].n);
	tap_ok(b->n == 20, "20 boost frames (got %zu)", b->n);
	tap_ok(c->n == 69, "69 coast frames, one without estimate (got %zu)", c->n);
	tap_ok(r.phase[IMUFREQ_COMPARE_PHASE_AFTER].n == 6, "6 frames after the end (got %zu)",
	       r.phase[IMUFREQ_COMPARE_PHASE_AFTER].n);
	tap_ok(r.all.n == 89, "all = boost + coast (got %zu)", r.all.n);
	tap_close(b->mean_rel, 0.03, 1e-12, 0, "boost mean relative difference 3 %");
	tap_close(b->max_abs_rel, 0.03, 1e-12, 0, "boost max relative difference 3 %");
	tap_close(b->correlation, 1.0, 1e-12, 0, "boost correlation 1 (measured = 1.03 theory)");
	tap_close(c->rms_diff, 0.2, 1e-12, 0, "coast RMS difference 0.2");
	tap_close(c->max_abs_diff, 0.2, 1e-12, 0, "coast max difference 0.2");
	tap_close(c->rms_sigmas, 2.0, 1e-12, 0, "coast RMS difference 2 sigma");
	tap_ok(c->n_sigma == 69, "sigmas counted where sigma exists");
	/* 69 alternating +-0.2: 35 of one sign, 34 of the other -> mean +-0.2/69. */
	tap_close(fabs(c->mean_diff), 0.2 / 69, 1e-9, 0, "coast mean difference 0.2/69");
	/*
	 * Coast correlation by hand: theory spans 11..14.5 (var 1.0208 by the uniform-grid
	 * formula below), noise +-0.2 nearly uncorrelated with it: r = sd_t/sqrt(sd_t^2+0.04)
	 * up to the small noise-theory covariance, which we compute directly.
	 */
	double mt = 0, mm = 0;
	size_t k = 0;
	for (int i = 0; i < M; i++)
		if (r.frames[i].phase == IMUFREQ_COMPARE_PHASE_COAST && isfinite(me[i])) {
			mt += th[i];
			mm += me[i];
			k++;
		}
	mt /= (double)k;
	mm /= (double)k;
	double sxy = 0, sxx = 0, syy = 0;
	for (int i = 0; i < M; i++)
		if (r.frames[i].phase == IMUFREQ_COMPARE_PHASE_COAST && isfinite(me[i])) {
			sxy += (me[i] - mm) * (th[i] - mt);
			sxx += (me[i] - mm) * (me[i] - mm);
			syy += (th[i] - mt) * (th[i] - mt);
		}
	tap_close(c->correlation, sxy / sqrt(sxx * syy), 1e-12, 0, "coast correlation (2nd pass)");
	tap_ok(c->correlation > 0.97 && c->correlation < 1, "coast correlation plausible: %.4f",
	       c->correlation);
	tap_close(b->median_rel, 0.03, 1e-9, 0, "boost median relative difference 3 %");
	tap_close(c->median_abs_rel, 0.2 / (10 + 0.5 * 5.0), 0.05, 0,
	          "coast median |rel| about 0.2 / theory at mid-coast");
	tap_close(c->frac_within, 1.0, 0, 0, "coast: every frame within 3 %");
	tap_ok(!r.frames[60].counted && r.frames[61].counted, "counted flags");
	tap_ok(isnan(r.frames[60].diff) && r.frames[60].phase == IMUFREQ_COMPARE_PHASE_COAST,
	       "frame without estimate has NaN difference");
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	const char *names[1] = {"p_hz"};
	const double *cols[1] = {tt};
	rc = imufreq_compare_write_csv(m, &r, 1, names, cols, &err);
	fclose(m);
	int lines = 0;
	for (size_t i = 0; i < len; i++)
		lines += buf[i] == '\n';
	tap_ok(rc == 0 && lines == M + 1, "CSV has a header and %d rows (got %d)", M, lines - 1);
	tap_ok(strncmp(buf, "time_s,phase,measured_hz,sigma_hz,theory_hz,diff_hz,rel_diff,"
	                    "diff_sigmas,counted,p_hz\n-0.5,pad,", 94) == 0, "CSV header and first row");
	tap_ok(strstr(buf, "\n5.5,coast,,0.1,12.75,,,,0,5.5\n") != NULL,
	       "CSV leaves NaN fields empty");
	free(buf);
	FILE *full = fopen("/dev/full", "w");
	if (full) {
		setvbuf(full, NULL, _IONBF, 0);
		tap_ok(imufreq_compare_write_csv(full, &r, 0, NULL, NULL, &err) == IMUFREQ_EIO,
		       "CSV to a full disk fails: %s", err.msg);
		fclose(full);
	}
	/* A mask leaves frames out of the statistics but keeps their differences. */
	{
		unsigned char use[M];
		for (int i = 0; i < M; i++)
			use[i] = !(tt[i] >= 2.0 && tt[i] < 3.0 - 1e-9);
		struct imufreq_compare_result r2;
		imufreq_compare_frames(tt, me, sg, th, use, M, 2.0 - 1e-9, 9.0 - 1e-9, 0.01, &r2,
		                       &err);
		tap_ok(r2.phase[IMUFREQ_COMPARE_PHASE_COAST].n == 59 && isfinite(r2.frames[26].diff) &&
		       !r2.frames[26].counted, "masked frames: 10 fewer in coast, differences kept");
		tap_close(r2.phase[IMUFREQ_COMPARE_PHASE_COAST].frac_within, 0.0, 0, 0,
		          "no coast frame within 1 %");
		imufreq_compare_result_release(&r2);
	}
	/* The JSON report of this comparison, read back. */
	double rt[3] = {0, 1, 2}, rp[3] = {5, 20, 25}, rr[3] = {10, 10, 10};
	struct imufreq_resonance_result res;
	struct imufreq_compare_report rep;
	memset(&rep, 0, sizeof rep);
	imufreq_resonance_params_init(&rep.res_params);
	imufreq_resonance_find(rt, rp, rr, 3, &rep.res_params, &res, &err);
	rep.log = "flight.csv";
	rep.rocket = "rocket.json";
	rep.trajectory = "measured";
	imufreq_compare_align(12.5, 0, 0.25, &rep.align, &err);
	rep.burnout_s = 2;
	rep.end_s = 9;
	rep.end_event = "apogee";
	rep.quantity = IMUFREQ_Q_OMEGA;
	rep.signal = "q";
	rep.frame = "body";
	rep.freq = &r;
	rep.res_pcrit = &res;
	rep.with_frames = 1;
	buf = NULL;
	m = open_memstream(&buf, &len);
	rc = imufreq_compare_write_json(m, &rep, &err);
	fclose(m);
	cJSON *j = rc ? NULL : cJSON_Parse(buf);
	tap_ok(j != NULL, "JSON report parses (%s)", err.msg);
	cJSON *coast = cJSON_GetObjectItem(cJSON_GetObjectItem(j, "phases"), "coast");
	tap_close(cJSON_GetNumberValue(cJSON_GetObjectItem(coast, "rms_diff_hz")), 0.2, 1e-12, 0,
	          "JSON phases.coast.rms_diff_hz");
	tap_close(cJSON_GetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "alignment"),
	                                                   "offset_s")), 0.25, 0, 0,
	          "JSON alignment.offset_s");
	cJSON *vs = cJSON_GetObjectItem(cJSON_GetObjectItem(j, "resonance"), "vs_p_crit");
	tap_ok(strcmp(cJSON_GetStringValue(cJSON_GetObjectItem(vs, "verdict")), "passed") == 0 &&
	       cJSON_GetArraySize(cJSON_GetObjectItem(vs, "intervals")) == 1,
	       "JSON resonance.vs_p_crit verdict and intervals");
	cJSON *f60 = cJSON_GetArrayItem(cJSON_GetObjectItem(j, "frames"), 60);
	tap_ok(cJSON_IsNull(cJSON_GetObjectItem(f60, "diff_hz")) &&
	       cJSON_IsString(cJSON_GetObjectItem(f60, "diff_hz_reason")) &&
	       cJSON_GetArraySize(cJSON_GetObjectItem(j, "frames")) == M,
	       "JSON frames: %d rows, NaN written as null with a reason", M);
	tap_ok(cJSON_GetObjectItem(j, "resonance") &&
	       !cJSON_GetObjectItem(cJSON_GetObjectItem(j, "resonance"), "vs_pitch_frequency"),
	       "JSON: absent resonance comparison is left out");
	cJSON_Delete(j);
	free(buf);
	imufreq_resonance_result_release(&res);
	imufreq_compare_result_release(&r);
	imufreq_compare_result_release(NULL);
	tap_ok(imufreq_compare_frames(tt, me, sg, th, NULL, M, NAN, NAN, NAN, &r, &err) == IMUFREQ_EINVAL,
	       "burnout time required: %s", err.msg);
}

static void fill_t(double dt)
{
	for (int i = 0; i < N; i++)
		t[i] = i * dt;
}

static void test_resonance(void)
{
	struct imufreq_resonance_params par;
	imufreq_resonance_params_init(&par);
	struct imufreq_resonance_result r;
	struct imufreq_error err = {0};

	/*
	 * Rising through: |p| = 1 + 8t against p_crit = 13 - t (Hz) meet at t = 4/3 s; the
	 * 10 % band is entered at 10.7/8.9 s and left at 13.3/9.1 s (0.259 s: passing).
	 */
	fill_t(0.005);
	for (int i = 0; i < N; i++) {
		p[i] = -(1 + 8 * t[i]) * 2 * M_PI; /* negative spin: magnitude counts */
		ref[i] = (13 - t[i]) * 2 * M_PI;
	}
	int rc = imufreq_resonance_find(t, p, ref, 400, &par, &r, &err);
	tap_ok(rc == 0 && r.verdict == IMUFREQ_RESONANCE_PASSED, "rising: verdict %s (%s)",
	       imufreq_resonance_verdict_name(r.verdict), r.verdict_text);
	tap_close(r.first_cross_t, 4.0 / 3.0, 0, 2e-4, "rising: crossing time");
	tap_ok(r.first_cross_dir == 1 && r.n_crossings == 1, "rising: one rising crossing");
	tap_ok(r.n_intervals == 1, "rising: one interval (got %zu)", r.n_intervals);
	if (r.n_intervals == 1) {
		tap_close(r.intervals[0].t_start, 10.7 / 8.9, 0, 2e-4, "rising: band entered");
		tap_close(r.intervals[0].t_end, 13.3 / 9.1, 0, 2e-4, "rising: band left");
		tap_close(r.intervals[0].duration, 13.3 / 9.1 - 10.7 / 8.9, 0, 4e-4,
		          "rising: duration");
		tap_ok(r.intervals[0].crossing == 1, "rising: interval says rising");
	}
	tap_ok(strcmp(r.verdict_text, "passed through resonance at t=1.33 s") == 0,
	       "verdict text: %s", r.verdict_text);
	imufreq_resonance_result_release(&r);

	/* Falling through, coarse sampling (0.1 s): |p| = 20 - 8t, p_crit 13: t = 0.875 s. */
	fill_t(0.1);
	for (int i = 0; i < 30; i++) {
		p[i] = 20 - 8 * t[i];
		ref[i] = 13;
	}
	imufreq_resonance_find(t, p, ref, 30, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_PASSED && r.first_cross_dir == -1,
	       "falling: passed, falling (%s)", r.verdict_text);
	tap_close(r.first_cross_t, 0.875, 0, 1e-9, "falling: crossing (linear data, exact)");
	imufreq_resonance_result_release(&r);

	/* Jumping across the band between two samples still finds the crossing. */
	double tj[3] = {0, 1, 2}, pj[3] = {5, 20, 25}, rj[3] = {10, 10, 10};
	imufreq_resonance_find(tj, pj, rj, 3, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_PASSED && r.n_intervals == 1,
	       "band jumped in one step: passed (%s)", r.verdict_text);
	tap_close(r.first_cross_t, 1.0 / 3.0, 0, 1e-12, "jump: crossing interpolated");
	if (r.n_intervals == 1)
		tap_close(r.intervals[0].duration, 2.0 / 15.0, 0, 1e-12, "jump: band width in time");
	imufreq_resonance_result_release(&r);

	/* Dwelling: |p| = p_crit (1 + 0.05 sin 3t) for 10 s, crossing many times. */
	fill_t(0.005);
	for (int i = 0; i < N; i++) {
		ref[i] = 40 + t[i];
		p[i] = ref[i] * (1 + 0.05 * sin(3 * t[i]));
	}
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_DWELT && r.n_intervals == 1,
	       "dwelling: verdict %s", r.verdict_text);
	tap_close(r.longest_s, 10.0, 0, 1e-9, "dwelling: the whole 10 s");
	tap_ok(strcmp(r.verdict_text, "dwelt near resonance for 10.00 s (lock-in risk)") == 0,
	       "dwell text");
	tap_ok(r.n_crossings == 9 && r.intervals[0].crossing == 2,
	       "dwelling: sin 3t changes sign at k pi/3, k = 1..9 (got %zu)", r.n_crossings);
	imufreq_resonance_result_release(&r);

	/* A NaN in the middle splits the dwelling interval in two. */
	p[1000] = NAN;
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.n_intervals == 2, "NaN splits the interval (got %zu)", r.n_intervals);
	tap_close(r.total_near_s, 10.0 - 0.01, 0, 1e-9, "NaN: the two intervals sum to 9.99 s");
	imufreq_resonance_result_release(&r);

	/* Approach without crossing: |p| peaks at 12 (7.7 % below 13) at t = 5 s. */
	for (int i = 0; i < N; i++) {
		p[i] = 12 - 0.3 * (t[i] - 5) * (t[i] - 5);
		ref[i] = 13;
	}
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_DWELT && r.n_crossings == 0,
	       "2 s in the band without crossing is dwelling by default: %s", r.verdict_text);
	tap_close(r.closest_t, 5.0, 0, 1e-9, "approach: closest at 5 s");
	tap_close(r.closest_dev, 1.0 / 13.0, 1e-9, 0, "approach: 1/13 below");
	/* In band while 12 - 0.3 u^2 >= 11.7: |u| <= 1 -> 2 s. */
	tap_ok(r.n_intervals == 1, "approach: one interval");
	imufreq_resonance_result_release(&r);
	par.dwell_s = 3.0;
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_APPROACHED, "approach with dwell 3 s: %s",
	       r.verdict_text);
	tap_close(r.longest_s, 2.0, 0, 1e-6, "approach: 2 s inside the band");
	imufreq_resonance_result_release(&r);
	par.dwell_s = 1.5;
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_DWELT, "same with dwell 1.5 s: %s", r.verdict_text);
	imufreq_resonance_result_release(&r);
	imufreq_resonance_params_init(&par);

	/* Far away: no approach. */
	for (int i = 0; i < N; i++)
		p[i] = 2;
	imufreq_resonance_find(t, p, ref, N, &par, &r, &err);
	tap_ok(r.verdict == IMUFREQ_RESONANCE_NO_APPROACH && r.n_intervals == 0 &&
	       strcmp(r.verdict_text, "no approach") == 0, "no approach: %s", r.verdict_text);
	tap_close(r.closest_dev, 11.0 / 13.0, 1e-12, 0, "no approach: closest deviation");
	imufreq_resonance_result_release(&r);

	par.band = 1.5;
	tap_ok(imufreq_resonance_find(t, p, ref, N, &par, &r, &err) == IMUFREQ_EINVAL,
	       "band outside (0, 1) rejected: %s", err.msg);
	imufreq_resonance_params_init(&par);
	double tb[3] = {0, 1, 1};
	tap_ok(imufreq_resonance_find(tb, p, ref, 3, &par, &r, &err) == IMUFREQ_EINVAL,
	       "non-increasing time rejected: %s", err.msg);
	tap_ok(strcmp(imufreq_compare_quantity_name(IMUFREQ_Q_OMEGA_1_BODY), "omega_1_body") == 0,
	       "quantity names");
	/* Theory quantities from a real short-period evaluation (paper-like state). */
	struct imufreq_sp_input in = {.v_mps = 250, .rho_kgm3 = 1.0, .mach = 0.75,
	                              .mass_kg = 10.6, .ix_kgm2 = 0.03, .iy_kgm2 = 4.9,
	                              .x_cg_m = 0.98, .cn_alpha = 10.2, .x_cp_m = 1.55,
	                              .cm_q = -1500, .cm_alphadot = -80, .s_ref_m2 = 0.01131,
	                              .l_ref_m = 0.12, .p_rad_s = 12.5};
	struct imufreq_sp_result sp;
	imufreq_theory_short_period(&in, &sp);
	double w1 = imufreq_compare_theory_value(&sp, IMUFREQ_Q_OMEGA_1);
	double w2 = imufreq_compare_theory_value(&sp, IMUFREQ_Q_OMEGA_2);
	/* omega_1 omega_2 = -omega_n^2 and omega_1 + omega_2 = P (DESIGN.md). */
	tap_close(w1 * w2, sp.omega_n * sp.omega_n, 1e-12, 0, "|omega_1| |omega_2| = omega_n^2");
	tap_close(w1 - w2, 12.5 * 0.03 / 4.9, 1e-9, 0, "|omega_1| - |omega_2| = P");
	tap_close(imufreq_compare_theory_value(&sp, IMUFREQ_Q_OMEGA_1_BODY), fabs(w1 - 12.5),
	          1e-12, 0, "fast mode from the body: |omega_1 - p|");
	tap_close(imufreq_compare_theory_value(&sp, IMUFREQ_Q_OMEGA), sp.omega, 0, 0,
	          "omega passes through");
}

/* The Jackpot rocket file we built from its metadata.json: loads, and gives its numbers. */
static void test_jackpot_rocket(void)
{
	const char *src = getenv("IMUFREQ_SRC");
	char path[1024];
	snprintf(path, sizeof path, "%s/tests/data/jackpot4-rocket.json", src ? src : ".");
	struct imufreq_rocket *rk = NULL;
	struct imufreq_error err = {0};
	int rc = imufreq_aero_rocket_load(&rk, path, &err);
	tap_ok(rc == 0, "jackpot4-rocket.json loads (%s)", err.msg);
	if (rc)
		return;
	struct imufreq_rocket_reference rref;
	struct imufreq_mass_props mp;
	struct imufreq_aero_coeffs ae;
	imufreq_rocket_reference(rk, &rref);
	imufreq_rocket_mass(rk, 10.0, &mp);
	imufreq_rocket_aero(rk, 0.3, &ae);
	struct imufreq_sp_input in = {.v_mps = 100, .rho_kgm3 = 1.15, .mach = 0.3,
	                              .mass_kg = mp.mass_kg, .ix_kgm2 = mp.ix_kgm2,
	                              .iy_kgm2 = mp.iy_kgm2, .x_cg_m = mp.x_cg_m,
	                              .cn_alpha = ae.cn_alpha, .x_cp_m = ae.x_cp_m,
	                              .cm_q = ae.cm_q, .cm_alphadot = ae.cm_alphadot,
	                              .s_ref_m2 = rref.s_m2, .l_ref_m = rref.l_m};
	struct imufreq_sp_result sp;
	imufreq_theory_short_period(&in, &sp);
	tap_close(sp.static_margin_cal, 3.24, 1e-3, 0, "Jackpot: stability margin 3.24 cal");
	tap_close(mp.mass_kg, 16.601, 1e-9, 0, "Jackpot: dry mass after burnout");
	/* omega_n^2 ~ CN_alpha qbar S margin d / I_y (the damping term is small). */
	double qbar = 0.5 * 1.15 * 100 * 100;
	double wn = sqrt(11.459 * qbar * 0.0182414692475 * 3.24 * 0.1524 / 11.45);
	tap_close(sp.omega_n, wn, 0.01, 0, "Jackpot: omega_n from the metadata's numbers");
	imufreq_rocket_free(rk);
}

/*
 * One comparison through the library alone (imufreq_compare_run on the sample log,
 * decoded by the test when decoded is 1) against what `imufreq compare` writes for the
 * same inputs: the JSON report and the overlay CSV must be the same bytes.
 */
static void lib_vs_cli_case(const char *dir, const char *name, const char *log,
                            const char *traj, const char *signal, int decoded)
{
	const char *src = getenv("IMUFREQ_SRC");
	char lp[1024], rp[1024], tp[1024], cj[1200], cc[1200], args[6000];
	snprintf(lp, sizeof lp, "%s/samples/%s", src, log);
	snprintf(rp, sizeof rp, "%s/samples/paper-rocket.json", src);
	snprintf(tp, sizeof tp, "%s/samples/%s", src, traj);
	snprintf(cj, sizeof cj, "%s/%s.cli.json", dir, name);
	snprintf(cc, sizeof cc, "%s/%s.cli.csv", dir, name);
	snprintf(args, sizeof args, "compare '%s' --rocket '%s' --trajectory '%s'%s%s -q "
	         "-o '%s' --csv '%s'", lp, rp, traj[0] ? tp : "measured",
	         signal ? " --signal " : "", signal ? signal : "", cj, cc);
	tap_ok(lvc_run(args) == 0, "%s: imufreq compare runs", name);

	struct imufreq_compare_options o;
	imufreq_compare_options_init(&o);
	o.log_path = lp;
	o.rocket_path = rp;
	o.trajectory = traj[0] ? tp : "measured";
	if (signal)
		o.analyze.signal = (enum imufreq_signal)imufreq_signal_from_name(signal);
	struct imufreq_series *series = NULL;
	struct imufreq_error err = {0};
	if (decoded) {
		tap_ok(imufreq_log_read(lp, &o.log_opts, &series, &err) == 0, "%s: log read (%s)",
		       name, err.msg);
		o.log = series;
	}
	struct imufreq_comparison *c = NULL;
	int rc = imufreq_compare_run(&o, &c, &err);
	tap_ok(rc == 0 && c, "%s: imufreq_compare_run (%s)", name, err.msg);
	char *text = NULL, *cli = lvc_read_file(cj), *cli_csv = lvc_read_file(cc), *csv = NULL;
	if (!rc && imufreq_compare_json(&c->report, &text, &err) == 0 && cli) {
		long d = lvc_first_diff(text, cli);
		tap_ok(d < 0, "%s: the library's JSON report is the CLI's (first difference at "
		       "byte %ld of %zu)", name, d, strlen(cli));
	} else {
		tap_ok(0, "%s: JSON report from the library and the CLI (%s)", name, err.msg);
	}
	char lc[1200];
	snprintf(lc, sizeof lc, "%s/%s.lib.csv", dir, name);
	FILE *f = fopen(lc, "w");
	if (!rc && f && imufreq_compare_write_overlay_csv(f, c, &err) == 0 && !fclose(f))
		csv = lvc_read_file(lc);
	else if (f)
		fclose(f);
	tap_ok(csv && cli_csv && strcmp(csv, cli_csv) == 0,
	       "%s: the library's overlay CSV is the CLI's", name);
	remove(cj);
	remove(cc);
	remove(lc);
	free(text);
	free(cli);
	free(csv);
	free(cli_csv);
	imufreq_comparison_free(c);
	imufreq_series_free(series);
}

static void test_lib_vs_cli(void)
{
	if (!getenv("IMUFREQ") || !getenv("IMUFREQ_SRC")) {
		tap_diag("IMUFREQ or IMUFREQ_SRC not set: library vs CLI not checked");
		return;
	}
	char dir[] = "/tmp/test_compare.XXXXXX";
	if (!tap_ok(mkdtemp(dir) != NULL, "temporary folder"))
		return;
	lib_vs_cli_case(dir, "paper-truth", "paper-flight.csv", "paper-flight-truth.csv",
	                "gz", 0);
	lib_vs_cli_case(dir, "paper-measured", "paper-flight.csv", "", NULL, 1);
	lib_vs_cli_case(dir, "spin-truth", "paper-flight-spin.csv",
	                "paper-flight-spin-truth.csv", NULL, 0);
	rmdir(dir);

	struct imufreq_compare_options o;
	imufreq_compare_options_init(&o);
	struct imufreq_comparison *c = (struct imufreq_comparison *)&o;
	struct imufreq_error err = {0};
	tap_ok(imufreq_compare_run(&o, &c, &err) == IMUFREQ_EINVAL && !c,
	       "no log and no rocket: EINVAL (%s)", err.msg);
}

int main(void)
{
	gsl_set_error_handler_off();
	test_align();
	test_resample();
	test_frames();
	test_resonance();
	test_jackpot_rocket();
	test_lib_vs_cli();
	return tap_done();
}
