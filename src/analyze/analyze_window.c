/*
 * analyze_window.c: the automatic STFT window of imufreq analyze (o->window_auto), sized
 * from the analysed signal itself. The rule and its reasons are stated with struct
 * imufreq_analyze_window in include/imufreq/analyze.h; imufreq(1) --window and
 * imufreq-report(5) stft.window_choice say it for users.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "analyze_internal.h"
#include "analyze_tuning.h"
#include "median.h"
#include "imufreq/analyze.h"
#include "imufreq/peak.h"
#include "imufreq/stft.h"
#include "imufreq/prepare.h"

/* The strongest free line of coarse frame f (both tables for a complex signal): the
 * candidate of largest peak-to-floor ratio at or above min_pfr_db that is not a line at
 * the roll rate (a body-fixed trim, forced at p: not the mode the window is sized for). */
static const struct imufreq_peak *frame_line(const struct imufreq_peak_table *const *pt,
                                             size_t ntab, size_t f, double p, int complex_nr,
                                             int rolling, double res_hz, double min_pfr_db)
{
	const struct imufreq_peak *best = NULL;
	for (size_t k = 0; k < ntab; k++) {
		size_t c = imufreq_peak_table_count(pt[k], f);
		const struct imufreq_peak *pk = imufreq_peak_table_get(pt[k], f);
		for (size_t j = 0; j < c; j++) {
			if (!(pk[j].pfr_db >= min_pfr_db))
				continue;
			if (imufreq_analyze_label(pk[j].freq_hz, p, complex_nr, rolling, res_hz) ==
			    IMUFREQ_MODE_ROLL_LINE)
				continue;
			if (!best || pk[j].pfr_db > best->pfr_db)
				best = &pk[j];
			break; /* the table is strongest first */
		}
	}
	return best;
}

void imufreq_analyze_window_init(struct imufreq_analyze_window *wc)
{
	memset(wc, 0, sizeof *wc);
	wc->binding = "default";
	wc->f_line_hz = wc->snr_db = wc->chirp_hz_per_s = wc->coarse_window_s = (double)NAN;
	wc->t_resolve_s = wc->t_crlb_s = wc->t_chirp_s = wc->t_span_s = (double)NAN;
}

int imufreq_analyze_window_choose(const struct imufreq_analysis *a,
                                  const struct imufreq_analyze_options *o,
                                  struct imufreq_analyze_window *wc, double *window_s,
                                  struct imufreq_error *err)
{
	imufreq_analyze_window_init(wc);
	*window_s = o->window_s;
	const struct imufreq_prepared *p = &a->prep;
	double fs = p->rate_hz;
	size_t i0 = imufreq_prepare_row_at(p, a->t_from_s);
	size_t i1 = imufreq_prepare_row_at(p, a->t_to_s) + 1;
	if (i1 > a->est.i1)
		i1 = a->est.i1;
	size_t n = i1 > i0 ? i1 - i0 : 0;
	double span_s = (double)n / fs;
	double band_hi = fmin(o->band_hi_hz, ANALYZE_BAND_HI_RATE * fs);
	/* The coarse window resolves every line of the band as given: min_cycles periods of
	 * its low edge (2 / 0.5 Hz = 4 s by default), within the span. */
	double tc = o->band_lo_hz > 0 && o->min_cycles > 0 ? o->min_cycles / o->band_lo_hz :
	            span_s;
	tc = fmin(tc, span_s);
	size_t lc = (size_t)lround(tc * fs);
	if (lc < 16 || n < lc) {
		snprintf(wc->reason, sizeof wc->reason, "default %g s: the span (%.3g s) is too "
		         "short for the coarse pass", o->window_s, span_s);
		return IMUFREQ_OK;
	}
	wc->coarse_window_s = (double)lc / fs;
	double floor_c = fmax(o->band_lo_hz, o->min_cycles / wc->coarse_window_s);
	int cplx = a->complex_signal;
	const double *arr = cplx ? NULL : imufreq_analyze_signal_data(p, &a->est, a->signal);
	double *re = NULL, *im = NULL, *pf = NULL, *fv = NULL, *tv = NULL, *dv = NULL;
	const double *sre = arr ? arr + i0 : NULL;
	struct imufreq_stft *st = NULL;
	struct imufreq_spectrogram *sg = NULL;
	struct imufreq_peak_table *pt[2] = {NULL, NULL};
	int rc = IMUFREQ_OK;
	if (!arr) {
		re = malloc(n * sizeof *re);
		im = cplx ? malloc(n * sizeof *im) : NULL;
		if (!re || (cplx && !im)) {
			rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
			goto out;
		}
		if ((rc = imufreq_analyze_signal_trim(p, &a->est, a->signal, i0, i1, 0, re, im, err)))
			goto out;
		sre = re;
	}
	struct imufreq_stft_options so;
	imufreq_stft_options_init(&so);
	so.fs_hz = fs;
	so.window_len = lc;
	so.hop = lc / 4 ? lc / 4 : 1;
	so.window = IMUFREQ_WINDOW_HANN;
	so.zero_pad = 2;
	so.detrend = IMUFREQ_DETREND_MEAN;
	so.complex_input = cplx;
	so.f_min_hz = cplx ? -band_hi : 0;
	so.f_max_hz = band_hi;
	if (!(st = imufreq_stft_alloc(&so, err))) {
		rc = err ? err->code : IMUFREQ_EINVAL;
		goto out;
	}
	/* Frames holding a missing sample (no airspeed, a gap) are left out by the STFT. */
	rc = imufreq_stft_run(st, sre, im, n, 0.0, NULL, 0, &sg, err);
	if (rc == IMUFREQ_ENODATA) {
		rc = IMUFREQ_OK;
		snprintf(wc->reason, sizeof wc->reason, "default %g s: no coarse frame of %.3g s "
		         "without a missing sample", o->window_s, wc->coarse_window_s);
		goto out;
	}
	if (rc)
		goto out;
	struct imufreq_peak_options po;
	imufreq_peak_options_init(&po);
	po.max_peaks = ANALYZE_MAX_PEAKS;
	/* From half a bin: what lies below the floor is found to drop its leakage with it
	 * (as the spectral stage does, analyze_run.c search_lo_hz). */
	const double search_lo = fmin(o->band_lo_hz, ANALYZE_HALF_BIN / wc->coarse_window_s);
	po.f_lo_hz = search_lo;
	po.f_hi_hz = band_hi;
	if ((rc = imufreq_peak_table_compute(sg, &po, &pt[0], err)))
		goto out;
	size_t ntab = 1;
	if (cplx) {
		po.f_lo_hz = -band_hi;
		po.f_hi_hz = -search_lo;
		if ((rc = imufreq_peak_table_compute(sg, &po, &pt[1], err)))
			goto out;
		ntab = 2;
		imufreq_peak_table_resolve_pair(pt[0], pt[1], floor_c, ANALYZE_LEAK_DB, NULL);
	} else {
		imufreq_peak_table_resolve(pt[0], floor_c, ANALYZE_LEAK_DB);
	}
	size_t nf = imufreq_spectrogram_frames(sg);
	pf = malloc(nf * sizeof *pf);
	fv = malloc(nf * sizeof *fv);
	tv = malloc(nf * sizeof *tv);
	dv = malloc(nf * sizeof *dv);
	if (!pf || !fv || !tv || !dv) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	if ((rc = imufreq_spectrogram_frame_mean(sg, a->est.p + i0, n, pf, err)))
		goto out;
	/* Per coarse frame: its line (signed Hz) or NaN. */
	size_t nl = 0;
	for (size_t f = 0; f < nf; f++) {
		const struct imufreq_peak *l = frame_line((const struct imufreq_peak_table *const *)pt,
		                                          ntab, f, pf[f], cplx,
		                                          fabs(pf[f]) > o->roll_threshold_rad_s,
		                                          ANALYZE_HALF_BIN / wc->coarse_window_s, o->min_pfr_db);
		fv[f] = l ? l->freq_hz : (double)NAN;
		if (l) {
			tv[nl] = fabs(l->freq_hz);
			dv[nl++] = l->snr;
		}
	}
	wc->coarse_frames = nf;
	wc->line_frames = nl;
	if (nl < 3) {
		snprintf(wc->reason, sizeof wc->reason, "default %g s: %zu of %zu coarse frames "
		         "(%.3g s) hold a line %g dB above the floor, fewer than 3", o->window_s, nl,
		         nf, wc->coarse_window_s, o->min_pfr_db);
		goto out;
	}
	wc->f_line_hz = imufreq_quantile_inplace(tv, nl, 0.5);
	double snr = imufreq_quantile_inplace(dv, nl, 0.5);
	wc->snr_db = 10 * log10(snr);
	/* Chirp: |d|f|/dt| between consecutive frames on the same line (same sign, within a
	 * factor 1.5 of each other: not a jump to the other mode or to another line). */
	const double *ft = imufreq_spectrogram_times(sg);
	size_t nd = 0;
	for (size_t f = 0; f + 1 < nf; f++) {
		double f0 = fv[f], f1 = fv[f + 1];
		if (isfinite(f0) && isfinite(f1) && f0 * f1 > 0 && fabs(f1 / f0) > 2.0 / 3.0 &&
		    fabs(f1 / f0) < 1.5 && ft[f + 1] > ft[f])
			dv[nd++] = fabs(fabs(f1) - fabs(f0)) / (ft[f + 1] - ft[f]);
	}
	if (nd >= 4)
		wc->chirp_hz_per_s = imufreq_quantile_inplace(dv, nd, 0.75);
	/* The bounds (imufreq/analyze.h). */
	wc->t_resolve_s = (o->min_cycles + 1) / wc->f_line_hz;
	double c = cplx ? sqrt(6.0) : sqrt(12.0);
	double nsamp = isfinite(snr) && snr > 0 ?
	               pow(2 * c * fs / (2 * M_PI * sqrt(snr) * 0.03 * wc->f_line_hz), 2.0 / 3.0) :
	               (double)NAN;
	wc->t_crlb_s = nsamp / fs;
	wc->t_chirp_s = wc->chirp_hz_per_s > 0 ? 1 / sqrt(wc->chirp_hz_per_s) : (double)NAN;
	wc->t_span_s = 0.25 * span_s;
	/* Target: the larger lower bound. Capped by the chirp bound, but never below the
	 * window that resolves the median line at all (min_cycles / f_line); then within
	 * the span and the coarse window whatever the rest says. */
	double w = wc->t_resolve_s;
	wc->binding = "resolution";
	if (isfinite(wc->t_crlb_s) && wc->t_crlb_s > w) {
		w = wc->t_crlb_s;
		wc->binding = "crlb";
	}
	if (isfinite(wc->t_chirp_s) && wc->t_chirp_s < w) {
		double floor_w = o->min_cycles / wc->f_line_hz;
		w = fmax(wc->t_chirp_s, floor_w);
		wc->binding = wc->t_chirp_s >= floor_w ? "chirp" : "resolution";
	}
	if (wc->t_span_s < w) {
		w = wc->t_span_s;
		wc->binding = "span";
	}
	if (wc->coarse_window_s < w) {
		w = wc->coarse_window_s;
		wc->binding = "coarse";
	}
	double hi = fmin(wc->coarse_window_s, wc->t_span_s);
	const char *hi_name = wc->t_span_s < wc->coarse_window_s ? "span" : "coarse";
	if (isfinite(wc->t_chirp_s) && wc->t_chirp_s < hi) {
		hi = wc->t_chirp_s;
		hi_name = "chirp";
	}
	/* At least 16 samples (the peak search needs a few tens of columns). */
	w = fmax(w, 16 / fs);
	*window_s = (double)lround(w * fs) / fs;
	wc->automatic = 1;
	snprintf(wc->reason, sizeof wc->reason, "auto: %.3g s (%s bound); median line %.3g Hz "
	         "in %zu of %zu coarse frames of %.3g s (SNR %.3g dB); needs >= %.3g s for %g "
	         "periods and >= %.3g s for the CRLB; <= %.3g s (%s: chirp %.3g Hz/s, span "
	         "%.3g s)", *window_s, wc->binding, wc->f_line_hz, nl, nf, wc->coarse_window_s,
	         wc->snr_db, wc->t_resolve_s, o->min_cycles + 1, wc->t_crlb_s, hi, hi_name,
	         wc->chirp_hz_per_s, span_s);
out:
	imufreq_peak_table_free(pt[0]);
	imufreq_peak_table_free(pt[1]);
	imufreq_spectrogram_free(sg);
	imufreq_stft_free(st);
	free(re);
	free(im);
	free(pf);
	free(fv);
	free(tv);
	free(dv);
	return rc;
}
