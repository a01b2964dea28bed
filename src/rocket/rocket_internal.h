/*
 * rocket_internal.h: what the rocket parser shares with the code that turns the "geometry"
 * section into aerodynamic tables (the aero module). Not installed.
 */
#ifndef IMUFREQ_ROCKET_INTERNAL_H
#define IMUFREQ_ROCKET_INTERNAL_H

#include <stddef.h>
#include <cjson/cJSON.h>

#include "imufreq/rocket.h"

enum rocket_coeff {
	ROCKET_CN_ALPHA,
	ROCKET_X_CP,
	ROCKET_CM_ALPHA,      /* about aero.cm_alpha_ref_x_m; converted to x_cp on evaluation */
	ROCKET_CM_Q,
	ROCKET_CM_ALPHADOT,
	ROCKET_CA_ON,
	ROCKET_CA_OFF,
	ROCKET_CL_P,
	ROCKET_CL_0,
	ROCKET_CL_DELTA,      /* times aero.fin_cant_deg gives cl_0 */
	ROCKET_COEFF_COUNT
};

/*
 * The geometry hook. rocket.c calls it with the "geometry" object (JSON path "geometry")
 * after every other section has been read and before the final consistency checks, so it
 * may use imufreq_rocket_reference() and imufreq_rocket_mass() on r. name is the file name
 * for messages ("<name>: geometry.fins[0].span_m: ..."). It may fill the aerodynamic tables
 * the file did not give with rocket_set_aero_table(); tables in the file override geometry.
 *
 * TODO(aero): src/rocket_geometry.c holds the placeholder that only keeps the node; the
 * aero helper replaces that file with the real geometry parser (same signature).
 */
int rocket_geometry_hook(struct imufreq_rocket *r, const cJSON *geometry, const char *name,
                         struct imufreq_error *err);

/*
 * Install a Mach table for coefficient c (copied; mach strictly increasing, n >= 1).
 * Does nothing and returns IMUFREQ_OK when the file already gave that coefficient (or
 * its alternative form: x_cp for cm_alpha, cl_0 for cl_delta). Sets the AERO part bit.
 */
int rocket_set_aero_table(struct imufreq_rocket *r, enum rocket_coeff c, const double *mach,
                          const double *val, size_t n, struct imufreq_error *err);

/* Bit (1u << c) for every table installed by rocket_set_aero_table (from geometry). */
unsigned rocket_aero_computed(const struct imufreq_rocket *r);

/* Keep a copy of the geometry node in r (freed with r) and set the GEOMETRY part bit. */
int rocket_keep_geometry(struct imufreq_rocket *r, const cJSON *geometry,
                         struct imufreq_error *err);
/* The kept geometry node, or NULL. */
const cJSON *rocket_geometry_json(const struct imufreq_rocket *r);

#endif
