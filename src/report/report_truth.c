/*
 * report_truth.c: the simulator's truth CSV (imufreq/report.h, imufreq-rocket(5)).
 *
 * Its first columns are imufreq's trajectory columns and its events come first as
 * "# event NAME T_S" lines (imufreq/trajectory.h), so the file is also a trajectory input
 * of `imufreq theory --trajectory` and `imufreq compare`; the theory columns are the short-period model
 * (imufreq/theory.h) evaluated at each simulated state, with the coefficients the
 * simulator used at that Mach number.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "imufreq/logwrite.h"
#include "imufreq/report.h"
#include "imufreq/sim.h"
#include "imufreq/theory.h"

static const char *const columns[] = {
	"time_s", "alt_m", "v_mps", "mach", "qbar_pa", "rho_kgm3", "p_rad_s",
	"mass_kg", "x_cg_m", "ix_kgm2", "iy_kgm2", "north_m", "east_m", "vz_mps",
	"phase", "pos_n_m", "pos_e_m", "pos_d_m", "vel_n_mps", "vel_e_mps", "vel_d_mps",
	"quat_w", "quat_x", "quat_y", "quat_z", "q_rad_s", "r_rad_s", "roll_angle_rad",
	"alpha_rad", "beta_rad", "alpha_total_rad", "pressure_pa", "temp_k", "thrust_n",
	"fx_cg_mps2", "fy_cg_mps2", "fz_cg_mps2",
	"cn_alpha", "x_cp_m", "cm_q", "cm_alphadot", "cl_p",
	"omega_n_rad_s", "zeta", "omega_rad_s", "omega_r_rad_s", "omega_1_rad_s",
	"omega_2_rad_s", "omega_1_body_rad_s", "omega_2_body_rad_s", "p_crit_rad_s",
};
#define NCOL (sizeof columns / sizeof columns[0])

/* The theory columns at one simulated state: the short-period model with the coefficients
 * the simulator used there. */
static void theory_at(const struct imufreq_sim_result *r, const struct imufreq_sim_sample *s,
                      struct imufreq_sp_result *th)
{
	struct imufreq_sp_input in = {
		.v_mps = s->airspeed_mps, .rho_kgm3 = s->rho_kgm3, .mach = s->mach,
		.mass_kg = s->mass.mass_kg, .ix_kgm2 = s->mass.ix_kgm2,
		.iy_kgm2 = s->mass.iy_kgm2, .x_cg_m = s->mass.x_cg_m,
		.cn_alpha = s->aero.cn_alpha, .x_cp_m = s->aero.x_cp_m, .cm_q = s->aero.cm_q,
		.cm_alphadot = isnan(s->aero.cm_alphadot) ? 0.0 : s->aero.cm_alphadot,
		.s_ref_m2 = r->s_ref_m2, .l_ref_m = r->l_ref_m, .p_rad_s = s->omega_rad_s[0],
	};
	/* Non-physical states (at rest: zero airspeed) give NaN columns, not an error. */
	(void)imufreq_theory_short_period(&in, th);
}

static void write_row(FILE *fp, const struct imufreq_sim_result *r,
                      const struct imufreq_sim_sample *s)
{
	char buf[40];
	struct imufreq_sp_result th;
	theory_at(r, s, &th);
	const double v[NCOL] = {
		s->t_s, s->alt_m, s->airspeed_mps, s->mach, s->qbar_pa, s->rho_kgm3,
		s->omega_rad_s[0], s->mass.mass_kg, s->mass.x_cg_m, s->mass.ix_kgm2,
		s->mass.iy_kgm2, s->pos_ned_m[0], s->pos_ned_m[1], -s->vel_ned_mps[2], s->phase,
		s->pos_ned_m[0], s->pos_ned_m[1], s->pos_ned_m[2],
		s->vel_ned_mps[0], s->vel_ned_mps[1], s->vel_ned_mps[2], s->quat[0], s->quat[1],
		s->quat[2], s->quat[3], s->omega_rad_s[1], s->omega_rad_s[2], s->roll_angle_rad,
		s->alpha_rad, s->beta_rad, s->alpha_total_rad, s->pressure_pa, s->temp_k,
		s->thrust_n, s->specific_force_cg_mps2[0], s->specific_force_cg_mps2[1],
		s->specific_force_cg_mps2[2], s->aero.cn_alpha, s->aero.x_cp_m, s->aero.cm_q,
		s->aero.cm_alphadot, s->aero.cl_p, th.omega_n, th.zeta, th.omega, th.omega_r,
		th.omega_1, th.omega_2, th.omega_1_body, th.omega_2_body, th.p_crit,
	};
	for (size_t i = 0; i < NCOL; i++) {
		imufreq_log_format_double(buf, sizeof buf, v[i]);
		fputs(buf, fp);
		fputc(i + 1 < NCOL ? ',' : '\n', fp);
	}
}

int imufreq_report_truth_csv(FILE *fp, const struct imufreq_sim_result *r, size_t every,
                             struct imufreq_error *err)
{
	char buf[40];
	if (every < 1)
		every = 1;
	/* Events first, as the trajectory reader takes them ("# event NAME T_S"). */
	for (size_t i = 0; i < r->n_events; i++) {
		imufreq_log_format_double(buf, sizeof buf, r->events[i].t_s);
		fprintf(fp, "# event %s %s\n", imufreq_sim_event_name(r->events[i].type), buf);
	}
	for (size_t i = 0; i < NCOL; i++)
		fprintf(fp, "%s%c", columns[i], i + 1 < NCOL ? ',' : '\n');
	for (size_t k = 0; k < r->n; k += every) {
		write_row(fp, r, &r->s[k]);
		if (ferror(fp))
			return imufreq_error_set(err, IMUFREQ_EIO, "truth CSV: cannot write: %s",
			                         errno ? strerror(errno) : "write error");
	}
	return IMUFREQ_OK;
}
