/*
 * dialect.h (internal): decimal commas. Spreadsheets in most of Europe export CSV with
 * ';' between fields and ',' as the decimal mark ("0,01;9,81;-0,25"). The CSV reader
 * calls log_dialect_line() on every line it cuts once it has chosen ';' as the separator
 * (from the header): the first row whose numbers show a decimal mark decides, and from
 * then on every comma inside a number becomes a point, in place, before the row is split.
 * Rows that cannot tell the mark (digit grouping "1.234,5", "1,234,567", or commas and
 * points as decimal marks in one file) are refused, never guessed.
 */
#ifndef IMUFREQ_DIALECT_H
#define IMUFREQ_DIALECT_H

#include <stddef.h>
#include "imufreq/error.h"
#include "imufreq/series.h"

enum log_decimal_mark {
	LOG_DECIMAL_UNKNOWN = 0, /* no row with a fractional number yet */
	LOG_DECIMAL_POINT,       /* "1.5": nothing to do */
	LOG_DECIMAL_COMMA,       /* "1,5": commas in numbers become points */
};

/* Zero-initialised storage owned by the reader. */
struct log_dialect {
	enum log_decimal_mark mark;
	long decided_line; /* the row that decided, for messages */
};

/*
 * One line (NUL-terminated, len bytes, ';'-separated) of the file name at line number
 * lineno: decides the mark when still unknown (meta "decimal_mark" = "comma" on s when it
 * is a comma), then rewrites decimal commas as points. EFORMAT, naming the line and the
 * field, when the row's numbers cannot tell the decimal mark.
 */
int log_dialect_line(struct log_dialect *d, struct imufreq_series *s, char *line,
                     size_t len, const char *name, long lineno, struct imufreq_error *err);

#endif
