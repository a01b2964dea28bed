/*
 * decompress.h (internal): gzip, xz and zstd logs, decompressed whole into memory with a
 * cap on the decompressed size, for imufreq_log_read() (sniff.c decides when).
 */
#ifndef IMUFREQ_DECOMPRESS_H
#define IMUFREQ_DECOMPRESS_H

#include <stddef.h>
#include "imufreq/error.h"

enum log_compression {
	LOG_COMPRESSION_NONE = 0,
	LOG_COMPRESSION_GZIP, /* RFC 1952, also several members one after the other */
	LOG_COMPRESSION_XZ,   /* .xz container (liblzma), concatenated streams too */
	LOG_COMPRESSION_ZSTD, /* Zstandard frames (RFC 8878) */
};

/*
 * Most bytes a compressed log may decompress to: 1 GiB, about three and a half hours of a
 * 1 kHz CSV log of seven columns (a one-hour one is 290 MB). A file that decompresses to
 * more is refused as a decompression bomb; a real log that large can be decompressed
 * first (a plain file is read in chunks, without this limit).
 */
#define LOG_DECOMPRESSED_MAX ((size_t)1 << 30)

/* The compression the first bytes show (magic numbers), or LOG_COMPRESSION_NONE. */
enum log_compression log_compression_probe(const unsigned char *head, size_t len);

/* "gzip", "xz", "zstd" ("" for none). */
const char *log_compression_name(enum log_compression c);

/*
 * Called once with the first decompressed bytes (at least check_len of them, or all when
 * the output is shorter): a non-zero status stops the decompression with that status
 * (a compressed image is refused before a bomb fills memory).
 */
typedef int (*log_decompress_check_fn)(const unsigned char *p, size_t n, void *ctx);

/*
 * Decompress fd (read to its end, not closed; fd < 0: head is the whole input) after the
 * head_len bytes the caller already read from it. At most max bytes of output. On success
 * *buf (malloc'd, NUL-terminated past *len) belongs to the caller. name is for messages.
 */
int log_decompress(int fd, const char *name, enum log_compression c,
                   const unsigned char *head, size_t head_len, size_t max,
                   log_decompress_check_fn check, size_t check_len, void *check_ctx,
                   char **buf, size_t *len, struct imufreq_error *err);

/*
 * When *buf (malloc'd, *len bytes) holds gzip, xz or zstd data, replace it by its
 * decompressed bytes (at most max, NUL-terminated past *len), freeing the old buffer; on
 * failure *buf is freed and NULL. Anything else is left as it is. For readers that take
 * a whole file into memory (a layout-described binary log).
 */
int log_decompress_buffer(char **buf, size_t *len, const char *name, size_t max,
                          struct imufreq_error *err);

#endif
