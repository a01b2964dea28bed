#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "imufreq/outfile.h"

struct imufreq_outfile {
	char *path;     /* as given */
	char *temp;     /* temporary file next to the target, NULL when writing directly */
	FILE *fp;
	int is_stdout;
};

static char *dup_str(const char *s)
{
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (d)
		memcpy(d, s, n);
	return d;
}

int imufreq_outfile_open(struct imufreq_outfile **out, const char *path,
                         struct imufreq_error *err)
{
	*out = NULL;
	struct imufreq_outfile *of = calloc(1, sizeof *of);
	if (!of || !(of->path = dup_str(path))) {
		free(of);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	if (strcmp(path, "-") == 0) {
		of->is_stdout = 1;
		of->fp = stdout;
		*out = of;
		return IMUFREQ_OK;
	}
	struct stat st;
	if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
		imufreq_outfile_abort(of);
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': is a directory", path);
	}
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		/* A device or FIFO: there is nothing to rename over; write it directly. */
		of->fp = fopen(path, "wb");
		if (!of->fp) {
			int e = errno;
			imufreq_outfile_abort(of);
			return imufreq_error_set(err, IMUFREQ_EIO, "cannot open '%s': %s", path,
			                         strerror(e));
		}
		*out = of;
		return IMUFREQ_OK;
	}
	size_t n = strlen(path);
	of->temp = malloc(n + 16);
	if (!of->temp) {
		imufreq_outfile_abort(of);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	/* The temporary file lives in the target's directory so that rename() is atomic. */
	const char *slash = strrchr(path, '/');
	size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
	memcpy(of->temp, path, dirlen);
	snprintf(of->temp + dirlen, n + 16 - dirlen, ".%s.XXXXXX", path + dirlen);
	int fd = mkstemp(of->temp);
	if (fd < 0) {
		int e = errno;
		free(of->temp);
		of->temp = NULL;
		imufreq_outfile_abort(of);
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot create '%s': %s", path,
		                         strerror(e));
	}
	/* mkstemp makes the file 0600; give it the usual permissions for a new file. */
	mode_t mask = umask(0);
	umask(mask);
	if (fchmod(fd, 0666 & ~mask) != 0) {
		/* Not fatal: the file is still written, only with narrower permissions. */
	}
	of->fp = fdopen(fd, "wb");
	if (!of->fp) {
		int e = errno;
		close(fd);
		imufreq_outfile_abort(of);
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot open '%s': %s", path,
		                         strerror(e));
	}
	*out = of;
	return IMUFREQ_OK;
}

FILE *imufreq_outfile_stream(struct imufreq_outfile *of) { return of->fp; }
const char *imufreq_outfile_path(const struct imufreq_outfile *of) { return of->path; }
const char *imufreq_outfile_temp_path(const struct imufreq_outfile *of) { return of->temp; }

static void destroy(struct imufreq_outfile *of)
{
	free(of->path);
	free(of->temp);
	free(of);
}

int imufreq_outfile_commit(struct imufreq_outfile *of, struct imufreq_error *err)
{
	int rc = IMUFREQ_OK;
	int failed = ferror(of->fp);
	int e = failed ? EIO : 0;
	if (fflush(of->fp) != 0) {
		failed = 1;
		e = errno;
	}
	if (of->is_stdout) {
		/* The CLI closes stdout at exit and checks that too. */
		if (failed)
			rc = imufreq_error_set(err, IMUFREQ_EIO, "cannot write to standard output: %s",
			                       strerror(e));
		destroy(of);
		return rc;
	}
	if (!failed && of->temp && fsync(fileno(of->fp)) != 0) {
		failed = 1;
		e = errno;
	}
	if (fclose(of->fp) != 0 && !failed) {
		failed = 1;
		e = errno;
	}
	of->fp = NULL;
	if (!failed && of->temp && rename(of->temp, of->path) != 0) {
		failed = 1;
		e = errno;
	}
	if (failed) {
		if (of->temp)
			unlink(of->temp);
		rc = imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': %s", of->path,
		                       strerror(e));
	}
	destroy(of);
	return rc;
}

void imufreq_outfile_abort(struct imufreq_outfile *of)
{
	if (!of)
		return;
	if (of->fp && !of->is_stdout)
		fclose(of->fp);
	if (of->temp)
		unlink(of->temp);
	destroy(of);
}
