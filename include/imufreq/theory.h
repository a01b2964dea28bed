/*
 * imufreq/theory.h: short-period (pitching) frequency, damping and roll resonance of a
 * finned rocket at one flight state, and along a trajectory.
 *
 * Linear short-period model (paper Eq. 1 with the corrections of DESIGN.md and
 * refs/theory.md section 0): with N_alpha = CN_alpha qbar S / m > 0 (the normal-force
 * slope, positive for a lifting body; the paper's Eq. 1 uses Nelson's Z_alpha = -N_alpha),
 *   alpha' = -(N_alpha/V) alpha + q,  q' = M_alpha alpha + M_alphadot alpha' + M_q q,
 * so that
 *   omega_n^2      = -M_alpha - M_q N_alpha / V,
 *   2 zeta omega_n = N_alpha / V - M_q - M_alphadot,
 * with the rate derivatives made dimensional with the l/(2V) factor the paper omits:
 *   M_alpha    = Cm_alpha qbar S l / I_y,
 *   M_q        = Cm_q qbar S l / I_y * l / (2V),   M_alphadot likewise.
 * Cm_alpha about the CG is -CN_alpha (x_cp - x_cg) / l (positions from the nose, aft > 0).
 * Then (paper Eq. 2) omega = omega_n sqrt(1 - zeta^2), omega_r = omega_n sqrt(1 - 2 zeta^2).
 * Rolling rocket (McCoy ch. 10; refs/theory.md section 2): P = p I_x/I_y, non-rolling-frame
 * modes omega_1,2 = P/2 +- sqrt(P^2/4 + omega_n^2) (omega_1 > 0 fast/nutation, omega_2 < 0
 * slow/precession), seen by a body-fixed IMU as omega_1,2 - p; roll resonance at
 * p_crit = omega_n / sqrt(1 - I_x/I_y).
 */
#ifndef IMUFREQ_THEORY_H
#define IMUFREQ_THEORY_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/rocket.h"
#include "imufreq/trajectory.h"

struct imufreq_sp_input {   /* one flight state; SI */
	double v_mps, rho_kgm3, mach;           /* airspeed, density, Mach */
	double mass_kg, ix_kgm2, iy_kgm2, x_cg_m;
	double cn_alpha, x_cp_m, cm_q, cm_alphadot;  /* per rad; rates per (q l/(2V)) */
	double s_ref_m2, l_ref_m;
	double p_rad_s;                          /* roll rate (0 if unknown) */
};

struct imufreq_sp_result {
	double qbar_pa, n_alpha, m_alpha, m_q, m_alphadot, cm_alpha, static_margin_cal;
	double omega_n, zeta, omega, omega_r;    /* rad/s; NaN where undefined */
	double omega_1, omega_2;                 /* non-rolling modes, P/2 +- sqrt(P^2/4+wn^2) */
	double omega_1_body, omega_2_body;       /* as a body-fixed IMU sees them (minus p) */
	double p_crit;                           /* omega_n / sqrt(1 - Ix/Iy) */
	const char *undefined_reason;            /* NULL, or why some values are NaN */
	/* Added after the shared contract: */
	double gyro_p;                           /* P = p I_x / I_y, rad/s */
};

/*
 * Evaluate the model at one state. Units: n_alpha = CN_alpha qbar S / m in m/s^2 per rad,
 * m_alpha in 1/s^2, m_q and m_alphadot in 1/s, cm_alpha per rad about x_cg,
 * static_margin_cal = (x_cp - x_cg) / l_ref (calibres when l_ref is the diameter).
 *
 * Every output is computed that can be; the rest is NaN and undefined_reason (a static
 * string) names the first reason: zero airspeed, a coefficient not given (NaN input),
 * statically unstable or neutral (omega_n^2 <= 0), overdamped (zeta >= 1, no omega),
 * zeta >= 1/sqrt(2) (no omega_r), I_x >= I_y (no p_crit). Those cases return IMUFREQ_OK.
 * Returns IMUFREQ_EINVAL (outputs NaN, reason set) for non-physical inputs: negative or
 * non-finite airspeed or density, mass, I_y, S or l not positive, I_x negative.
 */
IMUFREQ_API int imufreq_theory_short_period(const struct imufreq_sp_input *in,
                                struct imufreq_sp_result *out);

/* ---- along a trajectory ---- */

enum imufreq_theory_phase {
	IMUFREQ_PHASE_PAD = 0,   /* before ignition */
	IMUFREQ_PHASE_RAIL,      /* ignition to rail exit (when the trajectory has the event) */
	IMUFREQ_PHASE_BOOST,     /* rail exit (or ignition) to burnout */
	IMUFREQ_PHASE_COAST,     /* burnout to apogee */
	IMUFREQ_PHASE_DESCENT,   /* after apogee */
};

/* Where a point's inputs came from (bits of imufreq_theory_point.sources). */
enum imufreq_theory_source {
	IMUFREQ_SRC_MASS_TRAJ = 1 << 0,   /* mass, I_x, I_y, x_cg from the trajectory */
	IMUFREQ_SRC_MASS_ROCKET = 1 << 1, /* ... from the rocket file's schedule */
	IMUFREQ_SRC_CN_TRAJ = 1 << 2,     /* CN_alpha from the trajectory (OpenRocket estimate) */
	IMUFREQ_SRC_CN_ROCKET = 1 << 3,
	IMUFREQ_SRC_XCP_TRAJ = 1 << 4,
	IMUFREQ_SRC_XCP_ROCKET = 1 << 5,
	IMUFREQ_SRC_CMAD_ZERO = 1 << 6,   /* Cm_alphadot not given, taken as 0 */
	IMUFREQ_SRC_P_FIXED = 1 << 7,     /* roll rate from the options */
	IMUFREQ_SRC_P_TRAJ = 1 << 8,      /* roll rate from the trajectory */
};

struct imufreq_theory_options {
	double roll_rate_rad_s;  /* NaN (default): the trajectory's roll rate, 0 where absent */
	int cm_alphadot_zero;    /* 1 (default): a missing Cm_alphadot is taken as 0 (refs 4.4:
	                            negligible without lifting surfaces ahead) and flagged;
	                            0: missing, so zeta is NaN */
};
IMUFREQ_API void imufreq_theory_options_init(struct imufreq_theory_options *o);

struct imufreq_theory_point {
	double t_s;              /* trajectory time */
	int phase;               /* enum imufreq_theory_phase */
	unsigned sources;        /* enum imufreq_theory_source bits */
	double alt_m;
	struct imufreq_sp_input in;   /* the state the model was evaluated at */
	struct imufreq_sp_result sp;  /* the results (sp.undefined_reason: static string) */
};

/*
 * The model at every point of trajectory t. Inputs per point: airspeed, density and Mach
 * from the trajectory; mass properties from the trajectory where it has them (OpenRocket,
 * the point-mass model), else from rocket r at time t - t_ignition; CN_alpha, x_cp, Cm_q,
 * Cm_alphadot from r's Mach tables, else CN_alpha and x_cp from the trajectory (CN_alpha
 * rescaled to r's reference area); S and l from r. r may be NULL only if the trajectory
 * has everything but the damping (then zeta is NaN). *out (n = t->n entries) is owned by
 * the caller (free()).
 */
IMUFREQ_API int imufreq_theory_along(const struct imufreq_rocket *r, const struct imufreq_trajectory *t,
                         const struct imufreq_theory_options *o,
                         struct imufreq_theory_point **out, struct imufreq_error *err);

#define IMUFREQ_THEORY_MAX_WINDOWS 32

struct imufreq_theory_summary {
	/* Boost and coast points only (not pad, rail, descent). */
	double f_boost_min_hz, f_boost_max_hz;   /* omega_n / 2 pi over defined boost points */
	double f_coast_min_hz, f_coast_max_hz;   /* ... coast points (NaN if none) */
	double zeta_min, t_zeta_min;             /* minimum damping ratio (boost and coast) */
	double mach_max, t_mach_max, alt_max_m, qbar_max_pa;
	size_t n_points, n_undefined;            /* points with omega_n NaN (boost, coast) */
	const char *first_reason;                /* first undefined_reason met, or NULL */
	unsigned sources;                        /* OR of all points' sources */
	/* Intervals where |p| is within tol of p_crit (boost and coast). */
	size_t n_windows;
	struct {
		double t0_s, t1_s;
		double closest_ratio;                /* |p|/p_crit closest to 1 in the interval */
	} windows[IMUFREQ_THEORY_MAX_WINDOWS];
	size_t n_windows_dropped;                /* beyond IMUFREQ_THEORY_MAX_WINDOWS */
};

/* Summarise points; tol is the relative roll-resonance band (0.1 for 10 %). */
IMUFREQ_API void imufreq_theory_summarize(const struct imufreq_theory_point *p, size_t n, double tol,
                              struct imufreq_theory_summary *s);

/* ---- `imufreq theory` as one library call ---- */

/* Default roll-resonance band: |p| within 10 % of p_crit. */
#define IMUFREQ_THEORY_BAND_DEFAULT 0.1

struct imufreq_theory_run_options {
	const struct imufreq_rocket *rocket;          /* borrowed; required */
	/* Borrowed; NULL (default): the 3-DOF point-mass trajectory of the rocket. */
	const struct imufreq_trajectory *trajectory;
	/* Names of the two inputs for messages and the report (rocket.file, trajectory.file);
	 * trajectory_name NULL for the point-mass trajectory. */
	const char *rocket_name, *trajectory_name;
	struct imufreq_theory_options theory;         /* imufreq_theory_options_init */
	struct imufreq_point_mass_options point_mass; /* imufreq_point_mass_options_init */
	double band;       /* roll-resonance band, 0 < band < 1 (IMUFREQ_THEORY_BAND_DEFAULT) */
};
IMUFREQ_API void imufreq_theory_run_options_init(struct imufreq_theory_run_options *o);

struct imufreq_theory_run_result {
	/* The trajectory used: the caller's (borrowed) or the point-mass one (owned here). */
	const struct imufreq_trajectory *trajectory;
	struct imufreq_trajectory *point_mass;        /* owned; NULL with a caller's trajectory */
	struct imufreq_theory_point *points;          /* trajectory->n, owned */
	struct imufreq_theory_summary summary;        /* with options.band */
};

/*
 * The model along the trajectory and its summary (what `imufreq theory` prints and writes;
 * the report writers are in imufreq/report.h). Errors name rocket_name. On success *out is
 * owned by the caller (imufreq_theory_run_result_free).
 */
IMUFREQ_API int imufreq_theory_run(const struct imufreq_theory_run_options *o,
                                   struct imufreq_theory_run_result **out,
                                   struct imufreq_error *err);
IMUFREQ_API void imufreq_theory_run_result_free(struct imufreq_theory_run_result *r);

#endif
