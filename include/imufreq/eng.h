/*
 * imufreq/eng.h: RASP .eng motor thrust curves (the format of thrustcurve.org, OpenRocket,
 * RocketPy). Layout: comment lines start with ';'; the first other line is the header
 *   name diameter_mm length_mm delays propellant_kg total_kg manufacturer
 * followed by "time_s thrust_n" pairs, one per line, time increasing. The curve starts at
 * (0, 0) implicitly and is linear between points; the last point is burnout (thrust 0 in
 * well-formed files). A second motor in the same file (a new header line after the data)
 * is not read. Errors name the line: "motor.eng:7: time 0.4 does not increase". A last
 * point with thrust > 0 and no end of line after it is an error (the file was cut).
 */
#ifndef IMUFREQ_ENG_H
#define IMUFREQ_ENG_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include "imufreq/error.h"

#define IMUFREQ_ENG_MAX_POINTS 100000  /* size limit for the point count */

struct imufreq_eng {
	char name[64];
	char delays[64];
	char manufacturer[64];
	double diameter_mm, length_mm;
	double propellant_kg, total_kg;
	size_t n;         /* number of points, including the implicit (0, 0) */
	double *t_s;      /* n times, strictly increasing, t_s[0] = 0 */
	double *f_n;      /* n thrust values, >= 0 */
};

/* Read a file ("-" is not accepted: a rocket file refers to it by name). */
IMUFREQ_API int imufreq_eng_read(struct imufreq_eng **out, const char *path, struct imufreq_error *err);
/* The same from text in memory; name is used in messages. */
IMUFREQ_API int imufreq_eng_parse(struct imufreq_eng **out, const char *text, size_t len, const char *name,
                      struct imufreq_error *err);
IMUFREQ_API void imufreq_eng_free(struct imufreq_eng *e);

/* Total impulse (N s), trapezoidal (exact for the linear curve). */
IMUFREQ_API double imufreq_eng_total_impulse(const struct imufreq_eng *e);

#endif
