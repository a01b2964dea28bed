/*
 * decompress.c: gzip (zlib), xz (liblzma) and zstd (libzstd) logs into memory, with a
 * cap on the output (see decompress.h). Each codec runs the same loop: input from the
 * bytes already read, then the descriptor in chunks; output into one buffer that doubles
 * up to the cap; a stream that ends early is "cut short", one that keeps going past the
 * cap a decompression bomb.
 */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lzma.h>
#include <zlib.h>
#include <zstd.h>

#include "decompress.h"

#define IN_CHUNK ((size_t)1 << 16)
#define OUT_FIRST ((size_t)1 << 16) /* first output buffer; doubles from there */

static const unsigned char gzip_magic[] = {0x1f, 0x8b};
static const unsigned char xz_magic[] = {0xfd, '7', 'z', 'X', 'Z', 0x00};
static const unsigned char zstd_magic[] = {0x28, 0xb5, 0x2f, 0xfd};

enum log_compression log_compression_probe(const unsigned char *head, size_t len)
{
	if (len >= sizeof gzip_magic && memcmp(head, gzip_magic, sizeof gzip_magic) == 0)
		return LOG_COMPRESSION_GZIP;
	if (len >= sizeof xz_magic && memcmp(head, xz_magic, sizeof xz_magic) == 0)
		return LOG_COMPRESSION_XZ;
	if (len >= sizeof zstd_magic && memcmp(head, zstd_magic, sizeof zstd_magic) == 0)
		return LOG_COMPRESSION_ZSTD;
	return LOG_COMPRESSION_NONE;
}

const char *log_compression_name(enum log_compression c)
{
	switch (c) {
	case LOG_COMPRESSION_GZIP: return "gzip";
	case LOG_COMPRESSION_XZ: return "xz";
	case LOG_COMPRESSION_ZSTD: return "zstd";
	default: return "";
	}
}

struct flow {
	const char *name;
	enum log_compression c;
	struct imufreq_error *err;
	/* input: the head, then fd */
	int fd;
	const unsigned char *head;
	size_t head_len;
	int head_done, eof;
	unsigned char chunk[IN_CHUNK];
	/* output */
	unsigned char *out;
	size_t len, cap, max;
	log_decompress_check_fn check;
	size_t check_len;
	void *check_ctx;
	int checked;
};

/* Next input bytes; *n == 0 at the end of the input. */
static int next_input(struct flow *f, const unsigned char **p, size_t *n)
{
	*n = 0;
	if (!f->head_done) {
		f->head_done = 1;
		if (f->head_len) {
			*p = f->head;
			*n = f->head_len;
			return IMUFREQ_OK;
		}
	}
	if (f->fd < 0 || f->eof) {
		f->eof = 1;
		return IMUFREQ_OK;
	}
	for (;;) {
		ssize_t r = read(f->fd, f->chunk, sizeof f->chunk);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0)
			return imufreq_error_set(f->err, IMUFREQ_EIO, "%s: cannot read: %s", f->name,
			                         strerror(errno));
		if (r == 0)
			f->eof = 1;
		*p = f->chunk;
		*n = (size_t)r;
		return IMUFREQ_OK;
	}
}

/* Room for more output: *room bytes at f->out + f->len (one more than the cap allows). */
static int out_room(struct flow *f, size_t *room)
{
	if (f->len == f->cap) {
		if (f->cap > f->max)
			return imufreq_error_set(f->err, IMUFREQ_ELIMIT,
			                         "%s: %s data decompress to more than %zu MiB "
			                         "(a decompression bomb?): refused; decompress it "
			                         "yourself if it is a log that large", f->name,
			                         log_compression_name(f->c), f->max >> 20);
		size_t nc = f->cap ? f->cap * 2 : OUT_FIRST;
		if (nc > f->max + 1)
			nc = f->max + 1;
		unsigned char *nb = realloc(f->out, nc + 1);
		if (!nb)
			return imufreq_error_set(f->err, IMUFREQ_ENOMEM, "%s: out of memory", f->name);
		f->out = nb;
		f->cap = nc;
	}
	*room = f->cap - f->len;
	return IMUFREQ_OK;
}

/* After output grew: the caller's look at the first bytes, once. */
static int produced(struct flow *f, size_t n, int at_end)
{
	f->len += n;
	if (f->len > f->max)
		return out_room(f, &n); /* reports the bomb */
	if (f->check && !f->checked && (f->len >= f->check_len || at_end)) {
		f->checked = 1;
		return f->check(f->out, f->len, f->check_ctx);
	}
	return IMUFREQ_OK;
}

static int cut_short(struct flow *f)
{
	return imufreq_error_set(f->err, IMUFREQ_EFORMAT,
	                         "%s: the %s data end early (the file is cut short)", f->name,
	                         log_compression_name(f->c));
}

static int corrupt(struct flow *f, const char *why)
{
	return imufreq_error_set(f->err, IMUFREQ_EFORMAT, "%s: corrupt %s data: %s", f->name,
	                         log_compression_name(f->c), why);
}

/* gzip, member after member (gzip -d reads concatenated members the same way). */
static int run_gzip(struct flow *f)
{
	z_stream z;
	memset(&z, 0, sizeof z);
	if (inflateInit2(&z, 15 + 16) != Z_OK)
		return imufreq_error_set(f->err, IMUFREQ_ENOMEM, "%s: out of memory", f->name);
	int rc = IMUFREQ_OK, full = 0;
	for (;;) {
		/* A full output buffer may hold back output: flush before asking for input. */
		if (z.avail_in == 0 && !full) {
			const unsigned char *p;
			size_t n;
			if ((rc = next_input(f, &p, &n)))
				break;
			if (n == 0) {
				rc = cut_short(f);
				break;
			}
			z.next_in = (unsigned char *)(uintptr_t)p;
			z.avail_in = (uInt)n;
		}
		size_t room;
		if ((rc = out_room(f, &room)))
			break;
		if (room > UINT32_MAX)
			room = UINT32_MAX;
		z.next_out = f->out + f->len;
		z.avail_out = (uInt)room;
		int zr = inflate(&z, Z_NO_FLUSH);
		if (zr != Z_OK && zr != Z_STREAM_END && zr != Z_BUF_ERROR) {
			rc = zr == Z_MEM_ERROR ? imufreq_error_set(f->err, IMUFREQ_ENOMEM,
			                                           "%s: out of memory", f->name)
			                       : corrupt(f, z.msg ? z.msg : "inflate failed");
			break;
		}
		full = z.avail_out == 0;
		if ((rc = produced(f, room - z.avail_out, 0)))
			break;
		if (zr == Z_STREAM_END) {
			/* Another member follows, or the end (trailing bytes that are not a member
			 * are ignored, as gzip -d does). */
			const unsigned char *p = z.next_in;
			size_t n = z.avail_in;
			if (n == 0 && (rc = next_input(f, &p, &n)))
				break;
			if (n < 2 || memcmp(p, gzip_magic, 2) != 0)
				break;
			inflateReset(&z);
			z.next_in = (unsigned char *)(uintptr_t)p;
			z.avail_in = (uInt)n;
		}
	}
	inflateEnd(&z);
	return rc;
}

static int run_xz(struct flow *f)
{
	lzma_stream z = LZMA_STREAM_INIT;
	/* No memory limit of liblzma's own: the output cap bounds what a file can cost. */
	if (lzma_stream_decoder(&z, UINT64_MAX, LZMA_CONCATENATED) != LZMA_OK)
		return imufreq_error_set(f->err, IMUFREQ_ENOMEM, "%s: out of memory", f->name);
	int rc = IMUFREQ_OK;
	lzma_action act = LZMA_RUN;
	for (;;) {
		if (z.avail_in == 0 && act == LZMA_RUN) {
			const unsigned char *p;
			size_t n;
			if ((rc = next_input(f, &p, &n)))
				break;
			z.next_in = p;
			z.avail_in = n;
			if (n == 0)
				act = LZMA_FINISH;
		}
		size_t room;
		if ((rc = out_room(f, &room)))
			break;
		z.next_out = f->out + f->len;
		z.avail_out = room;
		lzma_ret zr = lzma_code(&z, act);
		if ((rc = produced(f, room - z.avail_out, 0)))
			break;
		if (zr == LZMA_STREAM_END)
			break;
		if (zr == LZMA_BUF_ERROR && act == LZMA_FINISH) {
			rc = cut_short(f);
			break;
		}
		if (zr == LZMA_MEM_ERROR) {
			rc = imufreq_error_set(f->err, IMUFREQ_ENOMEM, "%s: out of memory", f->name);
			break;
		}
		if (zr != LZMA_OK) {
			rc = corrupt(f, zr == LZMA_DATA_ERROR ? "bad data" :
			                zr == LZMA_FORMAT_ERROR ? "not an xz stream" :
			                zr == LZMA_OPTIONS_ERROR ? "unsupported options" :
			                "decoder error");
			break;
		}
	}
	lzma_end(&z);
	return rc;
}

static int run_zstd(struct flow *f)
{
	ZSTD_DStream *z = ZSTD_createDStream();
	if (!z)
		return imufreq_error_set(f->err, IMUFREQ_ENOMEM, "%s: out of memory", f->name);
	int rc = IMUFREQ_OK;
	ZSTD_inBuffer in = {NULL, 0, 0};
	size_t hint = 1; /* 0 once a frame is complete and flushed */
	int full = 0;
	for (;;) {
		if (in.pos == in.size && !full) {
			const unsigned char *p;
			size_t n;
			if ((rc = next_input(f, &p, &n)))
				break;
			if (n == 0) {
				if (hint != 0)
					rc = cut_short(f);
				break;
			}
			in.src = p;
			in.size = n;
			in.pos = 0;
		}
		size_t room;
		if ((rc = out_room(f, &room)))
			break;
		ZSTD_outBuffer out = {f->out + f->len, room, 0};
		hint = ZSTD_decompressStream(z, &out, &in);
		if (ZSTD_isError(hint)) {
			rc = corrupt(f, ZSTD_getErrorName(hint));
			break;
		}
		full = out.pos == out.size;
		if ((rc = produced(f, out.pos, 0)))
			break;
	}
	ZSTD_freeDStream(z);
	return rc;
}

int log_decompress(int fd, const char *name, enum log_compression c,
                   const unsigned char *head, size_t head_len, size_t max,
                   log_decompress_check_fn check, size_t check_len, void *check_ctx,
                   char **buf, size_t *len, struct imufreq_error *err)
{
	*buf = NULL;
	*len = 0;
	struct flow *f = calloc(1, sizeof *f);
	if (!f)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", name);
	f->name = name;
	f->c = c;
	f->err = err;
	f->fd = fd;
	f->head = head;
	f->head_len = head_len;
	f->max = max;
	f->check = check;
	f->check_len = check_len;
	f->check_ctx = check_ctx;
	int rc = c == LOG_COMPRESSION_GZIP ? run_gzip(f) :
	         c == LOG_COMPRESSION_XZ ? run_xz(f) :
	         c == LOG_COMPRESSION_ZSTD ? run_zstd(f) :
	         imufreq_error_set(err, IMUFREQ_EINVAL, "%s: not compressed", name);
	if (!rc && !f->checked)
		rc = produced(f, 0, 1);
	if (!rc && !f->out)
		rc = out_room(f, &(size_t){0});
	if (rc) {
		free(f->out);
	} else {
		f->out[f->len] = '\0';
		*buf = (char *)f->out;
		*len = f->len;
	}
	free(f);
	return rc;
}

int log_decompress_buffer(char **buf, size_t *len, const char *name, size_t max,
                          struct imufreq_error *err)
{
	enum log_compression c = log_compression_probe((const unsigned char *)*buf, *len);
	if (c == LOG_COMPRESSION_NONE)
		return IMUFREQ_OK;
	char *out;
	size_t n;
	int rc = log_decompress(-1, name, c, (const unsigned char *)*buf, *len, max, NULL, 0,
	                        NULL, &out, &n, err);
	free(*buf);
	*buf = rc ? NULL : out;
	*len = rc ? 0 : n;
	return rc;
}
