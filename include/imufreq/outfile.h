/*
 * imufreq/outfile.h: output files written whole or not at all.
 *
 * A regular output file is written to a temporary file in the same directory and renamed
 * over the target only by imufreq_outfile_commit(), after a successful flush, fsync and
 * close: a failed run (full disk, error, signal) never leaves a half-written file, and an
 * existing file is untouched until the new one is complete. The path "-" means stdout.
 * A target that exists and is not a regular file (a character device such as /dev/full,
 * a FIFO) is written directly, and every write error is still reported by commit.
 *
 * The new file keeps the mode of the file it replaces (a new file gets 0666 & ~umask).
 * A symbolic link is written through: the file it points to is replaced and the link
 * stays a link; a link to a missing file is an error. The temporary is named
 * ".NAME.XXXXXX", NAME shortened so that the whole fits NAME_MAX (255 bytes).
 *
 * Several outputs that must appear together: imufreq_outfile_finish() each (everything
 * written and on disk, nothing renamed yet), then imufreq_outfile_commit() each; on any
 * failure, imufreq_outfile_abort() the rest.
 */
#ifndef IMUFREQ_OUTFILE_H
#define IMUFREQ_OUTFILE_H

#include "imufreq/visibility.h"

#include <stdio.h>
#include "imufreq/error.h"

struct imufreq_outfile;

/* Open path for writing. On success *out owns the stream; finish with commit or abort. */
IMUFREQ_API int imufreq_outfile_open(struct imufreq_outfile **out, const char *path,
                         struct imufreq_error *err);

/* The stream to write to (owned by the outfile; do not fclose it). */
IMUFREQ_API FILE *imufreq_outfile_stream(struct imufreq_outfile *of);

/* The path the user gave ("-" for stdout). */
IMUFREQ_API const char *imufreq_outfile_path(const struct imufreq_outfile *of);

/*
 * The temporary file's path, or NULL when writing directly (stdout, devices). A CLI may
 * unlink it from a signal handler; the string lives until commit or abort.
 */
IMUFREQ_API const char *imufreq_outfile_temp_path(const struct imufreq_outfile *of);

/*
 * Flush, fsync and close, keeping the temporary file: after it only commit or abort may
 * be called. On an error the temporary file is removed (its name, returned by
 * imufreq_outfile_temp_path, stays valid until commit or abort) and the target is left
 * as it was; finish it with abort.
 */
IMUFREQ_API int imufreq_outfile_finish(struct imufreq_outfile *of, struct imufreq_error *err);

/*
 * Finish (if not yet done), then rename the temporary file over the target. Frees of in
 * all cases. On any error the temporary file is removed and the target left as it was.
 */
IMUFREQ_API int imufreq_outfile_commit(struct imufreq_outfile *of, struct imufreq_error *err);

/* Discard: close and remove the temporary file, free of. Accepts NULL. */
IMUFREQ_API void imufreq_outfile_abort(struct imufreq_outfile *of);

#endif
