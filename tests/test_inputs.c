/*
 * test_inputs.c (white box): the decompression cap, the sniffer's names for binary data
 * and UTF-16, the decimal-comma dialect, and the sensor-health findings on series built
 * here with known values (issue 15 items 3 and 7).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "decompress.h"
#include "dialect.h"
#include "imufreq/health.h"
#include "imufreq/series.h"
#include "sniff.h"
#include "tap.h"

#define D2R (3.14159265358979323846 / 180)

static void test_cap(void)
{
	/* 3000 bytes of text, gzip'd, against caps below and above it. */
	static unsigned char text[3000], gz[4096];
	for (size_t i = 0; i < sizeof text; i++)
		text[i] = (unsigned char)(i % 50 == 49 ? '\n' : '0' + i % 10);
	z_stream z;
	memset(&z, 0, sizeof z);
	deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
	z.next_in = text;
	z.avail_in = sizeof text;
	z.next_out = gz;
	z.avail_out = sizeof gz;
	deflate(&z, Z_FINISH);
	size_t n = sizeof gz - z.avail_out;
	deflateEnd(&z);
	tap_ok(log_compression_probe(gz, n) == LOG_COMPRESSION_GZIP, "gzip magic");
	struct imufreq_error err = {0};
	char *buf;
	size_t len;
	int rc = log_decompress(-1, "t.gz", LOG_COMPRESSION_GZIP, gz, n, 2999, NULL, 0, NULL,
	                        &buf, &len, &err);
	tap_ok(rc == IMUFREQ_ELIMIT && buf == NULL && strstr(err.msg, "decompression bomb"),
	       "3000 bytes against a cap of 2999: refused (%s)", err.msg);
	rc = log_decompress(-1, "t.gz", LOG_COMPRESSION_GZIP, gz, n, 3000, NULL, 0, NULL, &buf,
	                    &len, &err);
	tap_ok(rc == 0 && len == sizeof text && memcmp(buf, text, len) == 0 && buf[len] == 0,
	       "... against 3000: the bytes written, NUL-terminated");
	free(buf);
}

static void test_sniff(void)
{
	/* Little-endian 16-bit counts: every odd byte 0, like UTF-16, but not text. */
	unsigned char b[400];
	for (size_t i = 0; i < sizeof b; i += 2) {
		b[i] = (unsigned char)(i / 2 % 7);
		b[i + 1] = 0;
	}
	const char *hint, *what = log_sniff_not_log(b, sizeof b, &hint);
	tap_ok(what && strstr(what, "binary data") && strstr(hint, "--layout"),
	       "16-bit integers are binary data (%s)", what ? what : "text");
	const char u16[] = "t\0i\0m\0e\0,\0a\0x\0\n\0000\0,\0001\0\n\0";
	what = log_sniff_not_log((const unsigned char *)u16, sizeof u16 - 1, &hint);
	tap_ok(what && strstr(what, "UTF-16"), "UTF-16 without a byte-order mark (%s)",
	       what ? what : "text");
	const char csv[] = "time,ax\n0,1\n";
	tap_ok(!log_sniff_not_log((const unsigned char *)csv, sizeof csv - 1, &hint), "CSV is text");
}

static void test_dialect(void)
{
	struct imufreq_series *s = imufreq_series_alloc("d");
	struct log_dialect d = {0};
	struct imufreq_error err = {0};
	char l1[] = "0;12;3", l2[] = "0,25;-1,5e-3;\"7,125\";IMU0;24.06.2022", l3[] = "1;2,5;3";
	tap_ok(log_dialect_line(&d, s, l1, strlen(l1), "d", 2, &err) == 0 &&
	       d.mark == LOG_DECIMAL_UNKNOWN && strcmp(l1, "0;12;3") == 0,
	       "integers decide nothing");
	tap_ok(log_dialect_line(&d, s, l2, strlen(l2), "d", 3, &err) == 0 &&
	       d.mark == LOG_DECIMAL_COMMA &&
	       strcmp(l2, "0.25;-1.5e-3;\"7.125\";IMU0;24.06.2022") == 0,
	       "decimal commas become points, text and a date untouched (%s)", l2);
	tap_ok(log_dialect_line(&d, s, l3, strlen(l3), "d", 4, &err) == 0 &&
	       strcmp(l3, "1;2.5;3") == 0, "later rows follow");
	imufreq_series_free(s);
}

/* A 100 Hz log of 20 s: pad 5 s, then a flight that pitches over (rates in rad/s). */
static struct imufreq_series *flight(int dead)
{
	struct imufreq_series *s = imufreq_series_alloc("h.csv");
	for (int c = IMUFREQ_CH_AX; c <= IMUFREQ_CH_GZ; c++)
		imufreq_series_add_channel(s, (enum imufreq_channel)c, NULL, NULL, NULL);
	for (int i = 0; i < 2000; i++) {
		double t = i * 0.01, v[IMUFREQ_CH_COUNT] = {0};
		double w = 0.003 * sin(7.3 * t); /* noise-like wobble */
		v[IMUFREQ_CH_AX] = t < 5 ? 9.80665 + w : 40 - 1.7 * t;
		v[IMUFREQ_CH_AY] = w;
		v[IMUFREQ_CH_AZ] = -w;
		v[IMUFREQ_CH_GX] = 0.5 * w;
		v[IMUFREQ_CH_GY] = t < 5 ? w : -0.05 * (t - 5);
		v[IMUFREQ_CH_GZ] = 0.3 * w;
		if (dead == 1)
			v[IMUFREQ_CH_GX] = 64.15 * D2R + (i % 3 - 1) * 0.06 * D2R * (i % 7 == 0);
		if (dead == 2)
			v[IMUFREQ_CH_GY] = 2.385;
		if (dead == 3)
			v[IMUFREQ_CH_AX] = v[IMUFREQ_CH_AY] = v[IMUFREQ_CH_AZ] = 0.02 + w;
		imufreq_series_push(s, t, v, NULL);
	}
	return s;
}

static void test_health(void)
{
	struct imufreq_health h;
	struct imufreq_series *s = flight(0);
	tap_ok(imufreq_health_check(s, 0, &h, NULL) == 0 && h.n == 0, "a live log: no finding");
	imufreq_series_free(s);
	s = flight(1);
	imufreq_health_check(s, 0, &h, NULL);
	tap_ok(h.n == 1 && h.finding[0].channel == IMUFREQ_CH_GX &&
	       h.finding[0].problem == IMUFREQ_HEALTH_STUCK, "gx at 64.15 deg/s: stuck");
	tap_close(h.finding[0].value_si, 64.15 * D2R, 1e-12, 0, "... at its median");
	imufreq_series_free(s);
	s = flight(2);
	imufreq_health_check(s, 0, &h, NULL);
	tap_ok(h.n == 1 && h.finding[0].problem == IMUFREQ_HEALTH_CONSTANT &&
	       h.finding[0].value_si == 2.385 && strstr(h.finding[0].text, "gy: constant 137 deg/s"),
	       "gy constant 2.385 rad/s: %s", h.n ? h.finding[0].text : "none");
	struct imufreq_error err = {0};
	tap_ok(imufreq_health_require(s, 0, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "h.csv: dead"),
	       "require names the file: %s", err.msg);
	tap_ok(imufreq_health_explain(s, 0, IMUFREQ_ENODATA, &err) == IMUFREQ_ENODATA,
	       "a constant channel alone does not replace another stage's error");
	imufreq_series_free(s);
	s = flight(3);
	imufreq_health_check(s, 0, &h, NULL);
	tap_ok(h.n == 1 && h.finding[0].problem == IMUFREQ_HEALTH_NO_GRAVITY,
	       "accelerometers at 0.02 m/s^2: no gravity");
	tap_close(h.finding[0].value_si, sqrt(3) * 0.023, 0.01, 0, "... the largest |a|");
	tap_ok(imufreq_health_explain(s, 0, IMUFREQ_ENODATA, &err) == IMUFREQ_EFORMAT,
	       "... which explains another stage's failure");
	imufreq_series_free(s);
}

int main(void)
{
	test_cap();
	test_sniff();
	test_dialect();
	test_health();
	return tap_done();
}
