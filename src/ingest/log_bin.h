/*
 * log_bin.h (internal): the binary branch of imufreq_log_read()'s format dispatch.
 */
#ifndef IMUFREQ_LOG_BIN_H
#define IMUFREQ_LOG_BIN_H

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

/*
 * Read a binary log from fd (not closed) after the head_len bytes already read from it:
 * through the layout file when layout is not NULL, else as imfb when head starts with its
 * magic (or force_imfb is set). *handled is 0, and nothing is read, when the input is
 * neither (the caller reads it as CSV).
 */
int log_bin_read(int fd, const char *name, const unsigned char *head, size_t head_len,
                 const char *layout, int force_imfb, struct imufreq_series **out,
                 int *handled, struct imufreq_error *err);

#endif
