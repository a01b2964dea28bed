/*
 * imufreq/trajectory.h: a flight trajectory as the theory needs it (time, altitude,
 * airspeed, Mach, dynamic pressure, density, and what else the source provides), read
 * from imufreq's own trajectory CSV, an OpenRocket CSV export or a RocketPy export_data
 * CSV, or computed by a 3-DOF point-mass integration of a rocket file.
 * File formats: imufreq-rocket(5), TRAJECTORY FILES.
 *
 * Conventions: SI units. time_s is the source's time axis (OpenRocket and the point-mass
 * model: 0 at ignition); t_ignition_s says where ignition is on it, so that rocket-file
 * properties (given against time since ignition) are looked up at time_s - t_ignition_s.
 * alt_m is geometric altitude above mean sea level (a source that gives altitude above the
 * launch site gets the site altitude added). Airspeed is relative to the air.
 */
#ifndef IMUFREQ_TRAJECTORY_H
#define IMUFREQ_TRAJECTORY_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdio.h>
#include "imufreq/error.h"
#include "imufreq/rocket.h"

#define IMUFREQ_TRAJ_MAX_POINTS 50000000u /* size limit (rows) */
#define IMUFREQ_TRAJ_MAX_EVENTS 64

enum imufreq_traj_event_kind {
	IMUFREQ_EVENT_OTHER = 0,
	IMUFREQ_EVENT_IGNITION,
	IMUFREQ_EVENT_LIFTOFF,
	IMUFREQ_EVENT_RAIL_EXIT,
	IMUFREQ_EVENT_BURNOUT,
	IMUFREQ_EVENT_MACH1_UP,    /* Mach 1 crossed accelerating */
	IMUFREQ_EVENT_MACH1_DOWN,  /* Mach 1 crossed decelerating */
	IMUFREQ_EVENT_APOGEE,
};

struct imufreq_traj_event {
	int kind;          /* enum imufreq_traj_event_kind */
	double t_s;        /* on the trajectory's time axis */
	char name[32];     /* "rail_exit", "burnout", ... or the source's own name */
};

enum imufreq_traj_source {
	IMUFREQ_TRAJ_IMUFREQ = 1,
	IMUFREQ_TRAJ_OPENROCKET,
	IMUFREQ_TRAJ_ROCKETPY,
	IMUFREQ_TRAJ_POINT_MASS,
};

/* A plain result struct. Required columns are never NULL; optional ones are NULL when the
 * source lacks them (NaN entries mark single missing values). */
struct imufreq_trajectory {
	size_t n;
	int source;            /* enum imufreq_traj_source */
	double t_ignition_s;
	double s_ref_m2;       /* reference area of cn_alpha when the source has its own
	                          (OpenRocket), NaN when it is the rocket file's */
	double *time_s, *alt_m, *v_mps, *mach, *qbar_pa, *rho_kgm3;   /* required */
	double *p_rad_s;                                              /* roll rate */
	double *mass_kg, *ix_kgm2, *iy_kgm2, *x_cg_m, *x_cp_m, *cn_alpha;
	double *north_m, *east_m, *vz_mps;   /* position from the site, vertical speed */
	double *thrust_n, *drag_n;
	size_t n_events;
	struct imufreq_traj_event events[IMUFREQ_TRAJ_MAX_EVENTS];
	/* What the reader inferred or estimated, for the user (empty string if nothing). */
	char notes[1024];
};

enum imufreq_traj_column {
	IMUFREQ_TRAJ_COL_P = 1 << 0,
	IMUFREQ_TRAJ_COL_MASS = 1 << 1,   /* mass, ix, iy, x_cg together */
	IMUFREQ_TRAJ_COL_X_CP = 1 << 2,
	IMUFREQ_TRAJ_COL_CN_ALPHA = 1 << 3,
	IMUFREQ_TRAJ_COL_POSITION = 1 << 4, /* north, east, vz */
	IMUFREQ_TRAJ_COL_FORCES = 1 << 5,   /* thrust, drag */
};

/* Allocate n points with the required columns and the optional ones in cols (bitmask of
 * enum imufreq_traj_column). Arrays are filled with NaN. */
IMUFREQ_API int imufreq_trajectory_alloc(struct imufreq_trajectory **out, size_t n, unsigned cols,
                             struct imufreq_error *err);
IMUFREQ_API void imufreq_trajectory_free(struct imufreq_trajectory *t);

/*
 * OpenRocket exports: CN_alpha = CN / alpha only where |alpha| exceeds this. OpenRocket
 * prints five significant digits and computes CN linearly in alpha, so the ratio keeps
 * about four digits down to small angles; the bound only avoids dividing by an angle
 * printed as zero. (A 1 degree bound left most of a straight flight undefined.)
 */
#define IMUFREQ_TRAJ_CN_MIN_AOA_DEG 0.05

/* Time of the first event of this kind, or NaN. */
IMUFREQ_API double imufreq_trajectory_event_time(const struct imufreq_trajectory *t, int kind);
/* Add an event (ignored beyond IMUFREQ_TRAJ_MAX_EVENTS). */
IMUFREQ_API void imufreq_trajectory_add_event(struct imufreq_trajectory *t, int kind, double t_s,
                                  const char *name);

/*
 * Read a trajectory file ("-" = stdin), detecting the format from its header:
 * imufreq CSV (first line "time_s,..."), OpenRocket export (a "# Time (s),..." header
 * line after "#" comments, or its own "# Event ... occurred at t=..." lines), RocketPy
 * export_data ("# Time (s), X (m), ..." with its variable names).
 * site_altitude_m is added to altitudes given above the launch site (OpenRocket; RocketPy's
 * "Altitude AGL"), and is the site for the atmosphere where the file has no density.
 * Densities, Mach numbers and dynamic pressures the file does not give come from USSA76.
 * Errors name the file and line: "flight.csv:17: v_mps: \"1.2.3\" is not a number".
 */
IMUFREQ_API int imufreq_trajectory_read(struct imufreq_trajectory **out, const char *path,
                            double site_altitude_m, struct imufreq_error *err);
/* The same from text in memory (name for messages). */
IMUFREQ_API int imufreq_trajectory_parse(struct imufreq_trajectory **out, const char *text, size_t len,
                             const char *name, double site_altitude_m,
                             struct imufreq_error *err);

/*
 * Write imufreq's trajectory CSV: the header line, then one row per point with %.17g
 * numbers; optional columns only when present; events as "# event NAME T_S" lines
 * before the header.
 */
IMUFREQ_API int imufreq_trajectory_write_csv(FILE *fp, const struct imufreq_trajectory *t,
                                 struct imufreq_error *err);

/*
 * Event names of the trajectory files, either way: "ignition", "liftoff", "rail_exit"
 * (OpenRocket's "launchrod" too), "burnout", "mach1_up", "mach1_down", "apogee", case
 * insensitive. An unknown name is IMUFREQ_EVENT_OTHER; an unknown kind is "event".
 */
IMUFREQ_API int imufreq_trajectory_event_kind(const char *name);
IMUFREQ_API const char *imufreq_trajectory_event_name(int kind);

struct imufreq_point_mass_options {
	double dt_out_s;    /* output interval, s (default 0.01) */
	double rtol, atol;  /* ODE tolerances (default 1e-9 relative, 1e-6 absolute) */
	double t_max_s;     /* stop here if apogee is not reached (default 3600) */
	int to_ground;      /* 0: stop at apogee (default); 1: continue ballistically to z = site */
	int drag;           /* 1 (default): drag on; 0: vacuum (for tests) */
	int thrust;         /* 1 (default): thrust on; 0: off, start at v0 along the rail */
	double v0_mps;      /* initial speed along the rail (default 0) */
	int constant_gravity; /* 1: g0 everywhere (for tests); 0 (default): g(z) of USSA76 */
};
IMUFREQ_API void imufreq_point_mass_options_init(struct imufreq_point_mass_options *o);

/*
 * 3-DOF point-mass trajectory of the rocket file (mass, motor, aero.ca_on/ca_off and
 * reference needed; launch defaults to vertical): on the rail the motion is constrained
 * along it (no sliding back); after it, thrust acts along the airspeed vector, drag
 * q S C_A(Mach) against it, gravity g(z) of USSA76, in a flat-earth frame (north, east,
 * up) with the file's constant wind. The roll rate follows
 * I_x p' = qbar S l (Cl_0 + Cl_p p l/(2V)) when aero gives cl_p (0 otherwise). Integrated
 * with GSL's rk8pd driver to the stated tolerance; events rail exit, burnout, Mach 1 (both
 * directions) and apogee are located to 1e-9 s by re-integration.
 */
IMUFREQ_API int imufreq_trajectory_point_mass(struct imufreq_trajectory **out,
                                  const struct imufreq_rocket *r,
                                  const struct imufreq_point_mass_options *o,
                                  struct imufreq_error *err);

#endif
