/*
 * geometry_json.h (internal): the "geometry" object of the rocket file (imufreq-rocket(5)).
 */
#ifndef IMUFREQ_AERO_JSON_H
#define IMUFREQ_AERO_JSON_H

#include <cjson/cJSON.h>

#include "imufreq/aero.h"
#include "imufreq/error.h"

/*
 * Parse node (the value of the "geometry" key; path is its JSON path, e.g. "geometry")
 * into a new geometry, validated with imufreq_aero_geometry_check(). Unknown keys are
 * errors; every message starts with the JSON path of the offending value, e.g.
 * "geometry.fins[0].root_chord_m: must be positive (got -1)". On success *out is owned by
 * the caller (free()); on failure *out is NULL.
 */
int aero_geometry_from_json(const cJSON *node, const char *path,
                            struct imufreq_aero_geometry **out, struct imufreq_error *err);

#endif
