#include <stdarg.h>
#include <stdio.h>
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

int imufreq_error_set(struct imufreq_error *err, int code, const char *fmt, ...)
{
	if (!err)
		return code;
	err->code = code;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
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
	vsnprintf(head, sizeof head, fmt, ap);
	va_end(ap);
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
