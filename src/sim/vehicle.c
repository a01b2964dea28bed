/*
 * vehicle.c: vehicles built on another one (imufreq/sim.h). The fin-cant vehicle adds
 * the rolling moment of canted fins, Cl_delta(M) * cant, to the vehicle it wraps, with
 * Cl_delta from imufreq aero on the rocket's geometry: the roll forcing that drives a
 * rocket through roll resonance (paper, section 2).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include "imufreq/aero.h"
#include "imufreq/sim.h"

#define CANT_N IMUFREQ_SIM_CANT_MACH_N

struct cant_vehicle {
	struct imufreq_sim_vehicle base; /* the wrapped vehicle (owns what it owned) */
	double cant_rad;
	double mach[CANT_N], cl_delta[CANT_N];
	gsl_interp *interp;
	gsl_interp_accel *acc;
};

static void cant_aero(void *ctx, double mach, double x_cg_m, struct imufreq_aero_coeffs *out)
{
	struct cant_vehicle *c = ctx;
	c->base.aero(c->base.ctx, mach, x_cg_m, out);
	double m = fmin(fmax(mach, c->mach[0]), c->mach[CANT_N - 1]);
	double cl0 = isnan(out->cl_0) ? 0.0 : out->cl_0;
	out->cl_0 = cl0 + c->cant_rad * gsl_interp_eval(c->interp, c->mach, c->cl_delta, m, c->acc);
}

static void cant_mass(void *ctx, double t, struct imufreq_mass_props *o)
{
	struct cant_vehicle *c = ctx;
	c->base.mass(c->base.ctx, t, o);
}

static double cant_thrust(void *ctx, double t)
{
	struct cant_vehicle *c = ctx;
	return c->base.thrust(c->base.ctx, t);
}

static void cant_atm(void *ctx, double z, struct imufreq_atm *o)
{
	struct cant_vehicle *c = ctx;
	c->base.atmosphere(c->base.ctx, z, o);
}

/* The cant storage only: the wrapped vehicle's storage is released separately. */
static void cant_free(struct cant_vehicle *c)
{
	if (!c)
		return;
	gsl_interp_free(c->interp);
	gsl_interp_accel_free(c->acc);
	free(c);
}

static void cant_free_owned(void *owned)
{
	struct cant_vehicle *c = owned;
	imufreq_sim_vehicle_release(&c->base);
	cant_free(c);
}

/* Cl_delta on the grid, scaled to the vehicle's reference area and length. */
static int cant_table(struct cant_vehicle *c, const struct imufreq_rocket *r,
                      const struct imufreq_sim_vehicle *v, struct imufreq_error *err)
{
	struct imufreq_aero_geometry *g = malloc(sizeof *g);
	struct imufreq_aero_result *res = malloc(CANT_N * sizeof *res);
	int rc = IMUFREQ_OK;
	if (!g || !res) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto done;
	}
	if ((rc = imufreq_aero_rocket_geometry(r, g, err)))
		goto done;
	struct imufreq_aero_conditions cond;
	imufreq_aero_rocket_conditions(r, &cond);
	for (int i = 0; i < CANT_N; i++)
		c->mach[i] = IMUFREQ_SIM_CANT_MACH_STEP * i;
	if ((rc = imufreq_aero_table(g, c->mach, CANT_N, &cond, res, err)))
		goto done;
	for (int i = 0; i < CANT_N; i++) {
		imufreq_aero_rescale(&res[i], v->s_ref_m2, v->l_ref_m);
		c->cl_delta[i] = res[i].cl_delta;
	}
done:
	free(g);
	free(res);
	return rc;
}

int imufreq_sim_vehicle_add_fin_cant(struct imufreq_sim_vehicle *v,
                                     const struct imufreq_rocket *r, double cant_rad,
                                     struct imufreq_error *err)
{
	struct cant_vehicle *c = calloc(1, sizeof *c);
	if (!c)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	int rc = cant_table(c, r, v, err);
	if (rc)
		goto fail;
	c->interp = gsl_interp_alloc(gsl_interp_steffen, CANT_N);
	c->acc = gsl_interp_accel_alloc();
	if (!c->interp || !c->acc) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto fail;
	}
	int st = gsl_interp_init(c->interp, c->mach, c->cl_delta, CANT_N);
	if (st) {
		rc = imufreq_error_set(err, IMUFREQ_ENUMERIC, "%s", gsl_strerror(st));
		goto fail;
	}
	c->base = *v;
	c->cant_rad = cant_rad;
	v->ctx = c;
	v->mass = cant_mass;
	v->thrust = cant_thrust;
	v->aero = cant_aero;
	v->atmosphere = cant_atm;
	v->owned = c;
	v->free_owned = cant_free_owned;
	return IMUFREQ_OK;
fail:
	cant_free(c);
	return rc;
}
