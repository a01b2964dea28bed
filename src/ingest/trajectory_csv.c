/*
 * trajectory_csv.c: imufreq's trajectory CSV as written (imufreq-rocket(5), TRAJECTORY
 * FILES), and the event names of the trajectory files. The readers are in
 * src/theory/trajectory.c; writing files is ingest's job, and the names are shared so
 * that what is written reads back as the same event.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "imufreq/trajectory.h"

static const struct {
	const char *name;
	int kind;
} event_names[] = {
	{"ignition", IMUFREQ_EVENT_IGNITION}, {"liftoff", IMUFREQ_EVENT_LIFTOFF},
	{"rail_exit", IMUFREQ_EVENT_RAIL_EXIT}, {"launchrod", IMUFREQ_EVENT_RAIL_EXIT},
	{"burnout", IMUFREQ_EVENT_BURNOUT}, {"mach1_up", IMUFREQ_EVENT_MACH1_UP},
	{"mach1_down", IMUFREQ_EVENT_MACH1_DOWN}, {"apogee", IMUFREQ_EVENT_APOGEE},
};

int imufreq_trajectory_event_kind(const char *name)
{
	for (size_t i = 0; i < sizeof event_names / sizeof event_names[0]; i++)
		if (strcasecmp(event_names[i].name, name) == 0)
			return event_names[i].kind;
	return IMUFREQ_EVENT_OTHER;
}

const char *imufreq_trajectory_event_name(int kind)
{
	for (size_t i = 0; i < sizeof event_names / sizeof event_names[0]; i++)
		if (event_names[i].kind == kind)
			return event_names[i].name;
	return "event";
}

int imufreq_trajectory_write_csv(FILE *fp, const struct imufreq_trajectory *t,
                                 struct imufreq_error *err)
{
	for (size_t i = 0; i < t->n_events; i++)
		fprintf(fp, "# event %s %.17g\n",
		        t->events[i].kind == IMUFREQ_EVENT_OTHER ? t->events[i].name
		                                                 : imufreq_trajectory_event_name(t->events[i].kind),
		        t->events[i].t_s);
	const struct {
		const char *name;
		const double *a;
	} cols[] = {
		{"time_s", t->time_s}, {"alt_m", t->alt_m}, {"v_mps", t->v_mps}, {"mach", t->mach},
		{"qbar_pa", t->qbar_pa}, {"rho_kgm3", t->rho_kgm3}, {"p_rad_s", t->p_rad_s},
		{"mass_kg", t->mass_kg}, {"ix_kgm2", t->ix_kgm2}, {"iy_kgm2", t->iy_kgm2},
		{"x_cg_m", t->x_cg_m}, {"x_cp_m", t->x_cp_m}, {"cn_alpha", t->cn_alpha},
		{"north_m", t->north_m}, {"east_m", t->east_m}, {"vz_mps", t->vz_mps},
		{"thrust_n", t->thrust_n}, {"drag_n", t->drag_n},
	};
	const size_t nc = sizeof cols / sizeof cols[0];
	int first = 1;
	for (size_t j = 0; j < nc; j++)
		if (cols[j].a) {
			fprintf(fp, "%s%s", first ? "" : ",", cols[j].name);
			first = 0;
		}
	fputc('\n', fp);
	for (size_t i = 0; i < t->n; i++) {
		first = 1;
		for (size_t j = 0; j < nc; j++)
			if (cols[j].a) {
				fprintf(fp, first ? "%.17g" : ",%.17g", cols[j].a[i]);
				first = 0;
			}
		if (fputc('\n', fp) == EOF)
			break;
	}
	if (ferror(fp))
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot write the trajectory: %s",
		                         strerror(errno));
	return IMUFREQ_OK;
}
