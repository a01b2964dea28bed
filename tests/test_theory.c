/* Short-period theory at one state: imufreq_theory_short_period(). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_rng.h>

#include "imufreq/aero.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "imufreq/trajectory.h"
#include "tap.h"

/*
 * Closed form against the eigenvalues of the 2-state system (alpha, q):
 *   alpha' = -(N/V) alpha + q
 *   q'     = M_alpha alpha + M_alphadot alpha' + M_q q
 *          = (M_alpha - M_alphadot N/V) alpha + (M_q + M_alphadot) q.
 * For a complex pair lambda = -zeta wn +- i wn sqrt(1-zeta^2): |lambda| = wn,
 * -Re(lambda)/|lambda| = zeta. The derivatives are recomputed here from the coefficients.
 */
static void check_eigen(const struct imufreq_sp_input *in, int idx)
{
	struct imufreq_sp_result r;
	int st = imufreq_theory_short_period(in, &r);
	double q = 0.5 * in->rho_kgm3 * in->v_mps * in->v_mps;
	double k = q * in->s_ref_m2 * in->l_ref_m / in->iy_kgm2;
	double nv = in->cn_alpha * q * in->s_ref_m2 / in->mass_kg / in->v_mps;
	double ma = -in->cn_alpha * (in->x_cp_m - in->x_cg_m) / in->l_ref_m * k;
	double mq = in->cm_q * k * in->l_ref_m / (2 * in->v_mps);
	double mad = in->cm_alphadot * k * in->l_ref_m / (2 * in->v_mps);
	double a[4] = {-nv, 1.0, ma - mad * nv, mq + mad};
	gsl_matrix_view A = gsl_matrix_view_array(a, 2, 2);
	gsl_vector_complex *ev = gsl_vector_complex_alloc(2);
	gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(2);
	int gst = gsl_eigen_nonsymm(&A.matrix, ev, w);
	/* Product and sum of the eigenvalues also cover real (overdamped) pairs. */
	gsl_complex l0 = gsl_vector_complex_get(ev, 0);
	gsl_complex l1 = gsl_vector_complex_get(ev, 1);
	gsl_complex prod = gsl_complex_mul(l0, l1);
	double wn = sqrt(GSL_REAL(prod));
	double zeta = -GSL_REAL(gsl_complex_add(l0, l1)) / (2 * wn);
	tap_ok(st == IMUFREQ_OK && gst == GSL_SUCCESS, "state %d: computed (%s pair)", idx,
	       GSL_IMAG(l0) != 0 ? "complex" : "real");
	char name[64];
	snprintf(name, sizeof name, "state %d: omega_n^2 = lambda_1 lambda_2", idx);
	tap_close(r.omega_n, wn, 1e-9, 0, name);
	snprintf(name, sizeof name, "state %d: 2 zeta omega_n = -(lambda_1 + lambda_2)", idx);
	tap_close(r.zeta, zeta, 1e-9, 0, name);
	if (GSL_IMAG(l0) != 0) {
		snprintf(name, sizeof name, "state %d: omega = |Im(lambda)|", idx);
		tap_close(r.omega, fabs(GSL_IMAG(l0)), 1e-9, 0, name);
	} else {
		tap_ok(isnan(r.omega), "state %d: real pair, omega NaN", idx);
	}
	gsl_eigen_nonsymm_free(w);
	gsl_vector_complex_free(ev);
}

static struct imufreq_sp_input finner(void)
{
	struct imufreq_sp_input in = {0};
	in.v_mps = 1.077 * 340.294;
	in.rho_kgm3 = 1.225;
	in.mach = 1.077;
	in.mass_kg = 1.5894;
	in.ix_kgm2 = 1.92e-4;
	in.iy_kgm2 = 97.85e-4;
	in.x_cg_m = 5.5 * 0.03;
	in.cn_alpha = 18.47;
	in.x_cp_m = (5.5 + 52.65 / 18.47) * 0.03; /* Cm_alpha = -52.65 about the 5.5-cal CG */
	in.cm_q = -322;                          /* range data give Cm_q + Cm_alphadot */
	in.cm_alphadot = 0;
	in.s_ref_m2 = M_PI * 0.03 * 0.03 / 4;
	in.l_ref_m = 0.03;
	return in;
}

static struct imufreq_rocket *rocket(const char *json)
{
	struct imufreq_rocket *r = NULL;
	struct imufreq_error err = {0};
	if (imufreq_aero_rocket_parse(&r, json, strlen(json), "t.json", NULL, &err) != 0)
		tap_ok(0, "rocket parses: %s", err.msg);
	return r;
}

static struct imufreq_trajectory *traj(const char *text)
{
	struct imufreq_trajectory *t = NULL;
	struct imufreq_error err = {0};
	if (imufreq_trajectory_parse(&t, text, strlen(text), "t.csv", 0, &err) != 0)
		tap_ok(0, "trajectory parses: %s", err.msg);
	return t;
}

static void test_along(void)
{
	struct imufreq_error err = {0};
	/* Mass schedule from the rocket file; constant aero; the CG moves during the burn. */
	struct imufreq_rocket *r = rocket(
		"{\"reference\": {\"diameter_m\": 0.12},"
		" \"mass\": {\"liftoff\": {\"mass_kg\": 27.3, \"x_cg_m\": 1.3, \"ix_kgm2\": 0.06, \"iy_kgm2\": 6},"
		"  \"burnout\": {\"mass_kg\": 10.6, \"x_cg_m\": 1.1, \"ix_kgm2\": 0.03, \"iy_kgm2\": 3.6}},"
		" \"motor\": {\"thrust_n\": 5925, \"burn_time_s\": 4.25},"
		" \"aero\": {\"cn_alpha\": [[0, 9]], \"x_cp_m\": [[0, 1.5]], \"cm_q\": [[0, -800]]}}");
	struct imufreq_trajectory *t = traj(
		"# event burnout 4.25\n# event apogee 30\n"
		"time_s,alt_m,v_mps,p_rad_s\n-1,0,0,0\n1,500,300,10\n2,1500,500,20\n5,4000,700,30\n"
		"20,9000,300,40\n31,10000,10,50\n");
	struct imufreq_theory_point *p = NULL;
	int st = imufreq_theory_along(r, t, NULL, &p, &err);
	if (tap_ok(st == 0 && p, "theory along a trajectory (%s)", err.msg)) {
		tap_ok(p[0].phase == IMUFREQ_PHASE_PAD && p[1].phase == IMUFREQ_PHASE_BOOST &&
		       p[3].phase == IMUFREQ_PHASE_COAST && p[4].phase == IMUFREQ_PHASE_COAST &&
		       p[5].phase == IMUFREQ_PHASE_DESCENT, "phases from the events");
		struct imufreq_mass_props m;
		imufreq_rocket_mass(r, 2.0, &m);
		tap_close(p[2].sp.cm_alpha, -9 * (1.5 - m.x_cg_m) / 0.12, 1e-14, 0,
		          "Cm_alpha about the CG at t = 2 s");
		tap_close(p[2].in.iy_kgm2, m.iy_kgm2, 1e-15, 0, "I_y from the rocket schedule");
		tap_ok((p[2].sources & IMUFREQ_SRC_MASS_ROCKET) && (p[2].sources & IMUFREQ_SRC_CMAD_ZERO) &&
		       (p[2].sources & IMUFREQ_SRC_P_TRAJ), "sources: rocket mass, Cm_alphadot = 0, p "
		       "from the trajectory");
		tap_close(p[2].in.p_rad_s, 20, 0, 0, "roll rate from the trajectory");
		tap_ok(isnan(p[0].sp.omega_n) && p[0].sp.undefined_reason != NULL,
		       "no airspeed on the pad: omega_n missing, reason '%s'", p[0].sp.undefined_reason);
		/* Same point by hand through the single-state function. */
		struct imufreq_sp_result one;
		imufreq_theory_short_period(&p[3].in, &one);
		tap_close(p[3].sp.omega_n, one.omega_n, 1e-15, 0, "consistent with the single state");
		struct imufreq_theory_summary s;
		imufreq_theory_summarize(p, t->n, 0.1, &s);
		double fb0 = fmin(p[1].sp.omega_n, p[2].sp.omega_n) / (2 * M_PI);
		tap_close(s.f_boost_min_hz, fb0, 1e-15, 0, "summary: boost frequency minimum");
		tap_close(s.f_coast_max_hz, fmax(p[3].sp.omega_n, p[4].sp.omega_n) / (2 * M_PI), 1e-15,
		          0, "summary: coast frequency maximum");
		tap_close(s.mach_max, p[3].in.mach, 0, 0, "summary: max Mach");
		free(p);
	}
	/* Fixed roll rate; strict Cm_alphadot. */
	struct imufreq_theory_options o;
	imufreq_theory_options_init(&o);
	o.roll_rate_rad_s = 12.5;
	o.cm_alphadot_zero = 0;
	st = imufreq_theory_along(r, t, &o, &p, &err);
	tap_ok(st == 0 && p[2].in.p_rad_s == 12.5 && isnan(p[2].sp.zeta) &&
	       isfinite(p[2].sp.omega_n), "fixed roll rate; Cm_alphadot missing -> zeta NaN");
	free(p);
	imufreq_trajectory_free(t);

	/*
	 * Resonance windows: constant state, p ramps linearly through p_crit. With
	 * p = k t the band |p/p_crit - 1| <= 0.1 is t in [0.9, 1.1] p_crit / k.
	 */
	struct imufreq_sp_input in = finner();
	struct imufreq_sp_result rr;
	imufreq_theory_short_period(&in, &rr);
	size_t n = 2001;
	struct imufreq_theory_point *q = calloc(n, sizeof *q);
	double k = 2 * rr.p_crit / 2.0; /* p reaches 2 p_crit at t = 2 s */
	for (size_t i = 0; i < n; i++) {
		q[i].t_s = i * 0.001;
		q[i].phase = IMUFREQ_PHASE_COAST;
		q[i].in = in;
		q[i].in.p_rad_s = k * q[i].t_s;
		imufreq_theory_short_period(&q[i].in, &q[i].sp);
	}
	struct imufreq_theory_summary s;
	imufreq_theory_summarize(q, n, 0.1, &s);
	double t0 = 0.9 * rr.p_crit / k, t1 = 1.1 * rr.p_crit / k;
	/* p_crit does not depend on p, so the band is exact up to the 1 ms grid. */
	tap_ok(s.n_windows == 1 && fabs(s.windows[0].t0_s - t0) <= 0.0015 &&
	       fabs(s.windows[0].t1_s - t1) <= 0.0015 && fabs(s.windows[0].closest_ratio - 1) < 1e-3,
	       "one resonance window [%.4f, %.4f] s, expected [%.4f, %.4f]",
	       s.n_windows ? s.windows[0].t0_s : (double)NAN, s.n_windows ? s.windows[0].t1_s : (double)NAN, t0, t1);
	free(q);
	imufreq_rocket_free(r);

	/* An OpenRocket-like trajectory with mass columns and a CN estimate; the rocket file
	 * gives only damping: CN_alpha rescaled from the export's reference area. */
	r = rocket("{\"reference\": {\"diameter_m\": 0.1}, \"aero\": {\"cm_q\": [[0, -900]]}}");
	t = traj("# Time (s),Altitude (m),Total velocity (m/s),Mass (kg),"
	         "Longitudinal moment of inertia (kg\xc2\xb7m\xc2\xb2),"
	         "Rotational moment of inertia (kg\xc2\xb7m\xc2\xb2),CG location (cm),"
	         "CP location (cm),Angle of attack (rad),Normal force coefficient (\xe2\x80\x8b),"
	         "Reference area (cm\xc2\xb2)\n"
	         "1,100,200,20,10,0.05,150,180,0.05,0.5,157.08\n");
	st = imufreq_theory_along(r, t, NULL, &p, &err);
	if (tap_ok(st == 0, "OpenRocket-like trajectory + damping-only rocket (%s)", err.msg)) {
		double s_ref = M_PI * 0.01 / 4;
		tap_close(p[0].in.cn_alpha, 10 * 0.0157080 / s_ref, 1e-5, 0,
		          "CN_alpha = CN/alpha rescaled to the rocket's S_ref");
		tap_ok((p[0].sources & IMUFREQ_SRC_MASS_TRAJ) && (p[0].sources & IMUFREQ_SRC_CN_TRAJ) &&
		       (p[0].sources & IMUFREQ_SRC_XCP_TRAJ) && p[0].in.x_cg_m == 1.5 &&
		       isfinite(p[0].sp.zeta), "mass, CN_alpha and CP from the trajectory");
		free(p);
	}
	imufreq_trajectory_free(t);
	imufreq_rocket_free(r);
}

int main(void)
{
	gsl_set_error_handler_off();
	struct imufreq_sp_result r;

	/* 1. Closed form vs GSL eigenvalues, several constant-coefficient states. */
	struct imufreq_sp_input base = finner();
	check_eigen(&base, 0);
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 20261212);
	for (int i = 1; i <= 20; i++) {
		struct imufreq_sp_input in = base;
		in.v_mps = 30 + 900 * gsl_rng_uniform(rng);
		in.rho_kgm3 = 0.01 + 1.2 * gsl_rng_uniform(rng);
		in.mass_kg = 1 + 50 * gsl_rng_uniform(rng);
		in.iy_kgm2 = 0.01 + 20 * gsl_rng_uniform(rng);
		in.ix_kgm2 = in.iy_kgm2 * 0.05 * gsl_rng_uniform(rng);
		in.s_ref_m2 = 0.001 + 0.05 * gsl_rng_uniform(rng);
		in.l_ref_m = sqrt(4 * in.s_ref_m2 / M_PI);
		in.x_cg_m = 1 + gsl_rng_uniform(rng);
		in.cn_alpha = 2 + 15 * gsl_rng_uniform(rng);
		in.x_cp_m = in.x_cg_m + in.l_ref_m * (0.5 + 3 * gsl_rng_uniform(rng));
		in.cm_q = -(50 + 2000 * gsl_rng_uniform(rng));
		in.cm_alphadot = -200 * gsl_rng_uniform(rng) + 20;
		check_eigen(&in, i);
	}

	/*
	 * 2. Basic Finner at sea level, M 1.077 (refs/theory.md section 1: d = 30 mm,
	 * m = 1.5894 kg, Iy = 97.85 kg cm^2, Ix = 1.92 kg cm^2, CG 5.5 cal; DREV-TM-9703
	 * Table IX: CN_alpha 18.47, Cm_alpha -52.65, Cm_q + Cm_alphadot -322), by hand:
	 *   V = 1.077 * 340.294 = 366.497 m/s;  qbar = 0.6125 * 366.497^2 = 82 270.9 Pa
	 *   S = pi 0.03^2/4 = 7.06858e-4 m^2;  qbar S = 58.1538 N;  qbar S d / Iy = 178.295 1/s^2
	 *   N_alpha = 18.47 * 58.1538 / 1.5894 = 675.79 m/s^2;  N_alpha/V = 1.84392 1/s
	 *   M_alpha = -52.65 * 178.295 = -9387.2 1/s^2
	 *   M_q = -322 * 178.295 * 0.03/(2 * 366.497) = -2.34972 1/s
	 *   omega_n^2 = 9387.2 + 2.34972 * 1.84392 = 9391.56;  omega_n = 96.910 rad/s (15.42 Hz)
	 *   zeta = (1.84392 + 2.34972) / (2 * 96.910) = 0.021637
	 *   p_crit = 96.910 / sqrt(1 - 1.92/97.85) = 96.910 / 0.990141 = 97.875 rad/s
	 * (refs/theory.md section 0 quotes zeta 0.022 at M 1.08; the paper's signs give 0.003.)
	 */
	struct imufreq_sp_input bf = finner();
	tap_ok(imufreq_theory_short_period(&bf, &r) == IMUFREQ_OK && r.undefined_reason == NULL,
	       "Basic Finner: everything defined");
	tap_close(r.qbar_pa, 82270.9, 1e-5, 0, "Basic Finner qbar");
	tap_close(r.n_alpha, 675.79, 2e-5, 0, "Basic Finner N_alpha");
	tap_close(r.m_alpha, -9387.2, 1e-5, 0, "Basic Finner M_alpha");
	tap_close(r.cm_alpha, -52.65, 1e-12, 0, "Basic Finner Cm_alpha about the CG");
	tap_close(r.static_margin_cal, 2.8506, 1e-4, 0, "Basic Finner static margin");
	tap_close(r.m_q, -2.34972, 1e-5, 0, "Basic Finner M_q (with l/(2V))");
	tap_close(r.omega_n, 96.910, 1e-5, 0, "Basic Finner omega_n");
	tap_close(r.zeta, 0.021637, 5e-5, 0, "Basic Finner zeta");
	tap_close(r.p_crit, 97.875, 1e-5, 0, "Basic Finner p_crit");
	tap_close(r.omega_1, 96.910, 1e-5, 0, "no roll: omega_1 = omega_n");
	tap_close(r.omega_2, -96.910, 1e-5, 0, "no roll: omega_2 = -omega_n");

	/* 3. Modes of a rolling rocket, random inputs: product and sum of the roots. */
	for (int i = 0; i < 200; i++) {
		struct imufreq_sp_input in = base;
		in.v_mps = 50 + 800 * gsl_rng_uniform(rng);
		in.rho_kgm3 = 0.05 + gsl_rng_uniform(rng);
		in.ix_kgm2 = in.iy_kgm2 * 0.2 * gsl_rng_uniform(rng);
		in.p_rad_s = (gsl_rng_uniform(rng) - 0.5) * 4000;
		imufreq_theory_short_period(&in, &r);
		double P = in.p_rad_s * in.ix_kgm2 / in.iy_kgm2;
		double wn2 = r.omega_n * r.omega_n;
		int ok = fabs(r.omega_1 * r.omega_2 + wn2) <= 1e-12 * wn2 &&
		         fabs(r.omega_1 + r.omega_2 - P) <= 1e-12 * (fabs(P) + r.omega_n) &&
		         r.omega_1 > 0 && r.omega_2 < 0 &&
		         fabs(r.omega_1_body - (r.omega_1 - in.p_rad_s)) <= 1e-12 * (fabs(in.p_rad_s) + r.omega_1) &&
		         fabs(r.gyro_p - P) <= 1e-15 * fabs(P);
		if (!ok || i % 50 == 0)
			tap_ok(ok, "random %d: omega_1 omega_2 = -omega_n^2 (%.6g vs %.6g), "
			       "omega_1 + omega_2 = P (%.6g vs %.6g)", i, r.omega_1 * r.omega_2, -wn2,
			       r.omega_1 + r.omega_2, P);
	}
	/* Fast mode at p = p_crit equals p (the trim is body-fixed: zero body frequency). */
	bf.p_rad_s = 97.875047;
	imufreq_theory_short_period(&bf, &r);
	bf.p_rad_s = r.p_crit;
	imufreq_theory_short_period(&bf, &r);
	tap_close(r.omega_1_body, 0, 0, 1e-9, "at p = p_crit the fast mode is body-fixed");

	/* 4. Undefined values carry a reason; non-physical inputs fail. */
	struct imufreq_sp_input in = finner();
	in.v_mps = 0;
	tap_ok(imufreq_theory_short_period(&in, &r) == IMUFREQ_OK && isnan(r.omega_n) &&
	       isnan(r.m_q) && r.qbar_pa == 0 && r.undefined_reason &&
	       strstr(r.undefined_reason, "airspeed"), "V = 0: omega_n NaN, reason '%s'",
	       r.undefined_reason ? r.undefined_reason : "(none)");
	in = finner();
	in.x_cp_m = in.x_cg_m - 0.01;
	imufreq_theory_short_period(&in, &r);
	tap_ok(isnan(r.omega_n) && isnan(r.zeta) && isnan(r.p_crit) && isnan(r.omega_1) &&
	       r.m_alpha > 0 && r.undefined_reason && strstr(r.undefined_reason, "unstable"),
	       "CP ahead of CG: unstable, reason '%s'", r.undefined_reason);
	in = finner();
	in.cm_q = -2e7;
	imufreq_theory_short_period(&in, &r);
	tap_ok(r.zeta > 1 && isnan(r.omega) && isnan(r.omega_r) && isfinite(r.omega_n) &&
	       r.undefined_reason && strstr(r.undefined_reason, "overdamped"),
	       "overdamped: omega NaN, reason '%s'", r.undefined_reason);
	in = finner();
	in.cm_q = -21400; /* zeta about 0.8: between 1/sqrt(2) and 1 */
	imufreq_theory_short_period(&in, &r);
	tap_ok(r.zeta > M_SQRT1_2 && r.zeta < 1 && isfinite(r.omega) && isnan(r.omega_r) &&
	       r.undefined_reason && strstr(r.undefined_reason, "omega_r"),
	       "zeta = %.3f: omega defined, omega_r NaN", r.zeta);
	in = finner();
	in.ix_kgm2 = in.iy_kgm2;
	imufreq_theory_short_period(&in, &r);
	tap_ok(isnan(r.p_crit) && isfinite(r.omega_n) && r.undefined_reason &&
	       strstr(r.undefined_reason, "I_x"), "I_x = I_y: no p_crit");
	in = finner();
	in.cm_alphadot = NAN;
	imufreq_theory_short_period(&in, &r);
	tap_ok(isnan(r.omega_n) == 0 && isnan(r.zeta) && isfinite(r.m_alpha) &&
	       r.undefined_reason && strstr(r.undefined_reason, "not given"),
	       "Cm_alphadot missing: omega_n defined? %g, zeta NaN", r.omega_n);
	in = finner();
	in.mass_kg = -1;
	tap_ok(imufreq_theory_short_period(&in, &r) == IMUFREQ_EINVAL && isnan(r.omega_n) &&
	       r.undefined_reason != NULL, "negative mass is EINVAL");
	in = finner();
	in.v_mps = -3;
	tap_ok(imufreq_theory_short_period(&in, &r) == IMUFREQ_EINVAL, "negative speed is EINVAL");

	gsl_rng_free(rng);
	test_along();
	return tap_done();
}
