/*
 * plot_figures.c: the figures of `imufreq analyze --plot` and `imufreq compare --plot`,
 * built from plain arrays with the panel API of plot.c (the paper's Fig. 9 layout:
 * spectrogram with the tracked ridge and theory, then frequency against time and Mach).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/plot.h"

/* Colours: a colour-blind-safe set on white; light colours over the dark viridis end. */
enum {
	C_MEASURED = 0x1F77B4,
	C_THEORY = 0xD62728,
	C_SIM = 0x2CA02C,
	C_BETA = 0xFF7F0E,
	C_PCRIT = 0x9467BD,
	C_EVENT = 0x444444,
	C_SPEC_RIDGE = 0xFFFFFF,
	C_SPEC_THEORY = 0xFF4040,
	C_SPEC_ROLL = 0x00E5FF,
	C_SPEC_PCRIT = 0xFF66FF,
	C_SPEC_RIDGE2 = 0xFFB0B0, /* the second mode's ridge, beside the white first */
	C_SPEC_EVENT = 0xFFFFFF,  /* event lines over the spectrogram */
	C_PITCH_GREY = 0x7F7F7F,  /* the pitch frequency for reference in the roll panel */
};

#define XLABEL_T "time since lift-off (s)"

void imufreq_plot_flight_init(struct imufreq_plot_flight *f)
{
	memset(f, 0, sizeof *f);
	imufreq_plot_image_init(&f->spec);
	f->spec.db = NULL;
	f->f_max_hz = NAN;
}

static void span(const double *v, size_t n, double *lo, double *hi)
{
	if (!v)
		return;
	for (size_t i = 0; i < n; i++)
		if (isfinite(v[i])) {
			if (v[i] < *lo)
				*lo = v[i];
			if (v[i] > *hi)
				*hi = v[i];
		}
}

/* a[i] / (2 pi), magnitude when mag; NULL in, NULL out (and no error). */
static int to_hz(const double *a, size_t n, int mag, double **out)
{
	*out = NULL;
	if (!a)
		return 0;
	double *o = malloc((n ? n : 1) * sizeof *o);
	if (!o)
		return -1;
	for (size_t i = 0; i < n; i++)
		o[i] = (mag ? fabs(a[i]) : a[i]) / (2 * M_PI);
	*out = o;
	return 0;
}

struct work {
	double *roll_hz, *pcrit_hz, *lo, *hi;
};

static int add(struct imufreq_plot *p, size_t panel, const double *x, const double *y,
               size_t n, const double *lo, const double *hi, uint32_t rgb, double width,
               int dashed, enum imufreq_plot_mark mark, const char *label,
               struct imufreq_error *err)
{
	if (!x || !y || n == 0)
		return IMUFREQ_OK;
	struct imufreq_plot_style st;
	imufreq_plot_style_init(&st, rgb, label);
	st.width = width;
	st.dashed = dashed;
	st.mark = mark;
	return imufreq_plot_series(p, panel, x, y, n, lo, hi, &st, err);
}

static int events(struct imufreq_plot *p, size_t panel, const struct imufreq_plot_flight *f,
                  int labelled, uint32_t rgb, struct imufreq_error *err)
{
	if (!f->event_t_s)
		return IMUFREQ_OK;
	for (size_t k = 0; k < f->n_events; k++) {
		if (!isfinite(f->event_t_s[k]))
			continue;
		const char *name = labelled && f->event_names ? f->event_names[k] : NULL;
		int rc = imufreq_plot_event(p, panel, f->event_t_s[k], name, rgb, err);
		if (rc)
			return rc;
	}
	return IMUFREQ_OK;
}

/* Frequency panels end this much above the highest measured or theory value. */
#define FREQ_HEADROOM 1.3
/* Without --f-max the spectrogram ends at this many times the highest such value. */
#define SPEC_FMAX_FACTOR 2.0

/* What every panel of one figure shares: the time axis and the frequency range. */
struct frame {
	double t0, t1;  /* time axis of every time panel */
	double f1;      /* highest measured, theory or simulated frequency, Hz */
	double fmax;    /* top of the spectrogram, Hz (NaN: its own top) */
	const char *theory_label;
	int first_time_panel; /* the next time panel labels the events */
};

static void frame_init(struct frame *fr, const struct imufreq_plot_flight *f, unsigned want)
{
	size_t nf = f->n_frames, nr = f->n_roll;
	fr->theory_label = f->theory_label ? f->theory_label : "theory";
	/* One time axis for every time panel. */
	double t0 = INFINITY, t1 = -INFINITY;
	if (want & IMUFREQ_FIG_SPECTROGRAM) {
		t0 = f->spec.t0_s - 0.5 * f->spec.dt_s;
		t1 = f->spec.t0_s + ((double)f->spec.frames - 0.5) * f->spec.dt_s;
	} else {
		span(f->t_s, nf, &t0, &t1);
		if (want & IMUFREQ_FIG_ROLL)
			span(f->roll_t_s, nr, &t0, &t1);
		if (want & IMUFREQ_FIG_ANGLES)
			span(f->aoa_t_s, f->n_aoa, &t0, &t1);
	}
	if (!(t1 > t0)) {
		t0 = isfinite(t0) ? t0 - 1 : 0;
		t1 = t0 + 2;
	}
	fr->t0 = t0;
	fr->t1 = t1;
	/* Frequency axes: up to twice the highest measured or theory value. */
	double f0 = INFINITY, f1 = -INFINITY;
	span(f->freq_hz, nf, &f0, &f1);
	span(f->theory_hz, nf, &f0, &f1);
	span(f->sim_freq_hz, nf, &f0, &f1);
	fr->f1 = f1;
	fr->fmax = f->f_max_hz > 0 ? f->f_max_hz
	                           : (isfinite(f1) && f1 > 0 ? SPEC_FMAX_FACTOR * f1 : (double)NAN);
	fr->first_time_panel = !(want & IMUFREQ_FIG_SPECTROGRAM);
}

/* Axes of a time panel (x from the frame). */
static void time_axes(struct imufreq_plot_axes *ax, const struct frame *fr, const char *ylabel)
{
	imufreq_plot_axes_init(ax);
	ax->xlabel = XLABEL_T;
	ax->ylabel = ylabel;
	ax->x_min = fr->t0;
	ax->x_max = fr->t1;
}

static int panel_spectrogram(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                             const struct frame *fr, const struct work *w,
                             struct imufreq_error *err)
{
	size_t nf = f->n_frames, nr = f->n_roll, pn;
	char ylabel[160];
	if (f->signal)
		snprintf(ylabel, sizeof ylabel, "frequency of %s (Hz)", f->signal);
	else
		snprintf(ylabel, sizeof ylabel, "frequency (Hz)");
	struct imufreq_plot_axes ax;
	time_axes(&ax, fr, ylabel);
	ax.weight = 1.5;
	double fmax = fr->fmax;
	double ftop = f->spec.f0_hz + ((double)f->spec.bins - 0.5) * f->spec.df_hz;
	double fbot = f->spec.f0_hz - 0.5 * f->spec.df_hz;
	/* A two-sided spectrogram (complex signal) keeps its negative half. */
	ax.y_min = fbot < 0 && f->spec.f0_hz >= 0 ? 0 : fbot;
	ax.y_max = isfinite(fmax) && fmax < ftop && fmax > ax.y_min ? fmax : ftop;
	if (f->spec.f0_hz < 0 && isfinite(fmax) && -fmax > fbot)
		ax.y_min = -fmax;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = imufreq_plot_spectrogram(p, pn, &f->spec, err)) ||
	    (rc = add(p, pn, f->t_s, f->spec_ridge_hz[0] ? f->spec_ridge_hz[0] : f->freq_hz,
	              nf, NULL, NULL, C_SPEC_RIDGE, 3.5, 0, IMUFREQ_PLOT_SCATTER,
	              "tracked ridge", err)) ||
	    (rc = add(p, pn, f->t_s, f->spec_ridge_hz[1], nf, NULL, NULL, C_SPEC_RIDGE2, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, "tracked ridge (other mode)", err)) ||
	    (rc = add(p, pn, f->t_s, f->theory_hz, nf, NULL, NULL, C_SPEC_THEORY, 2.0, 0,
	              IMUFREQ_PLOT_LINE, fr->theory_label, err)) ||
	    (rc = add(p, pn, f->roll_t_s, w->roll_hz, nr, NULL, NULL, C_SPEC_ROLL, 1.5, 0,
	              IMUFREQ_PLOT_LINE, "roll rate |p|", err)) ||
	    (rc = add(p, pn, f->roll_t_s, w->pcrit_hz, nr, NULL, NULL, C_SPEC_PCRIT, 1.5, 1,
	              IMUFREQ_PLOT_LINE, "p_crit", err)) ||
	    (rc = events(p, pn, f, 1, C_SPEC_EVENT, err)))
		return rc;
	return IMUFREQ_OK;
}

static int panel_freq_time(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                           struct frame *fr, const struct work *w, struct imufreq_error *err)
{
	size_t nf = f->n_frames, pn;
	struct imufreq_plot_axes ax;
	time_axes(&ax, fr, "pitch frequency (Hz)");
	ax.y_min = 0;
	if (isfinite(fr->f1) && fr->f1 > 0)
		ax.y_max = FREQ_HEADROOM * fr->f1;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = add(p, pn, f->t_s, f->freq_hz, nf, w->lo, w->hi, C_MEASURED, 1.8, 0,
	              IMUFREQ_PLOT_LINE,
	              w->lo ? "measured (band: 1 sigma CRLB)" : "measured", err)) ||
	    (rc = add(p, pn, f->t_s, f->sim_freq_hz, nf, NULL, NULL, C_SIM, 1.5, 1,
	              IMUFREQ_PLOT_LINE, "simulation, measured", err)) ||
	    (rc = add(p, pn, f->t_s, f->theory_hz, nf, NULL, NULL, C_THEORY, 2.0, 0,
	              IMUFREQ_PLOT_LINE, fr->theory_label, err)) ||
	    (rc = events(p, pn, f, fr->first_time_panel, C_EVENT, err)))
		return rc;
	fr->first_time_panel = 0;
	return IMUFREQ_OK;
}

static int panel_freq_mach(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                           const struct frame *fr, const struct work *w,
                           struct imufreq_error *err)
{
	size_t nf = f->n_frames, pn;
	struct imufreq_plot_axes ax;
	imufreq_plot_axes_init(&ax);
	ax.xlabel = "Mach number";
	ax.ylabel = "pitch frequency (Hz)";
	ax.y_min = 0;
	if (isfinite(fr->f1) && fr->f1 > 0)
		ax.y_max = FREQ_HEADROOM * fr->f1;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = add(p, pn, f->mach, f->freq_hz, nf, w->lo, w->hi, C_MEASURED, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, "measured (bars: 1 sigma)", err)) ||
	    (rc = add(p, pn, f->mach, f->sim_freq_hz, nf, NULL, NULL, C_SIM, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, "simulation, measured", err)) ||
	    (rc = add(p, pn, f->mach, f->theory_hz, nf, NULL, NULL, C_THEORY, 2.0, 0,
	              IMUFREQ_PLOT_LINE, fr->theory_label, err)))
		return rc;
	return IMUFREQ_OK;
}

static int panel_angles(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                        struct frame *fr, struct imufreq_error *err)
{
	size_t pn;
	struct imufreq_plot_axes ax;
	time_axes(&ax, fr, "angle (deg)");
	ax.weight = 0.8;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = add(p, pn, f->aoa_t_s, f->alpha_deg, f->n_aoa, NULL, NULL, C_MEASURED, 1.2,
	              0, IMUFREQ_PLOT_LINE, "angle of attack alpha", err)) ||
	    (rc = add(p, pn, f->aoa_t_s, f->beta_deg, f->n_aoa, NULL, NULL, C_BETA, 1.2, 0,
	              IMUFREQ_PLOT_LINE, "sideslip beta", err)) ||
	    (rc = events(p, pn, f, fr->first_time_panel, C_EVENT, err)))
		return rc;
	fr->first_time_panel = 0;
	return IMUFREQ_OK;
}

static int panel_roll(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                      struct frame *fr, const struct work *w, struct imufreq_error *err)
{
	size_t nf = f->n_frames, nr = f->n_roll, pn;
	struct imufreq_plot_axes ax;
	time_axes(&ax, fr, "roll rate (Hz)");
	ax.y_min = 0;
	ax.weight = 0.8;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = add(p, pn, f->roll_t_s, w->roll_hz, nr, NULL, NULL, C_MEASURED, 1.5, 0,
	              IMUFREQ_PLOT_LINE, "roll rate |p|/2pi", err)) ||
	    (rc = add(p, pn, f->roll_t_s, w->pcrit_hz, nr, NULL, NULL, C_PCRIT, 1.8, 1,
	              IMUFREQ_PLOT_LINE, "p_crit/2pi (theory)", err)) ||
	    (rc = add(p, pn, f->t_s, f->freq_hz, nf, NULL, NULL, C_PITCH_GREY, 1.2, 0,
	              IMUFREQ_PLOT_LINE, "measured pitch frequency", err)) ||
	    (rc = events(p, pn, f, fr->first_time_panel, C_EVENT, err)))
		return rc;
	fr->first_time_panel = 0;
	return IMUFREQ_OK;
}

static int build(struct imufreq_plot *p, const struct imufreq_plot_flight *f, unsigned want,
                 struct work *w, struct imufreq_error *err)
{
	struct frame fr;
	frame_init(&fr, f, want);
	int rc = IMUFREQ_OK;
	if ((want & IMUFREQ_FIG_SPECTROGRAM) && (rc = panel_spectrogram(p, f, &fr, w, err)))
		return rc;
	if ((want & IMUFREQ_FIG_FREQ_TIME) && (rc = panel_freq_time(p, f, &fr, w, err)))
		return rc;
	if ((want & IMUFREQ_FIG_FREQ_MACH) && (rc = panel_freq_mach(p, f, &fr, w, err)))
		return rc;
	if ((want & IMUFREQ_FIG_ANGLES) && (rc = panel_angles(p, f, &fr, err)))
		return rc;
	if ((want & IMUFREQ_FIG_ROLL) && (rc = panel_roll(p, f, &fr, w, err)))
		return rc;
	return IMUFREQ_OK;
}

int imufreq_plot_flight(struct imufreq_plot **out, const struct imufreq_plot_flight *f,
                        struct imufreq_error *err)
{
	*out = NULL;
	unsigned want = f->panels ? f->panels : IMUFREQ_FIG_ALL;
	int has_frames = f->n_frames > 0 && f->t_s && (f->freq_hz || f->theory_hz);
	if (!(f->spec.db && f->spec.frames && f->spec.bins))
		want &= ~(unsigned)IMUFREQ_FIG_SPECTROGRAM;
	if (!has_frames)
		want &= ~(unsigned)IMUFREQ_FIG_FREQ_TIME;
	if (!has_frames || !f->mach)
		want &= ~(unsigned)IMUFREQ_FIG_FREQ_MACH;
	if (!(f->n_aoa && f->aoa_t_s && (f->alpha_deg || f->beta_deg)))
		want &= ~(unsigned)IMUFREQ_FIG_ANGLES;
	if (!(f->n_roll && f->roll_t_s && f->roll_rad_s))
		want &= ~(unsigned)IMUFREQ_FIG_ROLL;
	if (want == 0)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "plot: nothing to draw");
	double weights = 0;
	weights += (want & IMUFREQ_FIG_SPECTROGRAM) ? 1.5 : 0;
	weights += (want & IMUFREQ_FIG_FREQ_TIME) ? 1 : 0;
	weights += (want & IMUFREQ_FIG_FREQ_MACH) ? 1 : 0;
	weights += (want & IMUFREQ_FIG_ANGLES) ? 0.8 : 0;
	weights += (want & IMUFREQ_FIG_ROLL) ? 0.8 : 0;
	int width = f->width > 0 ? f->width : 1100;
	int height = f->height > 0 ? f->height : (int)(80 + 300 * weights);
	struct work w = {0};
	struct imufreq_plot *p = NULL;
	int rc = imufreq_plot_alloc(&p, width, height, f->title, err);
	if (rc)
		return rc;
	if (to_hz(f->roll_rad_s, f->n_roll, 1, &w.roll_hz) ||
	    to_hz(f->pcrit_rad_s, f->n_roll, 0, &w.pcrit_hz)) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	if (f->sigma_hz && f->freq_hz && f->n_frames) {
		w.lo = malloc(f->n_frames * sizeof *w.lo);
		w.hi = malloc(f->n_frames * sizeof *w.hi);
		if (!w.lo || !w.hi) {
			rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
			goto out;
		}
		for (size_t i = 0; i < f->n_frames; i++) {
			w.lo[i] = f->freq_hz[i] - f->sigma_hz[i];
			w.hi[i] = f->freq_hz[i] + f->sigma_hz[i];
		}
	}
	rc = build(p, f, want, &w, err);
out:
	free(w.roll_hz);
	free(w.pcrit_hz);
	free(w.lo);
	free(w.hi);
	if (rc) {
		imufreq_plot_free(p);
		return rc;
	}
	*out = p;
	return IMUFREQ_OK;
}

int imufreq_plot_flight_write(const struct imufreq_plot_flight *f, const char *path,
                              struct imufreq_error *err)
{
	struct imufreq_plot *p;
	int rc = imufreq_plot_flight(&p, f, err);
	if (rc)
		return rc;
	rc = imufreq_plot_write(p, path, err);
	imufreq_plot_free(p);
	return rc;
}
