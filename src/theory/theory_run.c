/* theory_run.c: `imufreq theory` as one library call (imufreq/theory.h). */
#include <math.h>
#include <stdlib.h>

#include "imufreq/theory.h"

void imufreq_theory_run_options_init(struct imufreq_theory_run_options *o)
{
	o->rocket = NULL;
	o->trajectory = NULL;
	o->rocket_name = "rocket";
	o->trajectory_name = NULL;
	imufreq_theory_options_init(&o->theory);
	imufreq_point_mass_options_init(&o->point_mass);
	o->band = IMUFREQ_THEORY_BAND_DEFAULT;
}

void imufreq_theory_run_result_free(struct imufreq_theory_run_result *r)
{
	if (!r)
		return;
	free(r->points);
	imufreq_trajectory_free(r->point_mass);
	free(r);
}

int imufreq_theory_run(const struct imufreq_theory_run_options *o,
                       struct imufreq_theory_run_result **out, struct imufreq_error *err)
{
	*out = NULL;
	const char *name = o->rocket_name ? o->rocket_name : "rocket";
	if (!o->rocket)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "theory: no rocket");
	if (!(o->band > 0 && o->band < 1))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "theory: band %g is not between 0 and 1",
		                         o->band);
	struct imufreq_theory_run_result *r = calloc(1, sizeof *r);
	if (!r)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	int rc;
	r->trajectory = o->trajectory;
	if (!r->trajectory) {
		rc = imufreq_trajectory_point_mass(&r->point_mass, o->rocket, &o->point_mass, err);
		if (rc)
			goto fail;
		r->trajectory = r->point_mass;
	}
	rc = imufreq_theory_along(o->rocket, r->trajectory, &o->theory, &r->points, err);
	if (rc)
		goto fail;
	imufreq_theory_summarize(r->points, r->trajectory->n, o->band, &r->summary);
	*out = r;
	return IMUFREQ_OK;
fail:
	imufreq_error_prefix(err, "%s: ", name);
	imufreq_theory_run_result_free(r);
	return rc;
}
