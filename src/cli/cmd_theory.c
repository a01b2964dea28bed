/*
 * imufreq theory: short-period frequency, damping and roll resonance along a trajectory
 * (a file, or the 3-DOF point-mass trajectory of the rocket file).
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "imufreq/aero.h"
#include "cli/commands.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "imufreq/trajectory.h"

const char cmd_theory_usage[] =
	"usage: imufreq theory ROCKET.json [options]\n\n"
	"Pitching (short-period) frequency, damping and critical roll rate along a trajectory.\n\n"
	"  -t, --trajectory FILE      trajectory: imufreq CSV, OpenRocket or RocketPy export\n"
	"                             (default: 3-DOF point-mass trajectory of ROCKET.json)\n"
	"  -p, --roll-rate HZ         constant roll rate (default: the trajectory's, else 0)\n"
	"  -o, --output FILE          write the table: JSON if FILE ends in .json, else CSV;\n"
	"                             - = CSV on stdout (the summary then goes to stderr)\n"
	"      --save-trajectory FILE write the trajectory used as imufreq trajectory CSV\n"
	"      --dt S                 point-mass output interval (default 0.01 s)\n"
	"      --band FRACTION        roll-resonance band around p_crit (default 0.1)\n"
	"      --strict-damping       a missing cm_alphadot makes zeta missing (default: 0)\n"
	"  -h, --help                 show this help\n";

enum { OPT_SAVE = 256, OPT_DT, OPT_BAND, OPT_STRICT };

static const char *phase_name(int ph)
{
	static const char *n[] = {"pad", "rail", "boost", "coast", "descent"};
	return ph >= 0 && ph < 5 ? n[ph] : "?";
}

static const char *source_name(int s)
{
	switch (s) {
	case IMUFREQ_TRAJ_IMUFREQ: return "imufreq";
	case IMUFREQ_TRAJ_OPENROCKET: return "openrocket";
	case IMUFREQ_TRAJ_ROCKETPY: return "rocketpy";
	case IMUFREQ_TRAJ_POINT_MASS: return "point-mass";
	default: return "unknown";
	}
}

/* The output columns: name and the value at a point. */
struct column {
	const char *name;
	double (*get)(const struct imufreq_theory_point *p);
};

#define GETTER(nm, expr) \
	static double get_##nm(const struct imufreq_theory_point *p) { return (expr); }
GETTER(time, p->t_s)
GETTER(alt, p->alt_m)
GETTER(mach, p->in.mach)
GETTER(v, p->in.v_mps)
GETTER(qbar, p->sp.qbar_pa)
GETTER(rho, p->in.rho_kgm3)
GETTER(p, p->in.p_rad_s)
GETTER(mass, p->in.mass_kg)
GETTER(ix, p->in.ix_kgm2)
GETTER(iy, p->in.iy_kgm2)
GETTER(xcg, p->in.x_cg_m)
GETTER(xcp, p->in.x_cp_m)
GETTER(sm, p->sp.static_margin_cal)
GETTER(cn, p->in.cn_alpha)
GETTER(cma, p->sp.cm_alpha)
GETTER(cmq, p->in.cm_q)
GETTER(cmad, p->in.cm_alphadot)
GETTER(na, p->sp.n_alpha)
GETTER(ma, p->sp.m_alpha)
GETTER(mq, p->sp.m_q)
GETTER(mad, p->sp.m_alphadot)
GETTER(wn, p->sp.omega_n)
GETTER(fn, p->sp.omega_n / (2 * M_PI))
GETTER(zeta, p->sp.zeta)
GETTER(w, p->sp.omega)
GETTER(wr, p->sp.omega_r)
GETTER(w1, p->sp.omega_1)
GETTER(w2, p->sp.omega_2)
GETTER(w1b, p->sp.omega_1_body)
GETTER(w2b, p->sp.omega_2_body)
GETTER(pc, p->sp.p_crit)
GETTER(pch, p->sp.p_crit / (2 * M_PI))

static const struct column columns[] = {
	{"time_s", get_time}, {"alt_m", get_alt}, {"mach", get_mach}, {"v_mps", get_v},
	{"qbar_pa", get_qbar}, {"rho_kgm3", get_rho}, {"p_rad_s", get_p}, {"mass_kg", get_mass},
	{"ix_kgm2", get_ix}, {"iy_kgm2", get_iy}, {"x_cg_m", get_xcg}, {"x_cp_m", get_xcp},
	{"static_margin_cal", get_sm}, {"cn_alpha", get_cn}, {"cm_alpha", get_cma},
	{"cm_q", get_cmq}, {"cm_alphadot", get_cmad}, {"n_alpha_mps2", get_na},
	{"m_alpha_s2", get_ma}, {"m_q_s", get_mq}, {"m_alphadot_s", get_mad},
	{"omega_n_rad_s", get_wn}, {"f_n_hz", get_fn}, {"zeta", get_zeta},
	{"omega_rad_s", get_w}, {"omega_r_rad_s", get_wr}, {"omega_1_rad_s", get_w1},
	{"omega_2_rad_s", get_w2}, {"omega_1_body_rad_s", get_w1b},
	{"omega_2_body_rad_s", get_w2b}, {"p_crit_rad_s", get_pc}, {"p_crit_hz", get_pch},
};
#define NCOL (sizeof columns / sizeof columns[0])

static void put_num(FILE *fp, double v)
{
	if (isnan(v))
		fputs("NaN", fp);
	else
		fprintf(fp, "%.10g", v);
}

static int write_csv(FILE *fp, const struct imufreq_theory_point *p, size_t n)
{
	fputs("phase", fp);
	for (size_t j = 0; j < NCOL; j++)
		fprintf(fp, ",%s", columns[j].name);
	fputs(",undefined\n", fp);
	for (size_t i = 0; i < n; i++) {
		fputs(phase_name(p[i].phase), fp);
		for (size_t j = 0; j < NCOL; j++) {
			fputc(',', fp);
			put_num(fp, columns[j].get(&p[i]));
		}
		/* Reasons are fixed strings without quotes; quoted because they hold commas. */
		if (p[i].sp.undefined_reason)
			fprintf(fp, ",\"%s\"\n", p[i].sp.undefined_reason);
		else
			fputs(",\n", fp);
		if (ferror(fp))
			return -1;
	}
	return ferror(fp) ? -1 : 0;
}

static cJSON *num_or_null(double v)
{
	return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

static void sources_json(cJSON *o, unsigned s)
{
	cJSON *a = cJSON_AddArrayToObject(o, "input_sources");
	static const struct {
		unsigned bit;
		const char *what;
	} b[] = {
		{IMUFREQ_SRC_MASS_TRAJ, "mass properties from the trajectory"},
		{IMUFREQ_SRC_MASS_ROCKET, "mass properties from the rocket file"},
		{IMUFREQ_SRC_CN_TRAJ, "cn_alpha from the trajectory"},
		{IMUFREQ_SRC_CN_ROCKET, "cn_alpha from the rocket file"},
		{IMUFREQ_SRC_XCP_TRAJ, "x_cp from the trajectory"},
		{IMUFREQ_SRC_XCP_ROCKET, "x_cp from the rocket file"},
		{IMUFREQ_SRC_CMAD_ZERO, "cm_alphadot not given: taken as 0"},
		{IMUFREQ_SRC_P_FIXED, "roll rate from --roll-rate"},
		{IMUFREQ_SRC_P_TRAJ, "roll rate from the trajectory"},
	};
	for (size_t i = 0; a && i < sizeof b / sizeof b[0]; i++)
		if (s & b[i].bit)
			cJSON_AddItemToArray(a, cJSON_CreateString(b[i].what));
}

static cJSON *summary_json(const struct imufreq_theory_summary *s, double band)
{
	cJSON *o = cJSON_CreateObject();
	if (!o)
		return NULL;
	cJSON_AddItemToObject(o, "f_n_boost_min_hz", num_or_null(s->f_boost_min_hz));
	cJSON_AddItemToObject(o, "f_n_boost_max_hz", num_or_null(s->f_boost_max_hz));
	cJSON_AddItemToObject(o, "f_n_coast_min_hz", num_or_null(s->f_coast_min_hz));
	cJSON_AddItemToObject(o, "f_n_coast_max_hz", num_or_null(s->f_coast_max_hz));
	cJSON_AddItemToObject(o, "zeta_min", num_or_null(s->zeta_min));
	cJSON_AddItemToObject(o, "zeta_min_time_s", num_or_null(s->t_zeta_min));
	cJSON_AddItemToObject(o, "mach_max", num_or_null(s->mach_max));
	cJSON_AddItemToObject(o, "mach_max_time_s", num_or_null(s->t_mach_max));
	cJSON_AddItemToObject(o, "alt_max_m", num_or_null(s->alt_max_m));
	cJSON_AddItemToObject(o, "qbar_max_pa", num_or_null(s->qbar_max_pa));
	cJSON_AddNumberToObject(o, "points", (double)s->n_points);
	cJSON_AddNumberToObject(o, "points_undefined", (double)s->n_undefined);
	if (s->first_reason)
		cJSON_AddStringToObject(o, "first_undefined_reason", s->first_reason);
	else
		cJSON_AddNullToObject(o, "first_undefined_reason");
	cJSON_AddNumberToObject(o, "resonance_band", band);
	cJSON *w = cJSON_AddArrayToObject(o, "resonance_windows");
	for (size_t i = 0; w && i < s->n_windows; i++) {
		cJSON *e = cJSON_CreateObject();
		if (!e)
			break;
		cJSON_AddNumberToObject(e, "t0_s", s->windows[i].t0_s);
		cJSON_AddNumberToObject(e, "t1_s", s->windows[i].t1_s);
		cJSON_AddNumberToObject(e, "closest_p_over_p_crit", s->windows[i].closest_ratio);
		cJSON_AddItemToArray(w, e);
	}
	cJSON_AddNumberToObject(o, "resonance_windows_dropped", (double)s->n_windows_dropped);
	sources_json(o, s->sources);
	return o;
}

static int write_json(FILE *fp, const char *rocket_path, const struct imufreq_rocket *r,
                      const char *traj_path, const struct imufreq_trajectory *t,
                      const struct imufreq_theory_point *p, const struct imufreq_theory_summary *s,
                      double band)
{
	cJSON *root = cJSON_CreateObject();
	if (!root)
		return -1;
	cJSON_AddStringToObject(root, "imufreq", imufreq_version());
	cJSON_AddStringToObject(root, "command", "theory");
	cJSON *ro = cJSON_AddObjectToObject(root, "rocket");
	if (ro) {
		cJSON_AddStringToObject(ro, "file", rocket_path);
		cJSON_AddStringToObject(ro, "name", imufreq_rocket_name(r));
	}
	cJSON *tr = cJSON_AddObjectToObject(root, "trajectory");
	if (tr) {
		cJSON_AddStringToObject(tr, "source", source_name(t->source));
		if (traj_path)
			cJSON_AddStringToObject(tr, "file", traj_path);
		else
			cJSON_AddNullToObject(tr, "file");
		cJSON_AddNumberToObject(tr, "t_ignition_s", t->t_ignition_s);
		cJSON_AddStringToObject(tr, "notes", t->notes);
		cJSON *ev = cJSON_AddArrayToObject(tr, "events");
		for (size_t i = 0; ev && i < t->n_events; i++) {
			cJSON *e = cJSON_CreateObject();
			if (!e)
				break;
			cJSON_AddStringToObject(e, "name", t->events[i].name);
			cJSON_AddNumberToObject(e, "t_s", t->events[i].t_s);
			cJSON_AddItemToArray(ev, e);
		}
	}
	cJSON *sj = summary_json(s, band);
	if (sj)
		cJSON_AddItemToObject(root, "summary", sj);
	cJSON *pts = cJSON_AddObjectToObject(root, "points");
	if (pts) {
		cJSON *ph = cJSON_AddArrayToObject(pts, "phase");
		for (size_t i = 0; ph && i < s->n_points; i++)
			cJSON_AddItemToArray(ph, cJSON_CreateString(phase_name(p[i].phase)));
		for (size_t j = 0; j < NCOL; j++) {
			cJSON *a = cJSON_AddArrayToObject(pts, columns[j].name);
			for (size_t i = 0; a && i < s->n_points; i++)
				cJSON_AddItemToArray(a, num_or_null(columns[j].get(&p[i])));
		}
		cJSON *u = cJSON_AddArrayToObject(pts, "undefined");
		for (size_t i = 0; u && i < s->n_points; i++)
			cJSON_AddItemToArray(u, p[i].sp.undefined_reason
			                            ? cJSON_CreateString(p[i].sp.undefined_reason)
			                            : cJSON_CreateNull());
	}
	char *text = cJSON_PrintUnformatted(root);
	cJSON_Delete(root);
	if (!text)
		return -1;
	fputs(text, fp);
	fputc('\n', fp);
	cJSON_free(text);
	return ferror(fp) ? -1 : 0;
}

static void print_summary(FILE *fp, const struct imufreq_rocket *r,
                          const struct imufreq_trajectory *t,
                          const struct imufreq_theory_summary *s, double band)
{
	double ta = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE);
	fprintf(fp, "rocket: %s\n", imufreq_rocket_name(r)[0] ? imufreq_rocket_name(r) : "(unnamed)");
	fprintf(fp, "trajectory: %s, %zu points; apogee %.0f m", source_name(t->source), t->n,
	        s->alt_max_m);
	if (isfinite(ta))
		fprintf(fp, " at %.2f s", ta);
	fprintf(fp, "; max Mach %.3f at %.2f s\n", s->mach_max, s->t_mach_max);
	if (t->notes[0])
		fprintf(fp, "trajectory notes: %s\n", t->notes);
	if (isfinite(s->f_boost_min_hz))
		fprintf(fp, "boost: natural frequency %.3f to %.3f Hz\n", s->f_boost_min_hz,
		        s->f_boost_max_hz);
	else
		fprintf(fp, "boost: natural frequency undefined\n");
	if (isfinite(s->f_coast_min_hz))
		fprintf(fp, "coast: natural frequency %.3f to %.3f Hz\n", s->f_coast_min_hz,
		        s->f_coast_max_hz);
	else
		fprintf(fp, "coast: natural frequency undefined\n");
	if (isfinite(s->zeta_min))
		fprintf(fp, "minimum damping ratio %.4f at %.2f s\n", s->zeta_min, s->t_zeta_min);
	else
		fprintf(fp, "damping ratio undefined\n");
	if (s->n_undefined)
		fprintf(fp, "%zu boost/coast points undefined (first reason: %s)\n", s->n_undefined,
		        s->first_reason ? s->first_reason : "?");
	if (s->n_windows == 0) {
		fprintf(fp, "roll rate never within %.0f %% of p_crit\n", band * 100);
	} else {
		fprintf(fp, "roll rate within %.0f %% of p_crit:", band * 100);
		for (size_t i = 0; i < s->n_windows; i++)
			fprintf(fp, "%s %.2f-%.2f s (closest |p|/p_crit %.3f)", i ? "," : "",
			        s->windows[i].t0_s, s->windows[i].t1_s, s->windows[i].closest_ratio);
		if (s->n_windows_dropped)
			fprintf(fp, " and %zu more", s->n_windows_dropped);
		fputc('\n', fp);
	}
	if (s->sources & IMUFREQ_SRC_CMAD_ZERO)
		fprintf(fp, "note: cm_alphadot not given, taken as 0 (--strict-damping to refuse)\n");
	if (s->sources & IMUFREQ_SRC_CN_TRAJ)
		fprintf(fp, "note: cn_alpha from the trajectory where the rocket file lacks it\n");
}

static int has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), k = strlen(ext);
	return n > k && strcmp(path + n - k, ext) == 0;
}

int cmd_theory(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"trajectory", required_argument, NULL, 't'},
		{"roll-rate", required_argument, NULL, 'p'},
		{"output", required_argument, NULL, 'o'},
		{"save-trajectory", required_argument, NULL, OPT_SAVE},
		{"dt", required_argument, NULL, OPT_DT},
		{"band", required_argument, NULL, OPT_BAND},
		{"strict-damping", no_argument, NULL, OPT_STRICT},
		{"help", no_argument, NULL, 'h'},
		{NULL, 0, NULL, 0},
	};
	const char *traj_path = NULL, *out_path = NULL, *save_path = NULL;
	struct imufreq_theory_options topt;
	imufreq_theory_options_init(&topt);
	struct imufreq_point_mass_options popt;
	imufreq_point_mass_options_init(&popt);
	double band = 0.1;
	int c;
	while ((c = getopt_long(argc, argv, "t:p:o:h", longopts, NULL)) != -1) {
		double v;
		switch (c) {
		case 't':
			traj_path = optarg;
			break;
		case 'p':
			if (cli_parse_double(optarg, &v) != 0)
				return cli_usage_error("theory", "--roll-rate: '%s' is not a number", optarg);
			topt.roll_rate_rad_s = 2 * M_PI * v;
			break;
		case 'o':
			out_path = optarg;
			break;
		case OPT_SAVE:
			save_path = optarg;
			break;
		case OPT_DT:
			if (cli_parse_double(optarg, &v) != 0 || !(v > 0))
				return cli_usage_error("theory", "--dt: '%s' is not a positive number",
				                       optarg);
			popt.dt_out_s = v;
			break;
		case OPT_BAND:
			if (cli_parse_double(optarg, &v) != 0 || !(v > 0) || !(v < 1))
				return cli_usage_error("theory", "--band: '%s' is not between 0 and 1",
				                       optarg);
			band = v;
			break;
		case OPT_STRICT:
			topt.cm_alphadot_zero = 0;
			break;
		case 'h':
			return cli_print_usage("theory");
		default:
			return cli_usage_error("theory", "unknown option");
		}
	}
	if (optind + 1 != argc)
		return cli_usage_error("theory", optind >= argc ? "a rocket file is required"
		                                                : "only one rocket file");
	const char *rocket_path = argv[optind];
	const char *files_in[] = {rocket_path, traj_path}, *files_out[] = {out_path, save_path};
	if (cli_check_files("theory", files_in, 2, files_out, 2))
		return CLI_EXIT_USAGE;

	struct imufreq_error err = {0};
	struct imufreq_rocket *r = NULL;
	struct imufreq_trajectory *t = NULL;
	struct imufreq_theory_point *pts = NULL;
	struct imufreq_outfile *of = NULL;
	int rc = CLI_EXIT_FAILURE;
	if (imufreq_rocket_load(&r, rocket_path, &err) != 0)
		goto fail;
	{ /* aero: say which tables came from the geometry */
		char note[512];
		imufreq_aero_rocket_describe(r, note, sizeof note);
		if (note[0])
			fprintf(stderr, "imufreq: %s: %s\n", rocket_path, note);
	}
	if (traj_path) {
		struct imufreq_launch_site site;
		imufreq_rocket_launch(r, &site);
		if (imufreq_trajectory_read(&t, traj_path, site.altitude_m, &err) != 0)
			goto fail;
	} else if (imufreq_trajectory_point_mass(&t, r, &popt, &err) != 0) {
		imufreq_error_prefix(&err, "%s: ", rocket_path);
		goto fail;
	}
	if (imufreq_theory_along(r, t, &topt, &pts, &err) != 0) {
		imufreq_error_prefix(&err, "%s: ", rocket_path);
		goto fail;
	}
	struct imufreq_theory_summary s;
	imufreq_theory_summarize(pts, t->n, band, &s);
	if (save_path) {
		if (cli_output_open(&of, save_path, &err) != 0)
			goto fail;
		if (imufreq_trajectory_write_csv(imufreq_outfile_stream(of), t, &err) != 0)
			goto fail;
		if (cli_output_commit(of, &err) != 0) {
			of = NULL;
			goto fail;
		}
		of = NULL;
	}
	if (out_path) {
		if (cli_output_open(&of, out_path, &err) != 0)
			goto fail;
		FILE *fp = imufreq_outfile_stream(of);
		int w = has_ext(out_path, ".json")
		            ? write_json(fp, rocket_path, r, traj_path, t, pts, &s, band)
		            : write_csv(fp, pts, t->n);
		if (w != 0) {
			imufreq_error_set(&err, IMUFREQ_EIO, "%s: cannot write the table", out_path);
			goto fail;
		}
		if (cli_output_commit(of, &err) != 0) {
			of = NULL;
			goto fail;
		}
		of = NULL;
	}
	print_summary(out_path && strcmp(out_path, "-") == 0 ? stderr : stdout, r, t, &s, band);
	rc = CLI_EXIT_OK;
	goto done;
fail:
	cli_fail(&err);
	cli_output_abort(of);
done:
	free(pts);
	imufreq_trajectory_free(t);
	imufreq_rocket_free(r);
	return rc;
}
