/*
 * readall.h (internal): read a whole file (or stdin) into memory with a size cap, for
 * readers that decode from a buffer. A directory, a read error, or more than max bytes
 * (/dev/zero) is an error naming the path; memory grows with the bytes that arrive.
 */
#ifndef IMUFREQ_READALL_H
#define IMUFREQ_READALL_H

#include <stddef.h>
#include "imufreq/error.h"

/* On success *buf (malloc'd, NUL-terminated past *len) belongs to the caller. */
int imufreq_read_all(const char *path, size_t max, char **buf, size_t *len,
                     struct imufreq_error *err);

/*
 * The same from an open descriptor (not closed), after head_len bytes the caller already
 * read from it (format detection); they come first in *buf. name is for messages.
 */
int imufreq_read_all_fd(int fd, const char *name, const void *head, size_t head_len,
                        size_t max, char **buf, size_t *len, struct imufreq_error *err);

#endif
