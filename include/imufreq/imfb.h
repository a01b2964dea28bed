/*
 * imufreq/imfb.h: imufreq's own binary log format (.imfb), specified in imufreq-log(5),
 * section "imufreq binary format".
 *
 * A file is a header (magic, version, channel table, CRC-32) followed by blocks of
 * little-endian samples, each with its own CRC-32, and an end block. The writer stores
 * every channel as f64 in SI units, so write + read gives the series back bit for bit
 * (NaN payloads and -0.0 included). The reader also accepts integer and f32 channels
 * with a scale and offset, for other producers.
 *
 * Damage is reported where it is: a bad checksum is an error naming the block and its
 * byte offset; a file cut inside a block (or before the end block) is read up to the last
 * whole block and the series carries a warning saying what was cut. The reader never
 * allocates from a count in the file: memory follows the bytes actually present.
 */
#ifndef IMUFREQ_IMFB_H
#define IMUFREQ_IMFB_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdio.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

#define IMUFREQ_IMFB_MAGIC "\x89IMFB\r\n\x1a"
#define IMUFREQ_IMFB_MAGIC_LEN 8
#define IMUFREQ_IMFB_VERSION 1
/* Rows per block the writer uses. */
#define IMUFREQ_IMFB_BLOCK_ROWS 16384

/* 1 when the first n bytes of a file start with the imfb magic (n >= 8), else 0. */
IMUFREQ_API int imufreq_imfb_probe(const void *head, size_t n);

/* Write s to fp (binary). Does not close fp; a write error is IMUFREQ_EIO. */
IMUFREQ_API int imufreq_imfb_write(FILE *fp, const struct imufreq_series *s, struct imufreq_error *err);
/* The same with block_rows rows per block (1 .. 2^20; 0 means IMUFREQ_IMFB_BLOCK_ROWS). */
IMUFREQ_API int imufreq_imfb_write_blocks(FILE *fp, const struct imufreq_series *s, unsigned block_rows,
                              struct imufreq_error *err);

/* Read the file at path ("-" = stdin). On success *out is a new series the caller frees. */
IMUFREQ_API int imufreq_imfb_read(const char *path, struct imufreq_series **out, struct imufreq_error *err);

/*
 * Read from an open stream; name is used in messages and as the series' source. head/
 * head_len are bytes already consumed from fp (e.g. by format detection; may be 0).
 */
IMUFREQ_API int imufreq_imfb_read_stream(FILE *fp, const char *name, const void *head, size_t head_len,
                             struct imufreq_series **out, struct imufreq_error *err);

/* Read from memory (len bytes at data). */
IMUFREQ_API int imufreq_imfb_read_buffer(const void *data, size_t len, const char *name,
                             struct imufreq_series **out, struct imufreq_error *err);

/* CRC-32 (IEEE 802.3, reflected, as zlib's crc32()): crc = imufreq_crc32(0, p, n). */
IMUFREQ_API unsigned long imufreq_crc32(unsigned long crc, const void *p, size_t n);

#endif
