/* inspect_run.c: `imufreq inspect` as one library call (imufreq/events.h). */
#include <stdlib.h>
#include <string.h>

#include "imufreq/events.h"
#include "imufreq/log.h"

void imufreq_inspect_run_options_init(struct imufreq_inspect_run_options *o)
{
	struct imufreq_log_options lo;
	imufreq_log_options_init(&lo);
	o->log = NULL;
	o->gap_factor = lo.gap_factor;
}

void imufreq_inspect_run_result_free(struct imufreq_inspect_run_result *r)
{
	if (!r)
		return;
	imufreq_log_time_stats_release(&r->time);
	free(r);
}

int imufreq_inspect_run(const struct imufreq_inspect_run_options *o,
                        struct imufreq_inspect_run_result **out, struct imufreq_error *err)
{
	*out = NULL;
	if (!o->log)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "inspect: no log");
	struct imufreq_inspect_run_result *r = calloc(1, sizeof *r);
	if (!r)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	int rc = imufreq_log_time_stats(o->log, o->gap_factor, &r->time, err);
	if (rc) {
		imufreq_inspect_run_result_free(r);
		return rc;
	}
	struct imufreq_error everr;
	imufreq_error_clear(&everr);
	rc = imufreq_events_guess(o->log, NULL, &r->events, &everr);
	if (rc == IMUFREQ_ENOMEM) {
		/* Too little data is something to show; running out of memory is a failure. */
		imufreq_inspect_run_result_free(r);
		return imufreq_error_set(err, rc, "%s", everr.msg);
	}
	r->have_events = rc == IMUFREQ_OK;
	memcpy(r->events_error, everr.msg, sizeof r->events_error);
	*out = r;
	return IMUFREQ_OK;
}
