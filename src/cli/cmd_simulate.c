/* imufreq simulate: fly a rocket file in 6-DOF and write the IMU log it would record. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "imufreq/aero.h"
#include "imufreq/imfb.h"
#include "imufreq/logwrite.h"
#include "imufreq/report.h"
#include "imufreq/rocket.h"
#include "imufreq/sim.h"

const char cmd_simulate_usage[] =
	"usage: imufreq simulate ROCKET.json -o FLIGHT [options]\n\n"
	"Fly the rocket in 6-DOF (variable mass, rail, wind, impulses) from the pad to apogee\n"
	"and write the IMU log its flight computer would record (CSV, or imfb binary), with\n"
	"the true state beside it. Prints the events, apogee and maximum Mach.\n\n"
	"options:\n"
	"  -o, --output FILE        IMU log to write ('-' = stdout)\n"
	"      --format FMT         csv or imfb (default: imfb when FILE ends in .imfb, else csv)\n"
	"      --truth FILE         truth CSV (state, alpha, beta, Mach, theory columns)\n"
	"      --truth-every N      write every N-th sample to the truth CSV (default 1)\n"
	"      --impulse T,DUR,F,AXIS[,X]\n"
	"                           force F (N) along body AXIS (y, z, -y, -z, x) from T for\n"
	"                           DUR s (since ignition), at X m from the nose (default: at\n"
	"                           the CG); repeatable\n"
	"      --rate HZ            output rate (default 1000)\n"
	"      --pad-time S         seconds on the pad before ignition (default 3)\n"
	"      --duration S         stop after S s of flight at the latest (default 1000)\n"
	"      --to-ground          fly on past apogee until ground impact or --duration\n"
	"      --sensor FILE|NAME   sensor model: ideal (default), mems-16g, mems-32g, tactical,\n"
	"                           or a JSON file\n"
	"      --seed N             seed of the sensor noise and turbulence (default 1)\n"
	"      --imu-position X[,Y,Z]  IMU position: X m from the nose, Y Z from the axis\n"
	"                           (default: the lift-off CG, on the axis)\n"
	"      --fin-misalignment DEG   body-fixed aerodynamic trim angle (pitch plane)\n"
	"      --fin-cant DEG       extra cant of every fin (roll forcing; needs the rocket\n"
	"                           file's geometry section)\n"
	"      --mass-offset M      CG offset from the roll axis along body y\n"
	"      --thrust-misalignment DEG  thrust tilt from body x (pitch plane)\n"
	"      --thrust-offset M    thrust line offset from the axis along body y\n"
	"      --wind SPEED,FROM_DEG    constant wind (replaces the rocket file's)\n"
	"      --turbulence SIGMA[,TAU] Gauss-Markov gusts, SIGMA m/s, correlation TAU s (1)\n"
	"      --tolerance E        integrator relative and absolute tolerance (default 1e-10)\n"
	"      --exact-output       end an integrator step on every sample (slower; default:\n"
	"                           Hermite interpolation between steps of at most 20 ms)\n"
	"      --quiet              print nothing on success\n";

#define MAX_IMPULSES 64
/* Option limits (the usage errors quote them). */
#define RATE_MAX_HZ 1e6
#define PAD_TIME_MAX_S 3600.0
#define DURATION_MAX_S 1e5
#define ANGLE_MAX_DEG 20.0      /* --fin-misalignment, --thrust-misalignment */
#define CANT_MAX_DEG 10.0       /* --fin-cant */
#define OFFSET_MAX_M 1.0        /* --mass-offset, --thrust-offset */
#define TOLERANCE_MAX 1e-2
#define TOLERANCE_DEFAULT 1e-10
#define TURB_TAU_DEFAULT_S 1.0

struct sim_args {
	const char *rocket, *out, *truth, *sensor, *format;
	long truth_every;
	int quiet;
	double finmis_deg, thrmis_deg, cant_deg, tol;
	struct imufreq_sim_impulse imp[MAX_IMPULSES];
	size_t n_imp;
	struct imufreq_simulate_run_options run;
};

/* Split s at commas into at most max numbers; returns the count or -1. */
static int parse_list(const char *s, double *v, int max, const char **axis)
{
	char buf[256];
	if (snprintf(buf, sizeof buf, "%s", s) >= (int)sizeof buf)
		return -1;
	int n = 0;
	char *p = buf;
	for (;;) {
		char *c = strchr(p, ',');
		if (c)
			*c = '\0';
		if (n >= max)
			return -1;
		if (axis && n == 3) {
			/* the AXIS field of --impulse */
			static const char *const names[] = {"x", "+x", "-x", "y", "+y", "-y",
			                                    "z", "+z", "-z"};
			int k = -1;
			for (int i = 0; i < 9; i++)
				if (strcmp(p, names[i]) == 0)
					k = i;
			if (k < 0)
				return -1;
			*axis = names[k];
			v[n++] = NAN;
		} else if (cli_parse_double(p, &v[n++]) != 0) {
			return -1;
		}
		if (!c)
			break;
		p = c + 1;
	}
	return n;
}

static int add_impulse(struct sim_args *a, const char *s)
{
	double v[5];
	const char *axis = NULL;
	int n = parse_list(s, v, 5, &axis);
	if (n < 4 || !axis)
		return cli_usage_error("simulate", "--impulse '%s': expected T,DUR,F,AXIS[,X] "
		                       "with AXIS one of x, y, z, -x, -y, -z", s);
	if (a->n_imp >= MAX_IMPULSES)
		return cli_usage_error("simulate", "--impulse: at most %d", MAX_IMPULSES);
	if (!(v[0] >= 0) || !(v[1] > 0))
		return cli_usage_error("simulate", "--impulse '%s': T must be >= 0 and DUR > 0", s);
	struct imufreq_sim_impulse *im = &a->imp[a->n_imp++];
	memset(im, 0, sizeof *im);
	im->t_s = v[0];
	im->dur_s = v[1];
	int k = axis[strlen(axis) - 1] - 'x';
	im->force_n[k] = axis[0] == '-' ? -v[2] : v[2];
	im->x_m = n == 5 ? v[4] : (double)NAN;
	return 0;
}

/* Degrees to radians, rounded as (x * pi) / 180. */
static double rad(double deg)
{
	return deg * M_PI / 180.0;
}

static int ends_with(const char *s, const char *suf)
{
	size_t n = strlen(s), m = strlen(suf);
	return n >= m && strcmp(s + n - m, suf) == 0;
}

enum {
	O_FORMAT = 256, O_TRUTH, O_TRUTH_EVERY, O_IMPULSE, O_RATE, O_PAD, O_DURATION,
	O_TO_GROUND, O_SENSOR, O_SEED, O_IMU, O_FINMIS, O_MASSOFF, O_THRMIS, O_THROFF,
	O_WIND, O_TURB, O_TOL, O_QUIET, O_EXACT, O_CANT,
};

/* The options of the flight and its asymmetries; 1 when c is not one of them, 0 when
 * handled, else the exit status of a usage error. */
static int flight_option(struct sim_args *a, int c, const char *arg)
{
	struct imufreq_sim_options *o = &a->run.sim;
	double v[3];
	int n;
	switch (c) {
	case O_RATE:
		if (cli_parse_double(arg, &o->rate_hz) || !(o->rate_hz > 0) || o->rate_hz > RATE_MAX_HZ)
			return cli_usage_error("simulate", "--rate '%s': 0 < HZ <= 1e6", arg);
		return 0;
	case O_PAD:
		if (cli_parse_double(arg, &o->pad_time_s) || o->pad_time_s < 0 ||
		    o->pad_time_s > PAD_TIME_MAX_S)
			return cli_usage_error("simulate", "--pad-time '%s': 0 to 3600 s", arg);
		return 0;
	case O_DURATION:
		if (cli_parse_double(arg, &o->t_max_s) || !(o->t_max_s > 0) || o->t_max_s > DURATION_MAX_S)
			return cli_usage_error("simulate", "--duration '%s': 0 < S <= 1e5", arg);
		return 0;
	case O_FINMIS:
		if (cli_parse_double(arg, &a->finmis_deg) || fabs(a->finmis_deg) > ANGLE_MAX_DEG)
			return cli_usage_error("simulate", "--fin-misalignment '%s': degrees, |d| <= 20",
			                       arg);
		return 0;
	case O_CANT:
		if (cli_parse_double(arg, &a->cant_deg) || fabs(a->cant_deg) > CANT_MAX_DEG)
			return cli_usage_error("simulate", "--fin-cant '%s': degrees, |d| <= 10", arg);
		return 0;
	case O_MASSOFF:
		if (cli_parse_double(arg, &o->mass_offset_m) || fabs(o->mass_offset_m) > OFFSET_MAX_M)
			return cli_usage_error("simulate", "--mass-offset '%s': metres, |m| <= 1", arg);
		return 0;
	case O_THRMIS:
		if (cli_parse_double(arg, &a->thrmis_deg) || fabs(a->thrmis_deg) > ANGLE_MAX_DEG)
			return cli_usage_error("simulate",
			                       "--thrust-misalignment '%s': degrees, |d| <= 20", arg);
		return 0;
	case O_THROFF:
		if (cli_parse_double(arg, &o->thrust_offset_m) || fabs(o->thrust_offset_m) > OFFSET_MAX_M)
			return cli_usage_error("simulate", "--thrust-offset '%s': metres, |m| <= 1", arg);
		return 0;
	case O_WIND:
		if (parse_list(arg, v, 2, NULL) != 2 || v[0] < 0)
			return cli_usage_error("simulate", "--wind '%s': SPEED,FROM_DEG", arg);
		a->run.wind_speed_mps = v[0];
		a->run.wind_from_deg = v[1];
		return 0;
	case O_TURB:
		n = parse_list(arg, v, 2, NULL);
		if (n < 1 || v[0] < 0 || (n == 2 && !(v[1] > 0)))
			return cli_usage_error("simulate", "--turbulence '%s': SIGMA[,TAU]", arg);
		o->turb_sigma_mps = v[0];
		o->turb_tau_s = n == 2 ? v[1] : TURB_TAU_DEFAULT_S;
		return 0;
	case O_TOL:
		if (cli_parse_double(arg, &a->tol) || !(a->tol > 0) || a->tol >= TOLERANCE_MAX)
			return cli_usage_error("simulate", "--tolerance '%s': 0 < E < 0.01", arg);
		return 0;
	default:
		return 1;
	}
}

/* The options of the run and its outputs; the same return values as flight_option. */
static int run_option(struct sim_args *a, int c, const char *arg)
{
	double v[3];
	long l;
	int n;
	switch (c) {
	case 'o': a->out = arg; return 0;
	case O_FORMAT:
		if (strcmp(arg, "csv") != 0 && strcmp(arg, "imfb") != 0)
			return cli_usage_error("simulate", "--format '%s': csv or imfb", arg);
		a->format = arg;
		return 0;
	case O_TRUTH: a->truth = arg; return 0;
	case O_TRUTH_EVERY:
		if (cli_parse_long(arg, &l) || l < 1)
			return cli_usage_error("simulate", "--truth-every '%s': a count >= 1", arg);
		a->truth_every = l;
		return 0;
	case O_IMPULSE: return add_impulse(a, arg) ? CLI_EXIT_USAGE : 0;
	case O_TO_GROUND: a->run.sim.flags |= IMUFREQ_SIM_NO_APOGEE_STOP; return 0;
	case O_SENSOR: a->sensor = arg; return 0;
	case O_SEED:
		if (cli_parse_long(arg, &l) || l < 0)
			return cli_usage_error("simulate", "--seed '%s': a number >= 0", arg);
		a->run.seed = (unsigned long)l;
		return 0;
	case O_IMU:
		n = parse_list(arg, v, 3, NULL);
		if (n != 1 && n != 3)
			return cli_usage_error("simulate", "--imu-position '%s': X or X,Y,Z (m)", arg);
		a->run.imu_position_m[0] = v[0];
		a->run.imu_position_m[1] = n == 3 ? v[1] : 0;
		a->run.imu_position_m[2] = n == 3 ? v[2] : 0;
		return 0;
	case O_QUIET: a->quiet = 1; return 0;
	case O_EXACT: a->run.sim.flags |= IMUFREQ_SIM_EXACT_OUTPUT; return 0;
	default: return flight_option(a, c, arg);
	}
}

/* Options into a; returns -1 to go on, else the exit status of a usage error. */
static int parse_options(int argc, char **argv, struct sim_args *a)
{
	static const struct option longopts[] = {
		{"output", required_argument, NULL, 'o'},
		{"format", required_argument, NULL, O_FORMAT},
		{"truth", required_argument, NULL, O_TRUTH},
		{"truth-every", required_argument, NULL, O_TRUTH_EVERY},
		{"impulse", required_argument, NULL, O_IMPULSE},
		{"rate", required_argument, NULL, O_RATE},
		{"pad-time", required_argument, NULL, O_PAD},
		{"duration", required_argument, NULL, O_DURATION},
		{"to-ground", no_argument, NULL, O_TO_GROUND},
		{"sensor", required_argument, NULL, O_SENSOR},
		{"seed", required_argument, NULL, O_SEED},
		{"imu-position", required_argument, NULL, O_IMU},
		{"fin-misalignment", required_argument, NULL, O_FINMIS},
		{"fin-cant", required_argument, NULL, O_CANT},
		{"mass-offset", required_argument, NULL, O_MASSOFF},
		{"thrust-misalignment", required_argument, NULL, O_THRMIS},
		{"thrust-offset", required_argument, NULL, O_THROFF},
		{"wind", required_argument, NULL, O_WIND},
		{"turbulence", required_argument, NULL, O_TURB},
		{"tolerance", required_argument, NULL, O_TOL},
		{"quiet", no_argument, NULL, O_QUIET},
		{"exact-output", no_argument, NULL, O_EXACT},
		{NULL, 0, NULL, 0},
	};
	int c;
	while ((c = getopt_long(argc, argv, "o:", longopts, NULL)) != -1) {
		int st = run_option(a, c, optarg);
		if (st == 1)
			return cli_usage_error("simulate", "bad option");
		if (st)
			return st;
	}
	if (optind + 1 != argc)
		return cli_usage_error("simulate", optind >= argc ? "no rocket file given"
		                                                  : "one rocket file only");
	if (!a->out)
		return cli_usage_error("simulate", "no output file (-o FILE)");
	a->rocket = argv[optind];
	const char *files_in[] = {a->rocket, a->sensor}, *files_out[] = {a->out, a->truth};
	if (cli_check_files("simulate", files_in, 2, files_out, 2))
		return CLI_EXIT_USAGE;
	struct imufreq_simulate_run_options *o = &a->run;
	o->rocket_name = a->rocket;
	o->fin_cant_name = "--fin-cant";
	o->fin_cant_rad = rad(a->cant_deg);
	o->sim.fin_misalignment_rad = rad(a->finmis_deg);
	o->sim.thrust_misalignment_rad = rad(a->thrmis_deg);
	o->sim.impulses = a->imp;
	o->sim.n_impulses = a->n_imp;
	o->sim.rtol = o->sim.atol = a->tol;
	return -1;
}

/* The IMU log and, with --truth, the truth CSV: both written, then both committed. */
static int write_outputs(const struct sim_args *a, const struct imufreq_simulate_run_result *res,
                         struct imufreq_error *err)
{
	struct imufreq_outfile *of = NULL, *tf = NULL;
	int rc = cli_output_open(&of, a->out, err);
	if (rc)
		return rc;
	int imfb = a->format ? strcmp(a->format, "imfb") == 0 : ends_with(a->out, ".imfb");
	FILE *fp = imufreq_outfile_stream(of);
	rc = imfb ? imufreq_imfb_write(fp, res->log, err) : imufreq_log_write_csv(fp, res->log, err);
	if (rc) {
		imufreq_error_prefix(err, "%s: ", a->out);
		goto fail;
	}
	if (a->truth) {
		if ((rc = cli_output_open(&tf, a->truth, err)))
			goto fail;
		rc = imufreq_report_truth_csv(imufreq_outfile_stream(tf), res->flight,
		                              (size_t)a->truth_every, err);
		if (rc) {
			imufreq_error_prefix(err, "%s: ", a->truth);
			goto fail;
		}
	}
	rc = cli_output_commit(of, err);
	of = NULL;
	if (rc)
		goto fail;
	return tf ? cli_output_commit(tf, err) : IMUFREQ_OK;
fail:
	cli_output_abort(of);
	cli_output_abort(tf);
	return rc;
}

/* The sensor model: a preset by name, else a sensor JSON file. */
static int load_sensor(const char *name, struct imufreq_sensor_model *m, struct imufreq_error *err)
{
	static const char *const presets[] = {"ideal", "mems-16g", "mems-32g", "tactical"};
	for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
		if (strcmp(name, presets[i]) == 0)
			return imufreq_sensor_preset(m, name, err);
	return imufreq_sensor_load(m, name, err);
}

int cmd_simulate(int argc, char **argv)
{
	struct sim_args a;
	memset(&a, 0, sizeof a);
	a.sensor = "ideal";
	a.truth_every = 1;
	a.tol = TOLERANCE_DEFAULT;
	imufreq_simulate_run_options_init(&a.run);
	int st = parse_options(argc, argv, &a);
	if (st >= 0)
		return st;
	struct imufreq_error err = {0};
	if (load_sensor(a.sensor, &a.run.sensor, &err))
		return cli_fail(&err);
	struct imufreq_rocket *rocket = NULL;
	if (imufreq_aero_rocket_load(&rocket, a.rocket, &err))
		return cli_fail(&err);
	if (!a.quiet) { /* aero: say which tables came from the geometry */
		char note[512];
		imufreq_aero_rocket_describe(rocket, note, sizeof note);
		if (note[0])
			fprintf(stderr, "imufreq: %s: %s\n", a.rocket, note);
	}
	a.run.rocket = rocket;
	struct imufreq_simulate_run_result *res = NULL;
	int status = CLI_EXIT_OK;
	if (imufreq_simulate_run(&a.run, &res, &err) || write_outputs(&a, res, &err))
		status = cli_fail(&err);
	else if (!a.quiet)
		imufreq_report_simulate_summary(strcmp(a.out, "-") == 0 ? stderr : stdout, res);
	imufreq_simulate_run_result_free(res);
	imufreq_rocket_free(rocket);
	return status;
}
