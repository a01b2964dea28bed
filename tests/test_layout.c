/* Unit tests of binary layouts: every layout error (with its JSON path), decoding of
 * tagged and fixed framings against values built here, truncation, and the PSAS log. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imufreq/layout.h"
#include "tap.h"

static int parse(const char *json, struct imufreq_layout **l, struct imufreq_error *err)
{
	imufreq_error_clear(err);
	return imufreq_layout_parse(json, strlen(json), "t.json", l, err);
}

/* A tagged layout whose one record has the numeric id ID, the message id being of TYPE. */
#define NUMID_LAYOUT(type, id)                                                               \
	"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"        \
	"\"type\":\"" type "\"},\"timestamp\":{\"offset\":8,\"type\":\"u32\"},\"length\":{\"offset\":12," \
	"\"type\":\"u16\"},\"header_size\":14},\"time\":{\"tick_hz\":1000},"                        \
	"\"records\":[{\"id\":" id ",\"fields\":[{\"offset\":0,"                               \
	"\"type\":\"i16\",\"channel\":\"ax\",\"unit\":\"g\"}]}]}"

/* Each case: a layout that must be refused, and the text its message must contain. */
static void test_layout_errors(void)
{
	const char *base_fields =
		"[{\"offset\":0,\"type\":\"u32\",\"channel\":\"time\",\"unit\":\"ticks\"},"
		"{\"offset\":4,\"type\":\"i16\",\"channel\":\"ax\",\"unit\":\"mg\"},";
	static const struct {
		const char *third_field, *want;
	} fcases[] = {
		{"{\"offset\":6,\"type\":\"int17\",\"channel\":\"ay\",\"unit\":\"g\"}",
		 "t.json: records[0].fields[2].type: \"int17\" is not a type"},
		{"{\"offset\":6,\"type\":\"u12\",\"channel\":\"ay\",\"unit\":\"g\"}",
		 "fields[2].type: \"u12\" is not a type"},
		{"{\"offset\":6,\"type\":\"i16\",\"channel\":\"ay\",\"unit\":\"furlong\"}",
		 "fields[2].unit: \"furlong\" is not a unit of this channel (\"m/s^2\", \"g\", \"mg\")"},
		{"{\"offset\":6,\"type\":\"i16\",\"channel\":\"ay\"}", "fields[2].unit: missing"},
		{"{\"offset\":6,\"type\":\"i16\",\"channel\":\"ax\",\"unit\":\"g\"}",
		 "fields[2].channel: channel ax is already fed"},
		{"{\"offset\":6,\"type\":\"i16\",\"channel\":\"bogus\",\"unit\":\"g\"}",
		 "fields[2].channel: \"bogus\" is not a channel"},
		{"{\"offset\":-1,\"type\":\"i16\"}", "fields[2].offset: must be an integer"},
		{"{\"offset\":6.5,\"type\":\"i16\"}", "fields[2].offset: must be an integer"},
		{"{\"type\":\"i16\"}", "fields[2].offset: missing"},
		{"{\"offset\":6}", "fields[2].type: missing"},
		{"{\"offset\":6,\"type\":\"i16\",\"scale\":0}", "fields[2].scale: must not be 0"},
		{"{\"offset\":6,\"type\":\"i16\",\"scale\":\"x\"}", "fields[2].scale: must be a finite"},
		{"{\"offset\":6,\"type\":\"i16\",\"colour\":1}", "fields[2].colour: unknown key"},
		{"{\"offset\":7,\"type\":\"i16\"}", "record_size: fields reach byte 9, beyond the record size 8"},
		{"{\"offset\":6,\"type\":\"u16\",\"channel\":\"time\",\"unit\":\"ticks\"}",
		 "fields[2].channel: a record has one time field"},
		{"7", "fields[2]: must be an object"},
	};
	struct imufreq_error err = {0};
	struct imufreq_layout *l = NULL;
	char json[2048], fields[1024];
	for (size_t i = 0; i < sizeof fcases / sizeof fcases[0]; i++) {
		snprintf(fields, sizeof fields, "%s%s]", base_fields, fcases[i].third_field);
		snprintf(json, sizeof json,
		         "{\"byte_order\":\"little\",\"framing\":\"fixed\",\"record_size\":8,"
		         "\"time\":{\"tick_hz\":1000},\"records\":[{\"fields\":%s}]}",
		         fields);
		int rc = parse(json, &l, &err);
		tap_ok(rc == IMUFREQ_EFORMAT && l == NULL && strstr(err.msg, fcases[i].want),
		       "refused: %s", err.msg);
	}
	static const struct {
		const char *json, *want;
	} cases[] = {
		{"[1,2]", "t.json: the layout must be a JSON object"},
		{"{\"byte_order\":\"little\",", "t.json:1:23: not valid JSON"},
		{"{\n\"byte_order\": \"middle\"}", "byte_order: \"middle\" is not \"big\" or \"little\""},
		{"{\"framing\":\"fixed\"}", "byte_order: missing"},
		{"{\"byte_order\":\"big\",\"framing\":\"stream\"}", "framing: \"stream\" is not"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":0,\"records\":[]}",
		 "record_size: must be at least 1"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,\"records\":[]}",
		 "records: must be a non-empty array"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,\"records\":[{\"fields\":"
		 "[{\"offset\":0,\"type\":\"u8\"}]}]}",
		 "records: no field feeds a channel"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,\"records\":[{\"fields\":"
		 "[{\"offset\":0,\"type\":\"f32\",\"channel\":\"gx\",\"unit\":\"deg/s\"}]}]}",
		 "time: needs a time field or rate_hz"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,\"records\":[{\"fields\":"
		 "[{\"offset\":0,\"type\":\"u16\",\"channel\":\"time\",\"unit\":\"ticks\"},"
		 "{\"offset\":2,\"type\":\"i16\",\"channel\":\"gx\",\"unit\":\"deg/s\"}]}]}",
		 "time.tick_hz: missing"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"records\":[]}", "message: missing"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"
		 "\"size\":4},\"length\":{\"offset\":4,\"type\":\"u16\"},\"header_size\":5},"
		 "\"records\":[]}",
		 "message.length: reaches beyond message.header_size"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"
		 "\"size\":4},\"length\":{\"offset\":4,\"type\":\"f32\"},\"header_size\":8},"
		 "\"records\":[]}",
		 "message.length: must be an integer type"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"
		 "\"size\":4},\"length\":{\"offset\":4,\"type\":\"u16\"},\"header_size\":6},"
		 "\"records\":[{\"id\":\"AB\",\"fields\":[{\"offset\":0,\"type\":\"u8\"}]}]}",
		 "records[0].id: must be a string of 4 characters"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"
		 "\"size\":4},\"length\":{\"offset\":4,\"type\":\"u16\"},\"header_size\":6},"
		 "\"records\":[{\"id\":\"ABCD\",\"fields\":[{\"offset\":0,\"type\":\"i16\",\"channel\":"
		 "\"ax\",\"unit\":\"g\"}]}]}",
		 "message.timestamp: missing: the primary record has no time field"},
		{"{\"byte_order\":\"big\",\"framing\":\"tagged\",\"message\":{\"id\":{\"offset\":0,"
		 "\"size\":4},\"length\":{\"offset\":4,\"type\":\"u16\"},\"header_size\":6},"
		 "\"records\":[{\"id\":\"ABCD\",\"fields\":[{\"offset\":0,\"type\":\"i16\",\"channel\":"
		 "\"ax\",\"unit\":\"g\"}]},{\"id\":\"ABCD\",\"fields\":[]}]}",
		 "records[1].id: the same id as an earlier record"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":2,\"tiem\":{}}",
		 "t.json: tiem: unknown key"},
		{"{\"byte_order\":\"big\",\"byte_order\":\"little\"}", "t.json: byte_order: duplicate key"},
		{"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,\"records\":[{\"fields\":"
		 "[{\"offset\":0,\"offset\":1,\"type\":\"u8\"}]}]}",
		 "records[0].fields[0].offset: duplicate key"},
		/* Numeric ids at and beyond the edges of their range (issue 19, item 1). */
		{NUMID_LAYOUT("u64", "18446744073709551615"), "records[0].id: must be an integer from 0 "
		 "to 9007199254740991"},
		{NUMID_LAYOUT("u64", "18446744073709551616"), "records[0].id: must be an integer"},
		{NUMID_LAYOUT("u64", "1e300"), "records[0].id: must be an integer"},
		{NUMID_LAYOUT("u64", "9007199254740993"), "records[0].id: must be an integer"},
		{NUMID_LAYOUT("u64", "9007199254740992"), "records[0].id: must be an integer"},
		{NUMID_LAYOUT("u8", "256"), "records[0].id: must be an integer from 0 to 255"},
		{NUMID_LAYOUT("u16", "-1"), "records[0].id: must be an integer from 0 to 65535"},
		{NUMID_LAYOUT("u16", "-0.5"), "records[0].id: must be an integer"},
		{NUMID_LAYOUT("u8", "[1]"), "records[0].id: must be an integer"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		int rc = parse(cases[i].json, &l, &err);
		tap_ok(rc == IMUFREQ_EFORMAT && l == NULL && strstr(err.msg, cases[i].want),
		       "refused: %s", err.msg);
	}
	static const struct {
		const char *json, *what;
	} edges[] = {
		{NUMID_LAYOUT("u64", "9007199254740991"), "u64 id 2^53 - 1"},
		{NUMID_LAYOUT("u8", "255"), "u8 id 255"},
		{NUMID_LAYOUT("u16", "0"), "u16 id 0"},
	};
	for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++) {
		tap_ok(parse(edges[i].json, &l, &err) == 0, "%s accepted: %s", edges[i].what,
		       l ? "" : err.msg);
		imufreq_layout_free(l);
		l = NULL;
	}
	/* 100,000 nested arrays: an error, not a stack overflow. */
	size_t deep = 100000;
	char *d = malloc(2 * deep + 1);
	memset(d, '[', deep);
	memset(d + deep, ']', deep);
	d[2 * deep] = 0;
	tap_ok(parse(d, &l, &err) == IMUFREQ_EFORMAT && strstr(err.msg, "nested deeper"),
	       "JSON nested 100000 deep: %s", err.msg);
	free(d);
	tap_ok(imufreq_layout_load("/nonexistent/x.json", &l, &err) == IMUFREQ_EIO,
	       "missing layout file: %s", err.msg);
	tap_ok(imufreq_layout_load("/", &l, &err) == IMUFREQ_EIO, "layout is a directory: %s",
	       err.msg);
}

/* Big-endian tagged messages: "IM" imu (i16 gyro, i16 accel), "BA" baro (u24 Pa); u16
 * tick counter at 1 kHz that wraps; an unknown "ZZ" message. */
static const char *tagged_json =
	"{\"name\":\"test logger\",\"byte_order\":\"big\",\"framing\":\"tagged\","
	"\"message\":{\"id\":{\"offset\":0,\"size\":2},\"timestamp\":{\"offset\":2,\"type\":\"u16\"},"
	"\"length\":{\"offset\":4,\"type\":\"u8\"},\"header_size\":5},"
	"\"time\":{\"tick_hz\":1000,\"wrap\":true},"
	"\"records\":[{\"id\":\"IM\",\"size\":4,\"primary\":true,\"fields\":["
	"{\"name\":\"g\",\"offset\":0,\"type\":\"i16\",\"scale\":0.05,\"unit\":\"deg/s\",\"channel\":\"gy\"},"
	"{\"name\":\"a\",\"offset\":2,\"type\":\"i16\",\"scale\":2.5,\"value_offset\":-100,\"unit\":\"mg\",\"channel\":\"ax\"}]},"
	"{\"id\":\"BA\",\"fields\":[{\"offset\":0,\"type\":\"u24\",\"unit\":\"Pa\",\"channel\":\"pressure\"}]}]}";

static size_t put_msg(uint8_t *b, const char *id, unsigned tick, const uint8_t *pl, unsigned n)
{
	b[0] = (uint8_t)id[0];
	b[1] = (uint8_t)id[1];
	b[2] = (uint8_t)(tick >> 8);
	b[3] = (uint8_t)tick;
	b[4] = (uint8_t)n;
	memcpy(b + 5, pl, n);
	return 5 + n;
}

static void test_tagged(void)
{
	struct imufreq_error err = {0};
	struct imufreq_layout *l = NULL;
	tap_ok(parse(tagged_json, &l, &err) == 0, "tagged layout loads: %s", err.msg);
	if (!l)
		return;
	uint8_t buf[4096];
	size_t n = 0;
	const size_t rows = 100;
	size_t ends[200], bounds[400], nb = 0;
	for (size_t i = 0; i < rows; i++) {
		unsigned tick = (unsigned)(65000 + 10 * i) & 0xffff; /* wraps after row 53 */
		int16_t g = (int16_t)(37 * (int)i - 1500), a = (int16_t)(-11 * (int)i + 400);
		uint8_t pl[4] = {(uint8_t)((uint16_t)g >> 8), (uint8_t)g, (uint8_t)((uint16_t)a >> 8),
		                 (uint8_t)a};
		if (i % 10 == 3) {
			uint32_t pa = 101325 - 7 * (uint32_t)i;
			uint8_t pb[3] = {(uint8_t)(pa >> 16), (uint8_t)(pa >> 8), (uint8_t)pa};
			n += put_msg(buf + n, "BA", tick, pb, 3);
			bounds[nb++] = n;
			uint8_t junk[7] = {1, 2, 3, 4, 5, 6, 7};
			n += put_msg(buf + n, "ZZ", tick, junk, 7);
			bounds[nb++] = n;
		}
		n += put_msg(buf + n, "IM", tick, pl, 4);
		ends[i] = n;
		bounds[nb++] = n;
	}
	struct imufreq_series *s = NULL;
	int rc = imufreq_layout_decode(l, buf, n, "t.bin", &s, &err);
	tap_ok(rc == 0 && imufreq_series_rows(s) == rows, "decoded %zu rows: %s",
	       s ? imufreq_series_rows(s) : 0, err.msg);
	if (!s)
		return;
	static double gy[100];
	memcpy(gy, imufreq_series_data(s, IMUFREQ_CH_GY), sizeof gy);
	const double *t = imufreq_series_time(s),
	             *ax = imufreq_series_data(s, IMUFREQ_CH_AX),
	             *p = imufreq_series_data(s, IMUFREQ_CH_PRESSURE);
	int bad_t = 0, bad_v = 0, bad_p = 0;
	for (size_t i = 0; i < rows; i++) {
		if (fabs(t[i] - (65.0 + 0.01 * (double)i)) > 1e-9)
			bad_t++;
		double g = (37.0 * (double)i - 1500) * 0.05 * 3.14159265358979323846 / 180;
		double a = ((-11.0 * (double)i + 400) * 2.5 - 100) * 9.80665e-3;
		if (fabs(gy[i] - g) > 1e-12 || fabs(ax[i] - a) > 1e-12)
			bad_v++;
		/* pressure is held from the last BA message (rows 3, 13, ...), NaN before */
		double want = i < 3 ? (double)NAN : 101325 - 7.0 * (double)(i - (i - 3) % 10);
		if (i < 3 ? !isnan(p[i]) : p[i] != want)
			bad_p++;
	}
	tap_ok(bad_t == 0, "time from a wrapping u16 tick counter unwrapped (%d bad)", bad_t);
	tap_ok(bad_v == 0, "i16 * scale + value_offset in deg/s and mg converted to SI (%d bad)", bad_v);
	tap_ok(bad_p == 0, "u24 pressure held from its own record (%d bad)", bad_p);
	tap_ok(imufreq_series_info(s, IMUFREQ_CH_PRESSURE)->n_missing == 3, "3 rows before the "
	       "first pressure are missing");
	tap_ok(imufreq_series_warning_count(s) == 1 && strstr(imufreq_series_warning(s, 0), "wrapped 1"),
	       "wrap reported: %s", imufreq_series_warning(s, 0));
	int meta_ok = 0;
	for (size_t i = 0; i < imufreq_series_meta_count(s); i++) {
		const char *k = imufreq_series_meta_key(s, i), *v = imufreq_series_meta_value(s, i);
		meta_ok += strcmp(k, "messages.IM") == 0 && strcmp(v, "100") == 0;
		meta_ok += strcmp(k, "messages.BA") == 0 && strcmp(v, "10") == 0;
		meta_ok += strcmp(k, "messages.skipped") == 0 && strncmp(v, "10 (70", 6) == 0;
	}
	tap_ok(meta_ok == 3, "message counts in the metadata");
	imufreq_series_free(s);

	/* Truncated at every byte: whole messages decoded, the cut one reported, never read. */
	int bad = 0;
	for (size_t len = 0; len < n; len++) {
		s = NULL;
		rc = imufreq_layout_decode(l, buf, len, "t.bin", &s, &err);
		size_t whole = 0;
		while (whole < rows && ends[whole] <= len)
			whole++;
		int at_boundary = len == 0;
		for (size_t i = 0; i < nb; i++)
			at_boundary |= bounds[i] == len;
		/* a cut between messages leaves nothing partial; any other cut is reported */
		size_t warned = s ? imufreq_series_warning_count(s) : 0;
		int wrap_warned = whole > 54;
		if (rc != 0 || imufreq_series_rows(s) != whole ||
		    warned != (size_t)(!at_boundary + wrap_warned) ||
		    (whole && memcmp(imufreq_series_data(s, IMUFREQ_CH_GY), gy, whole * 8) != 0)) {
			if (!bad++)
				tap_diag("len %zu: rc %d rows %zu (want %zu) %s", len, rc,
				         s ? imufreq_series_rows(s) : 0, whole, err.msg);
		}
		imufreq_series_free(s);
	}
	tap_ok(bad == 0, "truncated at each of %zu byte offsets: whole messages only, cut reported",
	       n);

	/* A known message with the wrong payload length is an error naming the byte offset. */
	buf[ends[4] + 4] = 3;
	rc = imufreq_layout_decode(l, buf, n, "t.bin", &s, &err);
	char want[80];
	snprintf(want, sizeof want, "t.bin: byte %zu: message IM has a 3-byte payload, the layout "
	         "wants 4", ends[4]);
	tap_ok(rc == IMUFREQ_EFORMAT && s == NULL && strstr(err.msg, want), "bad length: %s", err.msg);
	imufreq_layout_free(l);
}

static void test_fixed(void)
{
	struct imufreq_error err = {0};
	struct imufreq_layout *l = NULL;
	const char *json =
		"{\"byte_order\":\"little\",\"framing\":\"fixed\",\"header_bytes\":3,\"record_size\":14,"
		"\"time\":{\"rate_hz\":500,\"origin_s\":-2},\"records\":[{\"fields\":["
		"{\"offset\":0,\"type\":\"f32\",\"unit\":\"rad/s\",\"channel\":\"gz\"},"
		"{\"offset\":4,\"type\":\"f64\",\"unit\":\"degC\",\"channel\":\"temp\"},"
		"{\"offset\":12,\"type\":\"u8\",\"channel\":\"state\"},"
		"{\"offset\":13,\"type\":\"i8\",\"scale\":-0.5,\"unit\":\"g\",\"channel\":\"az\"}]}]}";
	tap_ok(parse(json, &l, &err) == 0, "fixed layout loads: %s", err.msg);
	if (!l)
		return;
	uint8_t b[3 + 14 * 20 + 5] = {0xde, 0xad, 0xbe};
	for (int i = 0; i < 20; i++) {
		uint8_t *r = b + 3 + 14 * i;
		float gz = 0.125f * (float)i - 1.0f;
		double tc = 20.5 + i;
		uint32_t u;
		uint64_t v;
		memcpy(&u, &gz, 4);
		memcpy(&v, &tc, 8);
		for (int k = 0; k < 4; k++)
			r[k] = (uint8_t)(u >> (8 * k));
		for (int k = 0; k < 8; k++)
			r[4 + k] = (uint8_t)(v >> (8 * k));
		r[12] = (uint8_t)(i / 5);
		r[13] = (uint8_t)(int8_t)(i - 10);
	}
	struct imufreq_series *s = NULL;
	int rc = imufreq_layout_decode(l, b, sizeof b, "f.bin", &s, &err);
	tap_ok(rc == 0 && imufreq_series_rows(s) == 20, "20 fixed records: %s", err.msg);
	if (s) {
		int badv = 0;
		for (int i = 0; i < 20; i++) {
			badv += imufreq_series_time(s)[i] != -2 + i / 500.0;
			badv += imufreq_series_data(s, IMUFREQ_CH_GZ)[i] != 0.125 * i - 1.0;
			badv += fabs(imufreq_series_data(s, IMUFREQ_CH_TEMP)[i] - (293.65 + i)) > 1e-12;
			badv += imufreq_series_data(s, IMUFREQ_CH_STATE)[i] != i / 5;
			badv += fabs(imufreq_series_data(s, IMUFREQ_CH_AZ)[i] - (i - 10) * -0.5 * 9.80665) > 1e-12;
		}
		tap_ok(badv == 0, "f32, f64 degC, u8 state, signed i8 with negative scale (%d bad)", badv);
		tap_ok(imufreq_series_warning_count(s) == 1 &&
		           strstr(imufreq_series_warning(s, 0), "byte 283: the last record is cut (5 of 14"),
		       "cut record reported: %s", imufreq_series_warning(s, 0));
	}
	imufreq_series_free(s);
	rc = imufreq_layout_decode(l, b, 2, "f.bin", &s, &err);
	tap_ok(rc == 0 && imufreq_series_rows(s) == 0 && imufreq_series_warning_count(s) == 1,
	       "file shorter than its header: empty with a warning");
	imufreq_series_free(s);
	imufreq_layout_free(l);
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* A time field in milliseconds needs no tick rate; a wrapping u16 ms counter unwraps. */
static void test_time_units(void)
{
	struct imufreq_error err = {0};
	struct imufreq_layout *l = NULL;
	const char *json =
		"{\"byte_order\":\"big\",\"framing\":\"fixed\",\"record_size\":4,"
		"\"time\":{\"wrap\":true},\"records\":[{\"fields\":["
		"{\"offset\":0,\"type\":\"u16\",\"scale\":2,\"unit\":\"ms\",\"channel\":\"time\"},"
		"{\"offset\":2,\"type\":\"i16\",\"unit\":\"mg\",\"channel\":\"ax\"}]}]}";
	tap_ok(parse(json, &l, &err) == 0, "time field in ms without tick_hz: %s", err.msg);
	if (!l)
		return;
	uint8_t b[4 * 50];
	for (int i = 0; i < 50; i++) {
		unsigned v = (unsigned)(65500 + 3 * i) & 0xffff;
		b[4 * i] = (uint8_t)(v >> 8);
		b[4 * i + 1] = (uint8_t)v;
		b[4 * i + 2] = 0;
		b[4 * i + 3] = (uint8_t)i;
	}
	struct imufreq_series *s = NULL;
	int rc = imufreq_layout_decode(l, b, sizeof b, "ms.bin", &s, &err);
	int bad = rc != 0;
	for (int i = 0; !bad && i < 50; i++)
		bad += fabs(imufreq_series_time(s)[i] - (65500 + 3 * i) * 2e-3) > 1e-9;
	tap_ok(!bad, "u16 ms counter x 2, wrapped at 65536, in seconds");
	imufreq_series_free(s);
	imufreq_layout_free(l);
}

/* The PSAS Launch 12 stream against what its README states. */
static void test_psas(void)
{
	const char *sh = getenv("IMUFREQ_SHARED"), *src = getenv("IMUFREQ_SRC");
	char log[1024], lay[1024];
	snprintf(log, sizeof log, "%s/flights/psas_l12_2015/telemetry.log", sh ? sh : "../shared");
	snprintf(lay, sizeof lay, "%s/samples/psas-l12.layout.json", src ? src : ".");
	FILE *fp = fopen(log, "rb");
	if (!fp) {
		tap_diag("SKIP PSAS: %s absent", log);
		return;
	}
	fclose(fp);
	struct imufreq_error err = {0};
	struct imufreq_layout *l = NULL;
	struct imufreq_series *s = NULL;
	tap_ok(imufreq_layout_load(lay, &l, &err) == 0, "samples/psas-l12.layout.json loads: %s",
	       err.msg);
	if (!l)
		return;
	tap_ok(imufreq_layout_read(l, log, &s, &err) == 0, "telemetry.log decodes: %s", err.msg);
	if (!s) {
		imufreq_layout_free(l);
		return;
	}
	size_t n = imufreq_series_rows(s);
	tap_ok(n == 40609, "40,609 ADIS samples (README): %zu", n);
	tap_ok(imufreq_series_warning_count(s) == 0, "whole file parses, nothing left over");
	const double *t = imufreq_series_time(s), *ax = imufreq_series_data(s, IMUFREQ_CH_AX);
	double *dt = malloc((n - 1) * sizeof *dt);
	for (size_t i = 0; i + 1 < n; i++)
		dt[i] = t[i + 1] - t[i];
	/* median interval by partial selection sort would be slow; qsort is fine here */
	qsort(dt, n - 1, sizeof *dt, cmp);
	double med_rate = 1.0 / dt[(n - 1) / 2];
	free(dt);
	tap_close(med_rate, 807.0, 0.01, 0, "median sample rate ~807 Hz (ADIS nominal 819.2)");
	tap_close(t[n - 1] - t[0], 50.0, 0.02, 0, "duration ~50 s (liftoff 4.5 s + 45 s to apogee)");
	double g = 9.80665, lift = NAN;
	for (size_t i = 0; i + 40 < n && isnan(lift); i++) {
		size_t k = 0;
		while (k < 40 && ax[i + k] > 2 * g)
			k++;
		if (k == 40)
			lift = t[i] - t[0];
	}
	tap_close(lift, 4.5, 0.05, 0, "liftoff (ax > 2 g for 40 samples) ~4.5 s after the first sample");
	double pad = 0;
	for (size_t i = 0; i < 800; i++)
		pad += ax[i] / 800;
	tap_close(pad, g, 0.03, 0, "board +x reads about +1 g on the pad");
	imufreq_series_free(s);
	imufreq_layout_free(l);
}

int main(void)
{
	test_layout_errors();
	test_tagged();
	test_fixed();
	test_time_units();
	test_psas();
	return tap_done();
}
