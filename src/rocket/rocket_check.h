/*
 * rocket_check.h: physical ranges of a rocket file's values, checked once the file is
 * parsed (imufreq_rocket_parse calls it). Private to rocket/.
 */
#ifndef IMUFREQ_ROCKET_CHECK_H
#define IMUFREQ_ROCKET_CHECK_H

#include <cjson/cJSON.h>

#include "imufreq/error.h"
#include "imufreq/rocket.h"

/*
 * Every number in root whose key names a mass (_kg), a force (_n), an inertia (_kgm2) or
 * a length (_m) must lie in the physical range of rocket_check.c. IMUFREQ_EFORMAT naming
 * the file and the JSON path otherwise: "rocket.json: motor.thrust_n: 1e+300 N is not
 * physical (0 to 1e+08 N)". Called before the consistency checks, whose messages assume
 * physical numbers.
 */
int rocket_check_json(const cJSON *root, const char *name, struct imufreq_error *err);

/*
 * The same ranges on what r was built with from every source: the motor's thrust curve
 * (a .eng file, or thrust_n) and the mass and inertias at lift-off and burnout.
 */
int rocket_check_ranges(const struct imufreq_rocket *r, const char *name,
                        struct imufreq_error *err);

#endif
