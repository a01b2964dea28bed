/*
 * cmd_inspect.c: `imufreq inspect LOG`: what a user needs to know about a log before
 * analysis (imufreq(1), INSPECT; JSON in imufreq-report(5), inspect).
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/logopts.h"
#include "imufreq/events.h"
#include "imufreq/log.h"
#include "imufreq/logstats.h"

const char cmd_inspect_usage[] =
	"usage: imufreq inspect [options] LOG\n\n"
	"Read LOG (\"-\" for standard input) and print its rows, channels and units, sample\n"
	"rate and jitter, duration, gaps, duplicate and backward timestamps, missing and\n"
	"saturated samples, warnings, and a first guess of the flight events.\n\n"
	"options:\n"
	"  --json                  print one JSON object (imufreq-report(5), inspect)\n"
	"  -h, --help              show this help\n"
	CLI_LOGOPTS_USAGE;

static void channel_range(const struct imufreq_series *s, int ch, double *mn, double *mx)
{
	const double *x = imufreq_series_data(s, ch);
	size_t n = imufreq_series_rows(s);
	*mn = INFINITY;
	*mx = -INFINITY;
	for (size_t i = 0; i < n; i++)
		if (isfinite(x[i])) {
			if (x[i] < *mn)
				*mn = x[i];
			if (x[i] > *mx)
				*mx = x[i];
		}
	if (*mn > *mx)
		*mn = *mx = (double)NAN;
}

static const char *meta(const struct imufreq_series *s, const char *key)
{
	for (size_t i = 0; i < imufreq_series_meta_count(s); i++)
		if (strcmp(imufreq_series_meta_key(s, i), key) == 0)
			return imufreq_series_meta_value(s, i);
	return NULL;
}

/* ---- JSON ---- */

/*
 * Building the object: any allocation that fails marks the builder, and the command then
 * fails instead of printing an object with keys missing.
 */
struct jb {
	int bad;
};

static cJSON *jcheck(struct jb *b, cJSON *x)
{
	if (!x)
		b->bad = 1;
	return x;
}

static cJSON *num(struct jb *b, double v)
{
	return jcheck(b, isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull());
}

static void put(struct jb *b, cJSON *o, const char *k, cJSON *item)
{
	if (!o || !item || !cJSON_AddItemToObject(o, k, item)) {
		b->bad = 1;
		cJSON_Delete(item);
	}
}

static void push(struct jb *b, cJSON *a, cJSON *item)
{
	if (!a || !item || !cJSON_AddItemToArray(a, item)) {
		b->bad = 1;
		cJSON_Delete(item);
	}
}

static void add_num(struct jb *b, cJSON *o, const char *k, double v) { put(b, o, k, num(b, v)); }

static void add_str(struct jb *b, cJSON *o, const char *k, const char *v)
{
	put(b, o, k, jcheck(b, v ? cJSON_CreateString(v) : cJSON_CreateNull()));
}

static cJSON *add_obj(struct jb *b, cJSON *o, const char *k)
{
	cJSON *x = jcheck(b, cJSON_CreateObject());
	put(b, o, k, x);
	return b->bad ? NULL : x;
}

static cJSON *time_events(struct jb *b, const struct imufreq_time_event *ev, size_t listed,
                          size_t count)
{
	cJSON *o = jcheck(b, cJSON_CreateObject());
	add_num(b, o, "count", (double)count);
	cJSON *a = jcheck(b, cJSON_CreateArray());
	put(b, o, "list", a);
	for (size_t i = 0; i < listed && !b->bad; i++) {
		cJSON *e = jcheck(b, cJSON_CreateObject());
		add_num(b, e, "row", (double)ev[i].row);
		add_num(b, e, "line", ev[i].line > 0 ? (double)ev[i].line : (double)NAN);
		add_num(b, e, "t_before_s", ev[i].t0_s);
		add_num(b, e, "dt_s", ev[i].dt_s);
		push(b, a, e);
	}
	return o;
}

static cJSON *event_json(struct jb *b, const struct imufreq_event *e)
{
	cJSON *o = jcheck(b, cJSON_CreateObject());
	put(b, o, "found", jcheck(b, cJSON_CreateBool(e->found)));
	add_num(b, o, "t_s", e->found ? e->t_s : (double)NAN);
	add_num(b, o, "row", e->found ? (double)e->row : (double)NAN);
	add_str(b, o, "method", e->method);
	return o;
}

static cJSON *vec3(struct jb *b, const double *v)
{
	cJSON *a = jcheck(b, cJSON_CreateArray());
	for (int k = 0; k < 3; k++)
		push(b, a, num(b, v[k]));
	return a;
}

static int print_json(const struct imufreq_series *s, const struct imufreq_time_stats *st,
                      const struct imufreq_flight_events *ev, int have_events,
                      const char *ev_error)
{
	struct jb jb = {0}, *b = &jb;
	cJSON *root = jcheck(b, cJSON_CreateObject());
	add_str(b, root, "file", imufreq_series_source(s));
	add_str(b, root, "format", meta(s, "format"));
	add_str(b, root, "logger", meta(s, "logger"));
	add_num(b, root, "rows", (double)st->rows);
	cJSON *t = add_obj(b, root, "time");
	add_str(b, t, "column", meta(s, "time.column"));
	add_str(b, t, "unit", meta(s, "time.unit"));
	add_num(b, t, "first_s", st->t_first_s);
	add_num(b, t, "last_s", st->t_last_s);
	add_num(b, t, "duration_s", st->duration_s);
	add_num(b, t, "median_dt_s", st->median_dt_s);
	add_num(b, t, "rate_hz", st->rate_hz);
	add_num(b, t, "jitter_s", st->jitter_s);
	add_num(b, t, "min_dt_s", st->min_dt_s);
	add_num(b, t, "max_dt_s", st->max_dt_s);
	add_num(b, t, "gap_factor", st->gap_factor);
	add_num(b, t, "gap_total_s", st->gap_total_s);
	add_num(b, t, "gaps_first_s", st->gaps_first_s);
	add_num(b, t, "gaps_last_s", st->gaps_last_s);
	add_num(b, t, "gap_typical_s", st->gap_typical_s);
	put(b, t, "gaps", time_events(b, st->gaps, st->n_gaps_listed, st->n_gaps));
	put(b, t, "duplicates", time_events(b, st->duplicates, st->n_duplicates_listed,
	                                    st->n_duplicates));
	put(b, t, "backwards", time_events(b, st->backwards, st->n_backwards_listed,
	                                   st->n_backwards));
	cJSON *chs = jcheck(b, cJSON_CreateArray());
	put(b, root, "channels", chs);
	for (int ch = 0; ch < IMUFREQ_CH_COUNT && !b->bad; ch++) {
		const struct imufreq_channel_info *inf = imufreq_series_info(s, ch);
		if (!inf)
			continue;
		double mn, mx;
		channel_range(s, ch, &mn, &mx);
		cJSON *c = jcheck(b, cJSON_CreateObject());
		add_str(b, c, "name", imufreq_channel_name(ch));
		add_str(b, c, "column", inf->column);
		add_str(b, c, "source_unit", inf->unit);
		add_str(b, c, "unit", imufreq_channel_unit(ch));
		add_num(b, c, "min", mn);
		add_num(b, c, "max", mx);
		add_num(b, c, "missing", (double)inf->n_missing);
		add_num(b, c, "saturated", (double)inf->n_saturated);
		add_num(b, c, "saturation_runs", (double)inf->n_saturation_runs);
		add_num(b, c, "saturation_value", inf->saturation_value);
		push(b, chs, c);
	}
	cJSON *e = add_obj(b, root, "events");
	if (have_events) {
		add_str(b, e, "signal", ev->signal);
		cJSON *pad = event_json(b, &ev->pad);
		add_num(b, pad, "t_end_s", ev->pad_end_s);
		put(b, pad, "accel_mps2", vec3(b, ev->pad_accel_mps2));
		add_num(b, pad, "accel_norm_mps2", ev->pad_accel_norm_mps2);
		add_num(b, pad, "accel_std_mps2", ev->pad_accel_std_mps2);
		put(b, pad, "gyro_rad_s", vec3(b, ev->pad_gyro_rad_s));
		add_num(b, pad, "axis_angle_deg", ev->pad_axis_angle_deg);
		put(b, e, "pad", pad);
		put(b, e, "liftoff", event_json(b, &ev->liftoff));
		put(b, e, "burnout", event_json(b, &ev->burnout));
		put(b, e, "apogee", event_json(b, &ev->apogee));
		add_str(b, e, "notes", ev->notes);
	} else {
		add_str(b, e, "error", ev_error);
	}
	cJSON *w = add_obj(b, root, "warnings");
	add_num(b, w, "count", (double)imufreq_series_warning_count(s));
	cJSON *wl = jcheck(b, cJSON_CreateArray());
	put(b, w, "list", wl);
	for (size_t i = 0; i < imufreq_series_warnings_kept(s) && !b->bad; i++)
		push(b, wl, jcheck(b, cJSON_CreateString(imufreq_series_warning(s, i))));
	cJSON *m = add_obj(b, root, "meta");
	for (size_t i = 0; i < imufreq_series_meta_count(s) && !b->bad; i++)
		add_str(b, m, imufreq_series_meta_key(s, i), imufreq_series_meta_value(s, i));
	char *txt = b->bad ? NULL : cJSON_Print(root);
	cJSON_Delete(root);
	if (!txt) {
		cli_error("out of memory");
		return CLI_EXIT_FAILURE;
	}
	fputs(txt, stdout);
	fputc('\n', stdout);
	cJSON_free(txt);
	return CLI_EXIT_OK;
}

/* ---- text ---- */

static void print_event(const char *name, const struct imufreq_event *e)
{
	if (e->found)
		printf("  %-9s t = %.4f s   (%s)\n", name, e->t_s, e->method);
	else
		printf("  %-9s not found (%s)\n", name, e->method);
}

static void print_time_list(const char *kind, const struct imufreq_time_event *ev,
                            size_t listed, size_t count)
{
	size_t k = listed < 10 ? listed : 10;
	for (size_t i = 0; i < k; i++) {
		if (ev[i].line > 0)
			printf("    line %ld: ", ev[i].line);
		else
			printf("    row %zu: ", ev[i].row);
		printf("%s %.6g s after t = %.6f s\n", kind, ev[i].dt_s, ev[i].t0_s);
	}
	if (count > k)
		printf("    ... %zu more\n", count - k);
}

static void print_text(const struct imufreq_series *s, const struct imufreq_time_stats *st,
                       const struct imufreq_flight_events *ev, int have_events,
                       const char *ev_error)
{
	const char *logger = meta(s, "logger");
	cli_print_escaped(stdout, "file:         %s (%s%s%s)\n", imufreq_series_source(s),
	       meta(s, "format") ? meta(s, "format") : "?", logger ? ", " : "",
	       logger ? logger : "");
	printf("rows:         %zu\n", st->rows);
	cli_print_escaped(stdout, "time:         column \"%s\" in %s; %.6g .. %.6g s, duration %.6g s\n",
	       meta(s, "time.column") ? meta(s, "time.column") : "?",
	       meta(s, "time.unit") ? meta(s, "time.unit") : "s", st->t_first_s, st->t_last_s,
	       st->duration_s);
	printf("sample rate:  %.6g Hz (median interval %.6g ms, jitter %.3g ms rms, "
	       "min %.6g ms, max %.6g ms)\n", st->rate_hz, st->median_dt_s * 1e3,
	       st->jitter_s * 1e3, st->min_dt_s * 1e3, st->max_dt_s * 1e3);
	printf("gaps:         %zu (steps over %.3g median intervals), %.6g s in total",
	       st->n_gaps, st->gap_factor, st->gap_total_s);
	if (st->n_gaps)
		printf(", from t = %.6g to %.6g s, typically %.6g s (%.4g Hz)", st->gaps_first_s,
		       st->gaps_last_s, st->gap_typical_s, 1 / st->gap_typical_s);
	printf("\n");
	print_time_list("gap of", st->gaps, st->n_gaps_listed, st->n_gaps);
	printf("duplicates:   %zu\n", st->n_duplicates);
	print_time_list("step", st->duplicates, st->n_duplicates_listed, st->n_duplicates);
	printf("backwards:    %zu\n", st->n_backwards);
	print_time_list("step", st->backwards, st->n_backwards_listed, st->n_backwards);
	printf("channels:\n  %-10s %-34s %-14s %-7s %13s %13s %8s %9s\n", "channel", "column",
	       "source unit", "unit", "min", "max", "missing", "saturated");
	for (int ch = 0; ch < IMUFREQ_CH_COUNT; ch++) {
		const struct imufreq_channel_info *inf = imufreq_series_info(s, ch);
		if (!inf)
			continue;
		double mn, mx;
		channel_range(s, ch, &mn, &mx);
		cli_print_escaped(stdout, "  %-10s %-34s %-14s %-7s %13.6g %13.6g %8zu %9zu\n", imufreq_channel_name(ch),
		       inf->column, inf->unit[0] ? inf->unit : "-", imufreq_channel_unit(ch), mn, mx,
		       inf->n_missing, inf->n_saturated);
	}
	if (meta(s, "state.codes"))
		cli_print_escaped(stdout, "state codes:  %s\n", meta(s, "state.codes"));
	if (meta(s, "sensor_to_body"))
		cli_print_escaped(stdout, "sensor to body matrix: %s\n", meta(s, "sensor_to_body"));
	for (size_t i = 0; i < imufreq_series_meta_count(s); i++)
		if (strncmp(imufreq_series_meta_key(s, i), "event.", 6) == 0)
			cli_print_escaped(stdout, "logged event: %s at t = %s s\n", imufreq_series_meta_key(s, i) + 6,
			       imufreq_series_meta_value(s, i));
	if (have_events) {
		printf("events (first guess from %s):\n", ev->signal);
		if (ev->pad.found) {
			printf("  %-9s t = %.4f .. %.4f s   (%s)\n", "pad", ev->pad.t_s, ev->pad_end_s,
			       ev->pad.method);
			printf("            specific force %.4g m/s^2 (std %.3g)", ev->pad_accel_norm_mps2,
			       ev->pad_accel_std_mps2);
			if (isfinite(ev->pad_axis_angle_deg))
				printf(", (%.4g, %.4g, %.4g) m/s^2, %.1f deg from body +x",
				       ev->pad_accel_mps2[0], ev->pad_accel_mps2[1], ev->pad_accel_mps2[2],
				       ev->pad_axis_angle_deg);
			if (isfinite(ev->pad_gyro_rad_s[0]))
				printf("; gyro bias (%.3g, %.3g, %.3g) deg/s",
				       ev->pad_gyro_rad_s[0] * 180 / 3.14159265358979323846,
				       ev->pad_gyro_rad_s[1] * 180 / 3.14159265358979323846,
				       ev->pad_gyro_rad_s[2] * 180 / 3.14159265358979323846);
			printf("\n");
		} else {
			print_event("pad", &ev->pad);
		}
		print_event("liftoff", &ev->liftoff);
		print_event("burnout", &ev->burnout);
		print_event("apogee", &ev->apogee);
		if (ev->notes[0])
			printf("  note: %s\n", ev->notes);
	} else {
		printf("events:       not guessed: %s\n", ev_error);
	}
	size_t nw = imufreq_series_warning_count(s);
	printf("warnings:     %zu\n", nw);
	for (size_t i = 0; i < imufreq_series_warnings_kept(s); i++)
		cli_print_escaped(stdout, "  %s\n", imufreq_series_warning(s, i));
	if (nw > imufreq_series_warnings_kept(s))
		printf("  ... %zu more\n", nw - imufreq_series_warnings_kept(s));
}

int cmd_inspect(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"json", no_argument, NULL, 'j'},
		{"help", no_argument, NULL, 'h'},
		CLI_LOGOPTS_LONG_OPTIONS,
		{NULL, 0, NULL, 0},
	};
	struct imufreq_log_options lo;
	imufreq_log_options_init(&lo);
	int json = 0, c;
	while ((c = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
		int h = cli_logopts_handle(&lo, c, optarg, "inspect");
		if (h < 0)
			return CLI_EXIT_USAGE;
		if (h > 0)
			continue;
		switch (c) {
		case 'j':
			json = 1;
			break;
		case 'h':
			return cli_print_usage("inspect");
		default:
			return cli_usage_error("inspect", "unknown option");
		}
	}
	if (argc - optind != 1)
		return cli_usage_error("inspect", argc - optind ? "give exactly one LOG" :
		                       "no LOG given");
	struct imufreq_error err;
	imufreq_error_clear(&err);
	struct imufreq_series *s;
	if (imufreq_log_read(argv[optind], &lo, &s, &err))
		return cli_fail(&err);
	struct imufreq_time_stats st;
	if (imufreq_log_time_stats(s, lo.gap_factor, &st, &err)) {
		imufreq_log_time_stats_release(&st);
		imufreq_series_free(s);
		return cli_fail(&err);
	}
	struct imufreq_flight_events ev;
	struct imufreq_error everr;
	imufreq_error_clear(&everr);
	int evrc = imufreq_events_guess(s, NULL, &ev, &everr);
	if (evrc == IMUFREQ_ENOMEM) {
		/* Too little data is something to show; running out of memory is a failure. */
		imufreq_log_time_stats_release(&st);
		imufreq_series_free(s);
		return cli_fail(&everr);
	}
	int have_events = evrc == IMUFREQ_OK;
	int rc;
	if (json) {
		rc = print_json(s, &st, &ev, have_events, everr.msg);
	} else {
		print_text(s, &st, &ev, have_events, everr.msg);
		rc = CLI_EXIT_OK;
	}
	imufreq_log_time_stats_release(&st);
	imufreq_series_free(s);
	return rc;
}
