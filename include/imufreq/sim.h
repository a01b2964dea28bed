/*
 * imufreq/sim.h: 6-DOF variable-mass flight simulator and the synthetic IMU it carries.
 *
 * The model (documented in imufreq(1), SIMULATE): a rigid body whose mass, CG and
 * inertia vary as propellant burns, thrust along body x through the nozzle exit, jet
 * damping and inertia-rate terms of a variable-mass body (paper Eqs. 3-4; Cornelisse,
 * Schoyer & Wakker, "Rocket Propulsion and Spaceflight Dynamics", 1979, ch. 11),
 * linear aerodynamics from Mach tables, flat non-rotating Earth, launch rail, wind,
 * impulses. Integrated with GSL odeiv2 (rk8pd, error per step bounded by rtol/atol).
 *
 * Frames and units: SI, radians. Launch-site frame NED with origin at the rail foot
 * (pos_ned_m[2] = -height above the site). Body axes x toward the nose, y right, z down
 * (DESIGN.md). The attitude quaternion quat = (w, x, y, z) rotates body vectors into
 * NED. Positions along the rocket (x_cg, x_cp, nozzle, IMU) from the nose tip, aft
 * positive. Time t in seconds since ignition; the pad segment before ignition has t < 0.
 */
#ifndef IMUFREQ_SIM_H
#define IMUFREQ_SIM_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdio.h>
#include "imufreq/atmosphere.h"
#include "imufreq/error.h"
#include "imufreq/rocket.h"
#include "imufreq/series.h"

/*
 * What the dynamics needs from a vehicle. Filled from a rocket file by
 * imufreq_sim_vehicle_from_rocket(), or from constants in tests. The callbacks must be
 * pure functions of their arguments (the integrator calls them at trial points).
 * Coefficients the vehicle lacks may be NaN: cm_alphadot, cl_p, cl_0 and ca_* are then
 * taken as 0; cn_alpha, x_cp_m and cm_q must be finite.
 */
struct imufreq_sim_vehicle {
	void *ctx;
	/* Mass properties at t (s since ignition), incl. rates (mdot >= 0 is outflow). */
	void (*mass)(void *ctx, double t_s, struct imufreq_mass_props *out);
	double (*thrust)(void *ctx, double t_s);     /* N, 0 outside the burn */
	/*
	 * Coefficients at mach with the pitch damping (cm_q, cm_alphadot) about x_cg_m, the
	 * CG at that moment (from the nose tip).
	 */
	void (*aero)(void *ctx, double mach, double x_cg_m, struct imufreq_aero_coeffs *out);
	void (*atmosphere)(void *ctx, double z_m, struct imufreq_atm *out); /* z above MSL */
	double burn_time_s;  /* thrust and mass flow end here (a breakpoint of the integration) */
	double nozzle_x_m;   /* nozzle exit from the nose tip */
	double s_ref_m2, l_ref_m;
	double length_m;     /* overall length (NaN when unknown) */
	/* Storage the vehicle owns (from imufreq_sim_vehicle_from_rocket or _add_fin_cant;
	 * NULL otherwise) and how imufreq_sim_vehicle_release frees it. */
	void *owned;
	void (*free_owned)(void *owned);
};

/*
 * A vehicle backed by a loaded rocket (borrowed: r must outlive v) and the USSA76
 * atmosphere. Needs the REFERENCE, MASS, MOTOR and AERO parts; EINVAL names what is
 * missing. A missing nozzle position defaults to the overall length.
 * Its aero callback follows imufreq_aero_rocket_at() (imufreq/aero.h), as `imufreq
 * theory` does: cm_q and cm_alphadot that the rocket computed from its geometry are
 * moved from the burnout CG of its tables to the CG of the moment (exact transfer,
 * imufreq_aero_transfer, with cn_q and cn_alphadot tabulated here on the same Mach grid);
 * tables the file gives are used as they are. Release with imufreq_sim_vehicle_release.
 */
IMUFREQ_API int imufreq_sim_vehicle_from_rocket(struct imufreq_sim_vehicle *v,
                                    const struct imufreq_rocket *r,
                                    struct imufreq_error *err);
/* Free what the vehicle owns (v->owned); NULL-safe, idempotent. */
IMUFREQ_API void imufreq_sim_vehicle_release(struct imufreq_sim_vehicle *v);

/* Mach grid of the fin-cant rolling moment: 0 to 5 in steps of 0.05. */
#define IMUFREQ_SIM_CANT_MACH_N 101
#define IMUFREQ_SIM_CANT_MACH_STEP 0.05

/*
 * Cant every fin of v by cant_rad more than rocket r's (src/sim/vehicle.c): v's aero
 * callback then adds the rolling moment Cl_delta(M) * cant_rad to cl_0 (a missing cl_0
 * counts as 0), with Cl_delta from the geometry of r (imufreq_aero_table with the
 * rocket's conditions, scaled to v's reference area and length) on the grid above,
 * interpolated (Steffen) and held constant outside it. v takes over what it owned; on
 * failure v is unchanged. Errors: r has no geometry section (IMUFREQ_ENODATA), ENOMEM,
 * ENUMERIC.
 */
IMUFREQ_API int imufreq_sim_vehicle_add_fin_cant(struct imufreq_sim_vehicle *v,
                                                 const struct imufreq_rocket *r, double cant_rad,
                                                 struct imufreq_error *err);

/* A force applied for a while: the paper's 0.2 s normal impulse. */
struct imufreq_sim_impulse {
	double t_s;          /* start, s since ignition */
	double dur_s;        /* duration (> 0); the force is constant over [t, t + dur) */
	double force_n[3];   /* body axes, N */
	double x_m;          /* point of application from the nose tip; NaN = at the CG */
};

enum imufreq_sim_flags {
	IMUFREQ_SIM_NO_GRAVITY = 1 << 0,  /* verification: switch gravity off */
	IMUFREQ_SIM_NO_AERO = 1 << 1,     /* verification: switch aerodynamics off */
	IMUFREQ_SIM_NO_APOGEE_STOP = 1 << 2, /* run on past apogee (until ground or t_max) */
	IMUFREQ_SIM_FREE_START = 1 << 3,  /* start in free flight from options.init_* */
	IMUFREQ_SIM_NO_THRUST = 1 << 4,   /* verification: thrust and mass flow off */
	/*
	 * End an integrator step on every output time, so that every sample is an
	 * integrator state. Default: samples by cubic Hermite interpolation between the
	 * integrator's own steps (at most 20 ms long), about 8x fewer right-hand-side
	 * evaluations at 1 kHz; the two differ by ~1e-4 of the oscillation amplitude.
	 */
	IMUFREQ_SIM_EXACT_OUTPUT = 1 << 5,
};

struct imufreq_sim_options {
	unsigned flags;                /* enum imufreq_sim_flags */
	/*
	 * Launch site (imufreq_sim_options_init: vertical rail of 0 m at sea level). A rail
	 * shorter than 1 cm is taken as 1 cm: the pad holds the rocket until it moves.
	 */
	double elevation_rad, azimuth_rad, rail_length_m, site_alt_m;
	double wind_ned_mps[3];        /* constant wind velocity (toward), NED */
	/*
	 * Turbulence: each NED component of the gust a first-order Gauss-Markov process
	 * with standard deviation turb_sigma_mps and correlation time turb_tau_s, sampled
	 * at turb_tau_s/8 and joined by a cubic spline (smooth, so the integrator is not
	 * forced into tiny steps). 0 = off. Seeded by turb_seed.
	 */
	double turb_sigma_mps, turb_tau_s;
	unsigned long turb_seed;
	/* Body-fixed asymmetries (the drivers of roll resonance). */
	double fin_misalignment_rad;   /* aerodynamic trim angle in the body x-z plane */
	double mass_offset_m;          /* CG offset from the roll axis along body y */
	double thrust_misalignment_rad;/* thrust tilted from body x in the x-z plane */
	double thrust_offset_m;        /* thrust line offset from the axis along body y */
	double iz_over_iy;             /* I_z / I_y (1 = axisymmetric; verification only) */
	const struct imufreq_sim_impulse *impulses; /* borrowed */
	size_t n_impulses;
	/* Initial state when IMUFREQ_SIM_FREE_START is set (t = 0, no rail, no pad). */
	double init_pos_ned_m[3], init_vel_ned_mps[3], init_quat[4], init_omega_rad_s[3];
	/* Integration and output. */
	double rtol, atol;             /* per-step error bound (default 1e-10, 1e-10) */
	double t_max_s;                /* stop here at the latest (default 1000 s) */
	double rate_hz;                /* output grid (default 1000 Hz), aligned to t = 0 */
	double pad_time_s;             /* samples at rest on the pad before ignition */
};

/* Defaults: see the comments above. */
IMUFREQ_API void imufreq_sim_options_init(struct imufreq_sim_options *o);

enum imufreq_sim_event_type {
	IMUFREQ_SIM_EV_IGNITION,
	IMUFREQ_SIM_EV_LIFTOFF,    /* first motion along the rail */
	IMUFREQ_SIM_EV_RAIL_EXIT,
	IMUFREQ_SIM_EV_BURNOUT,
	IMUFREQ_SIM_EV_MACH1_UP,   /* Mach 1 crossed accelerating */
	IMUFREQ_SIM_EV_MACH1_DOWN,
	IMUFREQ_SIM_EV_IMPULSE_START,
	IMUFREQ_SIM_EV_IMPULSE_END,
	IMUFREQ_SIM_EV_APOGEE,
	IMUFREQ_SIM_EV_GROUND,
	IMUFREQ_SIM_EV_TIME_LIMIT,
};
IMUFREQ_API const char *imufreq_sim_event_name(enum imufreq_sim_event_type t);

struct imufreq_sim_event {
	enum imufreq_sim_event_type type;
	double t_s, alt_m, airspeed_mps, mach;
};

/* The true state at one output time. */
struct imufreq_sim_sample {
	double t_s;
	int phase;                 /* 0 pad, 1 rail, 2 free flight */
	double pos_ned_m[3], vel_ned_mps[3], quat[4];
	double omega_rad_s[3];     /* p q r */
	double omega_dot_rad_s2[3];
	double roll_angle_rad;     /* integral of p since ignition */
	double alt_m;              /* above MSL */
	double alpha_rad, beta_rad, alpha_total_rad; /* NaN below 1 m/s airspeed */
	double airspeed_mps, mach, qbar_pa, rho_kgm3, pressure_pa, temp_k, sound_mps;
	double specific_force_cg_mps2[3]; /* body axes, what an accelerometer at the CG reads */
	double thrust_n;
	struct imufreq_mass_props mass;
	struct imufreq_aero_coeffs aero;
};

struct imufreq_sim_result {
	size_t n;                      /* samples, on the grid t = k / rate_hz */
	struct imufreq_sim_sample *s;
	size_t n_events;
	struct imufreq_sim_event events[64];
	double apogee_alt_m, apogee_t_s, max_mach, max_mach_t_s;
	double rail_exit_speed_mps;
	unsigned long rhs_evals, steps, failed_steps;
	double mass_offset_m;          /* copied from the options (the sensor needs it) */
	double s_ref_m2, l_ref_m;      /* copied from the vehicle (theory columns need them) */
};

/*
 * Fly. On success *out is owned by the caller (imufreq_sim_result_free). Fails with
 * EINVAL for bad options (message names the field), ENUMERIC when GSL fails (status in
 * the message), ENOMEM.
 */
IMUFREQ_API int imufreq_sim_run(const struct imufreq_sim_vehicle *v, const struct imufreq_sim_options *o,
                    struct imufreq_sim_result **out, struct imufreq_error *err);
IMUFREQ_API void imufreq_sim_result_free(struct imufreq_sim_result *r);

/* ---- sensor model (src/sim_sensor.c) ---- */

/*
 * One triad (accelerometer in m/s^2, gyro in rad/s). Applied in this order to the true
 * value x in sensor axes: y = (I + E) x + bias + n, then saturation at +-range, then
 * rounding to a multiple of resolution. E has the scale-factor errors on its diagonal
 * and the misalignments (cross-axis couplings, rad) off it. n is white Gaussian noise
 * with standard deviation noise_density * sqrt(rate_hz) per sample (the density is the
 * one-sided PSD level in unit/sqrt(Hz), i.e. the angle/velocity random walk).
 */
struct imufreq_sensor_triad {
	double noise_density;      /* unit/sqrt(Hz), 0 = none */
	double bias[3];            /* fixed bias */
	double bias_sigma;         /* plus a turn-on bias drawn once per axis, N(0, sigma) */
	double scale_factor[3];    /* fractional error (0.01 = +1 %) */
	double misalignment[6];    /* E_xy, E_xz, E_yx, E_yz, E_zx, E_zy, rad */
	double range;              /* saturation (>0), INFINITY = none */
	double resolution;         /* LSB, 0 = none */
};

struct imufreq_sensor_model {
	char name[64];
	struct imufreq_sensor_triad accel, gyro;
	/*
	 * An optional high-range axial accelerometer (ADXL375 class, as on TeleMega-type
	 * boards): channel accel_high along sensor x, modelled like accel (its x row).
	 */
	int has_accel_high;
	struct imufreq_sensor_triad accel_high;
	double baro_noise_pa, baro_resolution_pa;  /* 0 = none */
	double mount_deg[3];       /* sensor frame: roll, pitch, yaw (ZYX) from body axes */
};

/* Presets: "ideal", "mems-16g" (16 g / 2000 dps MEMS part), "mems-32g" (the same at 32 g),
 * "tactical". EINVAL otherwise. */
IMUFREQ_API int imufreq_sensor_preset(struct imufreq_sensor_model *m, const char *name,
                          struct imufreq_error *err);
/* Sensor JSON (imufreq-log(5), "Sensor model file"); errors name the JSON path. */
IMUFREQ_API int imufreq_sensor_parse(struct imufreq_sensor_model *m, const char *text, size_t len,
                         const char *name, struct imufreq_error *err);
IMUFREQ_API int imufreq_sensor_load(struct imufreq_sensor_model *m, const char *path,
                        struct imufreq_error *err);

/* Where the IMU sits: x from the nose tip (aft > 0); y, z from the roll axis. */
struct imufreq_imu_mount {
	double x_m, y_m, z_m;
};

/*
 * The log the IMU records along the simulated flight: channels ax ay az gx gy gz
 * pressure (and accel_high when the model has it) at every sample of r. Specific force at the sensor includes the lever-arm
 * terms omega_dot x r + omega x (omega x r), r from the (moving) CG to the IMU. All
 * randomness from gsl_rng_mt19937 seeded with seed: the same seed gives the same log.
 * *out is owned by the caller (imufreq_series_free).
 */
IMUFREQ_API int imufreq_sim_imu(const struct imufreq_sim_result *r, const struct imufreq_sensor_model *m,
                    const struct imufreq_imu_mount *pos, unsigned long seed,
                    struct imufreq_series **out, struct imufreq_error *err);

/* ---- `imufreq simulate` as one library call ---- */

/* Seconds on the pad before ignition in `imufreq simulate` (the analysis needs a still pad). */
#define IMUFREQ_SIMULATE_PAD_TIME_S 3.0

struct imufreq_simulate_run_options {
	const struct imufreq_rocket *rocket;  /* borrowed; REFERENCE, MASS, MOTOR and AERO */
	const char *rocket_name;              /* for messages */
	/*
	 * The flight (imufreq_sim_options_init, pad_time_s IMUFREQ_SIMULATE_PAD_TIME_S). The
	 * launch site (elevation, azimuth, rail, altitude, wind) is replaced by the rocket's
	 * launch section when it has one; turb_seed by seed.
	 */
	struct imufreq_sim_options sim;
	/* Constant wind that replaces the launch site's: speed (NaN, the default: none) and
	 * the compass direction it blows from. */
	double wind_speed_mps, wind_from_deg;
	double fin_cant_rad;                  /* imufreq_sim_vehicle_add_fin_cant; 0: none */
	const char *fin_cant_name;            /* names the cant in its errors ("fin cant") */
	struct imufreq_sensor_model sensor;   /* default: the "ideal" preset */
	/* IMU position (struct imufreq_imu_mount); x NaN (default): the lift-off CG, on the
	 * axis. */
	double imu_position_m[3];
	unsigned long seed;                   /* sensor noise and turbulence (default 1) */
};
IMUFREQ_API void imufreq_simulate_run_options_init(struct imufreq_simulate_run_options *o);

struct imufreq_simulate_run_result {
	struct imufreq_sim_result *flight;    /* the true flight, owned */
	struct imufreq_series *log;           /* what the IMU recorded, owned */
	double wall_ms, cpu_ms;               /* time the integration took */
};

/*
 * Fly the rocket and record its IMU (what `imufreq simulate` writes: the log with
 * imufreq_log_write_csv or imufreq_imfb_write, the truth with imufreq_report_truth_csv,
 * the summary with imufreq_report_simulate_summary). Errors name rocket_name. *out is
 * owned by the caller (imufreq_simulate_run_result_free).
 */
IMUFREQ_API int imufreq_simulate_run(const struct imufreq_simulate_run_options *o,
                                     struct imufreq_simulate_run_result **out,
                                     struct imufreq_error *err);
IMUFREQ_API void imufreq_simulate_run_result_free(struct imufreq_simulate_run_result *r);

#endif
