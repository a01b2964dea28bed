/*
 * imufreq/logwrite.h: write a series as imufreq's own CSV log.
 *
 * The CSV has one header row and one row per sample, comma-separated, '\n' line ends,
 * no comments and no quoting. Columns, in this order, each present only when the series
 * has the channel (time always):
 *
 *   time_s, ax_mps2, ay_mps2, az_mps2, gx_dps, gy_dps, gz_dps, pressure_pa,
 *   accel_high_mps2, baro_alt_m, temp_k, mx_t, my_t, mz_t, vn_mps, ve_mps, vd_mps, state
 *
 * Units are the suffixes: s, m/s^2, deg/s (the only column not in the series' SI unit:
 * angular rate is written in deg/s, as loggers do), Pa, m, K, T, m/s; state is the
 * logger's code as logged. A missing sample (NaN) is an empty field; +-Inf is written as
 * "inf"/"-inf".
 *
 * Numbers round-trip: every value is printed with the fewest significant digits (15 or
 * 17) that strtod() reads back to the same double, so reading the file back gives the
 * same series bit for bit. For gyro columns the value written is a deg/s number d chosen
 * so that d * IMUFREQ_DEG_TO_RAD (one multiplication, as the CSV reader converts) is
 * exactly the stored rad/s value whenever such a d exists (always, when the series was
 * itself read from a deg/s column); otherwise the nearest d. Zero keeps its sign (0, -0);
 * a rate beyond +-DBL_MAX pi/180 rad/s has no deg/s image and is written as inf/-inf.
 */
#ifndef IMUFREQ_LOGWRITE_H
#define IMUFREQ_LOGWRITE_H

#include "imufreq/visibility.h"

#include <stdio.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

/* deg/s -> rad/s as readers convert it: rad = deg * IMUFREQ_DEG_TO_RAD (one rounding). */
#define IMUFREQ_DEG_TO_RAD (3.14159265358979323846 / 180.0)

/*
 * The CSV column name imufreq writes for ch ("ax_mps2", "gx_dps", "state"...), or NULL
 * for IMUFREQ_CH_COUNT and out-of-range values. The time column is "time_s".
 */
IMUFREQ_API const char *imufreq_log_csv_column(enum imufreq_channel ch);

/*
 * Write s to fp as described above. The stream is not closed; write errors (full disk)
 * are reported as IMUFREQ_EIO when the caller's own flush/commit reports them too.
 */
IMUFREQ_API int imufreq_log_write_csv(FILE *fp, const struct imufreq_series *s, struct imufreq_error *err);

/*
 * Format one double as the CSV writer does into buf (size >= 32): shortest of %.15g /
 * %.17g that reads back exactly; "" for NaN. Returns the length.
 */
IMUFREQ_API int imufreq_log_format_double(char *buf, size_t size, double v);

#endif
