#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "imufreq/outfile.h"

/*
 * The longest file name a temporary may have: POSIX's NAME_MAX (255 on Linux, where it is
 * the same for every usual file system). The temporary ".NAME.XXXXXX" of a long NAME is
 * shortened to fit.
 */
#ifndef NAME_MAX
#define NAME_MAX 255
#endif
#define TEMP_SUFFIX ".XXXXXX"
/* Links followed before giving up with ELOOP, as the kernel's own limit (40). */
#define LINKS_MAX 40
/* readlink buffer when lstat gives no size (some file systems report 0). */
#define PATH_MAX_GUESS 4096

struct imufreq_outfile {
	char *path;     /* as given */
	char *target;   /* what is renamed over: path, or the file a symlink path points to */
	char *temp;     /* temporary file next to the target, NULL when writing directly */
	FILE *fp;       /* NULL once finished */
	int is_stdout;
	int finished;   /* flushed, synced and closed by imufreq_outfile_finish */
	int failed;     /* finish failed: the temporary is already removed */
};

static char *dup_str(const char *s)
{
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (d)
		memcpy(d, s, n);
	return d;
}

static void destroy(struct imufreq_outfile *of)
{
	free(of->path);
	free(of->target);
	free(of->temp);
	free(of);
}

/*
 * The temporary's name in target's directory: "." + the target's name (cut so that the
 * whole stays within NAME_MAX) + ".XXXXXX" for mkstemp.
 */
static char *temp_name(const char *target)
{
	const char *slash = strrchr(target, '/');
	size_t dirlen = slash ? (size_t)(slash - target) + 1 : 0;
	size_t base = strlen(target + dirlen);
	size_t keep = NAME_MAX - 1 - (sizeof TEMP_SUFFIX - 1);
	if (base > keep)
		base = keep;
	size_t n = dirlen + 1 + base + sizeof TEMP_SUFFIX;
	char *t = malloc(n);
	if (!t)
		return NULL;
	memcpy(t, target, dirlen);
	t[dirlen] = '.';
	memcpy(t + dirlen + 1, target + dirlen, base);
	memcpy(t + dirlen + 1 + base, TEMP_SUFFIX, sizeof TEMP_SUFFIX);
	return t;
}

/* The path link points to, relative paths taken from link's directory; NULL on error. */
static char *follow(const char *link)
{
	struct stat st;
	if (lstat(link, &st) != 0)
		return NULL;
	size_t cap = (st.st_size > 0 ? (size_t)st.st_size : PATH_MAX_GUESS) + 1;
	char *to = malloc(cap);
	if (!to)
		return NULL;
	ssize_t n = readlink(link, to, cap);
	if (n < 0 || (size_t)n >= cap) {
		if (n >= 0)
			errno = ENAMETOOLONG; /* the link changed between lstat and readlink */
		free(to);
		return NULL;
	}
	to[n] = '\0';
	const char *slash = strrchr(link, '/');
	if (to[0] == '/' || !slash)
		return to;
	size_t dirlen = (size_t)(slash - link) + 1;
	char *joined = malloc(dirlen + (size_t)n + 1);
	if (joined) {
		memcpy(joined, link, dirlen);
		memcpy(joined + dirlen, to, (size_t)n + 1);
	}
	free(to);
	return joined;
}

/*
 * A symbolic link is written through: the file it points to is replaced (as editors do),
 * the link stays. A link to a missing file is refused rather than guessed at.
 */
static int resolve_target(struct imufreq_outfile *of, struct imufreq_error *err)
{
	char *t = dup_str(of->path);
	struct stat st;
	for (int depth = 0; t && lstat(t, &st) == 0 && S_ISLNK(st.st_mode); depth++) {
		char *next = depth < LINKS_MAX ? follow(t) : NULL;
		if (depth >= LINKS_MAX)
			errno = ELOOP;
		free(t);
		t = next;
		if (!t) {
			int e = errno;
			if (e == ENOMEM)
				return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
			return imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': %s", of->path,
			                         strerror(e));
		}
	}
	if (!t)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	of->target = t;
	/* lstat failed on a link's destination (or on the path itself: a new file). */
	if (strcmp(t, of->path) != 0 && lstat(t, &st) != 0)
		return imufreq_error_set(err, IMUFREQ_EIO,
		                         "cannot write '%s': a symbolic link to '%s', which does not "
		                         "exist", of->path, t);
	return IMUFREQ_OK;
}

static int open_direct(struct imufreq_outfile *of, struct imufreq_error *err)
{
	/* A device or FIFO: there is nothing to rename over; write it directly. */
	of->fp = fopen(of->path, "wb");
	if (!of->fp)
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot open '%s': %s", of->path,
		                         strerror(errno));
	return IMUFREQ_OK;
}

/*
 * The temporary gets the mode of the file it replaces (a 0600 report stays 0600), or
 * for a new file the usual 0666 & ~umask (mkstemp makes it 0600).
 */
static void set_mode(int fd, const struct stat *old)
{
	mode_t mode;
	if (old) {
		mode = old->st_mode & 07777;
	} else {
		mode_t mask = umask(0);
		umask(mask);
		mode = 0666 & ~mask;
	}
	if (fchmod(fd, mode) != 0) {
		/* Not fatal: the file is still written, only with other permissions. */
	}
}

static int open_temp(struct imufreq_outfile *of, const struct stat *old,
                     struct imufreq_error *err)
{
	/* The temporary file lives in the target's directory so that rename() is atomic. */
	of->temp = temp_name(of->target);
	if (!of->temp)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	int fd = mkstemp(of->temp);
	if (fd < 0) {
		int e = errno;
		free(of->temp);
		of->temp = NULL;
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot create '%s': %s", of->path,
		                         strerror(e));
	}
	set_mode(fd, old);
	of->fp = fdopen(fd, "wb");
	if (!of->fp) {
		int e = errno;
		close(fd);
		return imufreq_error_set(err, e == ENOMEM ? IMUFREQ_ENOMEM : IMUFREQ_EIO,
		                         "cannot open '%s': %s", of->path, strerror(e));
	}
	return IMUFREQ_OK;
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
	int rc = resolve_target(of, err);
	struct stat st;
	int exists = !rc && stat(of->target, &st) == 0;
	if (!rc && exists && S_ISDIR(st.st_mode))
		rc = imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': is a directory", path);
	else if (!rc && exists && !S_ISREG(st.st_mode))
		rc = open_direct(of, err);
	else if (!rc)
		rc = open_temp(of, exists ? &st : NULL, err);
	if (rc) {
		imufreq_outfile_abort(of);
		return rc;
	}
	*out = of;
	return IMUFREQ_OK;
}

FILE *imufreq_outfile_stream(struct imufreq_outfile *of) { return of->fp; }
const char *imufreq_outfile_path(const struct imufreq_outfile *of) { return of->path; }
const char *imufreq_outfile_temp_path(const struct imufreq_outfile *of) { return of->temp; }

int imufreq_outfile_finish(struct imufreq_outfile *of, struct imufreq_error *err)
{
	if (of->failed)
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': an earlier write failed",
		                         of->path);
	if (of->finished)
		return IMUFREQ_OK;
	int failed = ferror(of->fp);
	int e = failed ? EIO : 0;
	if (fflush(of->fp) != 0) {
		failed = 1;
		e = errno;
	}
	if (of->is_stdout) {
		/* The CLI closes stdout at exit and checks that too. */
		of->fp = NULL;
		of->finished = 1;
		if (failed)
			return imufreq_error_set(err, IMUFREQ_EIO, "cannot write to standard output: %s",
			                         strerror(e));
		return IMUFREQ_OK;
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
	of->finished = 1;
	if (failed) {
		/* The name stays allocated: a signal handler may still hold it (see the header). */
		if (of->temp)
			unlink(of->temp);
		of->failed = 1;
		return imufreq_error_set(err, IMUFREQ_EIO, "cannot write '%s': %s", of->path,
		                         strerror(e));
	}
	return IMUFREQ_OK;
}

int imufreq_outfile_commit(struct imufreq_outfile *of, struct imufreq_error *err)
{
	int rc = imufreq_outfile_finish(of, err);
	if (!rc && of->temp && rename(of->temp, of->target) != 0) {
		int e = errno;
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
