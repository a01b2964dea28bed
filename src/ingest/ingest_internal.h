/*
 * ingest_internal.h: checks every log reader of the ingest folder makes on the series it
 * built (not installed).
 */
#ifndef IMUFREQ_INGEST_INTERNAL_H
#define IMUFREQ_INGEST_INTERNAL_H

#include "imufreq/error.h"
#include "imufreq/series.h"

/*
 * imufreq_series_warn() drops a warning it has no memory for; a reader must not then
 * return a log that looks whole. Call after reading: IMUFREQ_ENOMEM ("<source>: out of
 * memory") when a warning was lost, else IMUFREQ_OK.
 */
int ingest_warnings_intact(const struct imufreq_series *s, struct imufreq_error *err);

#endif
