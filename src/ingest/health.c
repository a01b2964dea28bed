/*
 * health.c: dead, stuck, constant and saturated sensors (imufreq/health.h). The whole log
 * is scanned once per channel for its extremes; the median and spread of a gyro come from
 * an even subsample (at most SUBSAMPLE_MAX samples), which is plenty for a criterion that
 * asks whether almost all of a log sits at one value, and keeps the check a few
 * milliseconds on a one-hour 1 kHz log.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>
#include <gsl/gsl_statistics_double.h>

#include "imufreq/health.h"
#include "imufreq/log.h"

#define G0 9.80665            /* standard gravity, m/s^2 */
#define MAD_TO_SIGMA 1.4826   /* MAD of a normal distribution x this = its sigma */
#define SUBSAMPLE_MAX 20000
#define R2D (180.0 / M_PI)

static int is_gyro(int ch)
{
	return ch >= IMUFREQ_CH_GX && ch <= IMUFREQ_CH_GZ;
}

/* A value as the message shows it: gyros in deg/s (what loggers and users use). */
static void show(char *out, size_t size, int ch, double v)
{
	if (is_gyro(ch))
		snprintf(out, size, "%.3g deg/s", v * R2D);
	else
		snprintf(out, size, "%.6g %s", v, imufreq_channel_unit((enum imufreq_channel)ch));
}

static struct imufreq_health_finding *add(struct imufreq_health *h, int ch,
                                          enum imufreq_health_problem p, double value,
                                          double spread, double fraction)
{
	if (h->n == IMUFREQ_HEALTH_MAX_FINDINGS)
		return NULL;
	struct imufreq_health_finding *f = &h->finding[h->n++];
	memset(f, 0, sizeof *f);
	f->channel = (enum imufreq_channel)ch;
	f->problem = p;
	f->value_si = value;
	f->spread_si = spread;
	f->fraction = fraction;
	return f;
}

/* Median and robust spread of the finite samples of x, from an even subsample. */
static int median_spread(const double *x, size_t n, double *work, double *med,
                         double *spread)
{
	size_t step = n / SUBSAMPLE_MAX + 1, m = 0;
	for (size_t i = 0; i < n; i += step)
		if (isfinite(x[i]))
			work[m++] = x[i];
	if (!m)
		return 0;
	*med = gsl_stats_median(work, 1, m);
	for (size_t i = 0; i < m; i++)
		work[i] = fabs(work[i] - *med);
	*spread = MAD_TO_SIGMA * gsl_stats_median(work, 1, m);
	return 1;
}

/*
 * "gx (column \"gyro_roll\")": the column to mend or delete. Not after --axes/--mount
 * (meta sensor_to_body), where a body channel mixes several columns.
 */
static void channel_label(const struct imufreq_series *s, int ch, char *out, size_t size)
{
	const char *nm = imufreq_channel_name((enum imufreq_channel)ch);
	const struct imufreq_channel_info *inf = imufreq_series_info(s, (enum imufreq_channel)ch);
	int rotated = 0;
	for (size_t i = 0; i < imufreq_series_meta_count(s); i++)
		rotated |= strcmp(imufreq_series_meta_key(s, i), "sensor_to_body") == 0;
	if (inf && inf->column && inf->column[0] && strcmp(inf->column, nm) != 0 && !rotated)
		snprintf(out, size, "%s (column \"%s\")", nm, inf->column);
	else
		snprintf(out, size, "%s", nm);
}

/* One channel: constant, then saturated, then (gyros) stuck. */
static void check_channel(const struct imufreq_series *s, int ch, double *work,
                          struct imufreq_health *h)
{
	size_t n = imufreq_series_rows(s), finite = 0;
	const double *x = imufreq_series_data(s, (enum imufreq_channel)ch);
	double mn = INFINITY, mx = -INFINITY;
	/* Plain comparisons, not fmin/fmax: the values are finite here, and the calls cost
	 * 30 ms over the nine channels of a one-hour 1 kHz log. */
	for (size_t i = 0; i < n; i++)
		if (isfinite(x[i])) {
			finite++;
			if (x[i] < mn)
				mn = x[i];
			if (x[i] > mx)
				mx = x[i];
		}
	if (finite < IMUFREQ_HEALTH_MIN_SAMPLES)
		return;
	char name[96], v[48], w[48]; /* a long column name is cut */
	channel_label(s, ch, name, sizeof name);
	struct imufreq_health_finding *f;
	if (mn == mx && mn == 0 && ch <= IMUFREQ_CH_GZ)
		return; /* an ideal simulation of a flight without roll or yaw: see zero_gyros */
	if (mn == mx) {
		show(v, sizeof v, ch, mn);
		if ((f = add(h, ch, IMUFREQ_HEALTH_CONSTANT, mn, 0, 1)))
			snprintf(f->text, sizeof f->text, "%s: constant %s for the whole log (all %zu "
			         "samples; a live sensor has noise)", name, v, finite);
		return;
	}
	const struct imufreq_channel_info *inf = imufreq_series_info(s, (enum imufreq_channel)ch);
	double sat = inf ? (double)inf->n_saturated / (double)finite : 0;
	if (sat >= IMUFREQ_HEALTH_SATURATED_FRACTION) {
		show(v, sizeof v, ch, inf->saturation_value);
		if ((f = add(h, ch, IMUFREQ_HEALTH_SATURATED, inf->saturation_value, 0, sat)))
			snprintf(f->text, sizeof f->text, "%s: at its rail %s for %.0f %% of the log "
			         "(saturated: it shows nothing but the rail)", name, v, 100 * sat);
		return;
	}
	double med, spread;
	if (!is_gyro(ch) || !median_spread(x, n, work, &med, &spread))
		return;
	if (fabs(med) > IMUFREQ_HEALTH_STUCK_MIN_RAD_S &&
	    spread < IMUFREQ_HEALTH_STUCK_SPREAD_RAD_S) {
		show(v, sizeof v, ch, med);
		show(w, sizeof w, ch, spread);
		if ((f = add(h, ch, IMUFREQ_HEALTH_STUCK, med, spread, 1)))
			snprintf(f->text, sizeof f->text, "%s: constant %s (spread %s) for the whole "
			         "log, also on the pad, where a live gyro reads about 0: stuck", name,
			         v, w);
	}
}

/*
 * An axis of the accelerometer or gyro triple at exactly 0 for the whole log is what an
 * ideal (noise-free) simulation of a flight without roll or yaw writes, so alone it is not
 * a finding (imufreq_log_check() warns "constant at 0"). Three gyros at exactly 0 are:
 * every flight pitches over in its gravity turn.
 */
static void check_zero_gyros(const struct imufreq_series *s, struct imufreq_health *h)
{
	size_t n = imufreq_series_rows(s);
	for (int ch = IMUFREQ_CH_GX; ch <= IMUFREQ_CH_GZ; ch++) {
		if (!imufreq_series_has(s, (enum imufreq_channel)ch))
			return;
		const double *x = imufreq_series_data(s, (enum imufreq_channel)ch);
		size_t finite = 0;
		for (size_t i = 0; i < n; i++) {
			if (isfinite(x[i]) && x[i] != 0)
				return;
			finite += isfinite(x[i]);
		}
		if (finite < IMUFREQ_HEALTH_MIN_SAMPLES)
			return;
	}
	struct imufreq_health_finding *f = add(h, IMUFREQ_CH_GX, IMUFREQ_HEALTH_CONSTANT, 0, 0, 1);
	if (f)
		snprintf(f->text, sizeof f->text, "gx, gy, gz: exactly 0 deg/s for the whole log, "
		         "not even the pitch-over of the gravity turn: dead or not logged");
}

/* The accelerometer triple: 1 g on the pad, more in boost. */
static void check_gravity(const struct imufreq_series *s, struct imufreq_health *h)
{
	for (int ch = IMUFREQ_CH_AX; ch <= IMUFREQ_CH_AZ; ch++) {
		if (!imufreq_series_has(s, (enum imufreq_channel)ch))
			return;
		for (size_t k = 0; k < h->n; k++)
			if (h->finding[k].channel == (enum imufreq_channel)ch)
				return; /* already named dead */
	}
	const double *x = imufreq_series_data(s, IMUFREQ_CH_AX),
	             *y = imufreq_series_data(s, IMUFREQ_CH_AY),
	             *z = imufreq_series_data(s, IMUFREQ_CH_AZ);
	size_t n = imufreq_series_rows(s), finite = 0;
	double top = 0;
	for (size_t i = 0; i < n; i++) {
		double m = sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
		if (isfinite(m)) {
			finite++;
			if (m > top)
				top = m;
		}
	}
	if (finite < IMUFREQ_HEALTH_MIN_SAMPLES || top >= IMUFREQ_HEALTH_GRAVITY_FRACTION * G0)
		return;
	struct imufreq_health_finding *f = add(h, IMUFREQ_CH_AX, IMUFREQ_HEALTH_NO_GRAVITY, top,
	                                       0, 1);
	char lx[96], ly[96], lz[96];
	channel_label(s, IMUFREQ_CH_AX, lx, sizeof lx);
	channel_label(s, IMUFREQ_CH_AY, ly, sizeof ly);
	channel_label(s, IMUFREQ_CH_AZ, lz, sizeof lz);
	if (f)
		snprintf(f->text, sizeof f->text, "%.60s, %.60s, %.60s: |a| at most %.3g m/s^2 (%.3g "
		         "g) for the whole log, where a live accelerometer reads 1 g on the pad and "
		         "more in boost: dead", lx, ly, lz, top, top / G0);
}

int imufreq_health_check(const struct imufreq_series *s, unsigned flags,
                         struct imufreq_health *h, struct imufreq_error *err)
{
	static const int channels[] = {IMUFREQ_CH_AX, IMUFREQ_CH_AY, IMUFREQ_CH_AZ,
	                               IMUFREQ_CH_GX, IMUFREQ_CH_GY, IMUFREQ_CH_GZ,
	                               IMUFREQ_CH_ACCEL_HIGH, IMUFREQ_CH_PRESSURE,
	                               IMUFREQ_CH_BARO_ALT};
	memset(h, 0, sizeof *h);
	size_t n = imufreq_series_rows(s);
	double *work = malloc((n < SUBSAMPLE_MAX ? n : SUBSAMPLE_MAX) * sizeof *work + 1);
	if (!work)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	for (size_t i = 0; i < sizeof channels / sizeof channels[0]; i++)
		if (imufreq_series_has(s, (enum imufreq_channel)channels[i]) &&
		    !((flags & IMUFREQ_HEALTH_NO_BARO) && (channels[i] == IMUFREQ_CH_PRESSURE ||
		                                           channels[i] == IMUFREQ_CH_BARO_ALT)))
			check_channel(s, channels[i], work, h);
	check_zero_gyros(s, h);
	check_gravity(s, h);
	free(work);
	return IMUFREQ_OK;
}

static int refuse(const struct imufreq_series *s, const struct imufreq_health *h,
                  struct imufreq_error *err);

int imufreq_health_require(const struct imufreq_series *s, unsigned flags,
                           struct imufreq_error *err)
{
	struct imufreq_health h;
	int rc = imufreq_health_check(s, flags, &h, err);
	return rc || h.n == 0 ? rc : refuse(s, &h, err);
}

int imufreq_health_explain(const struct imufreq_series *s, unsigned flags, int rc,
                           struct imufreq_error *err)
{
	struct imufreq_health h;
	if (rc == IMUFREQ_OK || rc == IMUFREQ_ENOMEM || imufreq_health_check(s, flags, &h, NULL))
		return rc;
	for (size_t k = 0; k < h.n; k++)
		if (h.finding[k].problem != IMUFREQ_HEALTH_CONSTANT)
			return refuse(s, &h, err);
	return rc;
}

/*
 * What to do: the analysis can do without the barometer (analyze --no-baro), not
 * without the accelerometers and gyros; a dead high-range accelerometer is replaced by
 * nothing better than its column deleted.
 */
static void remedy(const struct imufreq_health *h, char *out, size_t size)
{
	int imu = 0, baro = 0, high = 0;
	for (size_t k = 0; k < h->n; k++) {
		int ch = (int)h->finding[k].channel;
		imu |= ch <= IMUFREQ_CH_GZ;
		baro |= ch == IMUFREQ_CH_PRESSURE || ch == IMUFREQ_CH_BARO_ALT;
		high |= ch == IMUFREQ_CH_ACCEL_HIGH;
	}
	snprintf(out, size, "%s%s%s%s%s", imu ? "the analysis needs live accelerometers and "
	         "gyros: mend the log" : "", imu && (baro || high) ? "; " : "",
	         baro ? "leave the barometer out with --no-baro (analyze)" : "",
	         baro && high ? "; " : "",
	         high ? "delete the high-range accelerometer's column" : "");
}

/* One message: the file, every finding, what to do. */
static int refuse(const struct imufreq_series *s, const struct imufreq_health *h,
                  struct imufreq_error *err)
{
	char todo[256];
	remedy(h, todo, sizeof todo);
	char msg[IMUFREQ_ERROR_MSG_MAX];
	size_t len = 0;
	for (size_t k = 0; k < h->n && len < sizeof msg; k++) {
		int w = snprintf(msg + len, sizeof msg - len, "%s%s", k ? "; " : "",
		                 h->finding[k].text);
		if (w > 0)
			len += (size_t)w;
	}
	return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: dead sensor%s, the analysis would be "
	                         "nonsense: %s; %s", imufreq_series_source(s), h->n > 1 ? "s" : "",
	                         msg, todo);
}
