/*
 * json_internal.h (internal): where a cJSON parse stopped, for the messages of the JSON
 * readers (rocket file, sensor file, binary layouts).
 */
#ifndef IMUFREQ_JSON_INTERNAL_H
#define IMUFREQ_JSON_INTERNAL_H

#include <stddef.h>

/* Line and column (both from 1) of byte off in text. */
void json_line_col(const char *text, size_t off, long *line, long *col);

/*
 * Brackets open at offset off (outside strings): cJSON fails at the one that passes its
 * nesting limit, which deserves its own message.
 */
long json_depth_at(const char *text, size_t off);

#endif
