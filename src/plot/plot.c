/*
 * plot.c: stacked-panel figures with cairo (PNG through an image surface, SVG through
 * cairo-svg), written through caller streams so that imufreq_outfile can make a file
 * whole or not at all.
 *
 * Everything the layout needs (panel rectangles, resolved axis limits) is computed from
 * the figure alone, so imufreq_plot_to_device() gives exactly the coordinates drawing
 * uses; tests sample the written PNG there.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <gsl/gsl_math.h>

#include "imufreq-config.h"
#ifndef IMUFREQ_HAVE_FONTCONFIG
#define IMUFREQ_HAVE_FONTCONFIG 0
#endif
#include "imufreq/outfile.h"
#include "imufreq/plot.h"

#if IMUFREQ_HAVE_CAIRO
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#endif
#if IMUFREQ_HAVE_FONTCONFIG
#include <fontconfig/fontconfig.h>
#endif

struct series {
	double *x, *y, *lo, *hi; /* lo/hi NULL when no band */
	size_t n;
	struct imufreq_plot_style style;
	char *label;
};

struct event {
	double x;
	char *label; /* NULL = none */
	uint32_t rgb;
};

struct span {
	double x0, x1, alpha;
	uint32_t rgb;
	char *label; /* NULL = none */
};

struct note {
	char *text;
	int corner;
};

struct image {
	double *db;         /* cols x rows, column c = time cell, row 0 = lowest frequency */
	size_t cols, rows;
	double t_lo, t_hi;  /* outer edges of the first and last cells */
	double f_lo, f_hi;
	double db_min, db_max;
	char *cbar_label;
};

struct panel {
	struct imufreq_plot_axes axes;
	char *xlabel, *ylabel;
	struct series *series;
	size_t n_series;
	struct event *events;
	size_t n_events;
	struct span *spans;
	size_t n_spans;
	struct note *notes;
	size_t n_notes;
	struct image *img;
};

struct imufreq_plot {
	int width, height;
	char *title;
	struct panel panels[IMUFREQ_PLOT_MAX_PANELS];
	size_t n_panels;
};

struct rect {
	double x, y, w, h;
};

struct limits {
	double x0, x1, y0, y1;
	int ylog; /* y mapped by log10 (y0 > 0) */
};

/* Geometry of the whole figure: a scale for fonts and margins, and one rect per panel. */
struct layout {
	double s;
	double font;         /* tick labels */
	int has_image;
	struct rect r[IMUFREQ_PLOT_MAX_PANELS];
	struct limits lim[IMUFREQ_PLOT_MAX_PANELS];
};

static char *dup_or_null(const char *s, int *oom)
{
	if (!s)
		return NULL;
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (!d) {
		*oom = 1;
		return NULL;
	}
	memcpy(d, s, n);
	return d;
}

static double *dup_array(const double *a, size_t n)
{
	double *d = malloc(n ? n * sizeof *d : 1);
	if (d && n)
		memcpy(d, a, n * sizeof *d);
	return d;
}

int imufreq_plot_format_from_path(const char *path, enum imufreq_plot_format *fmt,
                                  struct imufreq_error *err)
{
	const char *dot = path ? strrchr(path, '.') : NULL;
	if (dot && strcasecmp(dot, ".png") == 0) {
		*fmt = IMUFREQ_PLOT_PNG;
		return IMUFREQ_OK;
	}
	if (dot && strcasecmp(dot, ".svg") == 0) {
		*fmt = IMUFREQ_PLOT_SVG;
		return IMUFREQ_OK;
	}
	if (dot && strcasecmp(dot, ".pdf") == 0) {
		*fmt = IMUFREQ_PLOT_PDF;
		return IMUFREQ_OK;
	}
	return imufreq_error_set(err, IMUFREQ_EINVAL,
	                         "%s: plot file name must end in .png, .svg or .pdf",
	                         path ? path : "(null)");
}

int imufreq_plot_alloc(struct imufreq_plot **out, int width, int height, const char *title,
                       struct imufreq_error *err)
{
	*out = NULL;
	if (width < 64 || height < 64 || width > IMUFREQ_PLOT_MAX_SIZE ||
	    height > IMUFREQ_PLOT_MAX_SIZE)
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "plot size %dx%d: each side must be 64..%d", width,
		                         height, IMUFREQ_PLOT_MAX_SIZE);
	struct imufreq_plot *p = calloc(1, sizeof *p);
	int oom = 0;
	if (!p)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	p->width = width;
	p->height = height;
	p->title = dup_or_null(title, &oom);
	if (oom) {
		free(p);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	*out = p;
	return IMUFREQ_OK;
}

static void image_free(struct image *img)
{
	if (!img)
		return;
	free(img->db);
	free(img->cbar_label);
	free(img);
}

void imufreq_plot_free(struct imufreq_plot *p)
{
	if (!p)
		return;
	for (size_t i = 0; i < p->n_panels; i++) {
		struct panel *pn = &p->panels[i];
		for (size_t k = 0; k < pn->n_series; k++) {
			struct series *s = &pn->series[k];
			free(s->x);
			free(s->y);
			free(s->lo);
			free(s->hi);
			free(s->label);
		}
		free(pn->series);
		for (size_t k = 0; k < pn->n_events; k++)
			free(pn->events[k].label);
		free(pn->events);
		for (size_t k = 0; k < pn->n_spans; k++)
			free(pn->spans[k].label);
		free(pn->spans);
		for (size_t k = 0; k < pn->n_notes; k++)
			free(pn->notes[k].text);
		free(pn->notes);
		image_free(pn->img);
		free(pn->xlabel);
		free(pn->ylabel);
	}
	free(p->title);
	free(p);
}

void imufreq_plot_axes_init(struct imufreq_plot_axes *a)
{
	memset(a, 0, sizeof *a);
	a->x_min = a->x_max = a->y_min = a->y_max = NAN;
	a->weight = 1.0;
	a->legend = 1;
}

int imufreq_plot_panel_add(struct imufreq_plot *p, const struct imufreq_plot_axes *a,
                           size_t *index, struct imufreq_error *err)
{
	if (p->n_panels >= IMUFREQ_PLOT_MAX_PANELS)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "plot: more than %d panels",
		                         IMUFREQ_PLOT_MAX_PANELS);
	if (!(a->weight > 0) || !isfinite(a->weight))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: panel weight %g must be > 0",
		                         a->weight);
	if (isfinite(a->x_min) && isfinite(a->x_max) && !(a->x_max > a->x_min))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: x limits %g..%g are empty",
		                         a->x_min, a->x_max);
	if (isfinite(a->y_min) && isfinite(a->y_max) && !(a->y_max > a->y_min))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: y limits %g..%g are empty",
		                         a->y_min, a->y_max);
	struct panel *pn = &p->panels[p->n_panels];
	memset(pn, 0, sizeof *pn);
	int oom = 0;
	pn->axes = *a;
	pn->xlabel = dup_or_null(a->xlabel, &oom);
	pn->ylabel = dup_or_null(a->ylabel, &oom);
	if (oom) {
		free(pn->xlabel);
		free(pn->ylabel);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	pn->axes.xlabel = pn->axes.ylabel = NULL;
	if (index)
		*index = p->n_panels;
	p->n_panels++;
	return IMUFREQ_OK;
}

void imufreq_plot_style_init(struct imufreq_plot_style *s, uint32_t rgb, const char *label)
{
	memset(s, 0, sizeof *s);
	s->rgb = rgb & 0xFFFFFFu;
	s->width = 1.5;
	s->mark = IMUFREQ_PLOT_LINE;
	s->label = label;
	s->band_alpha = 0.25;
}

static int check_panel(const struct imufreq_plot *p, size_t panel, struct imufreq_error *err)
{
	if (panel >= p->n_panels)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: no panel %zu (have %zu)",
		                         panel, p->n_panels);
	return IMUFREQ_OK;
}

int imufreq_plot_series(struct imufreq_plot *p, size_t panel, const double *x,
                        const double *y, size_t n, const double *y_lo, const double *y_hi,
                        const struct imufreq_plot_style *style, struct imufreq_error *err)
{
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	if (n > IMUFREQ_PLOT_MAX_POINTS)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "plot: series of %zu points (max %d)",
		                         n, IMUFREQ_PLOT_MAX_POINTS);
	if (n && (!x || !y))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: series without x or y");
	if ((y_lo == NULL) != (y_hi == NULL))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "plot: a band needs both y_lo and y_hi");
	if (!(style->width > 0) || !isfinite(style->width) || style->width > 100)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: line width %g not in (0, 100]",
		                         style->width);
	struct panel *pn = &p->panels[panel];
	struct series *grown = realloc(pn->series, (pn->n_series + 1) * sizeof *grown);
	if (!grown)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	pn->series = grown;
	struct series *s = &pn->series[pn->n_series];
	memset(s, 0, sizeof *s);
	int oom = 0;
	s->n = n;
	s->style = *style;
	s->label = dup_or_null(style->label, &oom);
	s->style.label = NULL;
	s->x = dup_array(x, n);
	s->y = dup_array(y, n);
	if (y_lo) {
		s->lo = dup_array(y_lo, n);
		s->hi = dup_array(y_hi, n);
		if (!s->lo || !s->hi)
			oom = 1;
	}
	if (oom || !s->x || !s->y) {
		free(s->x);
		free(s->y);
		free(s->lo);
		free(s->hi);
		free(s->label);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	pn->n_series++;
	return IMUFREQ_OK;
}

static int add_event(struct panel *pn, double x, const char *label, uint32_t rgb)
{
	struct event *grown = realloc(pn->events, (pn->n_events + 1) * sizeof *grown);
	if (!grown)
		return IMUFREQ_ENOMEM;
	pn->events = grown;
	int oom = 0;
	struct event *e = &pn->events[pn->n_events];
	e->x = x;
	e->rgb = rgb & 0xFFFFFFu;
	e->label = dup_or_null(label, &oom);
	if (oom)
		return IMUFREQ_ENOMEM;
	pn->n_events++;
	return IMUFREQ_OK;
}

int imufreq_plot_event(struct imufreq_plot *p, size_t panel, double x, const char *label,
                       uint32_t rgb, struct imufreq_error *err)
{
	if (!isfinite(x))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: event at non-finite x");
	if (panel == SIZE_MAX) {
		if (p->n_panels == 0)
			return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: no panels for the event");
		for (size_t i = 0; i < p->n_panels; i++)
			if (add_event(&p->panels[i], x, i == 0 ? label : NULL, rgb))
				return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		return IMUFREQ_OK;
	}
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	if (add_event(&p->panels[panel], x, label, rgb))
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	return IMUFREQ_OK;
}

int imufreq_plot_span(struct imufreq_plot *p, size_t panel, double x0, double x1,
                      uint32_t rgb, double alpha, const char *label,
                      struct imufreq_error *err)
{
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	if (!isfinite(x0) || !isfinite(x1) || !(x1 > x0) || !(alpha >= 0 && alpha <= 1))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "plot: span %g..%g (opacity %g) is not an interval", x0, x1,
		                         alpha);
	struct panel *pn = &p->panels[panel];
	struct span *grown = realloc(pn->spans, (pn->n_spans + 1) * sizeof *grown);
	if (!grown)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	pn->spans = grown;
	int oom = 0;
	struct span *sp = &pn->spans[pn->n_spans];
	*sp = (struct span){x0, x1, alpha, rgb & 0xFFFFFFu, dup_or_null(label, &oom)};
	if (oom)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	pn->n_spans++;
	return IMUFREQ_OK;
}

int imufreq_plot_note(struct imufreq_plot *p, size_t panel, const char *text, int corner,
                      struct imufreq_error *err)
{
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	if (!text)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: note without text");
	struct panel *pn = &p->panels[panel];
	struct note *grown = realloc(pn->notes, (pn->n_notes + 1) * sizeof *grown);
	if (!grown)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	pn->notes = grown;
	int oom = 0;
	pn->notes[pn->n_notes] = (struct note){dup_or_null(text, &oom), corner};
	if (oom)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	pn->n_notes++;
	return IMUFREQ_OK;
}

void imufreq_plot_image_init(struct imufreq_plot_image *img)
{
	memset(img, 0, sizeof *img);
	img->db_min = img->db_max = NAN;
	img->range_db = 60.0;
	img->dt_s = img->df_hz = 1.0;
	img->cbar_label = "power (dB)";
}

int imufreq_plot_spectrogram(struct imufreq_plot *p, size_t panel,
                             const struct imufreq_plot_image *in, struct imufreq_error *err)
{
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	struct panel *pn = &p->panels[panel];
	if (pn->img)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: panel %zu has a spectrogram",
		                         panel);
	if (!in->db || in->frames == 0 || in->bins == 0)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "plot: empty spectrogram");
	if (in->frames > SIZE_MAX / sizeof(double) / in->bins)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "plot: spectrogram %zu x %zu too large",
		                         in->frames, in->bins);
	if (!(in->dt_s > 0) || !(in->df_hz > 0) || !isfinite(in->dt_s) ||
	    !isfinite(in->df_hz) || !isfinite(in->t0_s) || !isfinite(in->f0_hz))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "plot: spectrogram steps must be finite and > 0");
	struct image *img = calloc(1, sizeof *img);
	if (!img)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	img->cols = in->frames < IMUFREQ_PLOT_IMAGE_MAX_COLS ? in->frames
	                                                     : IMUFREQ_PLOT_IMAGE_MAX_COLS;
	img->rows = in->bins < IMUFREQ_PLOT_IMAGE_MAX_ROWS ? in->bins
	                                                   : IMUFREQ_PLOT_IMAGE_MAX_ROWS;
	int oom = 0;
	img->db = malloc(img->cols * img->rows * sizeof *img->db);
	img->cbar_label = dup_or_null(in->cbar_label ? in->cbar_label : "dB", &oom);
	if (!img->db || oom) {
		image_free(img);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	/* Max-pool: cell c covers frames [c*frames/cols, (c+1)*frames/cols). */
	double top = -INFINITY;
	for (size_t c = 0; c < img->cols; c++) {
		size_t i0 = c * in->frames / img->cols, i1 = (c + 1) * in->frames / img->cols;
		for (size_t r = 0; r < img->rows; r++) {
			size_t j0 = r * in->bins / img->rows, j1 = (r + 1) * in->bins / img->rows;
			double m = NAN;
			for (size_t i = i0; i < i1; i++)
				for (size_t j = j0; j < j1; j++) {
					double v = in->db[i * in->bins + j];
					if (isfinite(v) && !(v <= m))
						m = v;
				}
			img->db[c * img->rows + r] = m;
			if (isfinite(m) && m > top)
				top = m;
		}
	}
	img->t_lo = in->t0_s - 0.5 * in->dt_s;
	img->t_hi = in->t0_s + ((double)in->frames - 0.5) * in->dt_s;
	img->f_lo = in->f0_hz - 0.5 * in->df_hz;
	img->f_hi = in->f0_hz + ((double)in->bins - 0.5) * in->df_hz;
	img->db_max = isfinite(in->db_max) ? in->db_max : (isfinite(top) ? top : 0.0);
	if (isfinite(in->db_min))
		img->db_min = in->db_min;
	else
		img->db_min = img->db_max - (in->range_db > 0 ? in->range_db : 60.0);
	if (!(img->db_max > img->db_min)) {
		image_free(img);
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: dB range %g..%g is empty",
		                         in->db_min, in->db_max);
	}
	pn->img = img;
	return IMUFREQ_OK;
}

/*
 * Viridis anchors: entries 0, 16, 32, ..., 240 and 255 of the 256-entry table published
 * with mpl-colormaps by N. Smith, S. van der Walt and E. Firing (CC0; the same table is
 * matplotlib's lib/matplotlib/_cm_listed.py `_viridis_data`). Viridis is smooth enough
 * that linear interpolation between these differs from the full table by less than one
 * 8-bit step in most places.
 */
static const double viridis_anchor[17][3] = {
	{0.267004, 0.004874, 0.329415}, {0.282327, 0.094955, 0.417331},
	{0.278826, 0.175490, 0.483397}, {0.258965, 0.251537, 0.524736},
	{0.229739, 0.322361, 0.545706}, {0.199430, 0.387607, 0.554642},
	{0.172719, 0.448791, 0.557885}, {0.149039, 0.508051, 0.557250},
	{0.127568, 0.566949, 0.550556}, {0.120638, 0.625828, 0.533488},
	{0.157851, 0.683765, 0.501686}, {0.246070, 0.738910, 0.452024},
	{0.369214, 0.788888, 0.382914}, {0.515992, 0.831158, 0.294279},
	{0.678489, 0.863742, 0.189503}, {0.845561, 0.887322, 0.099702},
	{0.993248, 0.906157, 0.143936},
};

void imufreq_plot_viridis(double t, double rgb[3])
{
	if (!(t > 0))
		t = 0;
	if (t > 1)
		t = 1;
	/* Anchor k sits at table index 16k (the last at 255), i.e. at t = 16k/255. */
	double idx = t * 255.0;
	size_t k = (size_t)(idx / 16.0);
	if (k > 15)
		k = 15;
	double a = 16.0 * (double)k, b = k == 15 ? 255.0 : 16.0 * (double)(k + 1);
	double u = (idx - a) / (b - a);
	for (int c = 0; c < 3; c++)
		rgb[c] = viridis_anchor[k][c] + u * (viridis_anchor[k + 1][c] - viridis_anchor[k][c]);
}

/* ---- layout ---- */

static void widen(double *lo, double *hi)
{
	if (!isfinite(*lo) || !isfinite(*hi)) {
		*lo = 0;
		*hi = 1;
		return;
	}
	if (*hi > *lo)
		return;
	double pad = fabs(*lo) * 0.1;
	if (pad == 0)
		pad = 1;
	*lo -= pad;
	*hi += pad;
}

static void span(const double *v, size_t n, double *lo, double *hi)
{
	for (size_t i = 0; i < n; i++)
		if (isfinite(v[i])) {
			if (v[i] < *lo)
				*lo = v[i];
			if (v[i] > *hi)
				*hi = v[i];
		}
}

/* A log axis pads its data span by this factor at either end. */
#define LOG_PAD 1.25
/* An automatic log axis needs data spanning at least this ratio (a decade). */
#define LOG_AUTO_RATIO 10.0

/* The y limits of a logarithmic axis from the positive data (0 when it stays linear). */
static int log_limits(const struct panel *pn, struct limits *l)
{
	const struct imufreq_plot_axes *a = &pn->axes;
	if (a->y_log == 0 || pn->img)
		return 0;
	double y0 = INFINITY, y1 = -INFINITY;
	int nonpos = 0;
	for (size_t k = 0; k < pn->n_series; k++) {
		const struct series *s = &pn->series[k];
		for (size_t i = 0; i < s->n; i++) {
			double v = s->y[i];
			if (!isfinite(v))
				continue;
			if (v <= 0) {
				nonpos = 1;
				continue;
			}
			y0 = v < y0 ? v : y0;
			y1 = v > y1 ? v : y1;
		}
	}
	if (!(y1 >= y0 && y0 > 0))
		return 0;
	if (a->y_log < 0 && (nonpos || y1 < LOG_AUTO_RATIO * y0))
		return 0;
	l->y0 = a->y_min > 0 ? a->y_min : y0 / LOG_PAD;
	l->y1 = a->y_max > l->y0 ? a->y_max : y1 * LOG_PAD;
	if (!(l->y1 > l->y0))
		l->y1 = l->y0 * LOG_AUTO_RATIO;
	l->ylog = 1;
	return 1;
}

static void resolve_limits(const struct panel *pn, struct limits *l)
{
	l->ylog = 0;
	double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
	if (pn->img) {
		x0 = pn->img->t_lo;
		x1 = pn->img->t_hi;
		y0 = pn->img->f_lo;
		y1 = pn->img->f_hi;
	} else {
		for (size_t k = 0; k < pn->n_series; k++) {
			const struct series *s = &pn->series[k];
			span(s->x, s->n, &x0, &x1);
			span(s->y, s->n, &y0, &y1);
			if (s->lo) {
				span(s->lo, s->n, &y0, &y1);
				span(s->hi, s->n, &y0, &y1);
			}
		}
		if (isfinite(y0) && isfinite(y1) && y1 > y0) {
			double pad = 0.05 * (y1 - y0);
			y0 -= pad;
			y1 += pad;
		}
	}
	const struct imufreq_plot_axes *a = &pn->axes;
	if (isfinite(a->x_min))
		x0 = a->x_min;
	if (isfinite(a->x_max))
		x1 = a->x_max;
	if (isfinite(a->y_min))
		y0 = a->y_min;
	if (isfinite(a->y_max))
		y1 = a->y_max;
	widen(&x0, &x1);
	widen(&y0, &y1);
	l->x0 = x0;
	l->x1 = x1;
	l->y0 = y0;
	l->y1 = y1;
	log_limits(pn, l);
}

static int compute_layout(const struct imufreq_plot *p, struct layout *L,
                          struct imufreq_error *err)
{
	double s = (double)p->width / 900.0;
	if (s < 0.75)
		s = 0.75;
	if (s > 2.5)
		s = 2.5;
	L->s = s;
	L->font = 11.0 * s;
	L->has_image = 0;
	for (size_t i = 0; i < p->n_panels; i++)
		if (p->panels[i].img)
			L->has_image = 1;
	double left = 74 * s, right = 18 * s + (L->has_image ? 84 * s : 0);
	double top = (p->title ? 34 : 12) * s;
	double per_bottom = 44 * s, per_gap = 10 * s;
	double weights = 0;
	for (size_t i = 0; i < p->n_panels; i++)
		weights += p->panels[i].axes.weight;
	double avail = (double)p->height - top - (double)p->n_panels * (per_bottom + per_gap) +
	               per_gap;
	double w = (double)p->width - left - right;
	if (p->n_panels == 0)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: no panels");
	if (avail < 24.0 * (double)p->n_panels || w < 40)
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "plot: %dx%d is too small for %zu panels", p->width,
		                         p->height, p->n_panels);
	double y = top;
	for (size_t i = 0; i < p->n_panels; i++) {
		double h = avail * p->panels[i].axes.weight / weights;
		L->r[i].x = left;
		L->r[i].y = y;
		L->r[i].w = w;
		L->r[i].h = h;
		y += h + per_bottom + per_gap;
		resolve_limits(&p->panels[i], &L->lim[i]);
	}
	return IMUFREQ_OK;
}

static double map_x(const struct rect *r, const struct limits *l, double x)
{
	return r->x + (x - l->x0) / (l->x1 - l->x0) * r->w;
}

static double map_y(const struct rect *r, const struct limits *l, double y)
{
	if (l->ylog) {
		if (!(y > 0))
			return isnan(y) ? y : r->y + r->h + 1e5; /* far below the panel */
		return r->y + r->h - log10(y / l->y0) / log10(l->y1 / l->y0) * r->h;
	}
	return r->y + r->h - (y - l->y0) / (l->y1 - l->y0) * r->h;
}

int imufreq_plot_to_device(const struct imufreq_plot *p, size_t panel, double x, double y,
                           double *dx, double *dy, struct imufreq_error *err)
{
	int rc = check_panel(p, panel, err);
	if (rc)
		return rc;
	struct layout L;
	rc = compute_layout(p, &L, err);
	if (rc)
		return rc;
	*dx = map_x(&L.r[panel], &L.lim[panel], x);
	*dy = map_y(&L.r[panel], &L.lim[panel], y);
	return IMUFREQ_OK;
}

/* A "nice" tick step (1, 2 or 5 times a power of ten) giving about target intervals. */
static double nice_step(double range, double target)
{
	if (target < 1)
		target = 1;
	double raw = range / target;
	double mag = pow(10.0, floor(log10(raw)));
	double f = raw / mag;
	double nf = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
	return nf * mag;
}

static void tick_label(double v, double step, char *buf, size_t len)
{
	if (fabs(v) < step * 1e-6)
		v = 0;
	if (fabs(v) >= 1e6 || (fabs(v) < 1e-4 && v != 0)) {
		snprintf(buf, len, "%.3g", v);
		return;
	}
	int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
	if (dec > 8)
		dec = 8;
	snprintf(buf, len, "%.*f", dec, v);
}

/* ---- drawing ---- */

#if IMUFREQ_HAVE_CAIRO

/* Device coordinates kept well inside cairo's 24.8 fixed-point range. */
static double clampd(double v)
{
	return v < -1e6 ? -1e6 : v > 1e6 ? 1e6 : v;
}

static void set_rgb(cairo_t *cr, uint32_t rgb, double alpha)
{
	cairo_set_source_rgba(cr, (double)((rgb >> 16) & 0xFF) / 255.0,
	                      (double)((rgb >> 8) & 0xFF) / 255.0, (double)(rgb & 0xFF) / 255.0,
	                      alpha);
}

static void font(cairo_t *cr, double size, int bold)
{
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
	                       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
}

/* Text anchored at (x, y): ha 0 left, 0.5 centre, 1 right; va 0 top, 0.5 middle, 1 bottom. */
static void text(cairo_t *cr, double x, double y, const char *s, double ha, double va)
{
	cairo_text_extents_t te;
	cairo_font_extents_t fe;
	cairo_text_extents(cr, s, &te);
	cairo_font_extents(cr, &fe);
	/* Cap height of DejaVu Sans is about 0.73 em; anchor on it, not on the ascent. */
	double cap = 0.73 * (fe.ascent + fe.descent) / 1.164;
	cairo_move_to(cr, x - ha * te.x_advance, y + (1.0 - va) * cap);
	cairo_show_text(cr, s);
}

static double text_width(cairo_t *cr, const char *s)
{
	cairo_text_extents_t te;
	cairo_text_extents(cr, s, &te);
	return te.x_advance;
}

static void draw_line_series(cairo_t *cr, const struct series *s, const struct rect *r,
                             const struct limits *l)
{
	if (s->lo && s->style.mark == IMUFREQ_PLOT_LINE) {
		/* The band: one closed polygon per run of finite lo/hi/x. */
		size_t i = 0;
		while (i < s->n) {
			while (i < s->n && !(isfinite(s->x[i]) && isfinite(s->lo[i]) &&
			                     isfinite(s->hi[i])))
				i++;
			size_t j = i;
			while (j < s->n && isfinite(s->x[j]) && isfinite(s->lo[j]) &&
			       isfinite(s->hi[j]))
				j++;
			if (j > i + 1) {
				cairo_new_path(cr);
				for (size_t k = i; k < j; k++)
					cairo_line_to(cr, clampd(map_x(r, l, s->x[k])),
					              clampd(map_y(r, l, s->hi[k])));
				for (size_t k = j; k-- > i;)
					cairo_line_to(cr, clampd(map_x(r, l, s->x[k])),
					              clampd(map_y(r, l, s->lo[k])));
				cairo_close_path(cr);
				set_rgb(cr, s->style.rgb, s->style.band_alpha);
				cairo_fill(cr);
			}
			i = j;
		}
	}
	set_rgb(cr, s->style.rgb, 1.0);
	if (s->style.mark == IMUFREQ_PLOT_SCATTER) {
		double rad = 0.5 * s->style.width;
		if (s->lo) {
			/* Error bars rather than a band: scatter points need not be ordered in x. */
			cairo_set_line_width(cr, 1.0);
			set_rgb(cr, s->style.rgb, s->style.band_alpha * 2 < 1 ? s->style.band_alpha * 2 : 1);
			for (size_t i = 0; i < s->n; i++) {
				if (!isfinite(s->x[i]) || !isfinite(s->lo[i]) || !isfinite(s->hi[i]))
					continue;
				double X = clampd(map_x(r, l, s->x[i]));
				cairo_move_to(cr, X, clampd(map_y(r, l, s->lo[i])));
				cairo_line_to(cr, X, clampd(map_y(r, l, s->hi[i])));
			}
			cairo_stroke(cr);
			set_rgb(cr, s->style.rgb, 1.0);
		}
		for (size_t i = 0; i < s->n; i++) {
			if (!isfinite(s->x[i]) || !isfinite(s->y[i]))
				continue;
			cairo_new_sub_path(cr);
			cairo_arc(cr, clampd(map_x(r, l, s->x[i])), clampd(map_y(r, l, s->y[i])),
			          rad, 0, 2 * M_PI);
		}
		cairo_fill(cr);
		return;
	}
	cairo_set_line_width(cr, s->style.width);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	if (s->style.dashed) {
		double d[2] = {6.0 * s->style.width / 1.5, 4.0 * s->style.width / 1.5};
		cairo_set_dash(cr, d, 2, 0);
	}
	cairo_new_path(cr);
	int pen = 0;
	for (size_t i = 0; i < s->n; i++) {
		if (!isfinite(s->x[i]) || !isfinite(s->y[i])) {
			pen = 0;
			continue;
		}
		double X = clampd(map_x(r, l, s->x[i])), Y = clampd(map_y(r, l, s->y[i]));
		if (pen)
			cairo_line_to(cr, X, Y);
		else
			cairo_move_to(cr, X, Y);
		pen = 1;
	}
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

static int draw_image(cairo_t *cr, const struct image *img, const struct rect *r,
                      const struct limits *l)
{
	cairo_surface_t *im = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, (int)img->cols,
	                                                 (int)img->rows);
	if (cairo_surface_status(im) != CAIRO_STATUS_SUCCESS) {
		cairo_surface_destroy(im);
		return IMUFREQ_ENOMEM;
	}
	cairo_surface_flush(im);
	unsigned char *data = cairo_image_surface_get_data(im);
	int stride = cairo_image_surface_get_stride(im);
	for (size_t row = 0; row < img->rows; row++) {
		/* Image row 0 is the top, i.e. the highest frequency. */
		size_t fr = img->rows - 1 - row;
		uint32_t *px = (uint32_t *)(void *)(data + (size_t)stride * row);
		for (size_t c = 0; c < img->cols; c++) {
			double v = img->db[c * img->rows + fr];
			if (!isfinite(v)) {
				px[c] = 0;
				continue;
			}
			double rgb[3];
			imufreq_plot_viridis((v - img->db_min) / (img->db_max - img->db_min), rgb);
			px[c] = 0xFF000000u | (uint32_t)(rgb[0] * 255.0 + 0.5) << 16 |
			        (uint32_t)(rgb[1] * 255.0 + 0.5) << 8 | (uint32_t)(rgb[2] * 255.0 + 0.5);
		}
	}
	cairo_surface_mark_dirty(im);
	double x0 = map_x(r, l, img->t_lo), x1 = map_x(r, l, img->t_hi);
	double y0 = map_y(r, l, img->f_hi), y1 = map_y(r, l, img->f_lo);
	cairo_save(cr);
	cairo_translate(cr, x0, y0);
	cairo_scale(cr, (x1 - x0) / (double)img->cols, (y1 - y0) / (double)img->rows);
	cairo_set_source_surface(cr, im, 0, 0);
	cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
	cairo_rectangle(cr, 0, 0, (double)img->cols, (double)img->rows);
	cairo_fill(cr);
	cairo_restore(cr);
	cairo_surface_destroy(im);
	return IMUFREQ_OK;
}

static void draw_colorbar(cairo_t *cr, const struct image *img, const struct rect *r,
                          const struct layout *L)
{
	double s = L->s;
	double bx = r->x + r->w + 14 * s, bw = 14 * s;
	cairo_surface_t *bar = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 256);
	if (cairo_surface_status(bar) != CAIRO_STATUS_SUCCESS) {
		cairo_surface_destroy(bar);
		return;
	}
	cairo_surface_flush(bar);
	unsigned char *data = cairo_image_surface_get_data(bar);
	int stride = cairo_image_surface_get_stride(bar);
	for (int k = 0; k < 256; k++) {
		double rgb[3];
		imufreq_plot_viridis((255.0 - k) / 255.0, rgb);
		uint32_t *px = (uint32_t *)(void *)(data + (size_t)stride * (size_t)k);
		px[0] = 0xFF000000u | (uint32_t)(rgb[0] * 255.0 + 0.5) << 16 |
		        (uint32_t)(rgb[1] * 255.0 + 0.5) << 8 | (uint32_t)(rgb[2] * 255.0 + 0.5);
	}
	cairo_surface_mark_dirty(bar);
	cairo_save(cr);
	cairo_translate(cr, bx, r->y);
	cairo_scale(cr, bw, r->h / 256.0);
	cairo_set_source_surface(cr, bar, 0, 0);
	cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
	cairo_rectangle(cr, 0, 0, 1, 256);
	cairo_fill(cr);
	cairo_restore(cr);
	cairo_surface_destroy(bar);
	set_rgb(cr, 0x222222, 1);
	cairo_set_line_width(cr, 1);
	cairo_rectangle(cr, bx, r->y, bw, r->h);
	cairo_stroke(cr);
	double span_db = img->db_max - img->db_min;
	double step = nice_step(span_db, r->h / (30 * s));
	font(cr, L->font, 0);
	double maxw = 0;
	for (double v = ceil(img->db_min / step - 1e-9) * step; v <= img->db_max + step * 1e-9;
	     v += step) {
		double y = r->y + r->h - (v - img->db_min) / span_db * r->h;
		char buf[32];
		tick_label(v, step, buf, sizeof buf);
		cairo_move_to(cr, bx + bw, y);
		cairo_line_to(cr, bx + bw + 4 * s, y);
		cairo_stroke(cr);
		text(cr, bx + bw + 6 * s, y, buf, 0, 0.5);
		double tw = text_width(cr, buf);
		if (tw > maxw)
			maxw = tw;
	}
	cairo_save(cr);
	cairo_translate(cr, bx + bw + 10 * s + maxw, r->y + 0.5 * r->h);
	cairo_rotate(cr, -M_PI / 2);
	text(cr, 0, 0, img->cbar_label, 0.5, 0);
	cairo_restore(cr);
}

/* Most y ticks of one panel. */
#define MAX_YTICKS 64

/*
 * The y tick values of a panel into v (at most MAX_YTICKS) and the step their labels are
 * written for: integer multiples of a nice step, or 1, 2, 5 times each power of ten on a
 * log axis (the powers of ten only when it spans more than three decades).
 */
static size_t y_ticks(const struct limits *l, const struct rect *r, double s, double *v,
                      double *label_step)
{
	size_t n = 0;
	if (!l->ylog) {
		double ystep = nice_step(l->y1 - l->y0, r->h / (40 * s));
		*label_step = ystep;
		for (double k = ceil(l->y0 / ystep - 1e-9);
		     k * ystep <= l->y1 + ystep * 1e-9 && n < MAX_YTICKS; k += 1)
			v[n++] = k * ystep;
		return n;
	}
	static const double mult[3] = {1, 2, 5};
	int few = log10(l->y1 / l->y0) > 3;
	*label_step = l->y0;
	for (double d = floor(log10(l->y0)); d <= ceil(log10(l->y1)) && n < MAX_YTICKS; d += 1)
		for (int m = 0; m < (few ? 1 : 3) && n < MAX_YTICKS; m++) {
			double t = mult[m] * pow(10.0, d);
			if (t >= l->y0 * (1 - 1e-9) && t <= l->y1 * (1 + 1e-9))
				v[n++] = t;
		}
	return n;
}

static void draw_axes(cairo_t *cr, const struct panel *pn, const struct rect *r,
                      const struct limits *l, const struct layout *L, int grid)
{
	double s = L->s;
	double xstep = nice_step(l->x1 - l->x0, r->w / (90 * s));
	double xs = ceil(l->x0 / xstep - 1e-9);
	double yv[MAX_YTICKS], ystep;
	size_t nyt = y_ticks(l, r, s, yv, &ystep);
	font(cr, L->font, 0);
	cairo_set_line_width(cr, 1);
	/* Grid and ticks, by integer multiples of the step so the values are exact. */
	for (double k = xs; k * xstep <= l->x1 + xstep * 1e-9; k += 1) {
		double v = k * xstep, X = floor(map_x(r, l, v)) + 0.5;
		if (grid) {
			set_rgb(cr, 0xDDDDDD, 1);
			cairo_move_to(cr, X, r->y);
			cairo_line_to(cr, X, r->y + r->h);
			cairo_stroke(cr);
		}
		set_rgb(cr, 0x222222, 1);
		cairo_move_to(cr, X, r->y + r->h);
		cairo_line_to(cr, X, r->y + r->h + 4 * s);
		cairo_stroke(cr);
		char buf[32];
		tick_label(v, xstep, buf, sizeof buf);
		text(cr, X, r->y + r->h + 6 * s, buf, 0.5, 0);
	}
	double maxw = 0;
	for (size_t k = 0; k < nyt; k++) {
		double v = yv[k], Y = floor(map_y(r, l, v)) + 0.5;
		if (grid) {
			set_rgb(cr, 0xDDDDDD, 1);
			cairo_move_to(cr, r->x, Y);
			cairo_line_to(cr, r->x + r->w, Y);
			cairo_stroke(cr);
		}
		set_rgb(cr, 0x222222, 1);
		cairo_move_to(cr, r->x - 4 * s, Y);
		cairo_line_to(cr, r->x, Y);
		cairo_stroke(cr);
		char buf[32];
		tick_label(v, l->ylog ? v : ystep, buf, sizeof buf);
		text(cr, r->x - 6 * s, Y, buf, 1, 0.5);
		double tw = text_width(cr, buf);
		if (tw > maxw)
			maxw = tw;
	}
	set_rgb(cr, 0x222222, 1);
	font(cr, L->font * 1.1, 0);
	if (pn->xlabel)
		text(cr, r->x + 0.5 * r->w, r->y + r->h + 6 * s + L->font * 1.5, pn->xlabel, 0.5, 0);
	if (pn->ylabel) {
		double x = r->x - 10 * s - maxw;
		if (x < L->font * 1.4)
			x = L->font * 1.4;
		cairo_save(cr);
		cairo_translate(cr, x, r->y + 0.5 * r->h);
		cairo_rotate(cr, -M_PI / 2);
		text(cr, 0, 0, pn->ylabel, 0.5, 1);
		cairo_restore(cr);
	}
}

static void draw_events(cairo_t *cr, const struct panel *pn, const struct rect *r,
                        const struct limits *l, const struct layout *L)
{
	double d[2] = {4 * L->s, 3 * L->s};
	font(cr, L->font * 0.95, 0);
	for (size_t k = 0; k < pn->n_events; k++) {
		const struct event *e = &pn->events[k];
		if (e->x < l->x0 || e->x > l->x1)
			continue;
		double X = floor(map_x(r, l, e->x)) + 0.5;
		set_rgb(cr, e->rgb, 0.9);
		cairo_set_line_width(cr, 1.2 * L->s);
		cairo_set_dash(cr, d, 2, 0);
		cairo_move_to(cr, X, r->y);
		cairo_line_to(cr, X, r->y + r->h);
		cairo_stroke(cr);
		cairo_set_dash(cr, NULL, 0, 0);
		if (e->label) {
			/* Written downward along the line, just right of it (left of it at the
			 * panel's right edge), from the top. */
			cairo_save(cr);
			double right = X + 3 * L->s + L->font * 1.2 > r->x + r->w;
			cairo_translate(cr, right ? X - 3 * L->s - L->font * 1.05 : X + 3 * L->s,
			                r->y + 4 * L->s);
			cairo_rotate(cr, M_PI / 2);
			set_rgb(cr, 0xFFFFFF, 0.75);
			double tw = text_width(cr, e->label);
			cairo_rectangle(cr, -1, -L->font * 1.05, tw + 2, L->font * 1.2);
			cairo_fill(cr);
			set_rgb(cr, 0x222222, 1);
			text(cr, 0, 0, e->label, 0, 1);
			cairo_restore(cr);
		}
	}
}

static void draw_spans(cairo_t *cr, const struct panel *pn, const struct rect *r,
                       const struct limits *l, const struct layout *L)
{
	for (size_t k = 0; k < pn->n_spans; k++) {
		const struct span *sp = &pn->spans[k];
		double a = sp->x0 > l->x0 ? sp->x0 : l->x0, b = sp->x1 < l->x1 ? sp->x1 : l->x1;
		if (!(b > a))
			continue;
		double X0 = map_x(r, l, a), X1 = map_x(r, l, b);
		set_rgb(cr, sp->rgb, sp->alpha);
		cairo_rectangle(cr, X0, r->y, X1 - X0, r->h);
		cairo_fill(cr);
		if (sp->label) {
			font(cr, L->font * 0.9, 0);
			set_rgb(cr, sp->rgb, 1);
			text(cr, X0 + 2 * L->s, r->y + 0.5 * r->h, sp->label, 0, 0.5);
		}
	}
}

/*
 * The box of a note (selecting its font): centred in the panel, or in its bottom left
 * (corner 1) or, a row higher, bottom right (2) corner; (x, y) is the text's centre.
 */
static struct rect note_box(cairo_t *cr, const struct note *nt, const struct rect *r,
                            const struct layout *L, double *x, double *y)
{
	font(cr, L->font * (nt->corner ? 1.0 : 1.3), nt->corner ? 0 : 1);
	double tw = text_width(cr, nt->text), h = L->font * (nt->corner ? 1.5 : 1.9);
	double pad = 6 * L->s;
	*x = nt->corner == 1   ? r->x + 2 * pad + 0.5 * tw
	     : nt->corner == 2 ? r->x + r->w - 2 * pad - 0.5 * tw
	                       : r->x + 0.5 * r->w;
	/* corner 2 sits one row above corner 1, so that two long notes never overlap */
	*y = nt->corner == 1   ? r->y + r->h - pad - 0.5 * h
	     : nt->corner == 2 ? r->y + r->h - pad - 1.6 * h
	                       : r->y + 0.5 * r->h;
	return (struct rect){*x - 0.5 * tw - pad, *y - 0.5 * h, tw + 2 * pad, h};
}

static void draw_notes(cairo_t *cr, const struct panel *pn, const struct rect *r,
                       const struct layout *L)
{
	for (size_t k = 0; k < pn->n_notes; k++) {
		const struct note *nt = &pn->notes[k];
		double x, y;
		struct rect b = note_box(cr, nt, r, L, &x, &y);
		set_rgb(cr, 0xFFFFFF, 0.85);
		cairo_rectangle(cr, b.x, b.y, b.w, b.h);
		cairo_fill(cr);
		set_rgb(cr, nt->corner ? 0x222222 : 0x666666, 1);
		text(cr, x, y, nt->text, 0.5, 0.5);
	}
}

static void draw_legend(cairo_t *cr, const struct panel *pn, const struct rect *r,
                        const struct limits *l, const struct layout *L)
{
	size_t n = 0;
	double maxw = 0, s = L->s;
	font(cr, L->font, 0);
	for (size_t k = 0; k < pn->n_series; k++)
		if (pn->series[k].label) {
			n++;
			double w = text_width(cr, pn->series[k].label);
			if (w > maxw)
				maxw = w;
		}
	if (n == 0 || !pn->axes.legend)
		return;
	double row = L->font * 1.45, pad = 6 * s, sample = 22 * s;
	double bw = pad * 3 + sample + maxw, bh = pad * 2 + row * (double)n;
	/*
	 * Put the legend in the corner where it hides the fewest data points (top right on
	 * a tie), counting every series' points in device coordinates.
	 */
	double bx = r->x + r->w - bw - 6 * s, by = r->y + 6 * s;
	size_t fewest = SIZE_MAX;
	for (int corner = 0; corner < 4; corner++) {
		double cx = corner & 1 ? r->x + 6 * s : r->x + r->w - bw - 6 * s;
		double cy = corner & 2 ? r->y + r->h - bh - 6 * s : r->y + 6 * s;
		size_t hidden = 0;
		for (size_t k = 0; k < pn->n_series; k++) {
			const struct series *se = &pn->series[k];
			for (size_t i = 0; i < se->n; i++) {
				double X = map_x(r, l, se->x[i]), Y = map_y(r, l, se->y[i]);
				if (X >= cx && X <= cx + bw && Y >= cy && Y <= cy + bh)
					hidden++;
			}
		}
		/* A note's box counts as hiding more than any data could. */
		for (size_t k = 0; k < pn->n_notes; k++) {
			double nx, ny;
			struct rect b = note_box(cr, &pn->notes[k], r, L, &nx, &ny);
			if (b.x < cx + bw && b.x + b.w > cx && b.y < cy + bh && b.y + b.h > cy)
				hidden += IMUFREQ_PLOT_MAX_POINTS;
		}
		font(cr, L->font, 0);
		if (hidden < fewest) {
			fewest = hidden;
			bx = cx;
			by = cy;
		}
	}
	set_rgb(cr, 0xFFFFFF, 0.85);
	cairo_rectangle(cr, bx, by, bw, bh);
	cairo_fill_preserve(cr);
	set_rgb(cr, 0x888888, 1);
	cairo_set_line_width(cr, 1);
	cairo_stroke(cr);
	double y = by + pad + 0.5 * row;
	for (size_t k = 0; k < pn->n_series; k++) {
		const struct series *se = &pn->series[k];
		if (!se->label)
			continue;
		double x = bx + pad;
		if (se->lo) {
			set_rgb(cr, se->style.rgb, se->style.band_alpha);
			cairo_rectangle(cr, x, y - 0.3 * row, sample, 0.6 * row);
			cairo_fill(cr);
		}
		set_rgb(cr, se->style.rgb, 1);
		if (se->style.mark == IMUFREQ_PLOT_SCATTER) {
			cairo_arc(cr, x + 0.5 * sample, y, 0.5 * se->style.width + 0.5, 0, 2 * M_PI);
			cairo_fill(cr);
		} else {
			cairo_set_line_width(cr, se->style.width);
			if (se->style.dashed) {
				double d[2] = {6.0 * se->style.width / 1.5, 4.0 * se->style.width / 1.5};
				cairo_set_dash(cr, d, 2, 0);
			}
			cairo_move_to(cr, x, y);
			cairo_line_to(cr, x + sample, y);
			cairo_stroke(cr);
			cairo_set_dash(cr, NULL, 0, 0);
		}
		set_rgb(cr, 0x222222, 1);
		text(cr, x + sample + pad, y, se->label, 0, 0.5);
		y += row;
	}
}

static int draw(cairo_t *cr, const struct imufreq_plot *p, const struct layout *L)
{
	set_rgb(cr, 0xFFFFFF, 1);
	cairo_paint(cr);
	cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
	if (p->title) {
		set_rgb(cr, 0x111111, 1);
		font(cr, L->font * 1.35, 1);
		text(cr, 0.5 * p->width, 9 * L->s, p->title, 0.5, 0);
	}
	for (size_t i = 0; i < p->n_panels; i++) {
		const struct panel *pn = &p->panels[i];
		const struct rect *r = &L->r[i];
		const struct limits *l = &L->lim[i];
		draw_axes(cr, pn, r, l, L, pn->img == NULL);
		cairo_save(cr);
		cairo_rectangle(cr, r->x, r->y, r->w, r->h);
		cairo_clip(cr);
		if (pn->img) {
			int rc = draw_image(cr, pn->img, r, l);
			if (rc) {
				cairo_restore(cr);
				return rc;
			}
		}
		draw_spans(cr, pn, r, l, L);
		for (size_t k = 0; k < pn->n_series; k++)
			draw_line_series(cr, &pn->series[k], r, l);
		draw_events(cr, pn, r, l, L);
		cairo_restore(cr);
		set_rgb(cr, 0x222222, 1);
		cairo_set_line_width(cr, 1);
		cairo_rectangle(cr, floor(r->x) + 0.5, floor(r->y) + 0.5, floor(r->w), floor(r->h));
		cairo_stroke(cr);
		draw_legend(cr, pn, r, l, L);
		draw_notes(cr, pn, r, L);
		if (pn->img)
			draw_colorbar(cr, pn->img, r, L);
	}
	return cairo_status(cr) == CAIRO_STATUS_SUCCESS ? IMUFREQ_OK : IMUFREQ_ENOMEM;
}

/* Where cairo's output goes: the stream, or (mem) a growing buffer first. */
struct sink {
	FILE *f;
	int failed, errnum;
	int mem;
	unsigned char *buf;
	size_t len, cap;
};

static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int len)
{
	struct sink *k = closure;
	if (k->failed)
		return CAIRO_STATUS_WRITE_ERROR;
	if (k->mem) {
		if (k->len + len > k->cap) {
			size_t cap = k->cap ? 2 * k->cap : 65536;
			while (cap < k->len + len)
				cap *= 2;
			unsigned char *g = realloc(k->buf, cap);
			if (!g) {
				k->failed = 1;
				k->errnum = ENOMEM;
				return CAIRO_STATUS_NO_MEMORY;
			}
			k->buf = g;
			k->cap = cap;
		}
		memcpy(k->buf + k->len, data, len);
		k->len += len;
		return CAIRO_STATUS_SUCCESS;
	}
	if (len && fwrite(data, 1, len, k->f) != len) {
		k->failed = 1;
		k->errnum = errno;
		return CAIRO_STATUS_WRITE_ERROR;
	}
	return CAIRO_STATUS_SUCCESS;
}

static void put_escaped(FILE *f, const char *s)
{
	for (; *s; s++) {
		if (*s == '&')
			fputs("&amp;", f);
		else if (*s == '<')
			fputs("&lt;", f);
		else
			fputc(*s, f);
	}
}

static void put_line(FILE *f, const char *kind, const char *s)
{
	if (!s)
		return;
	fprintf(f, "%s: ", kind);
	put_escaped(f, s);
	fputc('\n', f);
}

/* Every text of the figure, one "kind: text" line each, for search and screen readers. */
static void write_desc(FILE *f, const struct imufreq_plot *p)
{
	fputs("<desc>\n", f);
	put_line(f, "title", p->title);
	for (size_t i = 0; i < p->n_panels; i++) {
		const struct panel *pn = &p->panels[i];
		fprintf(f, "panel: %zu\n", i + 1);
		put_line(f, "x axis", pn->xlabel);
		put_line(f, "y axis", pn->ylabel);
		if (pn->img)
			put_line(f, "colour bar", pn->img->cbar_label);
		for (size_t k = 0; k < pn->n_series; k++)
			put_line(f, "legend", pn->series[k].label);
		for (size_t k = 0; k < pn->n_events; k++)
			put_line(f, "event", pn->events[k].label);
		for (size_t k = 0; k < pn->n_spans; k++) {
			const struct span *sp = &pn->spans[k];
			fprintf(f, "shaded: %.6g to %.6g", sp->x0, sp->x1);
			if (sp->label) {
				fputc(' ', f);
				put_escaped(f, sp->label);
			}
			fputc('\n', f);
		}
		for (size_t k = 0; k < pn->n_notes; k++)
			put_line(f, "note", pn->notes[k].text);
	}
	fputs("</desc>\n", f);
}

/* The buffered SVG to k->f with the figure's <desc> just before the closing tag. */
static void flush_svg(struct sink *k, const struct imufreq_plot *p)
{
	static const char close_tag[] = "</svg>";
	size_t at = k->len;
	for (size_t i = k->len; i >= sizeof close_tag - 1; i--)
		if (memcmp(k->buf + i - (sizeof close_tag - 1), close_tag, sizeof close_tag - 1) == 0) {
			at = i - (sizeof close_tag - 1);
			break;
		}
	errno = 0;
	if (fwrite(k->buf, 1, at, k->f) != at)
		goto fail;
	write_desc(k->f, p);
	if (fwrite(k->buf + at, 1, k->len - at, k->f) != k->len - at || ferror(k->f))
		goto fail;
	return;
fail:
	k->failed = 1;
	k->errnum = errno ? errno : EIO;
}

int imufreq_plot_write_stream(const struct imufreq_plot *p, FILE *f,
                              enum imufreq_plot_format fmt, struct imufreq_error *err)
{
	struct layout L;
	int rc = compute_layout(p, &L, err);
	if (rc)
		return rc;
	struct sink k = {f, 0, 0, fmt == IMUFREQ_PLOT_SVG, NULL, 0, 0};
	cairo_surface_t *sf;
	if (fmt == IMUFREQ_PLOT_SVG)
		sf = cairo_svg_surface_create_for_stream(sink_write, &k, p->width, p->height);
	else if (fmt == IMUFREQ_PLOT_PDF)
		sf = cairo_pdf_surface_create_for_stream(sink_write, &k, p->width, p->height);
	else
		sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, p->width, p->height);
	if (cairo_surface_status(sf) != CAIRO_STATUS_SUCCESS) {
		cairo_surface_destroy(sf);
		free(k.buf);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "plot: cannot create a %dx%d surface",
		                         p->width, p->height);
	}
	cairo_t *cr = cairo_create(sf);
	rc = draw(cr, p, &L);
	cairo_status_t cst = cairo_status(cr);
	cairo_destroy(cr);
	if (rc == IMUFREQ_OK && cst == CAIRO_STATUS_SUCCESS) {
		if (fmt != IMUFREQ_PLOT_PNG) {
			cairo_surface_finish(sf);
			cst = cairo_surface_status(sf);
		} else {
			cst = cairo_surface_write_to_png_stream(sf, sink_write, &k);
		}
	}
	cairo_surface_destroy(sf);
	if (k.mem && !k.failed && rc == IMUFREQ_OK && cst == CAIRO_STATUS_SUCCESS)
		flush_svg(&k, p);
	free(k.buf);
	if (k.failed)
		return imufreq_error_set(err, IMUFREQ_EIO, "plot: write failed: %s",
		                         strerror(k.errnum ? k.errnum : EIO));
	if (rc || cst != CAIRO_STATUS_SUCCESS)
		return imufreq_error_set(err, rc ? rc : IMUFREQ_ENOMEM, "plot: cairo: %s",
		                         cairo_status_to_string(cst));
	return IMUFREQ_OK;
}

void imufreq_plot_release_caches(void)
{
	cairo_debug_reset_static_data();
#if IMUFREQ_HAVE_FONTCONFIG
	FcFini();
#endif
}

#else /* !IMUFREQ_HAVE_CAIRO */

void imufreq_plot_release_caches(void)
{
}

int imufreq_plot_write_stream(const struct imufreq_plot *p, FILE *f,
                              enum imufreq_plot_format fmt, struct imufreq_error *err)
{
	(void)p;
	(void)f;
	(void)fmt;
	return imufreq_error_set(err, IMUFREQ_EINVAL, "plot: imufreq was built without cairo");
}

#endif

int imufreq_plot_write(const struct imufreq_plot *p, const char *path,
                       struct imufreq_error *err)
{
	enum imufreq_plot_format fmt = IMUFREQ_PLOT_PNG;
	int rc;
	if (strcmp(path, "-") != 0 && (rc = imufreq_plot_format_from_path(path, &fmt, err)))
		return rc;
	struct imufreq_outfile *of;
	if ((rc = imufreq_outfile_open(&of, path, err)))
		return rc;
	rc = imufreq_plot_write_stream(p, imufreq_outfile_stream(of), fmt, err);
	if (rc) {
		imufreq_outfile_abort(of);
		return imufreq_error_prefix(err, "%s: ", path);
	}
	return imufreq_outfile_commit(of, err);
}
