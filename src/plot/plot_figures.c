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
	C_SPEC_EVENT = 0xB0B0B0,  /* event lines over the spectrogram (and the white beyond) */
	C_PITCH_GREY = 0x7F7F7F,  /* the pitch frequency for reference in the roll panel */
	C_RESONANCE = 0xE377C2,   /* the shaded roll-resonance intervals */
	C_SPEC_THEORY2 = 0xFFA040, /* theory's second mode over the spectrogram */
};

/* Opacity of the shaded roll-resonance intervals. */
#define RES_ALPHA 0.22
/* The uncertainty band is drawn at least this fraction of the frequency axis wide, so that
 * a CRLB far below a pixel still shows where the line is trusted (the legend says so). */
#define BAND_MIN_FRAC 0.015
/* The spectrogram's frequency axis is scaled to this quantile of the plotted lines' |f|
 * (a few stray frames must not squash the mode); the line panels show every point. */
#define SPEC_QUANTILE 0.95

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
	double *roll_hz, *roll_signed_hz, *pcrit_hz, *pcrit_signed_hz, *lo, *hi;
};

/* A frame rolls when |p| exceeds this (0.05 rev/s: gyro bias and noise stay below it). */
#define SPIN_MIN_RAD_S (0.05 * 2 * M_PI)

/* +1 or -1 when most frames roll that way, 0 when most do not roll at all. */
static int spin_sign(const struct imufreq_plot_flight *f)
{
	size_t pos = 0, neg = 0, n = 0;
	for (size_t i = 0; f->roll_rad_s && i < f->n_roll; i++) {
		if (!isfinite(f->roll_rad_s[i]))
			continue;
		n++;
		pos += f->roll_rad_s[i] > SPIN_MIN_RAD_S;
		neg += f->roll_rad_s[i] < -SPIN_MIN_RAD_S;
	}
	if (2 * (pos + neg) < n)
		return 0;
	return pos > neg ? 1 : neg > pos ? -1 : 0;
}

static int any_finite(const double *v, size_t n)
{
	for (size_t i = 0; v && i < n; i++)
		if (isfinite(v[i]))
			return 1;
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/*
 * The quantile q of |f| over the measured line, theory and the simulation (the ridges
 * only when none of those has a value: a ridge may wander onto noise far above the mode);
 * NaN when nothing is finite.
 */
static double freq_top(const struct imufreq_plot_flight *f, double q)
{
	size_t nf = f->n_frames;
	int lines = any_finite(f->freq_hz, nf) || any_finite(f->theory_hz, nf) ||
	            any_finite(f->sim_freq_hz, nf) || any_finite(f->theory_signed_hz[0], nf);
	const double *v[7] = {f->freq_hz, f->theory_hz, f->sim_freq_hz, f->theory_signed_hz[0],
	                      f->theory_signed_hz[1], lines ? NULL : f->spec_ridge_hz[0],
	                      lines ? NULL : f->spec_ridge_hz[1]};
	size_t n = 0;
	double *all = malloc((nf ? 7 * nf : 1) * sizeof *all);
	if (!all) { /* no memory for the quantile: fall back on the largest value */
		double lo = INFINITY, hi = -INFINITY;
		for (int k = 0; k < 7; k++)
			span(v[k], nf, &lo, &hi);
		return isfinite(hi) ? hi : (double)NAN;
	}
	for (int k = 0; k < 7; k++)
		for (size_t i = 0; v[k] && i < nf; i++)
			if (isfinite(v[k][i]))
				all[n++] = fabs(v[k][i]);
	double top = NAN;
	if (n) {
		qsort(all, n, sizeof *all, cmp_double);
		top = all[(size_t)(q * (double)(n - 1))];
	}
	free(all);
	return top;
}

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

/*
 * The roll-resonance intervals shaded on a time panel; on the top one (labelled) also the
 * verdict, and the events that fall outside the time axis t0..t1, so none goes unsaid.
 */
static int resonance_and_notes(struct imufreq_plot *p, size_t panel,
                               const struct imufreq_plot_flight *f, int labelled, double t0,
                               double t1, struct imufreq_error *err)
{
	int rc;
	for (size_t k = 0; f->res_t0_s && f->res_t1_s && k < f->n_res; k++) {
		double a = f->res_t0_s[k], b = f->res_t1_s[k];
		if (!(isfinite(a) && isfinite(b)))
			continue;
		if (!(b > a)) { /* an instant: shade a sliver that can be seen */
			double w = 0.002 * (t1 - t0);
			a -= w;
			b += w;
		}
		if ((rc = imufreq_plot_span(p, panel, a, b, C_RESONANCE, RES_ALPHA,
		                            labelled ? "resonance" : NULL, err)))
			return rc;
	}
	if (!labelled)
		return IMUFREQ_OK;
	if (f->verdict && (rc = imufreq_plot_note(p, panel, f->verdict, 1, err)))
		return rc;
	char out[512];
	size_t len = 0;
	out[0] = 0;
	for (size_t k = 0; f->event_t_s && f->event_names && k < f->n_events; k++) {
		double t = f->event_t_s[k];
		if (!isfinite(t) || (t >= t0 && t <= t1) || !f->event_names[k])
			continue;
		int w = snprintf(out + len, sizeof out - len, "%s%s at %.2f s",
		                 len ? ", " : "beyond the time axis: ", f->event_names[k], t);
		if (w < 0 || (size_t)w >= sizeof out - len)
			break;
		len += (size_t)w;
	}
	if (len && (rc = imufreq_plot_note(p, panel, out, 2, err)))
		return rc;
	return IMUFREQ_OK;
}

/* Frequency panels end this much above the highest measured or theory value. */
#define FREQ_HEADROOM 1.3
/* Without --f-max the spectrogram ends at this many times the highest such value. */
#define SPEC_FMAX_FACTOR 2.0

/* An event at most this fraction of the time span beyond the data widens the axis, */
#define EVENT_REACH 0.25
/* with this fraction of the span as margin, so that its line and label show. */
#define EVENT_MARGIN 0.01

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
	/* Events a little outside the data widen the axis (lift-off before the first frame,
	 * apogee after the last); far ones are listed in a note instead. */
	double reach = EVENT_REACH * (t1 - t0), e0 = t0, e1 = t1;
	for (size_t k = 0; f->event_t_s && k < f->n_events; k++) {
		double t = f->event_t_s[k];
		if (t < e0 && t >= t0 - reach)
			e0 = t;
		if (t > e1 && t <= t1 + reach)
			e1 = t;
	}
	double margin = EVENT_MARGIN * (t1 - t0);
	t0 = e0 < t0 ? e0 - margin : t0;
	t1 = e1 > t1 ? e1 + margin : t1;
	fr->t0 = t0;
	fr->t1 = t1;
	/* Frequency axes: from the lines drawn, not from the analysis band. */
	fr->f1 = freq_top(f, 1.0);
	double fs = freq_top(f, SPEC_QUANTILE);
	fr->fmax = f->f_max_hz > 0 ? f->f_max_hz
	                           : (isfinite(fs) && fs > 0 ? SPEC_FMAX_FACTOR * fs : (double)NAN);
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

/* Theory's two signed modes over a two-sided spectrogram, named by the spin's sense. */
static int spec_theory(struct imufreq_plot *p, size_t pn, const struct imufreq_plot_flight *f,
                       const struct frame *fr, struct imufreq_error *err)
{
	size_t nf = f->n_frames;
	int two_sided = f->spec.f0_hz < 0;
	if (!two_sided || !f->theory_signed_hz[0])
		return add(p, pn, f->t_s, f->theory_hz, nf, NULL, NULL, C_SPEC_THEORY, 2.0, 0,
		           IMUFREQ_PLOT_LINE, fr->theory_label, err);
	/* omega_1 > 0 turns with a positive spin (nutation), omega_2 < 0 against it. */
	int sg = spin_sign(f);
	const char *n1 = sg > 0 ? "theory nutation omega_1/2pi" : sg < 0 ?
	                 "theory precession omega_1/2pi" : "theory omega_1/2pi";
	const char *n2 = sg > 0 ? "theory precession omega_2/2pi" : sg < 0 ?
	                 "theory nutation omega_2/2pi" : "theory omega_2/2pi";
	int rc = add(p, pn, f->t_s, f->theory_signed_hz[0], nf, NULL, NULL, C_SPEC_THEORY, 2.0, 0,
	             IMUFREQ_PLOT_LINE, n1, err);
	if (!rc)
		rc = add(p, pn, f->t_s, f->theory_signed_hz[1], nf, NULL, NULL, C_SPEC_THEORY2, 2.0,
		         0, IMUFREQ_PLOT_LINE, n2, err);
	return rc;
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
	int two_sided = f->spec.f0_hz < 0;
	ax.y_min = fbot < 0 && !two_sided ? 0 : fbot;
	ax.y_max = isfinite(fmax) && fmax < ftop && fmax > ax.y_min ? fmax : ftop;
	if (two_sided && isfinite(fmax) && -fmax > fbot)
		ax.y_min = -fmax;
	const double *r0 = f->spec_ridge_hz[0] ? f->spec_ridge_hz[0] : f->freq_hz;
	const char *nm0 = f->ridge_name[0] ? f->ridge_name[0] : "tracked ridge";
	const char *nm1 = f->ridge_name[1] ? f->ridge_name[1] : "tracked ridge (other mode)";
	/* Signed on a signed axis: a negative spin is drawn below zero, where its lines are. */
	const double *roll = two_sided ? w->roll_signed_hz : w->roll_hz;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = imufreq_plot_spectrogram(p, pn, &f->spec, err)) ||
	    (rc = spec_theory(p, pn, f, fr, err)) ||
	    (rc = add(p, pn, f->roll_t_s, roll, nr, NULL, NULL, C_SPEC_ROLL, 1.5, 0,
	              IMUFREQ_PLOT_LINE, two_sided ? "roll rate p/2pi (signed)" : "roll rate |p|/2pi",
	              err)) ||
	    (rc = add(p, pn, f->roll_t_s, two_sided ? w->pcrit_signed_hz : w->pcrit_hz, nr, NULL,
	              NULL, C_SPEC_PCRIT, 1.5, 1, IMUFREQ_PLOT_LINE,
	              two_sided ? "p_crit/2pi (on the spin's side)" : "p_crit/2pi", err)) ||
	    (rc = add(p, pn, f->t_s, r0, nf, NULL, NULL, C_SPEC_RIDGE, 3.5, 0,
	              IMUFREQ_PLOT_SCATTER, nm0, err)) ||
	    (rc = add(p, pn, f->t_s, f->spec_ridge_hz[1], nf, NULL, NULL, C_SPEC_RIDGE2, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, nm1, err)) ||
	    (rc = resonance_and_notes(p, pn, f, 1, fr->t0, fr->t1, err)) ||
	    (rc = events(p, pn, f, 1, C_SPEC_EVENT, err)))
		return rc;
	if (!any_finite(r0, nf) && !any_finite(f->spec_ridge_hz[1], nf))
		rc = imufreq_plot_note(p, pn, "no track", 0, err);
	return rc;
}

static int panel_freq_time(struct imufreq_plot *p, const struct imufreq_plot_flight *f,
                           struct frame *fr, const struct work *w, struct imufreq_error *err)
{
	size_t nf = f->n_frames, pn;
	struct imufreq_plot_axes ax;
	time_axes(&ax, fr, "pitch frequency (Hz)");
	ax.y_min = 0;
	ax.y_log = -1;
	if (isfinite(fr->f1) && fr->f1 > 0)
		ax.y_max = FREQ_HEADROOM * fr->f1;
	const char *mname = f->freq_name ? f->freq_name : "measured";
	char ml[160];
	snprintf(ml, sizeof ml, "%s (band: 1 sigma CRLB, drawn at least %.1f %% of the scale wide)",
	         mname, 200 * BAND_MIN_FRAC);
	int rc;
	/* Theory first: the measured line is drawn over it, not hidden under it. */
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = resonance_and_notes(p, pn, f, fr->first_time_panel, fr->t0, fr->t1, err)) ||
	    (rc = add(p, pn, f->t_s, f->theory_hz, nf, NULL, NULL, C_THEORY, 2.0, 0,
	              IMUFREQ_PLOT_LINE, fr->theory_label, err)) ||
	    (rc = add(p, pn, f->t_s, f->sim_freq_hz, nf, NULL, NULL, C_SIM, 1.5, 1,
	              IMUFREQ_PLOT_LINE, "simulation, measured", err)) ||
	    (rc = add(p, pn, f->t_s, f->freq_hz, nf, w->lo, w->hi, C_MEASURED, 1.8, 0,
	              IMUFREQ_PLOT_LINE, w->lo ? ml : mname, err)) ||
	    (rc = events(p, pn, f, fr->first_time_panel, C_EVENT, err)))
		return rc;
	if (!any_finite(f->freq_hz, nf) && (rc = imufreq_plot_note(p, pn, "no track", 0, err)))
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
	ax.xlabel = "Mach number (1)";
	ax.ylabel = "pitch frequency (Hz)";
	ax.y_min = 0;
	ax.y_log = -1;
	if (isfinite(fr->f1) && fr->f1 > 0)
		ax.y_max = FREQ_HEADROOM * fr->f1;
	int rc;
	if ((rc = imufreq_plot_panel_add(p, &ax, &pn, err)) ||
	    (rc = add(p, pn, f->mach, f->theory_hz, nf, NULL, NULL, C_THEORY, 2.0, 0,
	              IMUFREQ_PLOT_LINE, fr->theory_label, err)) ||
	    (rc = add(p, pn, f->mach, f->sim_freq_hz, nf, NULL, NULL, C_SIM, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, "simulation, measured", err)) ||
	    (rc = add(p, pn, f->mach, f->freq_hz, nf, w->lo, w->hi, C_MEASURED, 3.0, 0,
	              IMUFREQ_PLOT_SCATTER, "measured (bars: 1 sigma)", err)))
		return rc;
	if (!any_finite(f->freq_hz, nf) && (rc = imufreq_plot_note(p, pn, "no track", 0, err)))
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
	    (rc = resonance_and_notes(p, pn, f, fr->first_time_panel, fr->t0, fr->t1, err)) ||
	    (rc = add(p, pn, f->aoa_t_s, f->alpha_deg, f->n_aoa, NULL, NULL, C_MEASURED, 1.2,
	              0, IMUFREQ_PLOT_LINE, "angle of attack alpha", err)) ||
	    (rc = add(p, pn, f->aoa_t_s, f->beta_deg, f->n_aoa, NULL, NULL, C_BETA, 1.2, 0,
	              IMUFREQ_PLOT_LINE, "sideslip beta", err)) ||
	    (rc = events(p, pn, f, fr->first_time_panel, C_EVENT, err)))
		return rc;
	if (!any_finite(f->alpha_deg, f->n_aoa) && !any_finite(f->beta_deg, f->n_aoa) &&
	    (rc = imufreq_plot_note(p, pn, "no angles (airspeed too low throughout)", 0, err)))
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
	    (rc = resonance_and_notes(p, pn, f, fr->first_time_panel, fr->t0, fr->t1, err)) ||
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
	    to_hz(f->roll_rad_s, f->n_roll, 0, &w.roll_signed_hz) ||
	    to_hz(f->pcrit_rad_s, f->n_roll, 0, &w.pcrit_hz) ||
	    to_hz(f->pcrit_rad_s, f->n_roll, 0, &w.pcrit_signed_hz)) {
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
		double top = freq_top(f, 1.0), floor_hz = isfinite(top) ? BAND_MIN_FRAC * top : 0;
		for (size_t i = 0; i < f->n_frames; i++) {
			double h = f->sigma_hz[i] > floor_hz ? f->sigma_hz[i] : floor_hz;
			w.lo[i] = isfinite(f->sigma_hz[i]) ? f->freq_hz[i] - h : (double)NAN;
			w.hi[i] = isfinite(f->sigma_hz[i]) ? f->freq_hz[i] + h : (double)NAN;
		}
	}
	/* On a two-sided spectrogram p_crit sits on the side the spin turns. */
	if (w.pcrit_signed_hz && spin_sign(f) < 0)
		for (size_t i = 0; i < f->n_roll; i++)
			w.pcrit_signed_hz[i] = -w.pcrit_signed_hz[i];
	rc = build(p, f, want, &w, err);
out:
	free(w.roll_hz);
	free(w.roll_signed_hz);
	free(w.pcrit_hz);
	free(w.pcrit_signed_hz);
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
