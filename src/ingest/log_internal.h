/*
 * log_internal.h: the CSV reader's interface to the format dispatch of log.c, with the
 * column vocabulary it uses (log_columns.h). Not installed.
 */
#ifndef IMUFREQ_LOG_INTERNAL_H
#define IMUFREQ_LOG_INTERNAL_H

#include <stddef.h>
#include "imufreq/log.h"
#include "log_columns.h"

/* The CSV reader. prefix/prefix_len: bytes already read from fd (format detection). */
int log_csv_read(int fd, const char *name, const unsigned char *prefix, size_t prefix_len,
                 const struct imufreq_log_options *o, struct imufreq_series **out,
                 struct imufreq_error *err);

#endif
