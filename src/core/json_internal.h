/*
 * json_internal.h (internal): where a cJSON parse stopped, for the messages of the JSON
 * readers (rocket file, sensor file, binary layouts).
 */
#ifndef IMUFREQ_JSON_INTERNAL_H
#define IMUFREQ_JSON_INTERNAL_H

#include <stddef.h>
#include <cjson/cJSON.h>

/* Line and column (both from 1) of byte off in text. */
void json_line_col(const char *text, size_t off, long *line, long *col);

/*
 * Brackets open at offset off (outside strings): cJSON fails at the one that passes its
 * nesting limit, which deserves its own message.
 */
long json_depth_at(const char *text, size_t off);

/*
 * cJSON_ParseWithLengthOpts (end may be NULL; trailing text allowed) that tells running out
 * of memory from bad JSON, which cJSON reports alike (NULL): then *nomem is 1. A failed
 * malloc sets errno to ENOMEM and nothing else the parser calls does (strtod sets ERANGE
 * at most), so errno, cleared before the parse, tells; it is restored after a success.
 */
cJSON *json_parse(const char *text, size_t len, const char **end, int *nomem);

#endif
