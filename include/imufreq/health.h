/*
 * imufreq/health.h: is each sensor of a log alive? A dead, stuck, constant or always
 * saturated channel makes every angle and frequency computed from it nonsense, so
 * analyze and compare refuse such a log (imufreq_analyze_run() calls
 * imufreq_health_require()) with a message naming the channel and what it showed.
 *
 * The physics used: a live sensor has noise, so a channel identical for the whole log
 * is dead (exactly 0 excepted for one or two axes of the accelerometer or gyro triple:
 * an ideal simulation of a flight without roll or yaw writes that); a gyro reads about 0
 * on the pad (its bias) and changes in flight, so one that
 * sits far from 0 with almost no spread for the whole log is stuck; an accelerometer
 * reads 1 g on the pad and more in boost, so a triple that never reaches half a g is
 * dead; a channel at its rail for most of the log shows nothing but the rail.
 *
 * Channels looked at: the accelerometer and gyro triples, the high-range accelerometer,
 * the pressure and the barometric altitude (what analyze uses), in body axes as read.
 */
#ifndef IMUFREQ_HEALTH_H
#define IMUFREQ_HEALTH_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

/* A gyro whose median is farther than this from 0 (rad/s; 5 deg/s, above the zero-rate
 * offset of the MEMS gyros flown) ... */
#define IMUFREQ_HEALTH_STUCK_MIN_RAD_S (5.0 * 0.017453292519943295)
/* ... with a robust spread (1.4826 x the median absolute deviation) below this (rad/s;
 * 0.5 deg/s, less than the vibration of any boost) for the whole log is stuck. */
#define IMUFREQ_HEALTH_STUCK_SPREAD_RAD_S (0.5 * 0.017453292519943295)
/* An accelerometer triple whose largest magnitude stays below this fraction of 1 g. */
#define IMUFREQ_HEALTH_GRAVITY_FRACTION 0.5
/* A channel saturated (imufreq_channel_info.n_saturated) for at least this fraction of its
 * samples. */
#define IMUFREQ_HEALTH_SATURATED_FRACTION 0.9
/* Fewer finite samples than this: nothing to judge (a stub log, a unit test). */
#define IMUFREQ_HEALTH_MIN_SAMPLES 10

/* What the caller will not use, so not judged. */
enum imufreq_health_flags {
	IMUFREQ_HEALTH_NO_BARO = 1 << 0, /* pressure and baro_alt (analyze --no-baro) */
};

enum imufreq_health_problem {
	IMUFREQ_HEALTH_CONSTANT = 1, /* every finite sample equal: value_si */
	IMUFREQ_HEALTH_STUCK,        /* gyro at value_si (median) with spread_si */
	IMUFREQ_HEALTH_NO_GRAVITY,   /* accelerometer triple: |a| at most value_si */
	IMUFREQ_HEALTH_SATURATED,    /* at the rail value_si for fraction of the samples */
};

struct imufreq_health_finding {
	enum imufreq_channel channel; /* IMUFREQ_CH_AX for the accelerometer triple */
	enum imufreq_health_problem problem;
	double value_si, spread_si, fraction;
	/* "gx (column \"gyro_roll\"): constant 64.1 deg/s (spread 0.089 deg/s) for the whole
	 * log, ...: stuck", without the file name; gyros in deg/s, the rest in SI units */
	char text[320];
};

#define IMUFREQ_HEALTH_MAX_FINDINGS 12

struct imufreq_health {
	size_t n;
	struct imufreq_health_finding finding[IMUFREQ_HEALTH_MAX_FINDINGS];
};

/*
 * Judge every channel listed above that s has, but those flags (enum imufreq_health_flags)
 * leave out. *h is filled (n == 0: all alive). Fails only for lack of memory.
 */
IMUFREQ_API int imufreq_health_check(const struct imufreq_series *s, unsigned flags,
                                     struct imufreq_health *h, struct imufreq_error *err);

/*
 * IMUFREQ_OK when every sensor is alive; else IMUFREQ_EFORMAT with a message naming the
 * file, each dead channel and what it showed, and what to do (a dead barometer: leave it
 * out with --no-baro).
 */
IMUFREQ_API int imufreq_health_require(const struct imufreq_series *s, unsigned flags,
                                       struct imufreq_error *err);

/*
 * When an earlier stage failed on s with status rc (no lift-off found, ...): if a sensor
 * of s is dead in a way no log of a live one shows (no gravity, stuck, saturated), that is
 * why, and the result is IMUFREQ_EFORMAT with imufreq_health_require()'s message; else rc,
 * with err untouched. A constant channel alone does not replace the message: an ideal
 * simulated log of a rocket that never leaves the pad is constant too.
 */
IMUFREQ_API int imufreq_health_explain(const struct imufreq_series *s, unsigned flags, int rc,
                                       struct imufreq_error *err);

#endif
