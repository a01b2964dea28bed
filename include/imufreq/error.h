/*
 * imufreq/error.h: status codes and the error detail buffer shared by every module.
 *
 * Every library function that can fail returns an int status from enum imufreq_status
 * (0 = success) and, when the caller passes a non-NULL struct imufreq_error, writes a
 * human-readable message naming the file, line, column or JSON path and the offending
 * text, e.g. `flight.csv:1234: gyro_y: "1.2.3" is not a number`. The library never
 * prints, exits or aborts on bad input.
 */
#ifndef IMUFREQ_ERROR_H
#define IMUFREQ_ERROR_H

#include "imufreq/visibility.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

enum imufreq_status {
	IMUFREQ_OK = 0,
	IMUFREQ_EINVAL,   /* invalid argument or option value given by the caller */
	IMUFREQ_EIO,      /* reading or writing a file failed (errno detail in the message) */
	IMUFREQ_ENOMEM,   /* an allocation failed */
	IMUFREQ_EFORMAT,  /* the input is malformed: bad number, bad header, bad checksum... */
	IMUFREQ_ELIMIT,   /* the input exceeds a documented size limit */
	IMUFREQ_ENODATA,  /* too little usable data for the requested computation */
	IMUFREQ_ENUMERIC, /* a numerical method failed (GSL status in the message) */
	IMUFREQ_ESTATUS_COUNT
};

#define IMUFREQ_ERROR_MSG_MAX 1024

/* Storage the caller owns; zero-initialise or call imufreq_error_clear(). */
struct imufreq_error {
	int code;
	char msg[IMUFREQ_ERROR_MSG_MAX];
};

/* Short constant text for a status code ("malformed input", ...). Never NULL. */
IMUFREQ_API const char *imufreq_strerror(int code);

/* Reset to IMUFREQ_OK and an empty message. Accepts NULL. */
IMUFREQ_API void imufreq_error_clear(struct imufreq_error *err);

/*
 * Copy src to dst (size bytes, always NUL-terminated when size > 0), writing every byte
 * that could control a terminal as the four characters \xHH: C0 controls other than tab
 * and newline (ESC, BEL, CR...), DEL, the C1 controls U+0080-U+009F in UTF-8, and bytes
 * that are not valid UTF-8 (a lone 0x9B is CSI on an 8-bit terminal). Printable ASCII and
 * valid UTF-8 are copied as they are. Truncation never splits a character or an escape.
 * Returns the length written. Every message the library formats, and every line the CLI
 * prints, goes through it: strings from an input (a CSV header, a JSON key, an .eng field,
 * an imfb channel name) reach a terminal escaped.
 */
IMUFREQ_API size_t imufreq_text_escape(char *dst, size_t size, const char *src);
/*
 * printf to fp, the formatted text through imufreq_text_escape (newlines and tabs kept as
 * imufreq_text_escape keeps them): for report text that quotes strings from an input.
 */
IMUFREQ_API void imufreq_vfprintf_escaped(FILE *fp, const char *fmt, va_list ap);
IMUFREQ_API void imufreq_fprintf_escaped(FILE *fp, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/*
 * Record an error: sets err->code and formats the message (truncated to fit, escaped by
 * imufreq_text_escape).
 * Accepts err == NULL. Returns code, so callers can write `return imufreq_error_set(...)`.
 */
IMUFREQ_API int imufreq_error_set(struct imufreq_error *err, int code, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 3, 4)))
#endif
	;

/*
 * Prefix an existing message with context ("rocket.json: " + old message). Accepts NULL.
 * Returns err->code (or IMUFREQ_OK when err is NULL).
 */
IMUFREQ_API int imufreq_error_prefix(struct imufreq_error *err, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

/* Version string of the library ("0.1.0"). */
IMUFREQ_API const char *imufreq_version(void);

#endif
