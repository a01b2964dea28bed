/*
 * imufreq/plot.h: figures for flight reports, drawn with cairo to PNG, SVG or PDF.
 *
 * A figure is one or more panels stacked top to bottom, each with its own axes. A panel
 * holds line series (optionally with an uncertainty band), scatter series, vertical event
 * markers with labels, and at most one spectrogram image drawn underneath everything
 * else. All data are given in data coordinates as plain arrays and are copied: the caller
 * may free its arrays as soon as a call returns. NaN in a series breaks the line there
 * (scatter: the point is skipped).
 *
 * Output is deterministic: the same calls with the same data give the same PNG bytes
 * (cairo writes no time stamps; text uses the toy font API with "DejaVu Sans"/sans-serif
 * through fontconfig, so another machine with other fonts may differ).
 *
 * Built only when cairo was found (IMUFREQ_HAVE_CAIRO in imufreq-config.h); without it
 * every function that draws or writes returns IMUFREQ_EINVAL with "built without cairo".
 */
#ifndef IMUFREQ_PLOT_H
#define IMUFREQ_PLOT_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "imufreq/error.h"

enum imufreq_plot_format {
	IMUFREQ_PLOT_PNG = 0, /* raster, width x height pixels */
	IMUFREQ_PLOT_SVG,     /* vector, width x height points; every text of the figure is
	                         also listed in a <desc> element (cairo draws text as glyph
	                         outlines, so this keeps the figure searchable) */
	IMUFREQ_PLOT_PDF      /* vector, one page of width x height points */
};

/* Limits on what a figure accepts (EINVAL / ELIMIT beyond them). */
#define IMUFREQ_PLOT_MAX_SIZE 16384     /* pixels per side */
#define IMUFREQ_PLOT_MAX_PANELS 16
#define IMUFREQ_PLOT_MAX_POINTS 50000000 /* points in one series */
#define IMUFREQ_PLOT_IMAGE_MAX_COLS 2048 /* a spectrogram is max-pooled down to this */
#define IMUFREQ_PLOT_IMAGE_MAX_ROWS 1024

struct imufreq_plot;

/* Format from the file name's extension (.png, .svg or .pdf, any case); EINVAL otherwise. */
IMUFREQ_API int imufreq_plot_format_from_path(const char *path, enum imufreq_plot_format *fmt,
                                  struct imufreq_error *err);

/*
 * New empty figure of width x height (pixels for PNG, points for SVG; each 64..16384).
 * title may be NULL (no title line). *out is owned by the caller; free with _free.
 */
IMUFREQ_API int imufreq_plot_alloc(struct imufreq_plot **out, int width, int height, const char *title,
                       struct imufreq_error *err);
IMUFREQ_API void imufreq_plot_free(struct imufreq_plot *p); /* accepts NULL */

/* One panel's axes. Limits that are NaN are chosen from the data (see _panel_add). */
struct imufreq_plot_axes {
	const char *xlabel; /* with unit, e.g. "time since lift-off (s)"; NULL = none */
	const char *ylabel; /* e.g. "frequency (Hz)" */
	double x_min, x_max, y_min, y_max;
	double weight;      /* relative height among the panels (> 0; default 1) */
	int legend;         /* draw a legend of the labelled series (default 1) */
	int y_log;          /* 1: logarithmic y axis (limits and data <= 0 are dropped);
	                       -1: logarithmic when the data span at least a decade and are
	                       all > 0; 0 (default): linear */
};
/* All limits NaN, no labels, weight 1, legend on. */
IMUFREQ_API void imufreq_plot_axes_init(struct imufreq_plot_axes *a);

/*
 * Add a panel below the existing ones; *index (may be NULL) receives its number, used by
 * the calls below. Automatic limits: x spans the data (the spectrogram's extent when
 * there is one); y spans the data and bands with 5 % padding, or the spectrogram's
 * frequency extent. A degenerate span is widened so that ticks exist.
 */
IMUFREQ_API int imufreq_plot_panel_add(struct imufreq_plot *p, const struct imufreq_plot_axes *a,
                           size_t *index, struct imufreq_error *err);

enum imufreq_plot_mark {
	IMUFREQ_PLOT_LINE = 0,
	IMUFREQ_PLOT_SCATTER
};

struct imufreq_plot_style {
	uint32_t rgb;          /* 0xRRGGBB */
	double width;          /* line width, or marker diameter for scatter (px) */
	int dashed;            /* lines only */
	enum imufreq_plot_mark mark;
	const char *label;     /* legend entry; NULL = not in the legend */
	double band_alpha;     /* opacity of the uncertainty band (0..1) */
};
/* A solid line 1.5 px wide in colour rgb, band opacity 0.25, with the given label. */
IMUFREQ_API void imufreq_plot_style_init(struct imufreq_plot_style *s, uint32_t rgb, const char *label);

/*
 * A series of n points (x[i], y[i]) on panel. y_lo and y_hi (both or neither; may be NULL)
 * give the uncertainty: for a line, a band drawn under it in the same colour (a NaN in
 * either breaks the band); for a scatter, a vertical error bar through each point.
 * Labels and arrays are copied.
 */
IMUFREQ_API int imufreq_plot_series(struct imufreq_plot *p, size_t panel, const double *x,
                        const double *y, size_t n, const double *y_lo, const double *y_hi,
                        const struct imufreq_plot_style *style, struct imufreq_error *err);

/*
 * A vertical marker at x on panel (panel == SIZE_MAX: on every panel, labelled on the top
 * one only), drawn as a dashed line in rgb with label written along it (NULL = none).
 */
IMUFREQ_API int imufreq_plot_event(struct imufreq_plot *p, size_t panel, double x, const char *label,
                       uint32_t rgb, struct imufreq_error *err);

/*
 * A shaded interval x0..x1 (x0 < x1) across the whole height of panel, in rgb at opacity
 * alpha (0..1), drawn under the series, with label (NULL = none) written from its left
 * edge at mid-height.
 */
IMUFREQ_API int imufreq_plot_span(struct imufreq_plot *p, size_t panel, double x0, double x1,
                                  uint32_t rgb, double alpha, const char *label,
                                  struct imufreq_error *err);

/*
 * A line of text boxed in white: corner 0 in the middle of panel (e.g. "no track"), 1 in
 * its bottom left corner (e.g. a verdict), 2 in its bottom right one a row higher. The
 * legend keeps clear of notes. Copied.
 */
IMUFREQ_API int imufreq_plot_note(struct imufreq_plot *p, size_t panel, const char *text,
                                  int corner, struct imufreq_error *err);

/*
 * A spectrogram image: db[i * bins + j] is the level (dB) of frame i (centred at
 * t0_s + i*dt_s) and bin j (centred at f0_hz + j*df_hz); each cell is drawn as the
 * rectangle half a step either side of its centre, coloured by viridis from db_min
 * (darkest) to db_max (brightest), clamped outside; NaN cells are transparent.
 * Larger matrices are max-pooled to IMUFREQ_PLOT_IMAGE_MAX_COLS x _ROWS cells so that a
 * narrow ridge stays visible. A colour bar with a dB scale and cbar_label is drawn to
 * the right of the panel. One spectrogram per panel.
 */
struct imufreq_plot_image {
	const double *db;
	size_t frames, bins;
	double t0_s, dt_s, f0_hz, df_hz;   /* dt_s, df_hz > 0 */
	double db_min, db_max;             /* NaN: db_max = largest finite level,
	                                      db_min = db_max - range_db */
	double range_db;                   /* used only when db_min is NaN; default 60 */
	const char *cbar_label;            /* e.g. "power (dB)"; NULL = "dB" */
};
/* Zero matrix, NaN limits, range 60 dB, label "power (dB)". */
IMUFREQ_API void imufreq_plot_image_init(struct imufreq_plot_image *img);
IMUFREQ_API int imufreq_plot_spectrogram(struct imufreq_plot *p, size_t panel,
                             const struct imufreq_plot_image *img, struct imufreq_error *err);

/*
 * Where the data point (x, y) of panel lands in the output (pixels for PNG, points for
 * SVG; origin at the top left, y downward), with the limits that drawing will use.
 */
IMUFREQ_API int imufreq_plot_to_device(const struct imufreq_plot *p, size_t panel, double x, double y,
                           double *dx, double *dy, struct imufreq_error *err);

/* Draw and write to stream f (not closed). Write errors are reported as EIO. */
IMUFREQ_API int imufreq_plot_write_stream(const struct imufreq_plot *p, FILE *f,
                              enum imufreq_plot_format fmt, struct imufreq_error *err);

/*
 * Draw and write to path, whole or not at all (imufreq_outfile); the format comes from
 * the extension; "-" writes PNG to stdout.
 */
IMUFREQ_API int imufreq_plot_write(const struct imufreq_plot *p, const char *path,
                       struct imufreq_error *err);

/*
 * Release the process-wide caches of cairo and fontconfig (fonts, glyphs). Only for leak
 * checkers: call once at exit, after the last figure is freed. Harmless without cairo.
 */
IMUFREQ_API void imufreq_plot_release_caches(void);

/* ---- the report figures ---- */

/* Which panels imufreq_plot_flight draws (those whose data are missing are left out). */
enum imufreq_plot_flight_panels {
	IMUFREQ_FIG_SPECTROGRAM = 1 << 0, /* spectrogram + ridge, theory, |p|, p_crit, events */
	IMUFREQ_FIG_FREQ_TIME = 1 << 1,   /* frequency vs time: measured +- sigma, theory, sim */
	IMUFREQ_FIG_FREQ_MACH = 1 << 2,   /* frequency vs Mach (needs mach) */
	IMUFREQ_FIG_ANGLES = 1 << 3,      /* alpha, beta (deg) vs time */
	IMUFREQ_FIG_ROLL = 1 << 4,        /* |p| and p_crit (Hz) vs time */
	IMUFREQ_FIG_ALL = 0x1F
};

/*
 * Everything a flight figure shows, as plain arrays (any pointer may be NULL: that
 * element is not drawn). Times are seconds since lift-off on one time base. Frequencies
 * are Hz; roll rate and p_crit are rad/s, drawn as p/(2 pi) (signed) on a two-sided
 * spectrogram, |p|/(2 pi) elsewhere, and p_crit/(2 pi) Hz. Without f_max_hz the
 * spectrogram ends at twice the 95th percentile of |f| of the measured line, theory and
 * simulation (the ridges when those are empty); the line panels end 30 % above their
 * highest point and turn logarithmic when the lines span a decade.
 * A panel whose measured line has no finite point says "no track".
 */
struct imufreq_plot_flight {
	const char *title;
	int width, height;                 /* 0: 1100 x (300 per panel) */
	unsigned panels;                   /* enum imufreq_plot_flight_panels bits; 0 = all */
	struct imufreq_plot_image spec;    /* spec.db NULL: no spectrogram panel */
	const char *signal;                /* what the spectrogram is of, e.g. "pitch rate q" */
	double f_max_hz;                   /* top of the frequency axes; NaN/0 = automatic */
	/* the measured ridge, one value per frame */
	size_t n_frames;
	const double *t_s, *freq_hz, *sigma_hz;
	/* signed ridges drawn on the spectrogram instead of freq_hz (two-sided spectrogram
	 * of a complex signal: [0] the positive mode, [1] the negative one); NULL = freq_hz */
	const double *spec_ridge_hz[2];
	/* what each ridge is, for the legend (e.g. "nutation (turns with the spin)");
	 * NULL = "tracked ridge" */
	const char *ridge_name[2];
	const char *freq_name;             /* the measured line's legend; NULL = "measured" */
	const double *mach;                /* Mach at each frame */
	const double *theory_hz;           /* theory at each frame */
	const char *theory_label;          /* e.g. "theory omega/2pi"; NULL = "theory" */
	/* theory's two modes at their signed frequencies (Hz per frame: [0] omega_1/2pi,
	 * [1] omega_2/2pi), drawn on a two-sided spectrogram instead of theory_hz */
	const double *theory_signed_hz[2];
	const double *sim_freq_hz;         /* the simulation's own measured frequency */
	/* roll rate and p_crit on their own time grid */
	size_t n_roll;
	const double *roll_t_s, *roll_rad_s, *pcrit_rad_s;
	/* angle of attack and sideslip */
	size_t n_aoa;
	const double *aoa_t_s, *alpha_deg, *beta_deg;
	/* flight events: marked on every time panel, labelled on the top one; those outside
	 * the time axis are listed in a note */
	size_t n_events;
	const double *event_t_s;
	const char *const *event_names;
	/* roll resonance: intervals shaded on every time panel, verdict written on the top */
	size_t n_res;
	const double *res_t0_s, *res_t1_s;
	const char *verdict;               /* NULL: none written */
};
/* Zero everything, NaN f_max, an empty spectrogram (imufreq_plot_image_init). */
IMUFREQ_API void imufreq_plot_flight_init(struct imufreq_plot_flight *f);

/*
 * Build the figure of a flight: the panels selected (and present) stacked, time panels
 * sharing one time axis. *out is the caller's (imufreq_plot_free). `imufreq analyze
 * --plot` uses panels = IMUFREQ_FIG_SPECTROGRAM | IMUFREQ_FIG_FREQ_TIME without theory;
 * `imufreq compare --plot` all of them. ENODATA when no panel has data.
 */
IMUFREQ_API int imufreq_plot_flight(struct imufreq_plot **out, const struct imufreq_plot_flight *f,
                        struct imufreq_error *err);

/* imufreq_plot_flight, then imufreq_plot_write to path. */
IMUFREQ_API int imufreq_plot_flight_write(const struct imufreq_plot_flight *f, const char *path,
                              struct imufreq_error *err);

/*
 * The figure inputs of an `imufreq analyze` result, on the time base "seconds since
 * lift-off": the spectrogram of the analysed signal (recomputed with the analysis'
 * settings: same signal, window, hop, FFT length, band), the tracked ridge(s) with
 * their CRLB sigma (frames that are not valid or have low SNR are NaN) and mode names
 * (the most frequent label of each ridge), the mean roll rate per frame (signed), alpha
 * and beta (unwrapped; NaN where the estimate masked them for low airspeed), the flight
 * events and disturbances (rail exit, impulses), and the roll-resonance intervals. The arrays live in *store
 * until imufreq_plot_store_release(); f keeps pointers into it. title may be NULL.
 */
#define IMUFREQ_PLOT_MAX_EVENTS 48 /* events a figure marks (the rest are left out) */
struct imufreq_plot_store {
	double *buf[24];
	size_t n_buf;
	const char *names[IMUFREQ_PLOT_MAX_EVENTS];
	char signal[64];
	char ridge_name[2][64];
	char verdict[160];
};
struct imufreq_analysis;
struct imufreq_analyze_options;
IMUFREQ_API int imufreq_plot_from_analysis(struct imufreq_plot_flight *f, struct imufreq_plot_store *store,
                               const struct imufreq_analysis *a,
                               const struct imufreq_analyze_options *o, const char *title,
                               struct imufreq_error *err);
IMUFREQ_API void imufreq_plot_store_release(struct imufreq_plot_store *store); /* accepts NULL */

/*
 * `imufreq analyze --plot FILE`: the spectrogram with the ridge, roll rate and events,
 * and the frequency against time with its uncertainty band (no theory), written whole
 * or not at all to path (.png or .svg).
 */
IMUFREQ_API int imufreq_plot_analysis(const struct imufreq_analysis *a,
                          const struct imufreq_analyze_options *o, const char *path,
                          struct imufreq_error *err);

/*
 * `imufreq analyze --spectrogram FILE.csv`: the data behind the figure's spectrogram (the
 * same matrix imufreq_plot_from_analysis draws) to path, whole or not at all, as CSV with
 * the header "time_s,freq_hz,power_db" and one row per cell: time since lift-off of the
 * frame's centre, the bin's centre frequency (negative below zero for a complex signal),
 * and 10 log10 of the power (amplitude^2 of the signal's unit). Frames are in time order,
 * bins in frequency order within a frame; grid cells without a frame (gaps) and bins of
 * zero power are left out. ENODATA when the analysis has no spectrogram.
 */
IMUFREQ_API int imufreq_plot_spectrogram_csv(const struct imufreq_analysis *a,
                                             const struct imufreq_analyze_options *o,
                                             const char *path, struct imufreq_error *err);

/*
 * The viridis colour map at t in [0, 1] (clamped; NaN gives t = 0): rgb[0..2] in [0, 1].
 * Piecewise linear through 17 entries (0, 16, ..., 240, 255) of the published 256-entry
 * table of Smith, van der Walt and Firing (mpl-colormaps, CC0; matplotlib _cm_listed.py).
 */
IMUFREQ_API void imufreq_plot_viridis(double t, double rgb[3]);

/*
 * The figure of `imufreq aero` (the six panels of the paper's Fig. 4: axial force power
 * off and on, CN_alpha, Cm_alpha, Cl_p and the two dynamic derivatives, against Mach) for
 * the table r of imufreq_aero_run() (imufreq/aero.h) to path (.png or .svg); name is the
 * rocket file's name for the title.
 */
struct imufreq_aero_run_result;
IMUFREQ_API int imufreq_plot_aero(const struct imufreq_aero_run_result *r, const char *name,
                                  const char *path, struct imufreq_error *err);

#endif
