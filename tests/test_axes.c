/*
 * test_axes.c: the sensor-to-body rotation finder (imufreq/axes.h) on a piecewise
 * flight: 2 s still on a vertical rail (f = g up body +x), 1.5 s of boost at 5 g along
 * body +x, then coast. The log is what a board turned by a known rotation reads; the
 * finder must return that rotation's body x (the roll about it is not in the data).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/axes.h"
#include "imufreq/series.h"
#include "tap.h"

#define G0 9.80665

/* body = rows * sensor; the log holds sensor = rows^T body. */
static struct imufreq_series *flight(double rows[3][3], double pad_f, double boost_g)
{
	struct imufreq_series *s = imufreq_series_alloc("synthetic");
	static const enum imufreq_channel ch[6] = {IMUFREQ_CH_AX, IMUFREQ_CH_AY, IMUFREQ_CH_AZ,
	                                           IMUFREQ_CH_GX, IMUFREQ_CH_GY, IMUFREQ_CH_GZ};
	for (int k = 0; k < 6; k++)
		if (imufreq_series_add_channel(s, ch[k], NULL, NULL, NULL))
			return NULL;
	for (int i = 0; i < 1200; i++) {
		double t = i * 0.005, b[3] = {0, 0, 0};
		if (t < 2)
			b[0] = pad_f;
		else if (t < 3.5)
			b[0] = boost_g * G0 + (t - 2); /* varying: a constant reads as clipped */
		else
			b[0] = -0.5;
		double v[6] = {0, 0, 0, 0, 0, 0};
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 3; k++)
				v[j] += rows[k][j] * b[k];
		if (imufreq_series_push(s, t, v, NULL))
			return NULL;
	}
	return s;
}

static void check(const char *name, double rows[3][3], int applied, const char *perm)
{
	struct imufreq_series *s = flight(rows, G0, 5);
	struct imufreq_axes ax;
	struct imufreq_error e = {0};
	int rc = imufreq_axes_find(s, &ax, &e);
	tap_ok(rc == 0, "%s: found (%s)", name, rc ? e.msg : ax.sentence);
	tap_ok(ax.applied == applied, "%s: applied %d", name, ax.applied);
	tap_ok(strcmp(ax.perm, perm) == 0, "%s: nearest permutation %s, want %s", name, ax.perm,
	       perm);
	/* r's first row is body x in the log's frame: rows' first row */
	double d = 0;
	for (int j = 0; j < 3; j++)
		d += ax.r[0][j] * rows[0][j];
	tap_ok(acos(fmin(1.0, d)) * 180 / M_PI < 0.01, "%s: body x within 0.01 deg", name);
	imufreq_series_free(s);
}

int main(void)
{
	static double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
	static double cats[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
	static double upside[3][3] = {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
	double c = cos(2 * M_PI / 180), sn = sin(2 * M_PI / 180);
	double tilt[3][3] = {{c, 0, -sn}, {0, 1, 0}, {sn, 0, c}};
	check("right axes", id, 0, "x=+x,y=+y,z=+z");
	check("CATS", cats, 1, "x=-y,y=+x,z=+z");
	check("upside-down", upside, 1, "x=-x,y=-y,z=+z");
	check("2 deg tilt", tilt, 1, "x=+x,y=+y,z=+z");
	/* a CATS board turned to match: the finder keeps its y and z */
	struct imufreq_series *s = flight(cats, G0, 5);
	struct imufreq_axes ax;
	struct imufreq_error e = {0};
	imufreq_axes_find(s, &ax, &e);
	tap_ok(fabs(ax.r[1][0] - 1) < 1e-9 && fabs(ax.r[2][2] - 1) < 1e-9,
	       "CATS: body y = sensor x, z = z (least turn)");
	imufreq_series_free(s);
	/* pad along -y, boost along +x: the data cannot decide, and the message says so */
	static double pad_y[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
	s = flight(pad_y, G0, 5);
	double *ay = imufreq_series_data_mut(s, IMUFREQ_CH_AY), *axv =
	        imufreq_series_data_mut(s, IMUFREQ_CH_AX);
	for (size_t i = 0; i < 400; i++) {
		ay[i] = -G0;
		axv[i] = 0;
	}
	int rc = imufreq_axes_find(s, &ax, &e);
	tap_ok(rc == IMUFREQ_ENODATA && strstr(e.msg, "cannot decide") && strstr(e.msg, "give --"),
	       "pad and boost disagree: refused (%s)", rc ? e.msg : "accepted");
	imufreq_series_free(s);
	/* 1.5 g is no lift-off (events.h: 20 m/s^2 above the pad): nothing to decide from,
	 * the axes are kept (and prepare refuses the log for its missing lift-off) */
	s = flight(cats, G0, 1.5);
	rc = imufreq_axes_find(s, &ax, &e);
	tap_ok(rc == 0 && !ax.applied, "no lift-off, pad along -y: kept (%s)",
	       rc ? e.msg : ax.sentence);
	imufreq_series_free(s);
	s = flight(id, G0, 1.5);
	rc = imufreq_axes_find(s, &ax, &e);
	tap_ok(rc == 0 && !ax.applied, "no boost, pad along +x: kept (%s)", ax.sentence);
	imufreq_series_free(s);
	return tap_done();
}
