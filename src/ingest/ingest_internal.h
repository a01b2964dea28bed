/*
 * ingest_internal.h: checks every log reader of the ingest folder makes on the series it
 * built (not installed).
 */
#ifndef IMUFREQ_INGEST_INTERNAL_H
#define IMUFREQ_INGEST_INTERNAL_H

#include "imufreq/error.h"
#include "imufreq/log.h"
#include "imufreq/series.h"

/*
 * imufreq_series_warn() drops a warning it has no memory for; a reader must not then
 * return a log that looks whole. Call after reading: IMUFREQ_ENOMEM ("<source>: out of
 * memory") when a warning was lost, else IMUFREQ_OK.
 */
int ingest_warnings_intact(const struct imufreq_series *s, struct imufreq_error *err);

/*
 * Source values (imufreq_series_keep_source) of the angular rates read from deg/s, when
 * o->keep_source: imufreq's CSV writes gyro channels in deg/s, and several deg/s numbers
 * round to one rad/s sample, so the number the source had is kept to be written back.
 * ingest_keep_source declares them for channel ch converted with scale and offset (a
 * no-op for any other channel or unit); ingest_store_source fills the last row from the
 * row as read (raw) and as converted (si, indexed by channel; NaN stays NaN).
 */
int ingest_keep_source(struct imufreq_series *s, enum imufreq_channel ch, double scale,
                       double offset, const struct imufreq_log_options *o,
                       struct imufreq_error *err);
void ingest_store_source(struct imufreq_series *s, const double *raw, const double *si);

#endif
