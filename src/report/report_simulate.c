/* report_simulate.c: the terminal summary of `imufreq simulate` (imufreq/report.h). */
#include <stdio.h>

#include "imufreq/report.h"
#include "imufreq/sim.h"

int imufreq_report_simulate_summary(FILE *fp, const struct imufreq_simulate_run_result *res)
{
	const struct imufreq_sim_result *r = res->flight;
	fprintf(fp, "%-14s %10s %10s %10s %7s\n", "event", "t_s", "alt_m", "v_mps", "mach");
	for (size_t i = 0; i < r->n_events; i++) {
		const struct imufreq_sim_event *e = &r->events[i];
		fprintf(fp, "%-14s %10.4f %10.2f %10.2f %7.3f\n", imufreq_sim_event_name(e->type),
		        e->t_s, e->alt_m, e->airspeed_mps, e->mach);
	}
	fprintf(fp, "apogee %.3f m at %.4f s; max Mach %.3f at %.3f s; rail exit at %.2f m/s\n",
	        r->apogee_alt_m, r->apogee_t_s, r->max_mach, r->max_mach_t_s,
	        r->rail_exit_speed_mps);
	fprintf(fp, "integration %.1f ms CPU (%.1f ms wall), %lu RHS evaluations, %lu steps, "
	        "%zu rows\n", res->cpu_ms, res->wall_ms, r->rhs_evals, r->steps, r->n);
	return ferror(fp) ? IMUFREQ_EIO : IMUFREQ_OK;
}
