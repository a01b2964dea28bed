/*
 * layout.c: decode foreign binary logs through a JSON layout (imufreq-log(5), "Binary
 * layouts"). The layout is checked completely when it is loaded, so that the decoder's
 * inner loop only has to check lengths against the data. Values are assembled byte by
 * byte in the layout's byte order (bytes.h); nothing is cast from the buffer.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "bytes.h"
#include "imufreq/layout.h"
#include "ingest_internal.h"
#include "readall.h"
#include "json_internal.h"

#define FIELDS_MAX 256
#define RECORDS_MAX 256
#define OFFSET_MAX 65535
/* 2^64: the first double that no uint64_t (nor a 64-bit size_t) holds. */
#define UINT64_RANGE 18446744073709551616.0
/*
 * 2^53 - 1: the largest numeric message id a layout can state. A JSON number is read as a
 * double, which holds every integer up to 2^53 exactly but not above it (2^53 + 1 is read
 * as 2^53, 2^64 - 1 as 2^64), so a larger id could silently match a different message.
 */
#define ID_EXACT_MAX (((size_t)1 << 53) - 1)

enum { CH_TIME = -2, CH_NONE = -1 };

struct lfield {
	char *name, *unit;
	int channel;       /* enum imufreq_channel, CH_TIME or CH_NONE */
	size_t off;
	unsigned size;     /* bytes */
	char kind;         /* 'u', 'i', 'f' */
	double scale, add; /* value = raw * scale + add, in unit */
	double si_mul, si_add; /* SI = value * si_mul + si_add */
};

struct lrecord {
	uint64_t num_id;
	char str_id[9];
	size_t size; /* exact payload size, 0 = at least need */
	size_t need;
	int primary;
	struct lfield *f;
	size_t nf;
	int has_time;
	int time_in_ticks; /* the time field's unit is "ticks" (needs time.tick_hz) */
};

struct hfield {
	int present;
	size_t off;
	unsigned size;
	char kind;
};

struct imufreq_layout {
	char *name;
	int big, tagged;
	size_t header_bytes, record_size;     /* fixed framing */
	struct hfield id, ts, len;            /* tagged framing */
	int id_ascii;
	size_t msg_header;
	int have_tick;
	double tick_hz, rate_hz, t0;
	int wrap;
	struct lrecord *rec;
	size_t nrec;
	int feeds[IMUFREQ_CH_COUNT];          /* channel -> record index + 1 */
	size_t feed_field[IMUFREQ_CH_COUNT];
};

const char *imufreq_layout_name(const struct imufreq_layout *l)
{
	return l->name ? l->name : "";
}

void imufreq_layout_free(struct imufreq_layout *l)
{
	if (!l)
		return;
	for (size_t r = 0; r < l->nrec; r++) {
		for (size_t i = 0; i < l->rec[r].nf; i++) {
			free(l->rec[r].f[i].name);
			free(l->rec[r].f[i].unit);
		}
		free(l->rec[r].f);
	}
	free(l->rec);
	free(l->name);
	free(l);
}

/* ---- parsing, with JSON paths in every message ---- */

struct ctx {
	const char *file;
	struct imufreq_error *err;
};

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int bad(struct ctx *c, const char *path, const char *fmt, ...)
{
	char msg[512];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return imufreq_error_set(c->err, IMUFREQ_EFORMAT, "%s: %s: %s", c->file, path, msg);
}

static char *dup_s(const char *s)
{
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (d)
		memcpy(d, s, n);
	return d;
}

/*
 * Keys not in allowed[] are errors (a typo must not be silently ignored), and so is a key
 * given twice: cJSON would silently use the first and ignore the second.
 */
static int check_keys(struct ctx *c, const cJSON *obj, const char *path,
                      const char *const *allowed)
{
	if (!cJSON_IsObject(obj))
		return bad(c, path, "%s", "must be an object");
	for (const cJSON *k = obj->child; k; k = k->next) {
		int ok = 0;
		for (size_t i = 0; allowed[i]; i++)
			ok |= strcmp(k->string, allowed[i]) == 0;
		const char *why = ok ? NULL : "unknown key";
		for (const cJSON *e = obj->child; ok && e != k; e = e->next)
			if (strcmp(e->string, k->string) == 0)
				why = "duplicate key";
		if (why) {
			char p[256];
			snprintf(p, sizeof p, "%s%s%s", path, path[0] ? "." : "", k->string);
			return bad(c, p, "%s", why);
		}
	}
	return IMUFREQ_OK;
}

static void join(char *out, size_t n, const char *path, const char *key)
{
	snprintf(out, n, "%s%s%s", path, path[0] ? "." : "", key);
}

static int json_uint(struct ctx *c, const cJSON *obj, const char *path, const char *key,
                    int required, size_t max, size_t *out)
{
	char p[256];
	join(p, sizeof p, path, key);
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v) {
		if (required)
			return bad(c, p, "%s", "missing");
		return IMUFREQ_OK;
	}
	/*
	 * (double)max rounds up for max >= 2^53 (SIZE_MAX becomes 2^64), so the value is also
	 * compared with 2^64 itself: converting a double at or above it to size_t is undefined.
	 */
	if (!cJSON_IsNumber(v) || !(v->valuedouble >= 0) || v->valuedouble > (double)max ||
	    v->valuedouble >= UINT64_RANGE || v->valuedouble != floor(v->valuedouble)) {
		char m[96];
		snprintf(m, sizeof m, "must be an integer from 0 to %zu", max);
		return bad(c, p, "%s", m);
	}
	*out = (size_t)v->valuedouble;
	return IMUFREQ_OK;
}

static int get_num(struct ctx *c, const cJSON *obj, const char *path, const char *key,
                   double *out)
{
	char p[256];
	join(p, sizeof p, path, key);
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v)
		return IMUFREQ_OK;
	if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble))
		return bad(c, p, "%s", "must be a finite number");
	*out = v->valuedouble;
	return IMUFREQ_OK;
}

static int get_str(struct ctx *c, const cJSON *obj, const char *path, const char *key,
                   const char **out)
{
	char p[256];
	join(p, sizeof p, path, key);
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v)
		return IMUFREQ_OK;
	if (!cJSON_IsString(v))
		return bad(c, p, "%s", "must be a string");
	*out = v->valuestring;
	return IMUFREQ_OK;
}

static int get_bool(struct ctx *c, const cJSON *obj, const char *path, const char *key,
                    int *out)
{
	char p[256];
	join(p, sizeof p, path, key);
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
	if (!v)
		return IMUFREQ_OK;
	if (!cJSON_IsBool(v))
		return bad(c, p, "%s", "must be true or false");
	*out = cJSON_IsTrue(v);
	return IMUFREQ_OK;
}

/* "u8".."u64", "i8".."i64" in whole bytes, "f32", "f64". */
static int parse_type(const char *t, char *kind, unsigned *size)
{
	if (strcmp(t, "f32") == 0 || strcmp(t, "f64") == 0) {
		*kind = 'f';
		*size = t[1] == '3' ? 4 : 8;
		return 0;
	}
	if ((t[0] != 'u' && t[0] != 'i') || t[1] < '1' || t[1] > '9')
		return -1;
	char *end;
	errno = 0;
	long bits = strtol(t + 1, &end, 10);
	if (*end || errno || bits < 8 || bits > 64 || bits % 8)
		return -1;
	*kind = t[0];
	*size = (unsigned)(bits / 8);
	return 0;
}

static int parse_type_key(struct ctx *c, const cJSON *obj, const char *path, char *kind,
                          unsigned *size)
{
	const char *t = NULL;
	char p[256];
	join(p, sizeof p, path, "type");
	int rc = get_str(c, obj, path, "type", &t);
	if (rc)
		return rc;
	if (!t)
		return bad(c, p, "%s", "missing");
	if (parse_type(t, kind, size)) {
		char m[160];
		snprintf(m, sizeof m, "\"%.60s\" is not a type (u8..u64, i8..i64, f32, f64)", t);
		return bad(c, p, "%s", m);
	}
	return IMUFREQ_OK;
}

/* Units each kind of channel accepts, and their factor to SI (and offset, for degC). */
struct unit {
	const char *name;
	double mul, add;
};
static const struct unit u_accel[] = {{"m/s^2", 1, 0}, {"g", 9.80665, 0},
                                      {"mg", 9.80665e-3, 0}, {NULL, 0, 0}};
static const struct unit u_gyro[] = {{"rad/s", 1, 0},
                                     {"deg/s", 3.14159265358979323846 / 180.0, 0},
                                     {"rev/s", 2 * 3.14159265358979323846, 0}, {NULL, 0, 0}};
static const struct unit u_press[] = {{"Pa", 1, 0}, {"hPa", 100, 0}, {"mbar", 100, 0},
                                      {"kPa", 1000, 0}, {NULL, 0, 0}};
static const struct unit u_len[] = {{"m", 1, 0}, {"cm", 0.01, 0}, {"ft", 0.3048, 0},
                                    {NULL, 0, 0}};
static const struct unit u_temp[] = {{"K", 1, 0}, {"degC", 1, 273.15}, {NULL, 0, 0}};
static const struct unit u_mag[] = {{"T", 1, 0}, {"uT", 1e-6, 0}, {"gauss", 1e-4, 0},
                                    {"mgauss", 1e-7, 0}, {NULL, 0, 0}};
static const struct unit u_vel[] = {{"m/s", 1, 0}, {"cm/s", 0.01, 0}, {NULL, 0, 0}};
static const struct unit u_none[] = {{"", 1, 0}, {NULL, 0, 0}};
static const struct unit u_time[] = {{"s", 1, 0}, {"ms", 1e-3, 0}, {"us", 1e-6, 0},
                                     {"ns", 1e-9, 0}, {"ticks", 1, 0}, {NULL, 0, 0}};

static const struct unit *units_for(int ch)
{
	switch (ch) {
	case IMUFREQ_CH_AX: case IMUFREQ_CH_AY: case IMUFREQ_CH_AZ: case IMUFREQ_CH_ACCEL_HIGH:
		return u_accel;
	case IMUFREQ_CH_GX: case IMUFREQ_CH_GY: case IMUFREQ_CH_GZ:
		return u_gyro;
	case IMUFREQ_CH_PRESSURE:
		return u_press;
	case IMUFREQ_CH_BARO_ALT:
		return u_len;
	case IMUFREQ_CH_TEMP:
		return u_temp;
	case IMUFREQ_CH_MX: case IMUFREQ_CH_MY: case IMUFREQ_CH_MZ:
		return u_mag;
	case IMUFREQ_CH_VN: case IMUFREQ_CH_VE: case IMUFREQ_CH_VD:
		return u_vel;
	case CH_TIME:
		return u_time;
	default:
		return u_none;
	}
}

static int parse_field(struct ctx *c, struct imufreq_layout *l, struct lrecord *r,
                       size_t ri, const cJSON *fo, const char *path, struct lfield *f)
{
	static const char *const keys[] = {"name", "offset", "type", "scale", "value_offset",
	                                   "unit", "channel", NULL};
	int rc = check_keys(c, fo, path, keys);
	if (rc)
		return rc;
	const char *name = "", *unit = NULL, *chn = NULL;
	f->scale = 1;
	f->add = 0;
	if ((rc = get_str(c, fo, path, "name", &name)) ||
	    (rc = json_uint(c, fo, path, "offset", 1, OFFSET_MAX, &f->off)) ||
	    (rc = parse_type_key(c, fo, path, &f->kind, &f->size)) ||
	    (rc = get_num(c, fo, path, "scale", &f->scale)) ||
	    (rc = get_num(c, fo, path, "value_offset", &f->add)) ||
	    (rc = get_str(c, fo, path, "unit", &unit)) || (rc = get_str(c, fo, path, "channel", &chn)))
		return rc;
	char p[256];
	if (f->scale == 0) {
		join(p, sizeof p, path, "scale");
		return bad(c, p, "%s", "must not be 0");
	}
	f->channel = CH_NONE;
	if (chn) {
		join(p, sizeof p, path, "channel");
		if (strcmp(chn, "time") == 0)
			f->channel = CH_TIME;
		else if ((f->channel = imufreq_channel_from_name(chn)) < 0) {
			return bad(c, p, "\"%.60s\" is not a channel (time, ax, ay, az, gx, gy, gz, "
			           "accel_high, pressure, baro_alt, temp, mx, my, mz, vn, ve, vd, state)",
			           chn);
		}
		if (f->channel == CH_TIME) {
			if (r->has_time)
				return bad(c, p, "%s", "a record has one time field");
			r->has_time = 1;
		} else {
			if (l->feeds[f->channel]) {
				char m[96];
				snprintf(m, sizeof m, "channel %s is already fed by another field",
				         imufreq_channel_name(f->channel));
				return bad(c, p, "%s", m);
			}
			l->feeds[f->channel] = (int)ri + 1;
		}
		const struct unit *u = units_for(f->channel);
		join(p, sizeof p, path, "unit");
		if (!unit && f->channel != IMUFREQ_CH_STATE)
			return bad(c, p, "%s", "missing (each channel field states its unit)");
		if (!unit)
			unit = "";
		for (; u->name && strcmp(u->name, unit) != 0; u++)
			;
		if (!u->name) {
			char m[300], list[200] = "";
			for (const struct unit *k = units_for(f->channel); k->name; k++) {
				size_t n = strlen(list);
				snprintf(list + n, sizeof list - n, "%s\"%s\"", n ? ", " : "", k->name);
			}
			snprintf(m, sizeof m, "\"%.40s\" is not a unit of this channel (%s)", unit, list);
			return bad(c, p, "%s", m);
		}
		f->si_mul = u->mul;
		f->si_add = u->add;
		if (f->channel == CH_TIME)
			r->time_in_ticks = strcmp(u->name, "ticks") == 0;
	}
	f->name = dup_s(name);
	f->unit = dup_s(unit ? unit : "");
	if (!f->name || !f->unit)
		return imufreq_error_set(c->err, IMUFREQ_ENOMEM, "out of memory");
	if (f->off + f->size > r->need)
		r->need = f->off + f->size;
	return IMUFREQ_OK;
}

static int parse_hfield(struct ctx *c, const cJSON *root, const char *path, const char *key,
                        struct hfield *h, int allow_ascii, int *ascii)
{
	char p[256];
	join(p, sizeof p, path, key);
	const cJSON *o = cJSON_GetObjectItemCaseSensitive(root, key);
	if (!o)
		return IMUFREQ_OK;
	static const char *const keys[] = {"offset", "type", "size", NULL};
	int rc = check_keys(c, o, p, keys);
	if (rc)
		return rc;
	h->present = 1;
	if ((rc = json_uint(c, o, p, "offset", 1, OFFSET_MAX, &h->off)))
		return rc;
	const cJSON *t = cJSON_GetObjectItemCaseSensitive(o, "type");
	if (allow_ascii && !t) {
		size_t sz = 0;
		if ((rc = json_uint(c, o, p, "size", 1, 8, &sz)))
			return rc;
		if (sz == 0) {
			char q[280];
			join(q, sizeof q, p, "size");
			return bad(c, q, "%s", "must be 1 to 8");
		}
		h->size = (unsigned)sz;
		h->kind = 'a';
		*ascii = 1;
		return IMUFREQ_OK;
	}
	if ((rc = parse_type_key(c, o, p, &h->kind, &h->size)))
		return rc;
	if (h->kind == 'f')
		return bad(c, p, "%s", "must be an integer type");
	return IMUFREQ_OK;
}

static int parse_records(struct ctx *c, struct imufreq_layout *l, const cJSON *arr)
{
	if (!cJSON_IsArray(arr) || cJSON_GetArraySize(arr) == 0)
		return bad(c, "records", "%s", "must be a non-empty array");
	size_t n = (size_t)cJSON_GetArraySize(arr);
	if (n > RECORDS_MAX)
		return bad(c, "records", "%s", "has more than 256 entries");
	if (!l->tagged && n != 1)
		return bad(c, "records", "%s", "fixed framing has exactly one record");
	l->rec = calloc(n, sizeof *l->rec);
	if (!l->rec)
		return imufreq_error_set(c->err, IMUFREQ_ENOMEM, "out of memory");
	l->nrec = n;
	static const char *const keys[] = {"id", "size", "primary", "fields", NULL};
	size_t ri = 0;
	int n_primary = 0;
	for (const cJSON *ro = arr->child; ro; ro = ro->next, ri++) {
		struct lrecord *r = &l->rec[ri];
		char path[64], p[96];
		snprintf(path, sizeof path, "records[%zu]", ri);
		int rc = check_keys(c, ro, path, keys);
		if (rc)
			return rc;
		const cJSON *id = cJSON_GetObjectItemCaseSensitive(ro, "id");
		join(p, sizeof p, path, "id");
		if (l->tagged) {
			if (!id)
				return bad(c, p, "%s", "missing");
			if (l->id_ascii) {
				if (!cJSON_IsString(id) || strlen(id->valuestring) != l->id.size) {
					char m[64];
					snprintf(m, sizeof m, "must be a string of %u characters", l->id.size);
					return bad(c, p, "%s", m);
				}
				memcpy(r->str_id, id->valuestring, l->id.size);
			} else {
				size_t v = 0;
				size_t max = l->id.size >= 7 ? ID_EXACT_MAX
				                             : ((size_t)1 << (8 * l->id.size)) - 1;
				if ((rc = json_uint(c, ro, path, "id", 1, max, &v)))
					return rc;
				r->num_id = v;
			}
			for (size_t k = 0; k < ri; k++)
				if (l->id_ascii ? memcmp(l->rec[k].str_id, r->str_id, 8) == 0
				                : l->rec[k].num_id == r->num_id)
					return bad(c, p, "%s", "the same id as an earlier record");
		} else if (id) {
			return bad(c, p, "%s", "fixed framing has no message ids");
		}
		if ((rc = json_uint(c, ro, path, "size", 0, OFFSET_MAX, &r->size)) ||
		    (rc = get_bool(c, ro, path, "primary", &r->primary)))
			return rc;
		n_primary += r->primary;
		const cJSON *fa = cJSON_GetObjectItemCaseSensitive(ro, "fields");
		join(p, sizeof p, path, "fields");
		if (!cJSON_IsArray(fa) || cJSON_GetArraySize(fa) == 0)
			return bad(c, p, "%s", "must be a non-empty array");
		size_t nf = (size_t)cJSON_GetArraySize(fa);
		if (nf > FIELDS_MAX)
			return bad(c, p, "%s", "has more than 256 entries");
		r->f = calloc(nf, sizeof *r->f);
		if (!r->f)
			return imufreq_error_set(c->err, IMUFREQ_ENOMEM, "out of memory");
		size_t fi = 0;
		for (const cJSON *fo = fa->child; fo; fo = fo->next, fi++) {
			char fp[128];
			snprintf(fp, sizeof fp, "%s.fields[%zu]", path, fi);
			r->nf = fi + 1;
			if ((rc = parse_field(c, l, r, ri, fo, fp, &r->f[fi])))
				return rc;
			if (r->f[fi].channel >= 0)
				l->feed_field[r->f[fi].channel] = fi;
		}
		size_t limit = l->tagged ? r->size : l->record_size;
		if (limit && r->need > limit) {
			char m[128];
			snprintf(m, sizeof m, "fields reach byte %zu, beyond the record size %zu",
			         r->need, limit);
			return bad(c, l->tagged ? path : "record_size", "%s", m);
		}
		if (r->has_time && r->time_in_ticks && !l->have_tick)
			return bad(c, "time.tick_hz", "%s", "missing: a time field counts ticks");
	}
	if (n_primary > 1)
		return bad(c, "records", "%s", "more than one record is \"primary\"");
	if (n_primary == 0)
		l->rec[0].primary = 1;
	int any = 0;
	for (int ch = 0; ch < IMUFREQ_CH_COUNT; ch++)
		any |= l->feeds[ch] != 0;
	if (!any)
		return bad(c, "records", "%s", "no field feeds a channel");
	for (size_t k = 0; k < n; k++)
		if (l->rec[k].primary && !l->tagged && !l->rec[k].has_time && !(l->rate_hz > 0))
			return bad(c, "time", "%s", "needs a time field or rate_hz");
	for (size_t k = 0; k < n; k++)
		if (l->rec[k].primary && l->tagged && !l->rec[k].has_time && !l->ts.present)
			return bad(c, "message.timestamp", "%s",
			           "missing: the primary record has no time field");
	return IMUFREQ_OK;
}

static int parse_root(struct ctx *c, struct imufreq_layout *l, const cJSON *root)
{
	static const char *const keys[] = {"name", "byte_order", "framing", "header_bytes",
	                                   "record_size", "message", "time", "records", NULL};
	int rc = check_keys(c, root, "", keys);
	if (rc)
		return rc == IMUFREQ_EFORMAT && !cJSON_IsObject(root)
		               ? imufreq_error_set(c->err, IMUFREQ_EFORMAT,
		                                   "%s: the layout must be a JSON object", c->file)
		               : rc;
	const char *name = "", *order = NULL, *framing = NULL;
	if ((rc = get_str(c, root, "", "name", &name)) ||
	    (rc = get_str(c, root, "", "byte_order", &order)) ||
	    (rc = get_str(c, root, "", "framing", &framing)))
		return rc;
	if (!(l->name = dup_s(name)))
		return imufreq_error_set(c->err, IMUFREQ_ENOMEM, "out of memory");
	if (!order)
		return bad(c, "byte_order", "%s", "missing (\"big\" or \"little\")");
	if (strcmp(order, "big") && strcmp(order, "little"))
		return bad(c, "byte_order", "\"%.60s\" is not \"big\" or \"little\"", order);
	l->big = order[0] == 'b';
	if (!framing)
		return bad(c, "framing", "%s", "missing (\"fixed\" or \"tagged\")");
	if (strcmp(framing, "fixed") && strcmp(framing, "tagged"))
		return bad(c, "framing", "\"%.60s\" is not \"fixed\" or \"tagged\"", framing);
	l->tagged = framing[0] == 't';

	const cJSON *t = cJSON_GetObjectItemCaseSensitive(root, "time");
	if (t) {
		static const char *const tkeys[] = {"tick_hz", "wrap", "rate_hz", "origin_s", NULL};
		if ((rc = check_keys(c, t, "time", tkeys)))
			return rc;
		double tick = 0, rate = 0;
		if ((rc = get_num(c, t, "time", "tick_hz", &tick)) ||
		    (rc = get_num(c, t, "time", "rate_hz", &rate)) ||
		    (rc = get_bool(c, t, "time", "wrap", &l->wrap)) ||
		    (rc = get_num(c, t, "time", "origin_s", &l->t0)))
			return rc;
		if (cJSON_GetObjectItemCaseSensitive(t, "tick_hz")) {
			if (!(tick > 0))
				return bad(c, "time.tick_hz", "%s", "must be positive");
			l->have_tick = 1;
			l->tick_hz = tick;
		}
		if (cJSON_GetObjectItemCaseSensitive(t, "rate_hz") && !(rate > 0))
			return bad(c, "time.rate_hz", "%s", "must be positive");
		l->rate_hz = rate;
	}
	const cJSON *m = cJSON_GetObjectItemCaseSensitive(root, "message");
	if (l->tagged) {
		if (!m)
			return bad(c, "message", "%s", "missing (tagged framing)");
		static const char *const mkeys[] = {"id", "timestamp", "length", "header_size", NULL};
		if ((rc = check_keys(c, m, "message", mkeys)) ||
		    (rc = parse_hfield(c, m, "message", "id", &l->id, 1, &l->id_ascii)) ||
		    (rc = parse_hfield(c, m, "message", "timestamp", &l->ts, 0, NULL)) ||
		    (rc = parse_hfield(c, m, "message", "length", &l->len, 0, NULL)) ||
		    (rc = json_uint(c, m, "message", "header_size", 1, OFFSET_MAX, &l->msg_header)))
			return rc;
		if (!l->id.present)
			return bad(c, "message.id", "%s", "missing");
		if (!l->len.present)
			return bad(c, "message.length", "%s", "missing");
		const struct hfield *hf[3] = {&l->id, &l->ts, &l->len};
		const char *hn[3] = {"message.id", "message.timestamp", "message.length"};
		for (int i = 0; i < 3; i++)
			if (hf[i]->present && hf[i]->off + hf[i]->size > l->msg_header)
				return bad(c, hn[i], "%s", "reaches beyond message.header_size");
		if (l->ts.present && !l->have_tick)
			return bad(c, "time.tick_hz", "%s", "missing: the timestamp counts ticks");
		if (cJSON_GetObjectItemCaseSensitive(root, "record_size"))
			return bad(c, "record_size", "%s", "is for fixed framing");
	} else {
		if (m)
			return bad(c, "message", "%s", "is for tagged framing");
		if ((rc = json_uint(c, root, "", "record_size", 1, OFFSET_MAX, &l->record_size)) ||
		    (rc = json_uint(c, root, "", "header_bytes", 0, (size_t)1 << 30, &l->header_bytes)))
			return rc;
		if (l->record_size == 0)
			return bad(c, "record_size", "%s", "must be at least 1");
	}
	return parse_records(c, l, cJSON_GetObjectItemCaseSensitive(root, "records"));
}

int imufreq_layout_parse(const char *json, size_t len, const char *name,
                         struct imufreq_layout **out, struct imufreq_error *err)
{
	*out = NULL;
	if (len > IMUFREQ_LAYOUT_FILE_MAX)
		return imufreq_error_set(err, IMUFREQ_ELIMIT, "%s: layout larger than %zu bytes", name,
		                         IMUFREQ_LAYOUT_FILE_MAX);
	int oom;
	cJSON *root = json_parse(json, len, NULL, &oom);
	if (!root && oom)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory reading the JSON",
		                         name);
	if (!root) {
		/* cJSON reports where it stopped; turn that into a line and column. */
		const char *at = cJSON_GetErrorPtr();
		long line, col;
		json_line_col(json, at && at >= json && at <= json + len ? (size_t)(at - json) : 0,
		              &line, &col);
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld:%ld: not valid JSON (or nested deeper than %d)", name,
		                         line, col, CJSON_NESTING_LIMIT);
	}
	struct imufreq_layout *l = calloc(1, sizeof *l);
	if (!l) {
		cJSON_Delete(root);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	struct ctx c = {.file = name, .err = err};
	int rc = parse_root(&c, l, root);
	cJSON_Delete(root);
	if (rc) {
		imufreq_layout_free(l);
		return rc;
	}
	*out = l;
	return IMUFREQ_OK;
}

int imufreq_layout_load(const char *path, struct imufreq_layout **out,
                        struct imufreq_error *err)
{
	*out = NULL;
	char *buf;
	size_t len;
	int rc = imufreq_read_all(path, IMUFREQ_LAYOUT_FILE_MAX, &buf, &len, err);
	if (rc)
		return rc;
	rc = imufreq_layout_parse(buf, len, path, out, err);
	free(buf);
	return rc;
}

/* ---- decoding ---- */

static double field_raw(const struct lfield *f, const uint8_t *p, int big)
{
	if (f->kind == 'f') {
		uint64_t u = get_uint(p, f->size, big);
		return f->size == 4 ? (double)float_from_bits((uint32_t)u) : double_from_bits(u);
	}
	uint64_t u = get_uint(p, f->size, big);
	if (f->kind == 'i' && f->size < 8 && (u >> (8 * f->size - 1)) & 1)
		u |= ~(uint64_t)0 << (8 * f->size); /* sign-extend */
	return f->kind == 'i' ? (double)(int64_t)u : (double)u;
}

struct clock {
	int started;
	uint64_t last, high; /* unwrapped = high + counter */
	unsigned bits;
	size_t n_wraps, n_back;
};

/* Ticks since counter zero, adding 2^bits each time a wrapping counter goes backwards. */
static double unwrap(struct clock *k, uint64_t v, int wrap, unsigned bits)
{
	if (k->started && v < k->last) {
		if (wrap && bits < 64) {
			k->high += (uint64_t)1 << bits;
			k->n_wraps++;
		} else {
			k->n_back++;
		}
	}
	k->started = 1;
	k->last = v;
	return (double)k->high + (double)v;
}

struct dec {
	const struct imufreq_layout *l;
	struct imufreq_series *s;
	double held[IMUFREQ_CH_COUNT];
	struct clock clk;
	size_t *count;
	size_t unknown, unknown_bytes;
	const char *name;
};

static int emit(struct dec *d, const struct lrecord *r, const uint8_t *p, double t_hdr,
                size_t at, struct imufreq_error *err)
{
	const struct imufreq_layout *l = d->l;
	double t = t_hdr;
	for (size_t i = 0; i < r->nf; i++) {
		const struct lfield *f = &r->f[i];
		if (f->channel == CH_NONE)
			continue;
		double raw = field_raw(f, p + f->off, l->big);
		if (f->channel == CH_TIME) {
			uint64_t u = get_uint(p + f->off, f->size, l->big);
			double ticks = f->kind == 'u' ? unwrap(&d->clk, u, l->wrap, 8 * f->size) : raw;
			double hz = r->time_in_ticks ? l->tick_hz : 1;
			t = ticks * f->scale / hz * f->si_mul + l->t0;
			continue;
		}
		d->held[f->channel] = (raw * f->scale + f->add) * f->si_mul + f->si_add;
	}
	if (!r->primary)
		return IMUFREQ_OK;
	/* Channels of other records hold their last value into this row (imufreq-log(5)). */
	int rc = imufreq_series_push(d->s, t, d->held, err);
	if (rc)
		return imufreq_error_prefix(err, "byte %zu: ", at);
	return IMUFREQ_OK;
}

static int decode_fixed(struct dec *d, const uint8_t *b, size_t len, struct imufreq_error *err)
{
	const struct imufreq_layout *l = d->l;
	if (len < l->header_bytes) {
		imufreq_series_warn(d->s, 0, "file (%zu bytes) ends inside its %zu-byte header", len,
		                    l->header_bytes);
		return IMUFREQ_OK;
	}
	size_t n = (len - l->header_bytes) / l->record_size;
	int rc = imufreq_series_reserve(d->s, n, err);
	if (rc)
		return rc;
	const struct lrecord *r = &l->rec[0];
	for (size_t i = 0; i < n; i++) {
		size_t at = l->header_bytes + i * l->record_size;
		double t = r->has_time ? (double)NAN : (double)i / l->rate_hz + l->t0;
		if ((rc = emit(d, r, b + at, t, at, err)))
			return rc;
	}
	size_t tail = (len - l->header_bytes) % l->record_size;
	if (tail)
		imufreq_series_warn(d->s, 0,
		                    "byte %zu: the last record is cut (%zu of %zu bytes); not read",
		                    len - tail, tail, l->record_size);
	return IMUFREQ_OK;
}

static int decode_tagged(struct dec *d, const uint8_t *b, size_t len, struct imufreq_error *err)
{
	const struct imufreq_layout *l = d->l;
	size_t pos = 0;
	while (pos < len) {
		if (len - pos < l->msg_header) {
			imufreq_series_warn(d->s, 0,
			                    "byte %zu: the last message is cut inside its header (%zu of "
			                    "%zu bytes); not read",
			                    pos, len - pos, l->msg_header);
			break;
		}
		const uint8_t *h = b + pos;
		uint64_t plen = get_uint(h + l->len.off, l->len.size, l->big);
		if (plen > len - pos - l->msg_header) {
			imufreq_series_warn(d->s, 0,
			                    "byte %zu: the last message is cut (payload %llu bytes, %zu "
			                    "present); not read",
			                    pos, (unsigned long long)plen, len - pos - l->msg_header);
			break;
		}
		const struct lrecord *r = NULL;
		size_t ri = 0;
		for (; ri < l->nrec; ri++) {
			const struct lrecord *c = &l->rec[ri];
			if (l->id_ascii ? memcmp(h + l->id.off, c->str_id, l->id.size) == 0
			                : get_uint(h + l->id.off, l->id.size, l->big) == c->num_id) {
				r = c;
				break;
			}
		}
		size_t payload = pos + l->msg_header;
		if (!r) {
			d->unknown++;
			d->unknown_bytes += (size_t)plen;
		} else {
			if ((r->size && plen != r->size) || plen < r->need) {
				char id[16] = "";
				if (l->id_ascii) {
					for (unsigned i = 0; i < l->id.size; i++)
						id[i] = (char)(r->str_id[i] >= 32 && r->str_id[i] < 127 ? r->str_id[i] : '?');
				} else {
					snprintf(id, sizeof id, "%llu", (unsigned long long)r->num_id);
				}
				return imufreq_error_set(err, IMUFREQ_EFORMAT,
				                         "%s: byte %zu: message %s has a %llu-byte payload, the "
				                         "layout wants %s%zu",
				                         d->name, pos, id, (unsigned long long)plen,
				                         r->size ? "" : "at least ", r->size ? r->size : r->need);
			}
			d->count[ri]++;
			double t = (double)NAN;
			if (l->ts.present) {
				uint64_t u = get_uint(h + l->ts.off, l->ts.size, l->big);
				t = unwrap(&d->clk, u, l->wrap, 8 * l->ts.size) / l->tick_hz + l->t0;
			}
			int rc = emit(d, r, b + payload, t, pos, err);
			if (rc)
				return rc;
		}
		pos = payload + (size_t)plen;
	}
	return IMUFREQ_OK;
}

int imufreq_layout_decode(const struct imufreq_layout *l, const void *data, size_t len,
                          const char *name, struct imufreq_series **out,
                          struct imufreq_error *err)
{
	*out = NULL;
	struct dec d = {.l = l, .name = name};
	d.s = imufreq_series_alloc(name);
	d.count = calloc(l->nrec, sizeof *d.count);
	int rc = IMUFREQ_OK;
	if (!d.s || !d.count) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		goto out;
	}
	for (int ch = 0; ch < IMUFREQ_CH_COUNT; ch++) {
		d.held[ch] = (double)NAN;
		if (!l->feeds[ch])
			continue;
		const struct lfield *f = &l->rec[l->feeds[ch] - 1].f[l->feed_field[ch]];
		if ((rc = imufreq_series_add_channel(d.s, ch, f->name, f->unit, err)))
			goto out;
	}
	if ((rc = imufreq_series_set_meta(d.s, "layout", imufreq_layout_name(l), err)))
		goto out;
	rc = l->tagged ? decode_tagged(&d, data, len, err) : decode_fixed(&d, data, len, err);
	if (rc)
		goto out;
	if (l->tagged) {
		for (size_t i = 0; i < l->nrec; i++) {
			char key[32], val[32];
			if (l->id_ascii)
				snprintf(key, sizeof key, "messages.%.8s", l->rec[i].str_id);
			else
				snprintf(key, sizeof key, "messages.%llu", (unsigned long long)l->rec[i].num_id);
			snprintf(val, sizeof val, "%zu", d.count[i]);
			if ((rc = imufreq_series_set_meta(d.s, key, val, err)))
				goto out;
		}
		char val[64];
		snprintf(val, sizeof val, "%zu (%zu payload bytes)", d.unknown, d.unknown_bytes);
		if ((rc = imufreq_series_set_meta(d.s, "messages.skipped", val, err)))
			goto out;
	}
	if (d.clk.n_wraps)
		imufreq_series_warn(d.s, 0, "the time counter wrapped %zu times (unwrapped)",
		                    d.clk.n_wraps);
	if ((rc = ingest_warnings_intact(d.s, err)))
		goto out;
	/* Missing counts, as every reader reports them. */
	size_t rows = imufreq_series_rows(d.s);
	for (int ch = 0; ch < IMUFREQ_CH_COUNT; ch++) {
		const double *v = imufreq_series_data(d.s, ch);
		if (!v)
			continue;
		size_t m = 0;
		for (size_t i = 0; i < rows; i++)
			m += isnan(v[i]) != 0;
		imufreq_series_info_mut(d.s, ch)->n_missing = m;
	}
out:
	free(d.count);
	if (rc) {
		imufreq_series_free(d.s);
		return rc;
	}
	*out = d.s;
	return IMUFREQ_OK;
}

int imufreq_layout_read(const struct imufreq_layout *l, const char *path,
                        struct imufreq_series **out, struct imufreq_error *err)
{
	*out = NULL;
	char *buf;
	size_t len;
	int rc = imufreq_read_all(path, IMUFREQ_LAYOUT_DATA_MAX, &buf, &len, err);
	if (rc)
		return rc;
	rc = imufreq_layout_decode(l, buf, len, path, out, err);
	free(buf);
	return rc;
}
