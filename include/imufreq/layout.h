/*
 * imufreq/layout.h: foreign binary logs decoded through a layout description (JSON).
 *
 * A layout says how a logger's binary file is framed (fixed-size records, or tagged
 * messages: id, timestamp, length, payload), its byte order, and for each record type the
 * fields (byte offset, type u8..u64 / i8..i64 / f32 / f64, scale, value offset, unit) and
 * the imufreq channel each feeds; time comes from a counter with a tick rate (and, when
 * it wraps, its width), or from a fixed sample rate. The format is imufreq-log(5),
 * "Binary layouts"; samples/psas-l12.layout.json is a complete example.
 *
 * Errors in the layout name the JSON path (`psas.layout.json: records[0].fields[2].type:
 * "int17" is not a type`); errors in the data name the byte offset. A record cut by the
 * end of the file is reported as a warning on the series and not decoded.
 */
#ifndef IMUFREQ_LAYOUT_H
#define IMUFREQ_LAYOUT_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

struct imufreq_layout;

/*
 * Largest layout file and data file accepted (IMUFREQ_ELIMIT beyond). The data file is
 * held whole while it is decoded, and an endless input (/dev/zero, a pipe) is read up to
 * this size before it fails: 256 MiB bounds that to a second or two and a few hundred MB,
 * and still holds hours of a 1 kHz logger (PSAS Launch 12: 3.9 MB for its 50 s flight).
 */
#define IMUFREQ_LAYOUT_FILE_MAX ((size_t)1 << 20)
#define IMUFREQ_LAYOUT_DATA_MAX ((size_t)256 << 20)

/* Load and check a layout file. On success *out is owned by the caller (layout_free). */
IMUFREQ_API int imufreq_layout_load(const char *path, struct imufreq_layout **out,
                        struct imufreq_error *err);
/* The same from len bytes of JSON text; name is used in messages. */
IMUFREQ_API int imufreq_layout_parse(const char *json, size_t len, const char *name,
                         struct imufreq_layout **out, struct imufreq_error *err);
/* Accepts NULL. */
IMUFREQ_API void imufreq_layout_free(struct imufreq_layout *l);
/* The layout's "name" (never NULL). */
IMUFREQ_API const char *imufreq_layout_name(const struct imufreq_layout *l);

/*
 * Decode len bytes of data (a whole file) into a new series (*out, caller frees); name
 * is the source name used in messages. Counts per message id go into the series metadata.
 */
IMUFREQ_API int imufreq_layout_decode(const struct imufreq_layout *l, const void *data, size_t len,
                          const char *name, struct imufreq_series **out,
                          struct imufreq_error *err);
/* Read the file at path ("-" = stdin) and decode it. */
IMUFREQ_API int imufreq_layout_read(const struct imufreq_layout *l, const char *path,
                        struct imufreq_series **out, struct imufreq_error *err);

#endif
