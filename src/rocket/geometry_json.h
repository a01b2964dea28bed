/*
 * geometry_json.h (internal): the "geometry" object of the rocket file (imufreq-rocket(5)).
 */
#ifndef IMUFREQ_GEOMETRY_JSON_H
#define IMUFREQ_GEOMETRY_JSON_H

#include <cjson/cJSON.h>

#include "imufreq/error.h"
#include "imufreq/geometry.h"

/*
 * Parse node (the value of the "geometry" key; path is its JSON path, e.g. "geometry")
 * into *out (initialised first). Types, required keys and names are checked here, the
 * values against each other by imufreq_aero_geometry_check(). Unknown keys are errors;
 * every message starts with the JSON path of the offending value, e.g.
 * "geometry.nose.shape: \"spike\" is not one of ...".
 */
int rocket_geometry_from_json(const cJSON *node, const char *path,
                              struct imufreq_aero_geometry *out, struct imufreq_error *err);

#endif
