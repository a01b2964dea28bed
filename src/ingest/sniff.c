/*
 * sniff.c: the first bytes of a log decide how it is read (see sniff.h). Formats are
 * told by their magic numbers, never by the file's extension: a log named .csv that is
 * gzip data is read, a PNG named flight.csv is named a PNG image.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "decompress.h"
#include "imufreq/imfb.h"
#include "log_internal.h"
#include "sniff.h"

/*
 * Text has no control bytes but tab, line feed, vertical tab, form feed, carriage return
 * and the DOS end-of-file mark (0x1a); a NUL byte, or more than this fraction of other
 * control bytes, is binary data. Random bytes have about 12 % of them, a binary log
 * of integers many more.
 */
#define BINARY_CONTROL_FRACTION 0.01

/* A UTF-16 text has a NUL in at least this fraction of its odd (or even) bytes. */
#define UTF16_NUL_FRACTION 0.9

static const char HINT_NOT_DATA[] = "give the flight computer's log (CSV, imfb, or a binary "
                                    "log with --layout)";
static const char HINT_BINARY[] = "give its layout with --layout FILE (imufreq-log(5))";

static int starts(const unsigned char *p, size_t n, const char *magic, size_t len)
{
	return n >= len && memcmp(p, magic, len) == 0;
}

static int is_control(unsigned char c)
{
	return (c < 0x20 && c != '\t' && c != '\n' && c != '\v' && c != '\f' && c != '\r' &&
	        c != 0x1a) || c == 0x7f;
}

/*
 * UTF-16 without a byte-order mark: ASCII text with a NUL after (or before) each byte.
 * The other bytes must be text: 16-bit integers of a binary log have zero high bytes too.
 */
static int looks_utf16(const unsigned char *p, size_t n)
{
	size_t zero[2] = {0, 0}, ctl[2] = {0, 0};
	for (size_t i = 0; i < n; i++) {
		zero[i % 2] += p[i] == 0;
		ctl[i % 2] += p[i] == 0 || is_control(p[i]);
	}
	size_t half = n / 2;
	if (half < 4)
		return 0;
	for (int odd = 0; odd < 2; odd++)
		if (zero[odd] >= UTF16_NUL_FRACTION * (double)half && ctl[!odd] == 0)
			return 1;
	return 0;
}

const char *sniff_wide_text(const unsigned char *b, size_t n)
{
	if (n >= 4 && b[0] == 0xFF && b[1] == 0xFE && b[2] == 0 && b[3] == 0)
		return "text encoded in UTF-32 (little-endian byte order mark)";
	if (n >= 4 && b[0] == 0 && b[1] == 0 && b[2] == 0xFE && b[3] == 0xFF)
		return "text encoded in UTF-32 (big-endian byte order mark)";
	if (n >= 2 && b[0] == 0xFF && b[1] == 0xFE)
		return "text encoded in UTF-16 (little-endian byte order mark)";
	if (n >= 2 && b[0] == 0xFE && b[1] == 0xFF)
		return "text encoded in UTF-16 (big-endian byte order mark)";
	if (looks_utf16(b, n))
		return b[0] ? "text encoded in UTF-16 little-endian (NUL bytes between the characters)"
		            : "text encoded in UTF-16 big-endian (NUL bytes between the characters)";
	return NULL;
}

static int looks_binary(const unsigned char *p, size_t n)
{
	size_t ctl = 0;
	for (size_t i = 0; i < n; i++) {
		if (p[i] == 0)
			return 1;
		ctl += is_control(p[i]);
	}
	return n && (double)ctl > BINARY_CONTROL_FRACTION * (double)n;
}

/* A zip archive: name what its first member shows (an OpenRocket design, a workbook). */
static const char *zip_kind(const unsigned char *p, size_t n, const char **hint)
{
	static const char ork[] = "rocket.ork";
	size_t name_len = n >= 30 ? (size_t)p[26] | (size_t)p[27] << 8 : 0;
	const unsigned char *nm = p + 30;
	if (name_len && 30 + name_len <= n) {
		if (name_len == sizeof ork - 1 && memcmp(nm, ork, name_len) == 0) {
			*hint = "export the simulation's data from OpenRocket as CSV (the .ork file "
			        "is the design, not a flight)";
			return "an OpenRocket design (.ork, a zip archive), not a log";
		}
		if ((name_len > 3 && memcmp(nm, "xl/", 3) == 0) ||
		    (name_len == 19 && memcmp(nm, "[Content_Types].xml", 19) == 0)) {
			*hint = "save the sheet as CSV";
			return "an Office document (a zip archive, e.g. .xlsx), not a log";
		}
	}
	*hint = "unzip it and give the log inside";
	return "a zip archive, not a log";
}

static const unsigned char *skip_text_start(const unsigned char *p, size_t n, size_t *left)
{
	size_t i = starts(p, n, "\xef\xbb\xbf", 3) ? 3 : 0;
	while (i < n && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n'))
		i++;
	*left = n - i;
	return p + i;
}

/* JSON or XML text. */
static const char *markup_kind(const unsigned char *p, size_t n, const char **hint)
{
	size_t m;
	const unsigned char *t = skip_text_start(p, n, &m);
	if (m && (t[0] == '{' ||
	          (t[0] == '[' && m > 1 && strchr("{[\"-0123456789] \t\r\n", t[1]) && t[1]))) {
		*hint = "a rocket description goes to --rocket, a sensor model to --sensor; give "
		        "the flight log here";
		return "JSON, not a log";
	}
	if ((m >= 5 && strncasecmp((const char *)t, "<html", 5) == 0) ||
	    (m >= 14 && strncasecmp((const char *)t, "<!doctype html", 14) == 0)) {
		*hint = "a download that saved the web page instead of the file? fetch the raw "
		        "file";
		return "an HTML page, not a log";
	}
	if (m > 1 && t[0] == '<' && (t[1] == '?' || t[1] == '!' ||
	                             (t[1] >= 'a' && t[1] <= 'z') || (t[1] >= 'A' && t[1] <= 'Z'))) {
		*hint = "an OpenRocket design (.ork, .rkt) is not a flight: export the simulation's "
		        "data from OpenRocket as CSV";
		return "XML, not a log";
	}
	return NULL;
}

const char *log_sniff_not_log(const unsigned char *p, size_t n, const char **hint)
{
	static const struct {
		const char *magic;
		size_t len;
		const char *what;
	} magics[] = {
		{"\x89PNG\r\n\x1a\n", 8, "a PNG image, not a log"},
		{"\xff\xd8\xff", 3, "a JPEG image, not a log"},
		{"GIF87a", 6, "a GIF image, not a log"},
		{"GIF89a", 6, "a GIF image, not a log"},
		{"%PDF-", 5, "a PDF document, not a log"},
		{"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1", 8, "an Office document (e.g. .xls), not a log"},
		{"BZh", 3, "bzip2 data (imufreq decompresses gzip, xz and zstd)"},
		{"7z\xbc\xaf\x27\x1c", 6, "a 7-Zip archive, not a log"},
		{"Rar!\x1a\x07", 6, "a RAR archive, not a log"},
	};
	*hint = HINT_NOT_DATA;
	if (log_compression_probe(p, n) != LOG_COMPRESSION_NONE || imufreq_imfb_probe(p, n))
		return NULL;
	for (size_t i = 0; i < sizeof magics / sizeof magics[0]; i++)
		if (starts(p, n, magics[i].magic, magics[i].len)) {
			if (magics[i].magic[0] == 'B' || magics[i].magic[0] == '7' ||
			    magics[i].magic[0] == 'R')
				*hint = "decompress it, or unpack the archive, and give the log inside";
			return magics[i].what;
		}
	if (starts(p, n, "PK\x03\x04", 4) || starts(p, n, "PK\x05\x06", 4))
		return zip_kind(p, n, hint);
	if (n >= 262 && memcmp(p + 257, "ustar", 5) == 0) {
		*hint = "unpack it and give the log inside";
		return "a tar archive, not a log";
	}
	const char *wide = sniff_wide_text(p, n);
	if (wide) {
		*hint = "imufreq reads ASCII or UTF-8; convert it first, e.g. iconv -t UTF-8";
		return wide;
	}
	const char *m = markup_kind(p, n, hint);
	if (m)
		return m;
	if (looks_binary(p, n)) {
		*hint = HINT_BINARY;
		return "binary data, not a CSV log";
	}
	return NULL;
}

static int refuse(const char *name, const char *how, const char *what, const char *hint,
                  struct imufreq_error *err)
{
	return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: %s%s: %s", name, how,
	                         what, hint);
}

struct inner_check {
	const char *name;
	enum log_compression c;
	struct imufreq_error *err;
};

/* The first decompressed bytes: a log, or something named before it fills memory. */
static int check_inner(const unsigned char *p, size_t n, void *ctx)
{
	const struct inner_check *k = ctx;
	char how[32];
	snprintf(how, sizeof how, "%s data holding ", log_compression_name(k->c));
	enum log_compression twice = log_compression_probe(p, n);
	if (twice != LOG_COMPRESSION_NONE)
		return refuse(k->name, how, twice == LOG_COMPRESSION_GZIP ? "gzip data" :
		              twice == LOG_COMPRESSION_XZ ? "xz data" : "zstd data", "compressed twice: "
		              "decompress it once first", k->err);
	const char *hint, *what = log_sniff_not_log(p, n, &hint);
	return what ? refuse(k->name, how, what, hint, k->err) : IMUFREQ_OK;
}

static int read_compressed(int fd, const char *name, enum log_compression c,
                           const unsigned char *head, size_t head_len,
                           const struct imufreq_log_options *o, struct imufreq_series **out,
                           struct imufreq_error *err)
{
	struct inner_check k = {name, c, err};
	char *buf;
	size_t len;
	int rc = log_decompress(fd, name, c, head, head_len, LOG_DECOMPRESSED_MAX, check_inner,
	                        LOG_SNIFF_BYTES, &k, &buf, &len, err);
	if (rc)
		return rc;
	int imfb = o->format != IMUFREQ_LOG_FORMAT_CSV &&
	           (o->format == IMUFREQ_LOG_FORMAT_IMFB || imufreq_imfb_probe(buf, len));
	if (imfb) {
		rc = imufreq_imfb_read_buffer(buf, len, name, out, err);
		if (!rc)
			rc = imufreq_series_set_meta(*out, "format", "imfb", err);
	} else {
		rc = log_csv_read(-1, name, (const unsigned char *)buf, len, o, out, err);
	}
	free(buf);
	if (!rc)
		rc = imufreq_series_set_meta(*out, "compression", log_compression_name(c), err);
	if (rc) {
		imufreq_series_free(*out);
		*out = NULL;
	}
	return rc;
}

/* Up to LOG_SNIFF_BYTES of the input: head, then more from fd (a pipe may be slow). */
static int fill_probe(int fd, const char *name, const unsigned char *head, size_t head_len,
                      unsigned char *probe, size_t *n, struct imufreq_error *err)
{
	memcpy(probe, head, head_len);
	*n = head_len;
	while (fd >= 0 && *n < LOG_SNIFF_BYTES) {
		ssize_t r = read(fd, probe + *n, LOG_SNIFF_BYTES - *n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0)
			return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot read: %s", name,
			                         strerror(errno));
		if (r == 0)
			break;
		*n += (size_t)r;
	}
	return IMUFREQ_OK;
}

int log_text_read(int fd, const char *name, const unsigned char *head, size_t head_len,
                  const struct imufreq_log_options *o, struct imufreq_series **out,
                  struct imufreq_error *err)
{
	*out = NULL;
	const unsigned char *p = head;
	size_t n = head_len;
	unsigned char *probe = NULL;
	int rc;
	if (fd >= 0 && head_len < LOG_SNIFF_BYTES) {
		probe = malloc(LOG_SNIFF_BYTES);
		if (!probe)
			return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		if ((rc = fill_probe(fd, name, head, head_len, probe, &n, err)))
			goto done;
		p = probe;
	}
	const char *hint, *what = log_sniff_not_log(p, n < LOG_SNIFF_BYTES ? n : LOG_SNIFF_BYTES,
	                                             &hint);
	enum log_compression c = log_compression_probe(p, n);
	if (what)
		rc = refuse(name, "", what, hint, err);
	else if (c != LOG_COMPRESSION_NONE)
		rc = read_compressed(fd, name, c, p, n, o, out, err);
	else
		rc = log_csv_read(fd, name, p, n, o, out, err);
done:
	free(probe);
	return rc;
}
