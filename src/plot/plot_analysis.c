/*
 * plot_analysis.c: the figure inputs of an `imufreq analyze` result.
 *
 * The analysis keeps its track but not its spectrogram (frames x bins complex values
 * would double its memory), so the image is recomputed here with exactly the settings
 * imufreq_analyze_run() used (src/analyze_run.c, spectral()): the same signal rows, the
 * same finite segments, window, hop, FFT length, linear detrend and band.
 */
#include <math.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/analyze.h"
#include "imufreq/outfile.h"
#include "imufreq/plot.h"
#include "imufreq/stft.h"
#include "imufreq/prepare.h"

static double *take(struct imufreq_plot_store *st, size_t n)
{
	if (st->n_buf >= sizeof st->buf / sizeof st->buf[0])
		return NULL;
	double *b = malloc((n ? n : 1) * sizeof *b);
	if (b)
		st->buf[st->n_buf++] = b;
	return b;
}

void imufreq_plot_store_release(struct imufreq_plot_store *st)
{
	if (!st)
		return;
	for (size_t i = 0; i < st->n_buf; i++)
		free(st->buf[i]);
	memset(st, 0, sizeof *st);
}

/* Finite runs of the signal: frames never straddle NaN (as the analysis did). */
static int segments(const double *re, const double *im, size_t n,
                    struct imufreq_stft_segment **out, size_t *nout)
{
	size_t cap = 8, k = 0, i = 0;
	struct imufreq_stft_segment *s = malloc(cap * sizeof *s);
	if (!s)
		return IMUFREQ_ENOMEM;
	while (i < n) {
		while (i < n && !(isfinite(re[i]) && (!im || isfinite(im[i]))))
			i++;
		size_t a = i;
		while (i < n && isfinite(re[i]) && (!im || isfinite(im[i])))
			i++;
		if (i > a) {
			if (k == cap) {
				struct imufreq_stft_segment *g = realloc(s, 2 * cap * sizeof *g);
				if (!g) {
					free(s);
					return IMUFREQ_ENOMEM;
				}
				s = g;
				cap *= 2;
			}
			s[k].start = a;
			s[k].end = i;
			k++;
		}
	}
	*out = s;
	*nout = k;
	return IMUFREQ_OK;
}

/*
 * The spectrogram in dB on a uniform frame grid from the first to the last frame (frames
 * of different segments keep their own times; grid cells without a frame are NaN).
 */
static int spectrogram_db(struct imufreq_plot_flight *f, struct imufreq_plot_store *st,
                          const struct imufreq_analysis *a,
                          const struct imufreq_analyze_options *o, double t_lift,
                          struct imufreq_error *err)
{
	const struct imufreq_prepared *p = &a->prep;
	size_t i0 = imufreq_prepare_row_at(p, a->t_from_s);
	size_t i1 = imufreq_prepare_row_at(p, a->t_to_s) + 1;
	if (i1 > a->est.i1)
		i1 = a->est.i1;
	size_t n = i1 > i0 ? i1 - i0 : 0;
	if (a->window_len < 8 || n < a->window_len || a->n_frames == 0)
		return IMUFREQ_OK; /* the analysis had no frames: nothing to draw */
	double *re = malloc(n * sizeof *re), *im = a->complex_signal ? malloc(n * sizeof *im) : NULL;
	struct imufreq_stft_segment *seg = NULL;
	struct imufreq_stft *stft = NULL;
	struct imufreq_spectrogram *sg = NULL;
	double *row = NULL;
	size_t nseg = 0;
	int rc;
	if (!re || (a->complex_signal && !im)) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	if ((rc = imufreq_analyze_signal_trim(p, &a->est, a->signal, i0, i1, a->trim_rows, re, im,
	                                      err)))
		goto out;
	if (segments(re, im, n, &seg, &nseg)) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	struct imufreq_stft_options so;
	imufreq_stft_options_init(&so);
	so.fs_hz = p->rate_hz;
	so.window_len = a->window_len;
	so.hop = a->hop;
	so.window = (enum imufreq_window)o->window;
	so.zero_pad = o->zero_pad;
	so.detrend = IMUFREQ_DETREND_LINEAR;
	so.complex_input = a->complex_signal;
	so.f_min_hz = a->complex_signal ? -a->band_hi_hz : 0;
	so.f_max_hz = a->band_hi_hz;
	if (!(stft = imufreq_stft_alloc(&so, err))) {
		rc = err ? err->code : IMUFREQ_EINVAL;
		goto out;
	}
	const double *t = imufreq_series_time(p->uniform);
	rc = imufreq_stft_run(stft, re, im, n, t[i0], seg, nseg, &sg, err);
	if (rc == IMUFREQ_ENODATA) {
		rc = IMUFREQ_OK;
		goto out;
	}
	if (rc)
		goto out;
	size_t nf = imufreq_spectrogram_frames(sg), nb = imufreq_spectrogram_bins(sg);
	const double *ft = imufreq_spectrogram_times(sg), *fq = imufreq_spectrogram_freqs(sg);
	double dt = (double)a->hop / p->rate_hz;
	size_t cols = (size_t)lround((ft[nf - 1] - ft[0]) / dt) + 1;
	if (cols > 4 * nf + 16)
		cols = 4 * nf + 16; /* long gaps: never a huge mostly-empty image */
	if (nb == 0 || cols > SIZE_MAX / sizeof(double) / nb) {
		rc = imufreq_error_set(err, IMUFREQ_ELIMIT, "plot: spectrogram too large");
		goto out;
	}
	double *db = take(st, cols * nb);
	row = malloc(nb * sizeof *row);
	if (!db || !row) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	for (size_t k = 0; k < cols * nb; k++)
		db[k] = NAN;
	for (size_t i = 0; i < nf; i++) {
		double c = round((ft[i] - ft[0]) / dt);
		if (!(c >= 0 && c < (double)cols) || !imufreq_spectrogram_frame_valid(sg, i))
			continue;
		if ((rc = imufreq_spectrogram_power(sg, i, IMUFREQ_POWER_AMPLITUDE2, row, err)))
			goto out;
		for (size_t j = 0; j < nb; j++)
			db[(size_t)c * nb + j] = row[j] > 0 ? 10.0 * log10(row[j]) : (double)NAN;
	}
	f->spec.db = db;
	f->spec.frames = cols;
	f->spec.bins = nb;
	f->spec.t0_s = ft[0] - t_lift;
	f->spec.dt_s = dt;
	f->spec.f0_hz = fq[0];
	f->spec.df_hz = nb > 1 ? (fq[nb - 1] - fq[0]) / (double)(nb - 1) : 1.0;
	f->spec.range_db = 50;
	f->spec.cbar_label = "power (dB re 1 unit^2)";
out:
	free(row);
	imufreq_spectrogram_free(sg);
	imufreq_stft_free(stft);
	free(seg);
	free(re);
	free(im);
	return rc;
}

/* Legend names of the mode labels (enum imufreq_mode_label). */
static const char *const mode_text[IMUFREQ_MODE_LABEL_COUNT] = {
	"tracked ridge", "short-period mode (no roll)", "nutation (turns with the spin)",
	"precession (turns against the spin)", "trim / roll line (at the roll rate)",
	"body-axis line (nutation or precession, shifted by p)",
};

/* The name of ridge m: its most frequent label over the valid frames. */
static void ridge_name(const struct imufreq_analysis *a, size_t m, char *out, size_t len)
{
	size_t count[IMUFREQ_MODE_LABEL_COUNT] = {0};
	for (size_t i = 0; i < a->n_frames; i++) {
		int l = a->track[m][i].valid ? a->track[m][i].label : IMUFREQ_MODE_NONE;
		if (l > IMUFREQ_MODE_NONE && l < IMUFREQ_MODE_LABEL_COUNT)
			count[l]++;
	}
	size_t best = IMUFREQ_MODE_NONE;
	for (size_t l = 1; l < IMUFREQ_MODE_LABEL_COUNT; l++)
		if (count[l] > count[best])
			best = l;
	if (best == IMUFREQ_MODE_NONE)
		snprintf(out, len, "tracked ridge%s", m ? " (other mode)" : "");
	else if (best == IMUFREQ_MODE_SHORT_PERIOD && a->n_modes > 1)
		snprintf(out, len, "%s, f %s 0", mode_text[best], m ? "<" : ">");
	else
		snprintf(out, len, "%s", mode_text[best]);
}

/*
 * Unwrap an angle series in degrees in place: a jump of more than half a turn between two
 * finite neighbours is taken as a wrap of atan2 at +-180 deg, not as motion.
 */
static void unwrap_deg(double *v, size_t n)
{
	double prev = NAN, shift = 0;
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(v[i]))
			continue;
		double x = v[i] + shift;
		if (isfinite(prev)) {
			while (x - prev > 180.0) {
				x -= 360.0;
				shift -= 360.0;
			}
			while (x - prev < -180.0) {
				x += 360.0;
				shift += 360.0;
			}
		}
		v[i] = x;
		prev = x;
	}
}

/* Flight events, then the disturbances the analysis found that are not already events. */
static int flight_events(struct imufreq_plot_flight *f, struct imufreq_plot_store *st,
                         const struct imufreq_analysis *a, double tl)
{
	double *ev = take(st, IMUFREQ_PLOT_MAX_EVENTS);
	if (!ev)
		return IMUFREQ_ENOMEM;
	size_t ne = 0;
	for (int k = IMUFREQ_EV_LIFTOFF; k < IMUFREQ_EV_COUNT; k++)
		if (isfinite(a->prep.events[k].t_s)) {
			ev[ne] = a->prep.events[k].t_s - tl;
			st->names[ne] = imufreq_event_name((enum imufreq_event_kind)k);
			ne++;
		}
	int have_burnout = isfinite(a->prep.events[IMUFREQ_EV_BURNOUT].t_s);
	for (size_t k = 0; k < a->n_dist && ne < IMUFREQ_PLOT_MAX_EVENTS; k++) {
		const struct imufreq_disturbance *d = &a->dist[k];
		if (!isfinite(d->t_s) || (d->kind == IMUFREQ_DIST_BURNOUT && have_burnout))
			continue;
		ev[ne] = d->t_s - tl;
		st->names[ne] = imufreq_disturbance_name(d->kind);
		ne++;
	}
	f->n_events = ne;
	f->event_t_s = ev;
	f->event_names = st->names;
	return IMUFREQ_OK;
}

/* The roll-resonance intervals and a one-line verdict of them. */
static int resonance(struct imufreq_plot_flight *f, struct imufreq_plot_store *st,
                     const struct imufreq_analysis *a, const struct imufreq_analyze_options *o,
                     double tl)
{
	double longest = 0;
	if (a->n_res) {
		double *t0 = take(st, a->n_res), *t1 = take(st, a->n_res);
		if (!t0 || !t1)
			return IMUFREQ_ENOMEM;
		for (size_t k = 0; k < a->n_res; k++) {
			t0[k] = a->res[k].t0_s - tl;
			t1[k] = a->res[k].t1_s - tl;
			if (a->res[k].duration_s > longest)
				longest = a->res[k].duration_s;
		}
		f->n_res = a->n_res;
		f->res_t0_s = t0;
		f->res_t1_s = t1;
		snprintf(st->verdict, sizeof st->verdict,
		         "roll resonance (|p| within %g %% of the pitch frequency): %zu interval%s, "
		         "longest %.2f s (shaded)", 100 * o->resonance_tol, a->n_res,
		         a->n_res == 1 ? "" : "s", longest);
	} else {
		snprintf(st->verdict, sizeof st->verdict,
		         "no roll resonance: |p| never within %g %% of the pitch frequency",
		         100 * o->resonance_tol);
	}
	f->verdict = st->verdict;
	return IMUFREQ_OK;
}

int imufreq_plot_from_analysis(struct imufreq_plot_flight *f, struct imufreq_plot_store *st,
                               const struct imufreq_analysis *a,
                               const struct imufreq_analyze_options *o, const char *title,
                               struct imufreq_error *err)
{
	memset(st, 0, sizeof *st);
	imufreq_plot_flight_init(f);
	f->title = title;
	double tl = a->prep.events[IMUFREQ_EV_LIFTOFF].t_s;
	if (!isfinite(tl))
		tl = 0;
	int rc = spectrogram_db(f, st, a, o, tl, err);
	if (rc)
		goto fail;
	snprintf(st->signal, sizeof st->signal, "%s", imufreq_signal_name(a->signal));
	f->signal = st->signal;
	size_t nf = a->n_frames;
	if (nf) {
		double *t = take(st, nf), *fr = take(st, nf), *sg = take(st, nf), *p = take(st, nf);
		double *r0 = take(st, nf), *r1 = a->n_modes > 1 ? take(st, nf) : NULL;
		if (!t || !fr || !sg || !p || !r0 || (a->n_modes > 1 && !r1)) {
			rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
			goto fail;
		}
		for (size_t i = 0; i < nf; i++) {
			t[i] = a->track[0][i].t_s - tl;
			p[i] = a->p_frame[i];
			/* The compared frequency: the mode turning with the spin (complex), the one
			 * line (real); as analyze's omega_pitch, NaN for low-SNR frames. */
			size_t m = a->n_modes > 1 && a->p_frame[i] < 0 ? 1 : 0;
			const struct imufreq_analysis_point *tp = &a->track[m][i];
			int ok = tp->valid && !tp->low_snr;
			fr[i] = ok ? fabs(tp->freq_hz) : (double)NAN;
			sg[i] = ok ? tp->crlb_hz : (double)NAN;
			r0[i] = a->track[0][i].valid ? a->track[0][i].freq_hz : (double)NAN;
			if (r1)
				r1[i] = a->track[1][i].valid ? a->track[1][i].freq_hz : (double)NAN;
		}
		f->n_frames = nf;
		f->t_s = t;
		f->freq_hz = fr;
		f->sigma_hz = sg;
		f->spec_ridge_hz[0] = r0;
		f->spec_ridge_hz[1] = r1;
		ridge_name(a, 0, st->ridge_name[0], sizeof st->ridge_name[0]);
		f->ridge_name[0] = st->ridge_name[0];
		if (r1) {
			ridge_name(a, 1, st->ridge_name[1], sizeof st->ridge_name[1]);
			f->ridge_name[1] = st->ridge_name[1];
		}
		f->n_roll = nf;
		f->roll_t_s = t;
		f->roll_rad_s = p;
	}
	/* Angles over the analysed span, decimated to about 4000 points for the figure. */
	const struct imufreq_estimate *e = &a->est;
	const double *ut = imufreq_series_time(a->prep.uniform);
	size_t i0 = e->i0, i1 = e->i1, step = (i1 - i0) / 4000 + 1, na = (i1 - i0) / step;
	if (na && e->alpha && e->beta) {
		double *t = take(st, na), *al = take(st, na), *be = take(st, na);
		if (!t || !al || !be) {
			rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
			goto fail;
		}
		for (size_t k = 0; k < na; k++) {
			size_t i = i0 + k * step;
			t[k] = ut[i] - tl;
			al[k] = e->alpha[i] * 180.0 / M_PI;
			be[k] = e->beta[i] * 180.0 / M_PI;
		}
		unwrap_deg(al, na);
		unwrap_deg(be, na);
		f->n_aoa = na;
		f->aoa_t_s = t;
		f->alpha_deg = al;
		f->beta_deg = be;
	}
	if (flight_events(f, st, a, tl) || resonance(f, st, a, o, tl)) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto fail;
	}
	return IMUFREQ_OK;
fail:
	imufreq_plot_store_release(st);
	return rc;
}

int imufreq_plot_analysis(const struct imufreq_analysis *a,
                          const struct imufreq_analyze_options *o, const char *path,
                          struct imufreq_error *err)
{
	struct imufreq_plot_flight f;
	struct imufreq_plot_store st;
	char title[160];
	const char *src = imufreq_series_source(a->prep.uniform);
	const char *base = src ? strrchr(src, '/') : NULL;
	snprintf(title, sizeof title, "imufreq analyze: %s", base ? base + 1 : src ? src : "");
	int rc = imufreq_plot_from_analysis(&f, &st, a, o, title, err);
	if (rc)
		return rc;
	f.panels = IMUFREQ_FIG_SPECTROGRAM | IMUFREQ_FIG_FREQ_TIME;
	rc = imufreq_plot_flight_write(&f, path, err);
	imufreq_plot_store_release(&st);
	return rc;
}

static int write_cells(FILE *fp, const struct imufreq_plot_image *img)
{
	fputs("time_s,freq_hz,power_db\n", fp);
	for (size_t i = 0; i < img->frames; i++)
		for (size_t j = 0; j < img->bins; j++) {
			double v = img->db[i * img->bins + j];
			if (!isfinite(v))
				continue;
			fprintf(fp, "%.9g,%.9g,%.6g\n", img->t0_s + (double)i * img->dt_s,
			        img->f0_hz + (double)j * img->df_hz, v);
		}
	return ferror(fp) ? IMUFREQ_EIO : IMUFREQ_OK;
}

int imufreq_plot_spectrogram_csv(const struct imufreq_analysis *a,
                                 const struct imufreq_analyze_options *o, const char *path,
                                 struct imufreq_error *err)
{
	struct imufreq_plot_flight f;
	struct imufreq_plot_store st;
	int rc = imufreq_plot_from_analysis(&f, &st, a, o, NULL, err);
	if (rc)
		return rc;
	if (!f.spec.db) {
		imufreq_plot_store_release(&st);
		return imufreq_error_set(err, IMUFREQ_ENODATA, "%s: the analysis has no spectrogram",
		                         path);
	}
	struct imufreq_outfile *of;
	if ((rc = imufreq_outfile_open(&of, path, err))) {
		imufreq_plot_store_release(&st);
		return rc;
	}
	rc = write_cells(imufreq_outfile_stream(of), &f.spec);
	imufreq_plot_store_release(&st);
	if (rc) {
		imufreq_outfile_abort(of);
		return imufreq_error_set(err, rc, "%s: write failed", path);
	}
	return imufreq_outfile_commit(of, err);
}
