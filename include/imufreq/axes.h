/*
 * imufreq/axes.h: the sensor-to-body rotation from the data.
 *
 * On the pad the specific force points up (within the rail's tilt of body +x); in boost
 * it points along body +x (thrust and drag act along the axis; the lift of a few degrees
 * of angle of attack is a small part of it). The boost direction in the frame of the log
 * as read (after the header's, the vendor preset's and the options' axes) gives body +x;
 * the pad direction checks it. The board's roll about the rocket axis changes neither, so
 * no data shows it: the rotation found is the least turn that takes the measured axis to
 * +x, keeping the given y and z as close as possible. That roll only splits alpha from
 * beta in the fins' frame (--mount x=DEG); the total angle of attack and the frequencies
 * do not depend on it.
 */
#ifndef IMUFREQ_AXES_H
#define IMUFREQ_AXES_H

#include "imufreq/visibility.h"

#include "imufreq/error.h"
#include "imufreq/series.h"

/* Boost axis within this of the log's +x: the axes as read are kept (a tilt this small
 * costs less than the 0.5 deg the estimator is held to, and keeps the log bit-for-bit). */
#define IMUFREQ_AXES_KEEP_DEG 0.5
/* Beyond this the log's axes (header, preset, options) disagree with the data; between
 * KEEP and this the board is only tilted. Either way the data's rotation is applied. */
#define IMUFREQ_AXES_DISAGREE_DEG 3.0
/* Pad and boost directions further apart than this: the data cannot decide (a rail is
 * never this far from vertical, so one of the two is not what it should be). */
#define IMUFREQ_AXES_PAD_BOOST_MAX_DEG 45.0
/* Without a boost to check: a pad direction within this of +x is taken as right. */
#define IMUFREQ_AXES_PAD_ONLY_MAX_DEG 30.0
/* Boost samples: |f| above this many g, from lift-off to burnout (or this long). */
#define IMUFREQ_AXES_BOOST_MIN_G 2.0
#define IMUFREQ_AXES_BOOST_MAX_S 1.0
#define IMUFREQ_AXES_BOOST_MIN_SAMPLES 10
/* On the rail (this long from lift-off) f minus the pad's f is along the rocket axis. */
#define IMUFREQ_AXES_RAIL_S 0.2
/* The pad's mean specific force is gravity's reaction when within this fraction of g. */
#define IMUFREQ_AXES_PAD_G_TOL 0.1
/* A rail sample turns less than this (rad/s, the pad's gyro bias removed). */
#define IMUFREQ_AXES_RAIL_MAX_RATE 0.1

struct imufreq_axes {
	int checked;        /* a boost was there to check the axes with */
	int applied;        /* r turns the log's accelerometer, gyro and magnetometer */
	const char *source; /* "data", "header" or "options" (static text) */
	double r[3][3];     /* body = r * (log as read); the identity when not applied, the
	                       exact permutation when the boost is within KEEP of one */
	char perm[24];      /* r's nearest signed permutation, "x=-y,y=+x,z=+z" */
	double tilt_deg;    /* boost axis vs that permutation's body x */
	double angle_deg;   /* boost axis vs the log's +x (NaN without a boost) */
	double pad_boost_deg; /* pad vs boost directions (NaN without either) */
	char option[128];   /* the option that gives r: "--axes x=-y,y=+x,z=+z" when r is a
	                       permutation, else "--mount z=135.2" (a turn about one sensor
	                       axis) or "--mount" and r's nine numbers */
	char sentence[320]; /* "axes from the data: x=-y,y=+x,z=+z, tilt 1.9 deg", or why kept */
};

/*
 * Find the axes of `log` (needs ax, ay, az). IMUFREQ_ENODATA with the exact option to give
 * when the data cannot decide and the log's axes are not plausible; otherwise *out says
 * what was found and whether the caller should apply r.
 */
IMUFREQ_API int imufreq_axes_find(const struct imufreq_series *log, struct imufreq_axes *out,
                                  struct imufreq_error *err);
/*
 * The same with the log's first event guess already made (imufreq_events_guess on log; NULL
 * when it found none), so that a caller that needs the guess anyway makes it once.
 */
struct imufreq_flight_events;
IMUFREQ_API int imufreq_axes_find_guessed(const struct imufreq_series *log,
                                          const struct imufreq_flight_events *guess,
                                          struct imufreq_axes *out, struct imufreq_error *err);

/* Turn the accelerometer, gyro and magnetometer triples of s by a->r (in place). */
IMUFREQ_API void imufreq_axes_apply(struct imufreq_series *s, const struct imufreq_axes *a);

#endif
