/*
 * Short-period theory at one state: the paper's Eqs. 1-2 with the sign and l/(2V)
 * corrections derived in refs/theory.md section 0 (see imufreq/theory.h), plus the
 * epicyclic modes of a rolling rocket (McCoy, Modern Exterior Ballistics, ch. 10).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/aero.h"
#include "imufreq/theory.h"

static const char reason_input[] = "non-physical input (negative speed or density, "
                                   "mass, I_y, S or l not positive)";
static const char reason_speed[] = "zero airspeed";
static const char reason_coeff[] = "a coefficient or mass property is not given";
static const char reason_unstable[] = "statically unstable or neutral (omega_n^2 <= 0)";
static const char reason_overdamped[] = "overdamped (zeta >= 1): no oscillation frequency";
static const char reason_resonance[] = "zeta >= 1/sqrt(2): no resonance peak omega_r";
static const char reason_inertia[] = "I_x >= I_y: no critical roll rate";

static void set_all_nan(struct imufreq_sp_result *o)
{
	o->qbar_pa = o->n_alpha = o->m_alpha = o->m_q = o->m_alphadot = NAN;
	o->cm_alpha = o->static_margin_cal = NAN;
	o->omega_n = o->zeta = o->omega = o->omega_r = NAN;
	o->omega_1 = o->omega_2 = o->omega_1_body = o->omega_2_body = NAN;
	o->p_crit = o->gyro_p = NAN;
}

static void note(struct imufreq_sp_result *o, const char *why)
{
	if (o->undefined_reason == NULL)
		o->undefined_reason = why;
}

int imufreq_theory_short_period(const struct imufreq_sp_input *in,
                                struct imufreq_sp_result *out)
{
	set_all_nan(out);
	out->undefined_reason = NULL;
	/* NaN inputs are "not given" (handled below); only values that are wrong fail here. */
	if (in->v_mps < 0 || isinf(in->v_mps) || in->rho_kgm3 < 0 || isinf(in->rho_kgm3) ||
	    in->mass_kg <= 0 || in->iy_kgm2 <= 0 || in->ix_kgm2 < 0 || !(in->s_ref_m2 > 0) ||
	    !(in->l_ref_m > 0) || isinf(in->mass_kg) || isinf(in->iy_kgm2)) {
		out->undefined_reason = reason_input;
		return IMUFREQ_EINVAL;
	}
	const double v = in->v_mps, s = in->s_ref_m2, l = in->l_ref_m;
	const double m = in->mass_kg, iy = in->iy_kgm2, ix = in->ix_kgm2;
	const double p = isfinite(in->p_rad_s) ? in->p_rad_s : 0.0;

	if (isnan(m) || isnan(iy) || isnan(in->x_cg_m) || isnan(in->cn_alpha) ||
	    isnan(in->x_cp_m) || isnan(in->rho_kgm3) || isnan(v))
		note(out, reason_coeff);

	out->qbar_pa = 0.5 * in->rho_kgm3 * v * v;
	out->static_margin_cal = (in->x_cp_m - in->x_cg_m) / l;
	/* Moment about the CG of a normal force acting at the CP (nose-up positive). */
	out->cm_alpha = -in->cn_alpha * out->static_margin_cal;
	out->n_alpha = in->cn_alpha * out->qbar_pa * s / m;
	const double k = out->qbar_pa * s * l / iy; /* moment per unit coefficient / I_y */
	out->m_alpha = out->cm_alpha * k;

	if (!(v > 0)) {
		/* The rate derivatives and N_alpha/V have V in the denominator. */
		note(out, reason_speed);
	} else {
		/* l/(2V): Cm_q and Cm_alphadot are per (q l/(2V)); the paper's formula omits it. */
		out->m_q = in->cm_q * k * l / (2.0 * v);
		out->m_alphadot = in->cm_alphadot * k * l / (2.0 * v);
		if (isnan(in->cm_q) || isnan(in->cm_alphadot))
			note(out, reason_coeff);
		const double nv = out->n_alpha / v;
		const double wn2 = -out->m_alpha - out->m_q * nv;
		if (wn2 > 0) {
			out->omega_n = sqrt(wn2);
			out->zeta = (nv - out->m_q - out->m_alphadot) / (2.0 * out->omega_n);
		} else if (!isnan(wn2)) {
			note(out, reason_unstable);
		}
	}
	if (isfinite(out->zeta)) {
		double z2 = out->zeta * out->zeta;
		if (z2 < 1.0)
			out->omega = out->omega_n * sqrt(1.0 - z2);
		else
			note(out, reason_overdamped);
		if (2.0 * z2 < 1.0)
			out->omega_r = out->omega_n * sqrt(1.0 - 2.0 * z2);
		else
			note(out, reason_resonance);
	}

	const double ratio = ix / iy;
	out->gyro_p = isnan(ix) ? (double)NAN : p * ratio;
	if (isnan(ix))
		note(out, reason_coeff);
	if (isfinite(out->omega_n) && isfinite(out->gyro_p)) {
		/* Roots of w^2 - P w - wn^2 = 0; the product form avoids cancellation in the
		 * smaller root when P >> omega_n. */
		double hp = 0.5 * out->gyro_p;
		double r = sqrt(hp * hp + out->omega_n * out->omega_n);
		double big = hp >= 0 ? hp + r : hp - r;
		double small = -out->omega_n * out->omega_n / big;
		out->omega_1 = hp >= 0 ? big : small;
		out->omega_2 = hp >= 0 ? small : big;
		out->omega_1_body = out->omega_1 - p;
		out->omega_2_body = out->omega_2 - p;
	}
	if (isfinite(out->omega_n) && !isnan(ix)) {
		if (ratio < 1.0)
			out->p_crit = out->omega_n / sqrt(1.0 - ratio);
		else
			note(out, reason_inertia);
	}
	return IMUFREQ_OK;
}

/* ---- along a trajectory ---- */

void imufreq_theory_options_init(struct imufreq_theory_options *o)
{
	o->roll_rate_rad_s = NAN;
	o->cm_alphadot_zero = 1;
}

static double col(const double *a, size_t i)
{
	return a ? a[i] : (double)NAN;
}

int imufreq_theory_along(const struct imufreq_rocket *r, const struct imufreq_trajectory *t,
                         const struct imufreq_theory_options *opt,
                         struct imufreq_theory_point **out, struct imufreq_error *err)
{
	*out = NULL;
	struct imufreq_theory_options o;
	if (opt)
		o = *opt;
	else
		imufreq_theory_options_init(&o);
	struct imufreq_rocket_reference ref = {NAN, NAN, NAN, NAN};
	unsigned has = r ? imufreq_rocket_has(r) : 0;
	if (r)
		imufreq_rocket_reference(r, &ref);
	if (!(has & IMUFREQ_ROCKET_REFERENCE))
		return imufreq_error_set(err, IMUFREQ_ENODATA, "theory: the rocket file needs a "
		                         "reference section (S and l)");
	if (t->n == 0)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "theory: the trajectory is empty");
	struct imufreq_theory_point *pts = calloc(t->n, sizeof *pts);
	if (pts == NULL)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "theory: out of memory");

	/* Phases: ignition, burnout and apogee on the trajectory's time axis. */
	double t_ign = t->t_ignition_s;
	double t_bo = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_BURNOUT);
	if (isnan(t_bo) && (has & IMUFREQ_ROCKET_MOTOR))
		t_bo = t_ign + imufreq_rocket_burn_time(r);
	double t_rail = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_RAIL_EXIT);
	double t_ap = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE);
	if (isnan(t_ap)) {
		size_t imax = 0;
		for (size_t i = 1; i < t->n; i++)
			if (t->alt_m[i] > t->alt_m[imax])
				imax = i;
		t_ap = t->time_s[imax];
	}
	/* CN_alpha of an OpenRocket export is on its own reference area. */
	double cn_scale = isfinite(t->s_ref_m2) ? t->s_ref_m2 / ref.s_m2 : 1.0;

	for (size_t i = 0; i < t->n; i++) {
		struct imufreq_theory_point *p = &pts[i];
		struct imufreq_sp_input *in = &p->in;
		double tt = t->time_s[i];
		p->t_s = tt;
		p->alt_m = t->alt_m[i];
		p->phase = tt < t_ign ? IMUFREQ_PHASE_PAD
		           : (isfinite(t_rail) && tt < t_rail) ? IMUFREQ_PHASE_RAIL
		           : (isfinite(t_bo) && tt < t_bo) ? IMUFREQ_PHASE_BOOST
		           : tt <= t_ap ? IMUFREQ_PHASE_COAST : IMUFREQ_PHASE_DESCENT;
		in->v_mps = t->v_mps[i];
		in->rho_kgm3 = t->rho_kgm3[i];
		in->mach = t->mach[i];
		in->s_ref_m2 = ref.s_m2;
		in->l_ref_m = ref.l_m;

		in->mass_kg = col(t->mass_kg, i);
		in->ix_kgm2 = col(t->ix_kgm2, i);
		in->iy_kgm2 = col(t->iy_kgm2, i);
		in->x_cg_m = col(t->x_cg_m, i);
		int traj_mass = isfinite(in->mass_kg) && isfinite(in->ix_kgm2) &&
		                isfinite(in->iy_kgm2) && isfinite(in->x_cg_m);
		if (traj_mass) {
			p->sources |= IMUFREQ_SRC_MASS_TRAJ;
		} else if (has & IMUFREQ_ROCKET_MASS) {
			struct imufreq_mass_props m;
			imufreq_rocket_mass(r, tt - t_ign, &m);
			in->mass_kg = m.mass_kg;
			in->ix_kgm2 = m.ix_kgm2;
			in->iy_kgm2 = m.iy_kgm2;
			in->x_cg_m = m.x_cg_m;
			p->sources |= IMUFREQ_SRC_MASS_ROCKET;
		}

		struct imufreq_aero_coeffs c = {0};
		c.cn_alpha = c.x_cp_m = c.cm_q = c.cm_alphadot = NAN;
		/* aero: pitch damping from the geometry is computed about this point's CG
		 * (tables the file gives are used as they are). */
		if ((has & IMUFREQ_ROCKET_AERO) &&
		    imufreq_aero_rocket_at(r, in->mach, in->x_cg_m, &c, NULL) != IMUFREQ_OK)
			imufreq_rocket_aero(r, in->mach, &c);
		if (isfinite(c.cn_alpha)) {
			in->cn_alpha = c.cn_alpha;
			p->sources |= IMUFREQ_SRC_CN_ROCKET;
		} else {
			in->cn_alpha = col(t->cn_alpha, i) * cn_scale;
			if (isfinite(in->cn_alpha))
				p->sources |= IMUFREQ_SRC_CN_TRAJ;
		}
		if (isfinite(c.x_cp_m)) {
			in->x_cp_m = c.x_cp_m;
			p->sources |= IMUFREQ_SRC_XCP_ROCKET;
		} else {
			in->x_cp_m = col(t->x_cp_m, i);
			if (isfinite(in->x_cp_m))
				p->sources |= IMUFREQ_SRC_XCP_TRAJ;
		}
		in->cm_q = c.cm_q;
		in->cm_alphadot = c.cm_alphadot;
		if (isnan(in->cm_alphadot) && o.cm_alphadot_zero) {
			in->cm_alphadot = 0.0;
			p->sources |= IMUFREQ_SRC_CMAD_ZERO;
		}
		if (isfinite(o.roll_rate_rad_s)) {
			in->p_rad_s = o.roll_rate_rad_s;
			p->sources |= IMUFREQ_SRC_P_FIXED;
		} else {
			double pr = col(t->p_rad_s, i);
			in->p_rad_s = isfinite(pr) ? pr : 0.0;
			if (isfinite(pr))
				p->sources |= IMUFREQ_SRC_P_TRAJ;
		}
		/* EINVAL marks a non-physical state (e.g. a descent row without mass); the
		 * point carries the reason, the run goes on. */
		(void)imufreq_theory_short_period(in, &p->sp);
	}
	*out = pts;
	return IMUFREQ_OK;
}

void imufreq_theory_summarize(const struct imufreq_theory_point *p, size_t n, double tol,
                              struct imufreq_theory_summary *s)
{
	memset(s, 0, sizeof *s);
	s->f_boost_min_hz = s->f_boost_max_hz = s->f_coast_min_hz = s->f_coast_max_hz = NAN;
	s->zeta_min = s->t_zeta_min = s->mach_max = s->t_mach_max = NAN;
	s->alt_max_m = s->qbar_max_pa = NAN;
	s->n_points = n;
	int in_window = 0;
	for (size_t i = 0; i < n; i++) {
		const struct imufreq_theory_point *q = &p[i];
		s->sources |= q->sources;
		if (isfinite(q->alt_m) && !(q->alt_m <= s->alt_max_m))
			s->alt_max_m = q->alt_m;
		if (q->phase != IMUFREQ_PHASE_BOOST && q->phase != IMUFREQ_PHASE_COAST) {
			in_window = 0;
			continue;
		}
		if (isfinite(q->in.mach) && !(q->in.mach <= s->mach_max)) {
			s->mach_max = q->in.mach;
			s->t_mach_max = q->t_s;
		}
		if (isfinite(q->sp.qbar_pa) && !(q->sp.qbar_pa <= s->qbar_max_pa))
			s->qbar_max_pa = q->sp.qbar_pa;
		if (q->sp.undefined_reason && !s->first_reason)
			s->first_reason = q->sp.undefined_reason;
		double wn = q->sp.omega_n;
		if (!isfinite(wn)) {
			s->n_undefined++;
			in_window = 0;
			continue;
		}
		double f = wn / (2 * M_PI);
		double *lo = q->phase == IMUFREQ_PHASE_BOOST ? &s->f_boost_min_hz : &s->f_coast_min_hz;
		double *hi = q->phase == IMUFREQ_PHASE_BOOST ? &s->f_boost_max_hz : &s->f_coast_max_hz;
		if (!(f >= *lo))
			*lo = f;
		if (!(f <= *hi))
			*hi = f;
		if (isfinite(q->sp.zeta) && !(q->sp.zeta >= s->zeta_min)) {
			s->zeta_min = q->sp.zeta;
			s->t_zeta_min = q->t_s;
		}
		double ratio = fabs(q->in.p_rad_s) / q->sp.p_crit;
		int near = isfinite(ratio) && fabs(ratio - 1.0) <= tol;
		if (near) {
			if (!in_window) {
				if (s->n_windows < IMUFREQ_THEORY_MAX_WINDOWS) {
					s->windows[s->n_windows].t0_s = q->t_s;
					s->windows[s->n_windows].closest_ratio = ratio;
					s->n_windows++;
				} else {
					s->n_windows_dropped++;
				}
				in_window = 1;
			}
			if (s->n_windows && s->n_windows_dropped == 0) {
				s->windows[s->n_windows - 1].t1_s = q->t_s;
				double *cr = &s->windows[s->n_windows - 1].closest_ratio;
				if (fabs(ratio - 1) < fabs(*cr - 1))
					*cr = ratio;
			}
		} else {
			in_window = 0;
		}
	}
}
