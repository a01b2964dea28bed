/*
 * sniff.h (internal): what a file is, from its first bytes, before the CSV reader sees
 * it. Compressed logs (gzip, xz, zstd) are decompressed and read; an image, a document,
 * an archive, JSON, XML or binary data is refused with a message that names it, instead
 * of the CSV reader's "malformed quoted field" or "no time column recognised".
 */
#ifndef IMUFREQ_SNIFF_H
#define IMUFREQ_SNIFF_H

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/log.h"
#include "imufreq/series.h"

/*
 * Bytes looked at: one disk block holds the header of any format named below, and enough
 * of a text log to tell it from binary data.
 */
#define LOG_SNIFF_BYTES 4096

/*
 * What p[0..n) shows when it is not a text log: a phrase for a message ("a PNG image",
 * "binary data"), with *hint set to what to do instead (never NULL then). NULL for text
 * (a CSV log, or something the CSV reader will judge) and for the compressed formats
 * and imfb, which are logs.
 */
const char *log_sniff_not_log(const unsigned char *p, size_t n, const char **hint);

/*
 * The text branch of imufreq_log_read(), in place of log_csv_read() with the same
 * arguments: reads up to LOG_SNIFF_BYTES from fd, refuses what is not a log, decompresses
 * a compressed log (at most LOG_DECOMPRESSED_MAX bytes; then imfb or CSV, as the
 * decompressed bytes show, meta "compression" set), and gives the rest to the CSV reader.
 */
int log_text_read(int fd, const char *name, const unsigned char *head, size_t head_len,
                  const struct imufreq_log_options *o, struct imufreq_series **out,
                  struct imufreq_error *err);

/*
 * The encoding of a text in UTF-16 or UTF-32 (a byte order mark, or NUL bytes between
 * ASCII characters), as "text encoded in ...", or NULL: read as bytes such a file looks
 * like one field full of NULs. Used by the sniffer and by the CSV reader's first chunk.
 */
const char *sniff_wide_text(const unsigned char *b, size_t n);

#endif
