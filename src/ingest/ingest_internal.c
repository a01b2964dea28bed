/*
 * ingest_internal.c: checks shared by the log readers (ingest_internal.h).
 */
#include <math.h>

#include "imufreq/logwrite.h"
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

static int is_gyro(enum imufreq_channel ch)
{
	return ch == IMUFREQ_CH_GX || ch == IMUFREQ_CH_GY || ch == IMUFREQ_CH_GZ;
}

int ingest_keep_source(struct imufreq_series *s, enum imufreq_channel ch, double scale,
                       double offset, const struct imufreq_log_options *o,
                       struct imufreq_error *err)
{
	if (!o || !o->keep_source || !is_gyro(ch) || scale != IMUFREQ_DEG_TO_RAD || offset != 0)
		return IMUFREQ_OK;
	return imufreq_series_keep_source(s, ch, scale, err);
}

void ingest_store_source(struct imufreq_series *s, const double *raw, const double *si)
{
	size_t rows = imufreq_series_rows(s);
	if (rows == 0)
		return;
	for (int ch = IMUFREQ_CH_GX; ch <= IMUFREQ_CH_GZ; ch++) {
		double *src = imufreq_series_source_values_mut(s, ch);
		if (src)
			src[rows - 1] = isnan(si[ch]) ? si[ch] : raw[ch];
	}
}
