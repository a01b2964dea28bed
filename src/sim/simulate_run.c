/* simulate_run.c: `imufreq simulate` as one library call (imufreq/sim.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_math.h>

#include "imufreq/sim.h"

#define MS_PER_S 1e3
#define S_PER_NS 1e-9

void imufreq_simulate_run_options_init(struct imufreq_simulate_run_options *o)
{
	memset(o, 0, sizeof *o);
	o->rocket_name = "rocket";
	imufreq_sim_options_init(&o->sim);
	o->sim.pad_time_s = IMUFREQ_SIMULATE_PAD_TIME_S;
	o->wind_speed_mps = (double)NAN;
	o->wind_from_deg = 0.0;
	o->fin_cant_name = "fin cant";
	(void)imufreq_sensor_preset(&o->sensor, "ideal", NULL); /* a known preset cannot fail */
	o->imu_position_m[0] = (double)NAN;
	o->seed = 1;
}

void imufreq_simulate_run_result_free(struct imufreq_simulate_run_result *r)
{
	if (!r)
		return;
	imufreq_sim_result_free(r->flight);
	imufreq_series_free(r->log);
	free(r);
}

static double now_s(clockid_t clk)
{
	struct timespec ts;
	clock_gettime(clk, &ts);
	return (double)ts.tv_sec + S_PER_NS * (double)ts.tv_nsec;
}

/* The flight options: the caller's, with the rocket's launch site and the wind. */
static void flight_options(const struct imufreq_simulate_run_options *o,
                           struct imufreq_sim_options *so)
{
	*so = o->sim;
	if (imufreq_rocket_has(o->rocket) & IMUFREQ_ROCKET_LAUNCH) {
		struct imufreq_launch_site ls;
		imufreq_rocket_launch(o->rocket, &ls);
		so->elevation_rad = ls.elevation_rad;
		so->azimuth_rad = ls.azimuth_rad;
		so->rail_length_m = ls.rail_length_m;
		so->site_alt_m = ls.altitude_m;
		memcpy(so->wind_ned_mps, ls.wind_ned_mps, sizeof so->wind_ned_mps);
	}
	if (isfinite(o->wind_speed_mps)) {
		/* Wind from FROM_DEG blows toward FROM_DEG + 180. */
		double to = (o->wind_from_deg + 180.0) * M_PI / 180.0;
		so->wind_ned_mps[0] = o->wind_speed_mps * cos(to);
		so->wind_ned_mps[1] = o->wind_speed_mps * sin(to);
		so->wind_ned_mps[2] = 0;
	}
	so->turb_seed = o->seed;
}

static int vehicle(const struct imufreq_simulate_run_options *o, struct imufreq_sim_vehicle *v,
                   struct imufreq_error *err)
{
	int rc = imufreq_sim_vehicle_from_rocket(v, o->rocket, err);
	if (rc || o->fin_cant_rad == 0)
		return rc;
	if ((rc = imufreq_sim_vehicle_add_fin_cant(v, o->rocket, o->fin_cant_rad, err)))
		imufreq_error_prefix(err, "%s: ", o->fin_cant_name ? o->fin_cant_name : "fin cant");
	return rc;
}

/* The flight, timed. */
static int fly(const struct imufreq_simulate_run_options *o, struct imufreq_simulate_run_result *r,
               struct imufreq_error *err)
{
	struct imufreq_sim_vehicle veh;
	memset(&veh, 0, sizeof veh);
	int rc = vehicle(o, &veh, err);
	if (!rc) {
		struct imufreq_sim_options so;
		flight_options(o, &so);
		double t0 = now_s(CLOCK_MONOTONIC), c0 = now_s(CLOCK_PROCESS_CPUTIME_ID);
		rc = imufreq_sim_run(&veh, &so, &r->flight, err);
		r->wall_ms = MS_PER_S * (now_s(CLOCK_MONOTONIC) - t0);
		r->cpu_ms = MS_PER_S * (now_s(CLOCK_PROCESS_CPUTIME_ID) - c0);
	}
	imufreq_sim_vehicle_release(&veh);
	if (rc)
		imufreq_error_prefix(err, "%s: ", o->rocket_name ? o->rocket_name : "rocket");
	return rc;
}

int imufreq_simulate_run(const struct imufreq_simulate_run_options *o,
                         struct imufreq_simulate_run_result **out, struct imufreq_error *err)
{
	*out = NULL;
	if (!o->rocket)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "simulate: no rocket");
	struct imufreq_simulate_run_result *r = calloc(1, sizeof *r);
	if (!r)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	int rc = fly(o, r, err);
	if (rc)
		goto fail;
	struct imufreq_imu_mount mount = {o->imu_position_m[0], o->imu_position_m[1],
	                                  o->imu_position_m[2]};
	if (isnan(mount.x_m)) {
		struct imufreq_mass_props mp;
		imufreq_rocket_mass(o->rocket, 0.0, &mp);
		mount = (struct imufreq_imu_mount){mp.x_cg_m, 0.0, 0.0};
	}
	if ((rc = imufreq_sim_imu(r->flight, &o->sensor, &mount, o->seed, &r->log, err)))
		goto fail;
	*out = r;
	return IMUFREQ_OK;
fail:
	imufreq_simulate_run_result_free(r);
	return rc;
}
