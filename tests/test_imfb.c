/* Unit tests of the imfb binary format and the CSV writer: round trips, every error path. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imufreq/imfb.h"
#include "imufreq/log.h"
#include "imufreq/logwrite.h"
#include "imufreq/series.h"
#include "tap.h"

static uint8_t *find_bytes(uint8_t *hay, size_t n, const char *needle, size_t k)
{
	for (size_t i = 0; i + k <= n; i++)
		if (memcmp(hay + i, needle, k) == 0)
			return hay + i;
	return NULL;
}

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* A series with "high-entropy" values and the awkward ones: NaN, -0.0, Inf, denormals. */
static struct imufreq_series *make_series(size_t rows, int with_odd)
{
	struct imufreq_error err = {0};
	struct imufreq_series *s = imufreq_series_alloc("mem.csv");
	const int chs[] = {IMUFREQ_CH_AX, IMUFREQ_CH_AY, IMUFREQ_CH_AZ, IMUFREQ_CH_GX,
	                   IMUFREQ_CH_GY, IMUFREQ_CH_GZ, IMUFREQ_CH_PRESSURE, IMUFREQ_CH_TEMP,
	                   IMUFREQ_CH_STATE};
	for (size_t i = 0; i < sizeof chs / sizeof chs[0]; i++)
		imufreq_series_add_channel(s, chs[i], "col", "unit", &err);
	imufreq_series_set_meta(s, "format", "csv", &err);
	imufreq_series_set_meta(s, "logger", "test rig 2.385", &err);
	imufreq_series_set_meta(s, "source_lines", "0:2", &err);
	double v[IMUFREQ_CH_COUNT];
	uint64_t x = 0x9E3779B97F4A7C15u;
	for (size_t i = 0; i < rows; i++) {
		for (int c = 0; c < IMUFREQ_CH_COUNT; c++) {
			x ^= x << 13;
			x ^= x >> 7;
			x ^= x << 17;
			v[c] = ((double)(x >> 11) / 9007199254740992.0 - 0.5) * 2.385e2;
		}
		/* gyro values as a deg/s CSV reader makes them */
		v[IMUFREQ_CH_GX] = (double)(int)(v[IMUFREQ_CH_GX] * 100) / 100 * IMUFREQ_DEG_TO_RAD;
		v[IMUFREQ_CH_STATE] = (double)(i % 7);
		if (with_odd && i % 5 == 1)
			v[IMUFREQ_CH_AY] = (double)NAN;
		if (with_odd && i == 2) {
			v[IMUFREQ_CH_AX] = -0.0;
			v[IMUFREQ_CH_AZ] = (double)INFINITY;
			v[IMUFREQ_CH_PRESSURE] = 4.9e-324;
		}
		imufreq_series_push(s, 0.00123 * (double)i + 12.5, v, &err);
	}
	return s;
}

static int series_equal(const struct imufreq_series *a, const struct imufreq_series *b,
                        size_t rows)
{
	if (imufreq_series_rows(b) != rows)
		return 0;
	for (size_t i = 0; i < rows; i++)
		if (!same(imufreq_series_time(a)[i], imufreq_series_time(b)[i]))
			return 0;
	for (int c = 0; c < IMUFREQ_CH_COUNT; c++) {
		if (imufreq_series_has(a, c) != imufreq_series_has(b, c))
			return 0;
		const double *x = imufreq_series_data(a, c), *y = imufreq_series_data(b, c);
		for (size_t i = 0; x && i < rows; i++)
			if (!same(x[i], y[i]))
				return 0;
	}
	return 1;
}

static uint8_t *to_memory(const struct imufreq_series *s, unsigned block_rows, size_t *len)
{
	struct imufreq_error err = {0};
	FILE *fp = tmpfile();
	if (!fp || imufreq_imfb_write_blocks(fp, s, block_rows, &err))
		return NULL;
	long n = ftell(fp);
	rewind(fp);
	uint8_t *b = malloc((size_t)n);
	if (fread(b, 1, (size_t)n, fp) != (size_t)n) {
		free(b);
		b = NULL;
	}
	fclose(fp);
	*len = (size_t)n;
	return b;
}

static void fix_header_crc(uint8_t *b)
{
	uint32_t h = (uint32_t)b[12] | (uint32_t)b[13] << 8 | (uint32_t)b[14] << 16 |
	             (uint32_t)b[15] << 24;
	unsigned long c = imufreq_crc32(0, b, 16 + h);
	for (int i = 0; i < 4; i++)
		b[16 + h + i] = (uint8_t)(c >> (8 * i));
}

static int read_buf(const uint8_t *b, size_t n, struct imufreq_series **out,
                    struct imufreq_error *err)
{
	imufreq_error_clear(err);
	return imufreq_imfb_read_buffer(b, n, "t.imfb", out, err);
}

static void test_crc(void)
{
	tap_ok(imufreq_crc32(0, "123456789", 9) == 0xCBF43926ul, "CRC-32 check value 0xCBF43926");
	unsigned long whole = imufreq_crc32(0, "The quick brown fox jumps", 25);
	unsigned long parts = imufreq_crc32(imufreq_crc32(0, "The quick br", 12), "own fox jumps", 13);
	tap_ok(whole == parts && whole == 0xD78CE11Eul /* python3 zlib.crc32 */, "CRC-32 incremental = one pass (0x%08lx)",
	       whole);
}

static void test_roundtrip(void)
{
	struct imufreq_error err = {0};
	struct imufreq_series *s = make_series(1000, 1), *r = NULL;
	size_t n;
	uint8_t *b = to_memory(s, 64, &n);
	tap_ok(b != NULL, "write 1000 rows in 64-row blocks (%zu bytes)", n);
	int rc = read_buf(b, n, &r, &err);
	tap_ok(rc == 0, "read back: %s", err.msg);
	tap_ok(r && series_equal(s, r, 1000), "every sample equal bit for bit (NaN, -0, Inf, denormal)");
	tap_ok(r && imufreq_series_warning_count(r) == 0, "no warning on a whole file");
	tap_ok(r && imufreq_series_info(r, IMUFREQ_CH_AY)->n_missing == 200, "NaNs counted: %zu",
	       r ? imufreq_series_info(r, IMUFREQ_CH_AY)->n_missing : 0);
	tap_ok(r && strcmp(imufreq_series_info(r, IMUFREQ_CH_GX)->column, "col") == 0,
	       "source column kept");
	tap_ok(r && imufreq_series_meta_count(r) == 2 &&
	           strcmp(imufreq_series_meta_key(r, 0), "format") == 0 &&
	           strcmp(imufreq_series_meta_value(r, 0), "imfb") == 0 &&
	           strcmp(imufreq_series_meta_key(r, 1), "logger") == 0 &&
	           strcmp(imufreq_series_meta_value(r, 1), "test rig 2.385") == 0,
	       "metadata kept, format now imfb, source_lines dropped");
	imufreq_series_free(r);

	/* Through a stream, with the first bytes already consumed by format detection. */
	FILE *fp = tmpfile();
	fwrite(b + 8, 1, n - 8, fp);
	rewind(fp);
	rc = imufreq_imfb_read_stream(fp, "s.imfb", b, 8, &r, &err);
	tap_ok(rc == 0 && series_equal(s, r, 1000), "stream read with 8 bytes of head: %s", err.msg);
	imufreq_series_free(r);
	fclose(fp);

	/* Empty series: header and end block only. */
	struct imufreq_series *e = imufreq_series_alloc("e");
	imufreq_series_add_channel(e, IMUFREQ_CH_AX, NULL, NULL, &err);
	uint8_t *eb = to_memory(e, 0, &n);
	rc = read_buf(eb, n, &r, &err);
	tap_ok(rc == 0 && imufreq_series_rows(r) == 0 && imufreq_series_has(r, IMUFREQ_CH_AX),
	       "empty series round-trips");
	imufreq_series_free(r);
	imufreq_series_free(e);
	free(eb);
	free(b);
	imufreq_series_free(s);
}

static void test_errors(void)
{
	struct imufreq_error err = {0};
	struct imufreq_series *s = make_series(300, 1), *r = NULL;
	size_t n;
	uint8_t *b = to_memory(s, 100, &n), *c = malloc(n);
	uint32_t h = (uint32_t)b[12] | (uint32_t)b[13] << 8;
	size_t block0 = 16 + h + 4;

	memcpy(c, b, n);
	c[1] = 'X';
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "bad magic"),
	       "bad magic: %s", err.msg);
	tap_ok(read_buf(c, 0, &r, &err) == IMUFREQ_EFORMAT && r == NULL, "empty input: %s", err.msg);
	memcpy(c, b, n);
	c[8] = 2;
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "version 2"),
	       "bad version: %s", err.msg);
	memcpy(c, b, n);
	c[10] = 1;
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "flags"),
	       "unknown flags: %s", err.msg);
	memcpy(c, b, n);
	c[20] ^= 0x40;
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "header") &&
	           strstr(err.msg, "checksum"),
	       "damaged header: %s", err.msg);
	memcpy(c, b, n);
	c[14] = 0x20; /* header length 2 MiB */
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_ELIMIT, "oversized header length: %s", err.msg);

	/* Damage in block 1 (of 3 data blocks): the message names block 1 and its offset. */
	size_t blk = 16 + (size_t)100 * 10 * 8 + 4;
	memcpy(c, b, n);
	c[block0 + blk + 500] ^= 1;
	char want[64];
	snprintf(want, sizeof want, "byte %zu: block 1 (rows 100-199): checksum", block0 + blk);
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, want),
	       "bit flip in block 1: %s", err.msg);
	memcpy(c, b, n);
	c[block0 + blk + 4] = 7;
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "block 1 carries index 7"),
	       "block index out of sequence: %s", err.msg);
	memcpy(c, b, n);
	c[block0 + blk] = 'Z';
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "bad block marker"),
	       "bad block marker: %s", err.msg);
	memcpy(c, b, n);
	c[block0 + 9] = 0x7f; /* block 0 claims 32612 rows > 100 per block */
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "rows (must be"),
	       "block row count above the header's limit: %s", err.msg);
	uint8_t *d = malloc(n + 3);
	memcpy(d, b, n);
	memcpy(d + n, "xyz", 3);
	tap_ok(read_buf(d, n + 3, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "after the end"),
	       "trailing garbage: %s", err.msg);
	free(d);

	/* Header claims: 2^40 rows (a warning, no 8 TB allocation), 100000 channels, 2^21 rows/block. */
	memcpy(c, b, n);
	c[16 + 8 + 5] = 1; /* row count += 2^40 */
	fix_header_crc(c);
	int rc = read_buf(c, n, &r, &err);
	tap_ok(rc == 0 && imufreq_series_rows(r) == 300 && imufreq_series_warning_count(r) == 1,
	       "header claiming 2^40 rows read within bounded memory, warned: %s",
	       r ? imufreq_series_warning(r, 0) : err.msg);
	imufreq_series_free(r);
	memcpy(c, b, n);
	c[16 + 2] = 1; /* 65536 + 10 channels */
	fix_header_crc(c);
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_ELIMIT && strstr(err.msg, "channels"),
	       "too many channels: %s", err.msg);
	memcpy(c, b, n);
	c[16 + 4 + 2] = 0x20; /* 2^21 rows per block */
	fix_header_crc(c);
	tap_ok(read_buf(c, n, &r, &err) == IMUFREQ_ELIMIT && strstr(err.msg, "rows per block"),
	       "too many rows per block: %s", err.msg);
	/* A channel with a unit that is not the channel's SI unit. */
	memcpy(c, b, n);
	uint8_t *u = find_bytes(c, block0, "m/s^2", 5);
	if (u) {
		u[0] = 'k';
		fix_header_crc(c);
	}
	tap_ok(u && read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "must be 'm/s^2'"),
	       "wrong unit: %s", err.msg);
	memcpy(c, b, n);
	uint8_t *t = find_bytes(c, block0, "\x04\x00time", 6);
	if (t) {
		t[2] = 'T';
		fix_header_crc(c);
	}
	tap_ok(t && read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "no 'time'"),
	       "no time channel: %s", err.msg);
	memcpy(c, b, n);
	uint8_t *ty = find_bytes(c, block0, "\x0a\x00\x00\x00\x00\x00\x00\x00\x00\x00\xf0\x3f", 12);
	if (ty) {
		ty[0] = 42;
		fix_header_crc(c);
	}
	tap_ok(ty && read_buf(c, n, &r, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "type code 42"),
	       "bad channel type: %s", err.msg);
	free(c);

	/*
	 * Truncation at every byte offset: either an error naming the byte offset (inside the
	 * header, or before block 0 is whole: no rows to read) or success with exactly the
	 * whole blocks and a warning saying what was cut.
	 */
	int bad = 0, bad0 = 0;
	char at0[64];
	snprintf(at0, sizeof at0, "t.imfb: byte %zu: file cut ", block0);
	for (size_t len = 0; len < n; len++) {
		struct imufreq_series *q = NULL;
		rc = read_buf(b, len, &q, &err);
		if (len < block0) {
			if (rc != IMUFREQ_EFORMAT || !strstr(err.msg, "byte ") || q) {
				if (!bad++)
					tap_diag("len %zu: rc %d %s", len, rc, err.msg);
			}
			continue;
		}
		size_t whole = (len - block0) / blk;
		if (whole == 0) {
			if (rc != IMUFREQ_EFORMAT || q || strncmp(err.msg, at0, strlen(at0)) != 0 ||
			    !strstr(err.msg, "block 0")) {
				if (!bad0++)
					tap_diag("len %zu: rc %d %s", len, rc, err.msg);
			}
			imufreq_series_free(q);
			continue;
		}
		size_t want_rows = whole * 100 > 300 ? 300 : whole * 100;
		if (rc != 0 || imufreq_series_rows(q) != want_rows || !series_equal(s, q, want_rows) ||
		    imufreq_series_warning_count(q) != 1 || !strstr(imufreq_series_warning(q, 0), "cut")) {
			if (!bad++)
				tap_diag("len %zu: rc %d rows %zu %s", len, rc,
				         q ? imufreq_series_rows(q) : 0, err.msg);
		}
		imufreq_series_free(q);
	}
	tap_ok(bad == 0, "truncated at each of %zu byte offsets: error with offset or whole blocks "
	       "+ warning (%d bad)", n, bad);
	tap_ok(bad0 == 0, "cut before block 0 is whole (%zu offsets): refused, naming the file "
	       "and byte %zu (%d bad)", blk, block0, bad0);
	free(b);
	imufreq_series_free(s);
}

/* The CSV writer: parse its output with strtod (an independent reader) and compare bits. */
static void test_csv_writer(void)
{
	struct imufreq_error err = {0};
	struct imufreq_series *s = make_series(200, 1);
	FILE *fp = tmpfile();
	tap_ok(imufreq_log_write_csv(fp, s, &err) == 0, "write CSV: %s", err.msg);
	rewind(fp);
	char line[4096];
	fgets(line, sizeof line, fp);
	tap_ok(strcmp(line, "time_s,ax_mps2,ay_mps2,az_mps2,gx_dps,gy_dps,gz_dps,pressure_pa,"
	                    "temp_k,state\n") == 0,
	       "header: %s", line);
	const int order[] = {IMUFREQ_CH_AX, IMUFREQ_CH_AY, IMUFREQ_CH_AZ, IMUFREQ_CH_GX,
	                     IMUFREQ_CH_GY, IMUFREQ_CH_GZ, IMUFREQ_CH_PRESSURE, IMUFREQ_CH_TEMP,
	                     IMUFREQ_CH_STATE};
	size_t row = 0, bad = 0, bad_gx = 0, bad_nan = 0, longest = 0;
	while (fgets(line, sizeof line, fp)) {
		char *p = line;
		double t = strtod(p, &p);
		if (!same(t, imufreq_series_time(s)[row]))
			bad++;
		for (size_t k = 0; k < 9; k++) {
			if (*p++ != ',') {
				bad++;
				break;
			}
			double want = imufreq_series_data(s, order[k])[row];
			char *e;
			double v = strtod(p, &e);
			if (e == p) {
				if (!isnan(want))
					bad_nan++;
				continue;
			}
			if ((size_t)(e - p) > longest)
				longest = (size_t)(e - p);
			p = e;
			if (k >= 3 && k <= 5)
				v *= IMUFREQ_DEG_TO_RAD;
			if (!same(v, want)) {
				if (k == 3)
					bad_gx++;
				else if (k > 5)
					bad++;
			}
		}
		row++;
	}
	tap_ok(row == 200 && bad == 0 && bad_nan == 0,
	       "every value reads back bit for bit with strtod, NaN as empty (%zu rows, %zu bad)",
	       row, bad);
	tap_ok(bad_gx == 0, "gyro deg/s values map back to the same rad/s bits (%zu bad)", bad_gx);
	tap_ok(longest <= 24, "no value longer than 24 characters (%zu)", longest);
	fclose(fp);
	char b[40];
	imufreq_log_format_double(b, sizeof b, 0.1);
	tap_ok(strcmp(b, "0.1") == 0, "0.1 printed as 0.1");
	imufreq_log_format_double(b, sizeof b, 0.1 + 0.2);
	tap_ok(strcmp(b, "0.30000000000000004") == 0, "0.1+0.2 printed with 17 digits: %s", b);
	imufreq_log_format_double(b, sizeof b, (double)NAN);
	tap_ok(b[0] == 0, "NaN printed empty");
	FILE *full = fopen("/dev/full", "w");
	tap_ok(full && imufreq_log_write_csv(full, s, &err) == IMUFREQ_EIO,
	       "write to /dev/full fails: %s", err.msg);
	if (full)
		fclose(full);
	imufreq_series_free(s);
}

/* A NaN or infinite time in a block is refused (the CSV reader drops such rows). */
static void test_bad_time(void)
{
	struct imufreq_error err = {0};
	struct imufreq_series *s = make_series(300, 0), *r = NULL;
	imufreq_series_time_mut(s)[150] = (double)NAN;
	size_t n;
	uint8_t *b = to_memory(s, 100, &n);
	uint32_t h = (uint32_t)b[12] | (uint32_t)b[13] << 8;
	/* header, then block 0: 16-byte head, 100 rows of 10 f64 channels, CRC */
	size_t block1 = 16 + h + 4 + 16 + 100 * 10 * 8 + 4;
	char want[96];
	snprintf(want, sizeof want, "t.imfb: byte %zu: block 1: row 150: time is NaN", block1);
	int rc = read_buf(b, n, &r, &err);
	tap_ok(rc == IMUFREQ_EFORMAT && r == NULL && strncmp(err.msg, want, strlen(want)) == 0,
	       "NaN time refused with block, row and byte offset: %s", err.msg);
	free(b);
	imufreq_series_time_mut(s)[150] = 12.5;
	imufreq_series_time_mut(s)[0] = -(double)INFINITY;
	b = to_memory(s, 100, &n);
	rc = read_buf(b, n, &r, &err);
	tap_ok(rc == IMUFREQ_EFORMAT && r == NULL && strstr(err.msg, "block 0: row 0: time is infinite"),
	       "infinite time refused: %s", err.msg);
	free(b);
	imufreq_series_free(s);
}

/*
 * Issue 14: deg/s gyro numbers through CSV -> imfb -> CSV. Random deg/s values of which
 * some share their rad/s sample with a neighbouring double: the source numbers are kept
 * (keep_source), stored with scale pi/180, and written back as they were.
 */
static void test_source_values(void)
{
	struct imufreq_error err = {0};
	char *csv = malloc(64 * 1024);
	size_t len = (size_t)snprintf(csv, 64, "time_s,ax_mps2,gx_dps,gy_dps,gz_dps\n");
	uint64_t x = 0x2385DEADBEEF2385u;
	double deg[3 * 500];
	size_t shared = 0;
	for (int i = 0; i < 500; i++) {
		len += (size_t)snprintf(csv + len, 64, "%d.5,9.80665", i);
		for (int k = 0; k < 3; k++) {
			x ^= x << 13;
			x ^= x >> 7;
			x ^= x << 17;
			double d = ((double)(x >> 11) / 9007199254740992.0 - 0.5) * 800.0;
			deg[3 * i + k] = d;
			shared += nextafter(d, HUGE_VAL) * IMUFREQ_DEG_TO_RAD == d * IMUFREQ_DEG_TO_RAD ||
			          nextafter(d, -HUGE_VAL) * IMUFREQ_DEG_TO_RAD == d * IMUFREQ_DEG_TO_RAD;
			len += (size_t)snprintf(csv + len, 40, ",%.17g", d);
		}
		csv[len++] = '\n';
	}
	struct imufreq_log_options o;
	imufreq_log_options_init(&o);
	o.keep_source = 1;
	struct imufreq_series *s = NULL, *r = NULL;
	int rc = imufreq_log_read_buffer(csv, len, "r.csv", &o, &s, &err);
	tap_ok(rc == 0 && imufreq_series_source_scale(s, IMUFREQ_CH_GY) == IMUFREQ_DEG_TO_RAD,
	       "CSV read keeps the deg/s numbers (%zu of 1500 share their rad/s sample) %s",
	       shared, err.msg);
	if (rc) {
		free(csv);
		return;
	}
	size_t n;
	uint8_t *b = to_memory(s, 128, &n);
	rc = b ? imufreq_log_read_buffer(b, n, "r.imfb", &o, &r, &err) : -1;
	int bad = 0;
	for (int k = 0; rc == 0 && k < 3; k++) {
		const double *src = imufreq_series_source_values(r, IMUFREQ_CH_GX + k);
		const double *a = imufreq_series_data(s, IMUFREQ_CH_GX + k);
		const double *c = imufreq_series_data(r, IMUFREQ_CH_GX + k);
		for (int i = 0; i < 500; i++)
			bad += !src || !same(src[i], deg[3 * i + k]) || !same(a[i], c[i]);
	}
	tap_ok(rc == 0 && bad == 0 && shared > 0,
	       "imfb keeps them: deg/s numbers and rad/s samples bit for bit (%d bad) %s", bad,
	       err.msg);
	/* The CSV written from the imfb has the source's numbers. */
	FILE *fp = tmpfile();
	bad = rc || !fp || imufreq_log_write_csv(fp, r, &err) != 0;
	if (fp) {
		rewind(fp);
		char line[256];
		bad |= !fgets(line, sizeof line, fp);
		for (int i = 0; !bad && i < 500 && fgets(line, sizeof line, fp); i++) {
			double t, ax, g[3];
			bad |= sscanf(line, "%lf,%lf,%lf,%lf,%lf", &t, &ax, &g[0], &g[1], &g[2]) != 5;
			for (int k = 0; k < 3; k++)
				bad |= !same(g[k], deg[3 * i + k]);
		}
		fclose(fp);
	}
	tap_ok(!bad, "CSV from that imfb: every deg/s number as the source had it");
	imufreq_series_free(r);
	r = NULL;
	/* Without keep_source (an analysis) only the rad/s samples are kept. */
	o.keep_source = 0;
	rc = b ? imufreq_log_read_buffer(b, n, "r.imfb", &o, &r, &err) : -1;
	tap_ok(rc == 0 && !imufreq_series_source_values(r, IMUFREQ_CH_GX) &&
	       same(imufreq_series_data(r, IMUFREQ_CH_GX)[7], imufreq_series_data(s, IMUFREQ_CH_GX)[7]),
	       "without keep_source: the same rad/s samples, no source numbers");
	imufreq_series_free(r);
	imufreq_series_free(s);
	free(b);
	free(csv);
}

int main(void)
{
	test_crc();
	test_roundtrip();
	test_errors();
	test_bad_time();
	test_source_values();
	test_csv_writer();
	return tap_done();
}
