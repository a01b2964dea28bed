/*
 * trajectory_check.h: physical ranges of a trajectory row, checked where the values enter
 * (the trajectory reader, once per row). Private to theory/.
 */
#ifndef IMUFREQ_TRAJECTORY_CHECK_H
#define IMUFREQ_TRAJECTORY_CHECK_H

#include <stddef.h>

#include "imufreq/error.h"
#include "imufreq/trajectory.h"

/*
 * Row r of t, read from line `line` of file `name`: Mach, dynamic pressure, density,
 * airspeed, mass and inertias must be >= 0 (mass and inertias > 0) and below the bounds
 * in trajectory_check.c; NaN (a column not given) passes. IMUFREQ_EFORMAT with
 * "name:line: mach -5 is not physical (...)" otherwise.
 */
int trajectory_check_row(const struct imufreq_trajectory *t, size_t r, const char *name,
                         long line, struct imufreq_error *err);

#endif
