/*
 * 3-DOF point-mass trajectory of a rocket file (the paper's "theoretical trajectory", its
 * ref. 22): rail, then thrust along the airspeed vector, drag against it, gravity, USSA76,
 * flat earth (north, east, up), constant wind; plus the roll rate from the roll-moment
 * balance. Integrated with GSL's odeiv2 driver (rk8pd, adaptive step). The thrust of a
 * constant-thrust motor and the rail constraint are discontinuous, so the integration is
 * split at rail exit and burnout; Mach 1 and apogee are located by re-integrating from
 * the last output point (Illinois false position on the event function).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "imufreq/atmosphere.h"
#include "imufreq/trajectory.h"

enum { Y_N, Y_E, Y_U, Y_VN, Y_VE, Y_VU, Y_P, NY };
enum phase { PH_RAIL, PH_FREE };

#define G0 9.80665
#define EVENT_TOL_S 1e-9
#define ODE_FIRST_STEP_S 1e-3   /* the ODE driver's first trial step */
#define CA_PROBE_MACH 0.5       /* Mach number at which the file's drag tables are probed */
#define FALL_BELOW_SITE_M 1.0   /* below the site by this much after the rail: a failure */

struct pm {
	const struct imufreq_rocket *r;
	const struct imufreq_point_mass_options *o;
	struct imufreq_rocket_reference ref;
	struct imufreq_launch_site site;
	double rail_u[3];     /* unit vector along the rail (n, e, u) */
	enum phase phase;
	double burn_time;
	int have_ca_on;
	int has_aero;
};

/* Everything the right-hand side and the output rows share. */
struct state_info {
	double alt, rho, a, vair, mach, qbar, thrust, drag, mass, g, ix, cl0, clp;
	double vrel[3];
};

static void evaluate(const struct pm *pm, double t, const double y[], struct state_info *s)
{
	struct imufreq_atm atm;
	double alt = pm->site.altitude_m + y[Y_U];
	imufreq_atmosphere(alt, &atm);
	s->alt = alt;
	s->rho = atm.rho_kgm3;
	s->a = atm.a_mps;
	s->g = pm->o->constant_gravity ? G0 : atm.g_mps2;
	/* Wind blows toward wind_ned (north, east, down): airspeed = v - w. */
	s->vrel[0] = y[Y_VN] - pm->site.wind_ned_mps[0];
	s->vrel[1] = y[Y_VE] - pm->site.wind_ned_mps[1];
	s->vrel[2] = y[Y_VU] + pm->site.wind_ned_mps[2];
	s->vair = sqrt(s->vrel[0] * s->vrel[0] + s->vrel[1] * s->vrel[1] + s->vrel[2] * s->vrel[2]);
	s->mach = s->vair / s->a;
	s->qbar = 0.5 * s->rho * s->vair * s->vair;
	struct imufreq_mass_props m;
	imufreq_rocket_mass(pm->r, t, &m);
	s->mass = m.mass_kg;
	s->ix = m.ix_kgm2;
	s->thrust = pm->o->thrust ? imufreq_rocket_thrust(pm->r, t) : 0.0;
	s->drag = 0.0;
	s->cl0 = s->clp = 0.0;
	if (pm->has_aero) {
		struct imufreq_aero_coeffs c;
		imufreq_rocket_aero(pm->r, s->mach, &c);
		if (pm->o->drag) {
			int burning = t >= 0 && t < pm->burn_time && s->thrust > 0;
			double ca = burning && pm->have_ca_on ? c.ca_on : c.ca_off;
			s->drag = s->qbar * pm->ref.s_m2 * ca;
		}
		s->cl0 = isfinite(c.cl_0) ? c.cl_0 : 0.0;
		s->clp = isfinite(c.cl_p) ? c.cl_p : 0.0;
	}
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
	const struct pm *pm = params;
	struct state_info s;
	evaluate(pm, t, y, &s);
	dydt[Y_N] = y[Y_VN];
	dydt[Y_E] = y[Y_VE];
	dydt[Y_U] = y[Y_VU];
	double f[3] = {0, 0, -s.mass * s.g};
	double dir[3];
	if (s.vair > 1e-9) {
		for (int i = 0; i < 3; i++)
			dir[i] = s.vrel[i] / s.vair;
	} else {
		for (int i = 0; i < 3; i++)
			dir[i] = pm->rail_u[i];
	}
	if (pm->phase == PH_RAIL) {
		/* Thrust along the rail; drag opposes the airspeed; the rail carries the rest. */
		for (int i = 0; i < 3; i++)
			f[i] += s.thrust * pm->rail_u[i] - s.drag * dir[i];
		double fs = f[0] * pm->rail_u[0] + f[1] * pm->rail_u[1] + f[2] * pm->rail_u[2];
		double vs = y[Y_VN] * pm->rail_u[0] + y[Y_VE] * pm->rail_u[1] + y[Y_VU] * pm->rail_u[2];
		if (vs <= 0 && fs < 0)
			fs = 0; /* resting on the pad until thrust exceeds weight */
		for (int i = 0; i < 3; i++)
			dydt[Y_VN + i] = fs / s.mass * pm->rail_u[i];
		dydt[Y_P] = 0;
		return GSL_SUCCESS;
	}
	for (int i = 0; i < 3; i++)
		f[i] += (s.thrust - s.drag) * dir[i];
	for (int i = 0; i < 3; i++)
		dydt[Y_VN + i] = f[i] / s.mass;
	/* Roll: I_x p' = qbar S l (Cl_0 + Cl_p p l/(2V)), when the file gives the tables. */
	dydt[Y_P] = 0;
	if (s.vair > 1e-9 && (s.cl0 != 0 || s.clp != 0) && s.ix > 0)
		dydt[Y_P] = s.qbar * pm->ref.s_m2 * pm->ref.l_m *
		            (s.cl0 + s.clp * y[Y_P] * pm->ref.l_m / (2 * s.vair)) / s.ix;
	return GSL_SUCCESS;
}

/* Output rows, grown as needed. */
struct rows {
	size_t n, cap;
	double *t, *y; /* y: NY per row */
};

static int rows_push(struct rows *r, double t, const double y[])
{
	if (r->n == r->cap) {
		size_t nc = r->cap ? r->cap * 2 : 4096;
		if (nc > IMUFREQ_TRAJ_MAX_POINTS)
			return IMUFREQ_ELIMIT;
		double *nt = realloc(r->t, nc * sizeof *nt);
		if (nt == NULL)
			return IMUFREQ_ENOMEM;
		r->t = nt;
		double *ny = realloc(r->y, nc * NY * sizeof *ny);
		if (ny == NULL)
			return IMUFREQ_ENOMEM;
		r->y = ny;
		r->cap = nc;
	}
	r->t[r->n] = t;
	memcpy(r->y + r->n * NY, y, NY * sizeof *y);
	r->n++;
	return IMUFREQ_OK;
}

enum ev { EV_RAIL, EV_MACH_UP, EV_MACH_DOWN, EV_APOGEE, EV_GROUND, EV_COUNT };

static double event_fn(const struct pm *pm, int ev, double t, const double y[])
{
	switch (ev) {
	case EV_RAIL: {
		double s = y[Y_N] * pm->rail_u[0] + y[Y_E] * pm->rail_u[1] + y[Y_U] * pm->rail_u[2];
		return s - pm->site.rail_length_m;
	}
	case EV_MACH_UP:
	case EV_MACH_DOWN: {
		struct state_info si;
		evaluate(pm, t, y, &si);
		return ev == EV_MACH_UP ? si.mach - 1.0 : 1.0 - si.mach;
	}
	case EV_APOGEE:
		return -y[Y_VU];
	case EV_GROUND:
	default:
		return -y[Y_U];
	}
}

/* Integrate y from t0 to t1 with a fresh driver state (after a jump in t or y). */
static int advance(gsl_odeiv2_driver *d, double t0, double t1, double y[])
{
	double t = t0;
	gsl_odeiv2_driver_reset(d);
	if (t1 <= t0)
		return GSL_SUCCESS;
	return gsl_odeiv2_driver_apply(d, &t, t1, y);
}

/* Continue from t0 (where the driver stopped last) to t1, keeping its step size. */
static int proceed(gsl_odeiv2_driver *d, double t0, double t1, double y[])
{
	double t = t0;
	if (t1 <= t0)
		return GSL_SUCCESS;
	return gsl_odeiv2_driver_apply(d, &t, t1, y);
}

/*
 * Root of event ev in (ta, tb], given y at ta (event_fn < 0) and at tb (>= 0): Illinois
 * false position, each trial integrating from ta. Returns the time and the state there.
 */
static int locate(gsl_odeiv2_driver *d, const struct pm *pm, int ev, double ta,
                  const double ya[], double tb, const double yb[], double *tev, double yev[])
{
	double fa = event_fn(pm, ev, ta, ya), fb = event_fn(pm, ev, tb, yb);
	double a = ta, b = tb;
	double y[NY];
	int side = 0;
	memcpy(yev, yb, sizeof y);
	*tev = tb;
	for (int it = 0; it < 100 && b - a > EVENT_TOL_S; it++) {
		double tc = (fb - fa) != 0 ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
		if (!(tc > a && tc < b))
			tc = 0.5 * (a + b);
		memcpy(y, ya, sizeof y);
		int st = advance(d, ta, tc, y);
		if (st != GSL_SUCCESS)
			return st;
		double fc = event_fn(pm, ev, tc, y);
		if (fc >= 0) {
			b = tc;
			fb = fc;
			memcpy(yev, y, sizeof y);
			*tev = tc;
			if (side == -1)
				fa *= 0.5;
			side = -1;
		} else {
			a = tc;
			fa = fc;
			if (side == 1)
				fb *= 0.5;
			side = 1;
		}
	}
	return GSL_SUCCESS;
}

void imufreq_point_mass_options_init(struct imufreq_point_mass_options *o)
{
	memset(o, 0, sizeof *o);
	o->dt_out_s = 0.01;
	o->rtol = 1e-9;
	o->atol = 1e-6;
	o->t_max_s = 3600;
	o->to_ground = 0;
	o->drag = 1;
	o->thrust = 1;
	o->v0_mps = 0;
	o->constant_gravity = 0;
}

static int fill(struct imufreq_trajectory *t, const struct pm *pm, const struct rows *rw)
{
	for (size_t i = 0; i < rw->n; i++) {
		const double *y = rw->y + i * NY;
		double tt = rw->t[i];
		struct state_info s;
		evaluate(pm, tt, y, &s);
		t->time_s[i] = tt;
		t->alt_m[i] = s.alt;
		t->v_mps[i] = s.vair;
		t->mach[i] = s.mach;
		t->qbar_pa[i] = s.qbar;
		t->rho_kgm3[i] = s.rho;
		t->p_rad_s[i] = y[Y_P];
		struct imufreq_mass_props m;
		imufreq_rocket_mass(pm->r, tt, &m);
		t->mass_kg[i] = m.mass_kg;
		t->ix_kgm2[i] = m.ix_kgm2;
		t->iy_kgm2[i] = m.iy_kgm2;
		t->x_cg_m[i] = m.x_cg_m;
		struct imufreq_aero_coeffs c;
		imufreq_rocket_aero(pm->r, s.mach, &c);
		t->x_cp_m[i] = c.x_cp_m;
		t->cn_alpha[i] = c.cn_alpha;
		t->north_m[i] = y[Y_N];
		t->east_m[i] = y[Y_E];
		t->vz_mps[i] = y[Y_VU];
		t->thrust_n[i] = s.thrust;
		t->drag_n[i] = s.drag;
	}
	return IMUFREQ_OK;
}

/* The rocket file's sections the options need, and the integration's fixed data. */
static int pm_setup(struct pm *pm, const struct imufreq_rocket *r,
                    const struct imufreq_point_mass_options *o, struct imufreq_error *err)
{
	unsigned has = imufreq_rocket_has(r);
	if (!(has & IMUFREQ_ROCKET_MASS))
		return imufreq_error_set(err, IMUFREQ_ENODATA,
		                         "point-mass trajectory: the rocket file has no mass section");
	if (o->thrust && !(has & IMUFREQ_ROCKET_MOTOR))
		return imufreq_error_set(err, IMUFREQ_ENODATA,
		                         "point-mass trajectory: the rocket file has no motor section");
	if (!(o->dt_out_s > 0) || !(o->rtol > 0) || !(o->atol > 0) || !(o->t_max_s > 0))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "point-mass trajectory: dt, tolerances and t_max must be "
		                         "positive");
	memset(pm, 0, sizeof *pm);
	pm->r = r;
	pm->o = o;
	imufreq_rocket_reference(r, &pm->ref);
	imufreq_rocket_launch(r, &pm->site);
	pm->burn_time = o->thrust ? imufreq_rocket_burn_time(r) : 0.0;
	struct imufreq_aero_coeffs c0;
	imufreq_rocket_aero(r, CA_PROBE_MACH, &c0);
	pm->have_ca_on = isfinite(c0.ca_on);
	pm->has_aero = (has & IMUFREQ_ROCKET_AERO) != 0;
	if (o->drag) {
		if (!(has & IMUFREQ_ROCKET_REFERENCE) || (isnan(c0.ca_off) && isnan(c0.ca_on)))
			return imufreq_error_set(err, IMUFREQ_ENODATA,
			                         "point-mass trajectory: drag needs reference and "
			                         "aero.ca_off (or cd_off)");
		if (isnan(c0.ca_off))
			return imufreq_error_set(err, IMUFREQ_ENODATA,
			                         "point-mass trajectory: aero.ca_off (or cd_off) is "
			                         "needed for the coast");
	}
	double el = pm->site.elevation_rad, az = pm->site.azimuth_rad;
	pm->rail_u[0] = cos(el) * cos(az);
	pm->rail_u[1] = cos(el) * sin(az);
	pm->rail_u[2] = sin(el);
	return IMUFREQ_OK;
}

/* The integration as it goes: state, output rows, events found, event-function values. */
struct run {
	double y[NY], tcur;
	struct rows rw;
	struct {
		int kind;
		double t;
	} evs[IMUFREQ_TRAJ_MAX_EVENTS];
	size_t nev;
	int burnout_done;
	long k; /* output grid index */
	double fprev[EV_COUNT], fnext[EV_COUNT];
	int done, restart;
};

static void add_event(struct run *ru, int kind, double t)
{
	if (ru->nev < IMUFREQ_TRAJ_MAX_EVENTS) {
		ru->evs[ru->nev].kind = kind;
		ru->evs[ru->nev++].t = t;
	}
}

/*
 * The earliest event in (tprev, tnext] (y at tnext, yprev at tprev): *which is -1 when
 * there is none, else the event, with its time in *tev and the state there in ybest.
 */
static int earliest_event(gsl_odeiv2_driver *d, const struct pm *pm, struct run *ru,
                          double tprev, const double yprev[], double tnext, int *which,
                          double *tev, double ybest[], struct imufreq_error *err)
{
	const struct imufreq_point_mass_options *o = pm->o;
	double yev[NY];
	*which = -1;
	*tev = tnext;
	for (int e = 0; e < EV_COUNT; e++) {
		if (e == EV_RAIL && pm->phase != PH_RAIL)
			continue;
		if ((e == EV_APOGEE && (pm->phase == PH_RAIL || !ru->burnout_done)) ||
		    (e == EV_GROUND && !o->to_ground))
			continue;
		double fa = ru->fprev[e], fb = event_fn(pm, e, tnext, ru->y);
		ru->fnext[e] = fb;
		if (!(fa < 0 && fb >= 0))
			continue;
		ru->restart = 1;
		double te;
		int gs = locate(d, pm, e, tprev, yprev, tnext, ru->y, &te, yev);
		if (gs != GSL_SUCCESS)
			return imufreq_error_set(err, IMUFREQ_ENUMERIC, "point-mass trajectory: "
			                         "event search failed: %s", gsl_strerror(gs));
		if (*which < 0 || te < *tev) {
			*which = e;
			*tev = te;
			memcpy(ybest, yev, NY * sizeof *ybest);
		}
	}
	return IMUFREQ_OK;
}

static int rows_failed(int st, struct imufreq_error *err)
{
	return imufreq_error_set(err, st == IMUFREQ_ELIMIT ? IMUFREQ_ELIMIT : IMUFREQ_ENOMEM,
	                         "point-mass trajectory: too many points or out of memory");
}

/* Events found at the new point: burnout, the event, and what they end or change. */
static void record_events(struct pm *pm, struct run *ru, int which, int at_burnout)
{
	const struct imufreq_point_mass_options *o = pm->o;
	if (at_burnout) {
		ru->burnout_done = 1;
		add_event(ru, IMUFREQ_EVENT_BURNOUT, ru->tcur);
	}
	if (which >= 0 && ru->nev < IMUFREQ_TRAJ_MAX_EVENTS) {
		static const int kinds[EV_COUNT] = {IMUFREQ_EVENT_RAIL_EXIT,
		                                    IMUFREQ_EVENT_MACH1_UP,
		                                    IMUFREQ_EVENT_MACH1_DOWN, IMUFREQ_EVENT_APOGEE,
		                                    IMUFREQ_EVENT_OTHER};
		add_event(ru, kinds[which], ru->tcur);
		if (which == EV_RAIL)
			pm->phase = PH_FREE;
		if ((which == EV_APOGEE && !o->to_ground) || which == EV_GROUND)
			ru->done = 1;
	}
}

/*
 * One output interval (to the next grid point, or burnout when sooner): integrate, stop
 * at the earliest event, keep the row. *stop when the next point is past t_max.
 */
static int step(gsl_odeiv2_driver *d, struct pm *pm, struct run *ru, int *stop,
                struct imufreq_error *err)
{
	const struct imufreq_point_mass_options *o = pm->o;
	double tgrid = (double)(ru->k + 1) * o->dt_out_s;
	double tnext = tgrid;
	int at_burnout = 0;
	if (!ru->burnout_done && pm->burn_time <= tgrid) {
		tnext = pm->burn_time;
		at_burnout = 1;
	}
	if (tnext > o->t_max_s) {
		*stop = 1;
		return IMUFREQ_OK;
	}
	double yprev[NY];
	memcpy(yprev, ru->y, sizeof yprev);
	double tprev = ru->tcur;
	/* After an event search the driver's state belongs to a trial: restart. */
	int gs = ru->restart ? advance(d, tprev, tnext, ru->y) : proceed(d, tprev, tnext, ru->y);
	ru->restart = 0;
	if (gs != GSL_SUCCESS)
		return imufreq_error_set(err, IMUFREQ_ENUMERIC, "point-mass trajectory: GSL ODE "
		                         "driver failed at t = %g s: %s", tprev, gsl_strerror(gs));
	int which;
	double tev, ybest[NY];
	int st = earliest_event(d, pm, ru, tprev, yprev, tnext, &which, &tev, ybest, err);
	if (st)
		return st;
	if (which >= 0) {
		memcpy(ru->y, ybest, sizeof ru->y);
		ru->tcur = tev;
		at_burnout = 0;
	} else {
		ru->tcur = tnext;
	}
	if (ru->restart || at_burnout) {
		/* Event values at the new point (the phase may change below). */
		ru->restart = 1;
		for (int e = 0; e < EV_COUNT; e++)
			ru->fnext[e] = event_fn(pm, e, ru->tcur, ru->y);
	}
	memcpy(ru->fprev, ru->fnext, sizeof ru->fprev);
	if ((st = rows_push(&ru->rw, ru->tcur, ru->y)))
		return rows_failed(st, err);
	if (ru->tcur == tgrid)
		ru->k++;
	record_events(pm, ru, which, at_burnout);
	/* A rocket that never leaves the pad, or falls back below the site. */
	if (pm->phase == PH_FREE && ru->y[Y_U] < -FALL_BELOW_SITE_M && !o->to_ground)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "point-mass trajectory: the "
		                         "rocket falls below the launch site at t = %g s before "
		                         "apogee", ru->tcur);
	return IMUFREQ_OK;
}

/* The trajectory of the rows and events, with the rocket's mass and aero along it. */
static int make_trajectory(struct imufreq_trajectory **out, const struct pm *pm,
                           const struct run *ru, struct imufreq_error *err)
{
	const struct imufreq_point_mass_options *o = pm->o;
	struct imufreq_trajectory *t = NULL;
	int st = imufreq_trajectory_alloc(&t, ru->rw.n,
	                                  IMUFREQ_TRAJ_COL_P | IMUFREQ_TRAJ_COL_MASS |
	                                  IMUFREQ_TRAJ_COL_X_CP | IMUFREQ_TRAJ_COL_CN_ALPHA |
	                                  IMUFREQ_TRAJ_COL_POSITION | IMUFREQ_TRAJ_COL_FORCES,
	                                  err);
	if (st)
		return st;
	t->source = IMUFREQ_TRAJ_POINT_MASS;
	t->t_ignition_s = 0;
	/* Rail phase: the phase used by evaluate() does not matter for the outputs. */
	fill(t, pm, &ru->rw);
	imufreq_trajectory_add_event(t, IMUFREQ_EVENT_IGNITION, 0, "ignition");
	for (size_t i = 0; i < ru->nev; i++) {
		static const char *names[] = {"other", "ignition", "liftoff", "rail_exit", "burnout",
		                              "mach1_up", "mach1_down", "apogee"};
		imufreq_trajectory_add_event(t, ru->evs[i].kind, ru->evs[i].t,
		                             ru->evs[i].kind == IMUFREQ_EVENT_OTHER
		                                 ? "ground" : names[ru->evs[i].kind]);
	}
	snprintf(t->notes, sizeof t->notes, "3-DOF point mass, GSL rk8pd, rtol %g, atol %g, "
	         "output every %g s%s", o->rtol, o->atol, o->dt_out_s,
	         o->drag && !pm->have_ca_on ? "; no ca_on in the file: ca_off used during the burn"
	                                    : "");
	*out = t;
	return IMUFREQ_OK;
}

int imufreq_trajectory_point_mass(struct imufreq_trajectory **out,
                                  const struct imufreq_rocket *r,
                                  const struct imufreq_point_mass_options *opt,
                                  struct imufreq_error *err)
{
	*out = NULL;
	struct imufreq_point_mass_options o;
	if (opt)
		o = *opt;
	else
		imufreq_point_mass_options_init(&o);
	struct pm pm;
	int st = pm_setup(&pm, r, &o, err);
	if (st)
		return st;
	gsl_odeiv2_system sys = {rhs, NULL, NY, &pm};
	gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd,
	                                                     ODE_FIRST_STEP_S, o.atol, o.rtol);
	if (d == NULL)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "point-mass trajectory: out of memory");
	struct run run, *ru = &run;
	memset(ru, 0, sizeof *ru);
	for (int i = 0; i < 3; i++)
		ru->y[Y_VN + i] = o.v0_mps * pm.rail_u[i];
	pm.phase = pm.site.rail_length_m > 0 ? PH_RAIL : PH_FREE;
	if (pm.phase == PH_FREE)
		add_event(ru, IMUFREQ_EVENT_RAIL_EXIT, 0);
	ru->burnout_done = !(pm.burn_time > 0);
	ru->restart = 1;
	if ((st = rows_push(&ru->rw, 0, ru->y))) {
		st = rows_failed(st, err);
		goto fail;
	}
	for (int e = 0; e < EV_COUNT; e++)
		ru->fprev[e] = ru->fnext[e] = event_fn(&pm, e, 0, ru->y);
	int stop = 0;
	while (!ru->done && !stop)
		if ((st = step(d, &pm, ru, &stop, err)))
			goto fail;
	if (!ru->done && !o.to_ground) {
		st = imufreq_error_set(err, IMUFREQ_ENODATA, "point-mass trajectory: no apogee "
		                       "within %g s", o.t_max_s);
		goto fail;
	}
	st = make_trajectory(out, &pm, ru, err);
fail:
	free(ru->rw.t);
	free(ru->rw.y);
	gsl_odeiv2_driver_free(d);
	return *out ? IMUFREQ_OK : st;
}
