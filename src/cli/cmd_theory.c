/*
 * imufreq theory: short-period frequency, damping and roll resonance along a trajectory
 * (a file, or the 3-DOF point-mass trajectory of the rocket file).
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "imufreq/aero.h"
#include "imufreq/report.h"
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

struct theory_args {
	const char *traj_path, *out_path, *save_path;
	struct imufreq_theory_run_options run;
};

static int has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), k = strlen(ext);
	return n > k && strcmp(path + n - k, ext) == 0;
}

/* Options into a; returns -1 to go on, else the exit status (usage error or --help). */
static int parse_options(int argc, char **argv, struct theory_args *a)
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
	int c;
	while ((c = getopt_long(argc, argv, "t:p:o:h", longopts, NULL)) != -1) {
		double v;
		switch (c) {
		case 't':
			a->traj_path = optarg;
			break;
		case 'p':
			if (cli_parse_double(optarg, &v) != 0)
				return cli_usage_error("theory", "--roll-rate: '%s' is not a number", optarg);
			a->run.theory.roll_rate_rad_s = 2 * M_PI * v;
			break;
		case 'o':
			a->out_path = optarg;
			break;
		case OPT_SAVE:
			a->save_path = optarg;
			break;
		case OPT_DT:
			if (cli_parse_double(optarg, &v) != 0 || !(v > 0))
				return cli_usage_error("theory", "--dt: '%s' is not a positive number",
				                       optarg);
			a->run.point_mass.dt_out_s = v;
			break;
		case OPT_BAND:
			if (cli_parse_double(optarg, &v) != 0 || !(v > 0) || !(v < 1))
				return cli_usage_error("theory", "--band: '%s' is not between 0 and 1",
				                       optarg);
			a->run.band = v;
			break;
		case OPT_STRICT:
			a->run.theory.cm_alphadot_zero = 0;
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
	a->run.rocket_name = argv[optind];
	a->run.trajectory_name = a->traj_path;
	const char *files_in[] = {a->run.rocket_name, a->traj_path};
	const char *files_out[] = {a->out_path, a->save_path};
	if (cli_check_files("theory", files_in, 2, files_out, 2))
		return CLI_EXIT_USAGE;
	return -1;
}

/* The table (JSON if the name ends in .json, else CSV) into a->out_path. */
static int write_table(const struct theory_args *a, const struct imufreq_theory_run_result *r,
                       struct imufreq_error *err)
{
	char *text = NULL;
	if (has_ext(a->out_path, ".json") && imufreq_report_theory_json(&text, &a->run, r, err))
		return err->code;
	struct imufreq_outfile *of = NULL;
	int rc = cli_output_open(&of, a->out_path, err);
	if (rc) {
		free(text);
		return rc;
	}
	FILE *fp = imufreq_outfile_stream(of);
	if (text) {
		fputs(text, fp);
		free(text);
		rc = ferror(fp) ? IMUFREQ_EIO : IMUFREQ_OK;
	} else {
		rc = imufreq_report_theory_csv(fp, r, err);
	}
	if (rc) {
		cli_output_abort(of);
		return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot write the table", a->out_path);
	}
	return cli_output_commit(of, err);
}

static int save_trajectory(const char *path, const struct imufreq_trajectory *t,
                           struct imufreq_error *err)
{
	struct imufreq_outfile *of = NULL;
	int rc = cli_output_open(&of, path, err);
	if (rc)
		return rc;
	if ((rc = imufreq_trajectory_write_csv(imufreq_outfile_stream(of), t, err))) {
		cli_output_abort(of);
		return rc;
	}
	return cli_output_commit(of, err);
}

/* The rocket file, what aero computed from its geometry, and the trajectory file if any. */
static int read_inputs(struct theory_args *a, struct imufreq_rocket **r,
                       struct imufreq_trajectory **t, struct imufreq_error *err)
{
	if (imufreq_aero_rocket_load(r, a->run.rocket_name, err) != 0)
		return err->code;
	char note[512];
	imufreq_aero_rocket_describe(*r, note, sizeof note);
	if (note[0])
		fprintf(stderr, "imufreq: %s: %s\n", a->run.rocket_name, note);
	a->run.rocket = *r;
	if (!a->traj_path)
		return IMUFREQ_OK;
	struct imufreq_launch_site site;
	imufreq_rocket_launch(*r, &site);
	if (imufreq_trajectory_read(t, a->traj_path, site.altitude_m, err) != 0)
		return err->code;
	a->run.trajectory = *t;
	return IMUFREQ_OK;
}

static void print_summary(FILE *fp, const struct theory_args *a,
                          const struct imufreq_theory_run_result *r)
{
	imufreq_report_theory_summary(fp, &a->run, r);
	if (r->summary.sources & IMUFREQ_SRC_CMAD_ZERO)
		fprintf(fp, "note: cm_alphadot not given, taken as 0 (--strict-damping to refuse)\n");
	if (r->summary.sources & IMUFREQ_SRC_CN_TRAJ)
		fprintf(fp, "note: cn_alpha from the trajectory where the rocket file lacks it\n");
}

int cmd_theory(int argc, char **argv)
{
	struct theory_args a = {0};
	imufreq_theory_run_options_init(&a.run);
	int st = parse_options(argc, argv, &a);
	if (st >= 0)
		return st;
	struct imufreq_error err = {0};
	struct imufreq_rocket *r = NULL;
	struct imufreq_trajectory *t = NULL;
	struct imufreq_theory_run_result *res = NULL;
	int rc = CLI_EXIT_FAILURE;
	if (read_inputs(&a, &r, &t, &err) || imufreq_theory_run(&a.run, &res, &err) ||
	    (a.save_path && save_trajectory(a.save_path, res->trajectory, &err)) ||
	    (a.out_path && write_table(&a, res, &err))) {
		cli_fail(&err);
		goto done;
	}
	print_summary(a.out_path && strcmp(a.out_path, "-") == 0 ? stderr : stdout, &a, res);
	rc = CLI_EXIT_OK;
done:
	imufreq_theory_run_result_free(res);
	imufreq_trajectory_free(t);
	imufreq_rocket_free(r);
	return rc;
}
