/*
 * logwrite.c: imufreq's own CSV writer (see imufreq/logwrite.h for the format).
 *
 * Round-trip printing: %.17g always reads back to the same double (IEEE 754 binary64
 * needs at most 17 significant digits), but most values written by loggers have a short
 * form. We try %.15g first and keep it when strtod gives the same bits, else %.17g.
 * (%.16g would sometimes save one digit; two attempts keep the writer fast.)
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imufreq/logwrite.h"

/* Column order of the file: the contract puts pressure right after the gyro columns. */
static const enum imufreq_channel csv_order[IMUFREQ_CH_COUNT] = {
	IMUFREQ_CH_AX, IMUFREQ_CH_AY, IMUFREQ_CH_AZ, IMUFREQ_CH_GX, IMUFREQ_CH_GY,
	IMUFREQ_CH_GZ, IMUFREQ_CH_PRESSURE, IMUFREQ_CH_ACCEL_HIGH, IMUFREQ_CH_BARO_ALT,
	IMUFREQ_CH_TEMP, IMUFREQ_CH_MX, IMUFREQ_CH_MY, IMUFREQ_CH_MZ, IMUFREQ_CH_VN,
	IMUFREQ_CH_VE, IMUFREQ_CH_VD, IMUFREQ_CH_STATE,
};

static const char *const csv_names[IMUFREQ_CH_COUNT] = {
	[IMUFREQ_CH_AX] = "ax_mps2",
	[IMUFREQ_CH_AY] = "ay_mps2",
	[IMUFREQ_CH_AZ] = "az_mps2",
	[IMUFREQ_CH_GX] = "gx_dps",
	[IMUFREQ_CH_GY] = "gy_dps",
	[IMUFREQ_CH_GZ] = "gz_dps",
	[IMUFREQ_CH_ACCEL_HIGH] = "accel_high_mps2",
	[IMUFREQ_CH_PRESSURE] = "pressure_pa",
	[IMUFREQ_CH_BARO_ALT] = "baro_alt_m",
	[IMUFREQ_CH_TEMP] = "temp_k",
	[IMUFREQ_CH_MX] = "mx_t",
	[IMUFREQ_CH_MY] = "my_t",
	[IMUFREQ_CH_MZ] = "mz_t",
	[IMUFREQ_CH_VN] = "vn_mps",
	[IMUFREQ_CH_VE] = "ve_mps",
	[IMUFREQ_CH_VD] = "vd_mps",
	[IMUFREQ_CH_STATE] = "state",
};

const char *imufreq_log_csv_column(enum imufreq_channel ch)
{
	return (unsigned)ch < IMUFREQ_CH_COUNT ? csv_names[ch] : NULL;
}

static int same_bits(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

int imufreq_log_format_double(char *buf, size_t size, double v)
{
	if (isnan(v)) {
		if (size)
			buf[0] = '\0';
		return 0;
	}
	if (isinf(v))
		return snprintf(buf, size, "%s", v > 0 ? "inf" : "-inf");
	int n = snprintf(buf, size, "%.15g", v);
	if (n > 0 && (size_t)n < size && same_bits(strtod(buf, NULL), v))
		return n;
	return snprintf(buf, size, "%.17g", v);
}

/*
 * The deg/s number to write for a rad/s value x: the d near x/K with d*K == x exactly,
 * preferring one with a 15-digit form. The images of consecutive doubles d under d*K
 * are spaced 0.5 to 1.1 ulp(x) apart, so a match, when one exists, lies within a few
 * ulps of x/K.
 */
static double rad_to_written_deg(double x)
{
	/* Zero (either sign) is written as itself: searching round it would pick the
	 * smallest subnormal, whose product with K underflows to the same zero. */
	if (!isfinite(x) || x == 0.0)
		return x / IMUFREQ_DEG_TO_RAD;
	double d0 = x / IMUFREQ_DEG_TO_RAD;
	/* |x| > DBL_MAX K has no deg/s image (written as +-inf); and the search below must
	 * not step onto inf, where nextafter stands still. */
	if (!isfinite(d0))
		return d0;
	double best = d0;
	int found = 0;
	double lo = d0, hi = d0;
	for (int i = 0; i < 3; i++) {
		lo = nextafter(lo, -HUGE_VAL);
		hi = nextafter(hi, HUGE_VAL);
	}
	for (double d = lo; d <= hi && isfinite(d); d = nextafter(d, HUGE_VAL)) {
		if (!same_bits(d * IMUFREQ_DEG_TO_RAD, x))
			continue;
		char b[40];
		snprintf(b, sizeof b, "%.15g", d);
		if (same_bits(strtod(b, NULL), d))
			return d;
		if (!found) {
			best = d;
			found = 1;
		}
	}
	return best;
}

int imufreq_log_write_csv(FILE *fp, const struct imufreq_series *s, struct imufreq_error *err)
{
	const char *src = imufreq_series_source(s);
	const double *col[IMUFREQ_CH_COUNT];
	const double *deg[IMUFREQ_CH_COUNT]; /* a gyro channel's deg/s source values, or NULL */
	int is_gyro[IMUFREQ_CH_COUNT];
	size_t nc = 0;
	if (fputs("time_s", fp) == EOF)
		goto io;
	for (size_t k = 0; k < IMUFREQ_CH_COUNT; k++) {
		enum imufreq_channel ch = csv_order[k];
		if (!imufreq_series_has(s, ch))
			continue;
		if (fprintf(fp, ",%s", csv_names[ch]) < 0)
			goto io;
		col[nc] = imufreq_series_data(s, ch);
		is_gyro[nc] = ch == IMUFREQ_CH_GX || ch == IMUFREQ_CH_GY || ch == IMUFREQ_CH_GZ;
		deg[nc] = is_gyro[nc] && imufreq_series_source_scale(s, ch) == IMUFREQ_DEG_TO_RAD
		                  ? imufreq_series_source_values(s, ch)
		                  : NULL;
		nc++;
	}
	if (fputc('\n', fp) == EOF)
		goto io;
	const double *t = imufreq_series_time(s);
	size_t rows = imufreq_series_rows(s);
	char line[40 * (IMUFREQ_CH_COUNT + 1) + 2];
	for (size_t i = 0; i < rows; i++) {
		size_t len = (size_t)imufreq_log_format_double(line, 40, t[i]);
		for (size_t c = 0; c < nc; c++) {
			double v = col[c][i];
			if (deg[c] && same_bits(deg[c][i] * IMUFREQ_DEG_TO_RAD + -0.0, v))
				v = deg[c][i]; /* the source's own number */
			else if (is_gyro[c])
				v = rad_to_written_deg(v);
			line[len++] = ',';
			len += (size_t)imufreq_log_format_double(line + len, 40, v);
		}
		line[len++] = '\n';
		if (fwrite(line, 1, len, fp) != len)
			goto io;
	}
	if (fflush(fp) != 0 || ferror(fp))
		goto io;
	return IMUFREQ_OK;
io:
	return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot write CSV: %s", src,
	                         strerror(errno));
}
