#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imufreq-config.h"
#include "imufreq/error.h"

const char *imufreq_strerror(int code)
{
	switch (code) {
	case IMUFREQ_OK: return "success";
	case IMUFREQ_EINVAL: return "invalid argument";
	case IMUFREQ_EIO: return "input/output error";
	case IMUFREQ_ENOMEM: return "out of memory";
	case IMUFREQ_EFORMAT: return "malformed input";
	case IMUFREQ_ELIMIT: return "input exceeds a limit";
	case IMUFREQ_ENODATA: return "not enough data";
	case IMUFREQ_ENUMERIC: return "numerical failure";
	default: return "unknown error";
	}
}

void imufreq_error_clear(struct imufreq_error *err)
{
	if (!err)
		return;
	err->code = IMUFREQ_OK;
	err->msg[0] = '\0';
}

/*
 * Length of the valid UTF-8 sequence at s (2 to 4), or 0 when s[0] does not start one
 * (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
 */
static size_t utf8_length(const unsigned char *s)
{
	unsigned char c = s[0];
	size_t n;
	unsigned char lo = 0x80, hi = 0xBF; /* the range of the second byte */
	if (c >= 0xC2 && c <= 0xDF)
		n = 2;
	else if (c >= 0xE0 && c <= 0xEF)
		n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
	else if (c >= 0xF0 && c <= 0xF4)
		n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
	else
		return 0;
	if (s[1] < lo || s[1] > hi)
		return 0;
	for (size_t i = 2; i < n; i++)
		if (s[i] < 0x80 || s[i] > 0xBF)
			return 0;
	return n;
}

size_t imufreq_text_escape(char *dst, size_t size, const char *src)
{
	static const char hex[] = "0123456789abcdef";
	const unsigned char *s = (const unsigned char *)src;
	size_t o = 0;
	if (size == 0)
		return 0;
	while (*s) {
		size_t n = *s < 0x80 ? 1 : utf8_length(s);
		/* C1 controls: U+0080-U+009F, encoded C2 80 - C2 9F. */
		int control = n == 0 || (*s < 0x20 && *s != '\t' && *s != '\n') || *s == 0x7F ||
		              (n == 2 && s[0] == 0xC2 && s[1] < 0xA0);
		if (control) {
			size_t bytes = n ? n : 1;
			if (o + 4 * bytes >= size)
				break;
			for (size_t i = 0; i < bytes; i++) {
				dst[o++] = '\\';
				dst[o++] = 'x';
				dst[o++] = hex[s[i] >> 4];
				dst[o++] = hex[s[i] & 15];
			}
			s += bytes;
			continue;
		}
		if (o + n >= size)
			break;
		memcpy(dst + o, s, n);
		o += n;
		s += n;
	}
	dst[o] = '\0';
	return o;
}

int imufreq_error_set(struct imufreq_error *err, int code, const char *fmt, ...)
{
	if (!err)
		return code;
	err->code = code;
	char raw[IMUFREQ_ERROR_MSG_MAX];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(raw, sizeof raw, fmt, ap);
	va_end(ap);
	imufreq_text_escape(err->msg, sizeof err->msg, raw);
	return code;
}

int imufreq_error_prefix(struct imufreq_error *err, const char *fmt, ...)
{
	if (!err)
		return IMUFREQ_OK;
	char head[IMUFREQ_ERROR_MSG_MAX];
	char old[IMUFREQ_ERROR_MSG_MAX];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(old, sizeof old, fmt, ap);
	va_end(ap);
	imufreq_text_escape(head, sizeof head, old);
	memcpy(old, err->msg, sizeof old);
	/* Truncation is acceptable: a message longer than the buffer keeps its start. */
	size_t h = strlen(head);
	memcpy(err->msg, head, h + 1);
	size_t room = sizeof err->msg - 1 - h;
	size_t o = strlen(old);
	if (o > room)
		o = room;
	memcpy(err->msg + h, old, o);
	err->msg[h + o] = '\0';
	return err->code;
}

const char *imufreq_version(void)
{
	return IMUFREQ_VERSION;
}

/*
 * Format, then print escaped (imufreq_text_escape): a message may quote a string from an
 * input (a header, a JSON key, a channel name), which must not reach the terminal raw.
 * Messages longer than the first buffer are formatted again on the heap.
 */
void imufreq_vfprintf_escaped(FILE *fp, const char *fmt, va_list ap)
{
	char small[2048], *raw = small;
	va_list again;
	va_copy(again, ap);
	int n = vsnprintf(small, sizeof small, fmt, ap);
	if (n >= (int)sizeof small && (raw = malloc((size_t)n + 1)) != NULL)
		vsnprintf(raw, (size_t)n + 1, fmt, again);
	else
		raw = small;
	va_end(again);
	size_t cap = 4 * strlen(raw) + 1;
	char out[8192], *esc = cap <= sizeof out ? out : malloc(cap);
	if (esc) {
		imufreq_text_escape(esc, esc == out ? sizeof out : cap, raw);
		fputs(esc, fp);
	} else {
		imufreq_text_escape(out, sizeof out, raw); /* out of memory: the start of it */
		fputs(out, fp);
	}
	if (esc != out)
		free(esc);
	if (raw != small)
		free(raw);
}

void imufreq_fprintf_escaped(FILE *fp, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	imufreq_vfprintf_escaped(fp, fmt, ap);
	va_end(ap);
}
