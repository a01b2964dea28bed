#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "readall.h"

int imufreq_read_all_fd(int fd, const char *name, const void *head, size_t head_len,
                        size_t max, char **buf, size_t *len, struct imufreq_error *err)
{
	*buf = NULL;
	*len = 0;
	struct stat st;
	size_t cap = 65536;
	if (fstat(fd, &st) == 0) {
		if (S_ISDIR(st.st_mode))
			return imufreq_error_set(err, IMUFREQ_EIO, "cannot read '%s': is a directory",
			                         name);
		if (S_ISREG(st.st_mode) && st.st_size >= 0 && (unsigned long long)st.st_size < max)
			cap = (size_t)st.st_size + 1;
		/* A regular file already over the limit fails now, without reading it. */
		if (S_ISREG(st.st_mode) && (unsigned long long)st.st_size > max)
			return imufreq_error_set(err, IMUFREQ_ELIMIT,
			                         "%s: larger than the limit of %zu bytes (%lld bytes)",
			                         name, max, (long long)st.st_size);
	}
	if (head_len > max)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "%s: larger than the limit of %zu bytes",
		                         name, max);
	if (cap < head_len + 1)
		cap = head_len + 1;
	char *b = malloc(cap + 1);
	if (!b)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
	if (head_len)
		memcpy(b, head, head_len);
	size_t n = head_len;
	for (;;) {
		if (n == cap) {
			size_t ncap = cap > max / 2 ? max + 1 : cap * 2;
			if (ncap <= cap) {
				free(b);
				return imufreq_error_set(err, IMUFREQ_ELIMIT,
				                         "%s: larger than the limit of %zu bytes", name, max);
			}
			char *nb = realloc(b, ncap + 1);
			if (!nb) {
				free(b);
				return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
			}
			b = nb;
			cap = ncap;
		}
		ssize_t r = read(fd, b + n, cap - n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			int e = errno;
			free(b);
			return imufreq_error_set(err, IMUFREQ_EIO, "cannot read '%s': %s", name,
			                         strerror(e));
		}
		if (r == 0)
			break;
		n += (size_t)r;
		if (n > max) {
			free(b);
			return imufreq_error_set(err, IMUFREQ_ELIMIT,
			                         "%s: larger than the limit of %zu bytes", name, max);
		}
	}
	b[n] = '\0';
	*buf = b;
	*len = n;
	return IMUFREQ_OK;
}

int imufreq_read_all(const char *path, size_t max, char **buf, size_t *len,
                     struct imufreq_error *err)
{
	*buf = NULL;
	*len = 0;
	int is_stdin = strcmp(path, "-") == 0;
	int fd = is_stdin ? STDIN_FILENO : open(path, O_RDONLY);
	if (fd < 0)
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot open '%s': %s", path,
		                         strerror(errno));
	int rc = imufreq_read_all_fd(fd, path, NULL, 0, max, buf, len, err);
	if (!is_stdin)
		close(fd);
	return rc;
}
