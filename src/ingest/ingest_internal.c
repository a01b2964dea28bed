/*
 * ingest_internal.c: checks shared by the log readers (ingest_internal.h).
 */
#include "ingest_internal.h"

int ingest_warnings_intact(const struct imufreq_series *s, struct imufreq_error *err)
{
	size_t all = imufreq_series_warning_count(s);
	size_t want = all < IMUFREQ_SERIES_MAX_WARNINGS ? all : IMUFREQ_SERIES_MAX_WARNINGS;
	if (imufreq_series_warnings_kept(s) < want)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory",
		                         imufreq_series_source(s));
	return IMUFREQ_OK;
}
