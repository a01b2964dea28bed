/*
 * rocket_file.c: rocket_read_file() (rocket_file.h).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "readall.h"
#include "rocket_file.h"

int rocket_read_file(const char *path, size_t max, char **buf, size_t *len,
                     struct imufreq_error *err)
{
	*buf = NULL;
	*len = 0;
	FILE *fp = fopen(path, "rb");
	if (fp == NULL)
		return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot open: %s", path,
		                         strerror(errno));
	int st = imufreq_read_all_fd(fileno(fp), path, NULL, 0, max, buf, len, err);
	fclose(fp);
	return st;
}
