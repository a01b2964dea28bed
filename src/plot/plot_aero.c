/* plot_aero.c: the figure of `imufreq aero` (imufreq/plot.h, imufreq_plot_aero). */
#include <stdlib.h>
#include <string.h>

#include "imufreq/aero.h"
#include "imufreq/plot.h"

enum {
	AERO_PANELS = 6,       /* drag, CN_alpha, Cm_alpha, Cl_p, CN_q + CN_ad, Cm_q + Cm_ad */
	AERO_FIG_WIDTH = 1000, /* pixels (points for SVG) */
	AERO_FIG_HEIGHT = 1500,
};
#define COLOR_POWER_OFF 0x1f77b4
#define COLOR_POWER_ON 0xd62728

/* The panels' curves: y[k * n + i] for panel k, plus the power-on drag y2. */
static void curves(const struct imufreq_aero_run_result *r, double *x, double *y, double *y2)
{
	size_t n = r->n;
	for (size_t i = 0; i < n; i++) {
		const struct imufreq_aero_result *o = &r->rows[i];
		x[i] = o->mach;
		y[0 * n + i] = o->ca_off;
		y2[i] = o->ca_on;
		y[1 * n + i] = o->cn_alpha;
		y[2 * n + i] = -o->cn_alpha * (o->x_cp_m - o->x_ref_m) / o->l_ref_m;
		y[3 * n + i] = o->cl_p;
		y[4 * n + i] = o->cn_q + o->cn_alphadot;
		y[5 * n + i] = o->cm_q + o->cm_alphadot;
	}
}

static int panels(struct imufreq_plot *p, const double *x, const double *y, const double *y2,
                  size_t n, struct imufreq_error *err)
{
	static const char *const ylab[AERO_PANELS] = {
		"axial force coefficient CA (1)", "CN_alpha (1/rad)", "Cm_alpha (1/rad)",
		"Cl_p (per rad of p l/2V)", "CN_q + CN_alphadot (per rad of q l/2V)",
		"Cm_q + Cm_alphadot (per rad of q l/2V)"};
	int rc;
	for (size_t k = 0; k < AERO_PANELS; k++) {
		struct imufreq_plot_axes ax;
		imufreq_plot_axes_init(&ax);
		ax.xlabel = k == AERO_PANELS - 1 ? "Mach number (1)" : NULL;
		ax.ylabel = ylab[k];
		ax.legend = k == 0;
		size_t idx;
		if ((rc = imufreq_plot_panel_add(p, &ax, &idx, err)))
			return rc;
		struct imufreq_plot_style st;
		imufreq_plot_style_init(&st, COLOR_POWER_OFF, k == 0 ? "power off" : NULL);
		if ((rc = imufreq_plot_series(p, idx, x, y + k * n, n, NULL, NULL, &st, err)))
			return rc;
		if (k == 0) {
			imufreq_plot_style_init(&st, COLOR_POWER_ON, "power on");
			st.dashed = 1;
			if ((rc = imufreq_plot_series(p, idx, x, y2, n, NULL, NULL, &st, err)))
				return rc;
		}
	}
	return IMUFREQ_OK;
}

int imufreq_plot_aero(const struct imufreq_aero_run_result *r, const char *name,
                      const char *path, struct imufreq_error *err)
{
	int rc = IMUFREQ_ENOMEM;
	size_t n = r->n;
	struct imufreq_plot *p = NULL;
	double *x = malloc(n * sizeof *x), *y = malloc(AERO_PANELS * n * sizeof *y);
	double *y2 = malloc(n * sizeof *y2);
	if (!x || !y || !y2) {
		imufreq_error_set(err, rc, "out of memory");
		goto out;
	}
	curves(r, x, y, y2);
	char title[256];
	const char *base = strrchr(name, '/');
	snprintf(title, sizeof title, "%s: aerodynamic coefficients (moments about x = %.4g m)",
	         base ? base + 1 : name, r->rows[0].x_ref_m);
	if ((rc = imufreq_plot_alloc(&p, AERO_FIG_WIDTH, AERO_FIG_HEIGHT, title, err)) ||
	    (rc = panels(p, x, y, y2, n, err)))
		goto out;
	rc = imufreq_plot_write(p, path, err);
out:
	imufreq_plot_free(p);
	free(x);
	free(y);
	free(y2);
	return rc;
}
