/* imufreq simulate: fly a rocket file in 6-DOF and write the IMU log it would record. */
#include <ctype.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "imufreq/aero.h"
#include "cli/commands.h"
#include "imufreq/aero.h"
#include "imufreq/imfb.h"
#include "imufreq/logwrite.h"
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

struct sim_args {
	const char *rocket, *out, *truth, *sensor, *format;
	long truth_every;
	unsigned long seed;
	int have_imu, to_ground, quiet, have_wind, exact;
	double imu[3], wind_speed, wind_from_deg;
	struct imufreq_sim_impulse imp[MAX_IMPULSES];
	size_t n_imp;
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

/*
 * --fin-cant: the rocket's vehicle plus a rolling moment Cl_delta(M) * cant, with
 * Cl_delta from imufreq aero on the rocket's geometry at the Mach numbers of its tables.
 */
#define CANT_N 101 /* Mach 0 to 5 by 0.05 */
struct cant_vehicle {
	struct imufreq_sim_vehicle base;
	double cant_rad;
	double mach[CANT_N], cl_delta[CANT_N];
	gsl_interp *interp;
	gsl_interp_accel *acc;
};

static void cant_aero(void *ctx, double mach, double x_cg_m, struct imufreq_aero_coeffs *out)
{
	struct cant_vehicle *c = ctx;
	c->base.aero(c->base.ctx, mach, x_cg_m, out);
	double m = fmin(fmax(mach, c->mach[0]), c->mach[CANT_N - 1]);
	double cl0 = isnan(out->cl_0) ? 0.0 : out->cl_0;
	out->cl_0 = cl0 + c->cant_rad * gsl_interp_eval(c->interp, c->mach, c->cl_delta, m, c->acc);
}

static void cant_mass(void *ctx, double t, struct imufreq_mass_props *o)
{
	struct cant_vehicle *c = ctx;
	c->base.mass(c->base.ctx, t, o);
}

static double cant_thrust(void *ctx, double t)
{
	struct cant_vehicle *c = ctx;
	return c->base.thrust(c->base.ctx, t);
}

static void cant_atm(void *ctx, double z, struct imufreq_atm *o)
{
	struct cant_vehicle *c = ctx;
	c->base.atmosphere(c->base.ctx, z, o);
}

static int cant_init(struct cant_vehicle *c, const struct imufreq_rocket *r, double cant_rad,
                     struct imufreq_sim_vehicle *v, struct imufreq_error *err)
{
	struct imufreq_aero_geometry *g = malloc(sizeof *g);
	struct imufreq_aero_result *res = malloc(CANT_N * sizeof *res);
	int rc = IMUFREQ_OK;
	if (!g || !res) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "--fin-cant: out of memory");
		goto done;
	}
	if ((rc = imufreq_aero_rocket_geometry(r, g, err))) {
		imufreq_error_prefix(err, "--fin-cant: ");
		goto done;
	}
	struct imufreq_aero_conditions cond;
	imufreq_aero_rocket_conditions(r, &cond);
	for (int i = 0; i < CANT_N; i++)
		c->mach[i] = 0.05 * i;
	if ((rc = imufreq_aero_table(g, c->mach, CANT_N, &cond, res, err))) {
		imufreq_error_prefix(err, "--fin-cant: ");
		goto done;
	}
	for (int i = 0; i < CANT_N; i++) {
		imufreq_aero_rescale(&res[i], v->s_ref_m2, v->l_ref_m);
		c->cl_delta[i] = res[i].cl_delta;
	}
done:
	free(g);
	free(res);
	if (rc)
		return rc;
	c->interp = gsl_interp_alloc(gsl_interp_steffen, CANT_N);
	c->acc = gsl_interp_accel_alloc();
	if (!c->interp || !c->acc)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "--fin-cant: out of memory");
	int st = gsl_interp_init(c->interp, c->mach, c->cl_delta, CANT_N);
	if (st)
		return imufreq_error_set(err, IMUFREQ_ENUMERIC, "--fin-cant: %s", gsl_strerror(st));
	c->base = *v;
	c->cant_rad = cant_rad;
	v->ctx = c;
	v->mass = cant_mass;
	v->thrust = cant_thrust;
	v->aero = cant_aero;
	v->atmosphere = cant_atm;
	return IMUFREQ_OK;
}

static int ends_with(const char *s, const char *suf)
{
	size_t n = strlen(s), m = strlen(suf);
	return n >= m && strcmp(s + n - m, suf) == 0;
}

static double now_s(clockid_t clk)
{
	struct timespec ts;
	clock_gettime(clk, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void print_summary(FILE *fp, const struct imufreq_sim_result *r, double ms, double cpu_ms)
{
	fprintf(fp, "%-14s %10s %10s %10s %7s\n", "event", "t_s", "alt_m", "v_mps", "mach");
	for (size_t i = 0; i < r->n_events; i++) {
		const struct imufreq_sim_event *e = &r->events[i];
		fprintf(fp, "%-14s %10.4f %10.2f %10.2f %7.3f\n", imufreq_sim_event_name(e->type),
		        e->t_s, e->alt_m, e->airspeed_mps, e->mach);
	}
	fprintf(fp, "apogee %.3f m at %.4f s; max Mach %.3f at %.3f s; rail exit at %.2f m/s\n",
	        r->apogee_alt_m, r->apogee_t_s, r->max_mach, r->max_mach_t_s,
	        r->rail_exit_speed_mps);
	fprintf(fp, "integration %.1f ms CPU (%.1f ms wall), %lu RHS evaluations, %lu steps, "
	        "%zu rows\n", cpu_ms, ms, r->rhs_evals, r->steps, r->n);
}

static int write_outputs(const struct sim_args *a, const struct imufreq_sim_result *res,
                         const struct imufreq_series *log)
{
	struct imufreq_error err = {0};
	struct imufreq_outfile *of = NULL, *tf = NULL;
	int rc = cli_output_open(&of, a->out, &err);
	if (rc)
		return cli_fail(&err);
	int imfb = a->format ? strcmp(a->format, "imfb") == 0 : ends_with(a->out, ".imfb");
	if (imfb)
		rc = imufreq_imfb_write(imufreq_outfile_stream(of), log, &err);
	else
		rc = imufreq_log_write_csv(imufreq_outfile_stream(of), log, &err);
	if (rc) {
		cli_output_abort(of);
		imufreq_error_prefix(&err, "%s: ", a->out);
		return cli_fail(&err);
	}
	if (a->truth) {
		rc = cli_output_open(&tf, a->truth, &err);
		if (rc) {
			cli_output_abort(of);
			return cli_fail(&err);
		}
		struct imufreq_sim_result sub = *res;
		struct imufreq_sim_sample *picked = NULL;
		if (a->truth_every > 1) {
			picked = malloc((res->n / (size_t)a->truth_every + 1) * sizeof *picked);
			if (!picked) {
				cli_output_abort(of);
				cli_output_abort(tf);
				cli_error("out of memory");
				return CLI_EXIT_FAILURE;
			}
			sub.n = 0;
			for (size_t i = 0; i < res->n; i += (size_t)a->truth_every)
				picked[sub.n++] = res->s[i];
			sub.s = picked;
		}
		rc = imufreq_sim_write_truth(imufreq_outfile_stream(tf), &sub, &err);
		free(picked);
		if (rc) {
			cli_output_abort(of);
			cli_output_abort(tf);
			imufreq_error_prefix(&err, "%s: ", a->truth);
			return cli_fail(&err);
		}
	}
	rc = cli_output_commit(of, &err);
	if (rc) {
		cli_output_abort(tf);
		return cli_fail(&err);
	}
	if (tf && cli_output_commit(tf, &err))
		return cli_fail(&err);
	return CLI_EXIT_OK;
}

int cmd_simulate(int argc, char **argv)
{
	enum {
		O_FORMAT = 256, O_TRUTH, O_TRUTH_EVERY, O_IMPULSE, O_RATE, O_PAD, O_DURATION,
		O_TO_GROUND, O_SENSOR, O_SEED, O_IMU, O_FINMIS, O_MASSOFF, O_THRMIS, O_THROFF,
		O_WIND, O_TURB, O_TOL, O_QUIET, O_EXACT, O_CANT,
	};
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
	struct sim_args a;
	memset(&a, 0, sizeof a);
	a.sensor = "ideal";
	a.seed = 1;
	a.truth_every = 1;
	struct imufreq_sim_options o;
	imufreq_sim_options_init(&o);
	o.pad_time_s = 3.0;
	double finmis = 0, thrmis = 0, tol = 1e-10, cant = 0;
	int c;
	while ((c = getopt_long(argc, argv, "o:", longopts, NULL)) != -1) {
		double v[3];
		long l;
		int n;
		switch (c) {
		case 'o': a.out = optarg; break;
		case O_FORMAT:
			if (strcmp(optarg, "csv") != 0 && strcmp(optarg, "imfb") != 0)
				return cli_usage_error("simulate", "--format '%s': csv or imfb", optarg);
			a.format = optarg;
			break;
		case O_TRUTH: a.truth = optarg; break;
		case O_TRUTH_EVERY:
			if (cli_parse_long(optarg, &l) || l < 1)
				return cli_usage_error("simulate", "--truth-every '%s': a count >= 1", optarg);
			a.truth_every = l;
			break;
		case O_IMPULSE:
			if (add_impulse(&a, optarg))
				return CLI_EXIT_USAGE;
			break;
		case O_RATE:
			if (cli_parse_double(optarg, &o.rate_hz) || !(o.rate_hz > 0) || o.rate_hz > 1e6)
				return cli_usage_error("simulate", "--rate '%s': 0 < HZ <= 1e6", optarg);
			break;
		case O_PAD:
			if (cli_parse_double(optarg, &o.pad_time_s) || o.pad_time_s < 0 ||
			    o.pad_time_s > 3600)
				return cli_usage_error("simulate", "--pad-time '%s': 0 to 3600 s", optarg);
			break;
		case O_DURATION:
			if (cli_parse_double(optarg, &o.t_max_s) || !(o.t_max_s > 0) || o.t_max_s > 1e5)
				return cli_usage_error("simulate", "--duration '%s': 0 < S <= 1e5", optarg);
			break;
		case O_TO_GROUND: a.to_ground = 1; break;
		case O_SENSOR: a.sensor = optarg; break;
		case O_SEED:
			if (cli_parse_long(optarg, &l) || l < 0)
				return cli_usage_error("simulate", "--seed '%s': a number >= 0", optarg);
			a.seed = (unsigned long)l;
			break;
		case O_IMU:
			n = parse_list(optarg, v, 3, NULL);
			if (n != 1 && n != 3)
				return cli_usage_error("simulate", "--imu-position '%s': X or X,Y,Z (m)",
				                       optarg);
			a.imu[0] = v[0];
			a.imu[1] = n == 3 ? v[1] : 0;
			a.imu[2] = n == 3 ? v[2] : 0;
			a.have_imu = 1;
			break;
		case O_FINMIS:
			if (cli_parse_double(optarg, &finmis) || fabs(finmis) > 20)
				return cli_usage_error("simulate", "--fin-misalignment '%s': degrees, |d| <= 20",
				                       optarg);
			break;
		case O_CANT:
			if (cli_parse_double(optarg, &cant) || fabs(cant) > 10)
				return cli_usage_error("simulate", "--fin-cant '%s': degrees, |d| <= 10", optarg);
			break;
		case O_MASSOFF:
			if (cli_parse_double(optarg, &o.mass_offset_m) || fabs(o.mass_offset_m) > 1)
				return cli_usage_error("simulate", "--mass-offset '%s': metres, |m| <= 1",
				                       optarg);
			break;
		case O_THRMIS:
			if (cli_parse_double(optarg, &thrmis) || fabs(thrmis) > 20)
				return cli_usage_error("simulate",
				                       "--thrust-misalignment '%s': degrees, |d| <= 20", optarg);
			break;
		case O_THROFF:
			if (cli_parse_double(optarg, &o.thrust_offset_m) || fabs(o.thrust_offset_m) > 1)
				return cli_usage_error("simulate", "--thrust-offset '%s': metres, |m| <= 1",
				                       optarg);
			break;
		case O_WIND:
			if (parse_list(optarg, v, 2, NULL) != 2 || v[0] < 0)
				return cli_usage_error("simulate", "--wind '%s': SPEED,FROM_DEG", optarg);
			a.have_wind = 1;
			a.wind_speed = v[0];
			a.wind_from_deg = v[1];
			break;
		case O_TURB:
			n = parse_list(optarg, v, 2, NULL);
			if (n < 1 || v[0] < 0 || (n == 2 && !(v[1] > 0)))
				return cli_usage_error("simulate", "--turbulence '%s': SIGMA[,TAU]", optarg);
			o.turb_sigma_mps = v[0];
			o.turb_tau_s = n == 2 ? v[1] : 1.0;
			break;
		case O_TOL:
			if (cli_parse_double(optarg, &tol) || !(tol > 0) || tol >= 1e-2)
				return cli_usage_error("simulate", "--tolerance '%s': 0 < E < 0.01", optarg);
			break;
		case O_QUIET: a.quiet = 1; break;
		case O_EXACT: a.exact = 1; break;
		default: return cli_usage_error("simulate", "bad option");
		}
	}
	if (optind + 1 != argc)
		return cli_usage_error("simulate", optind >= argc ? "no rocket file given"
		                                                  : "one rocket file only");
	if (!a.out)
		return cli_usage_error("simulate", "no output file (-o FILE)");
	a.rocket = argv[optind];
	const char *files_in[] = {a.rocket, a.sensor}, *files_out[] = {a.out, a.truth};
	if (cli_check_files("simulate", files_in, 2, files_out, 2))
		return CLI_EXIT_USAGE;

	struct imufreq_error err = {0};
	struct imufreq_sensor_model sensor;
	int rc;
	if (strcmp(a.sensor, "ideal") == 0 || strcmp(a.sensor, "mems-16g") == 0 ||
	    strcmp(a.sensor, "mems-32g") == 0 || strcmp(a.sensor, "tactical") == 0)
		rc = imufreq_sensor_preset(&sensor, a.sensor, &err);
	else
		rc = imufreq_sensor_load(&sensor, a.sensor, &err);
	if (rc)
		return cli_fail(&err);

	struct imufreq_rocket *rocket = NULL;
	struct imufreq_sim_result *res = NULL;
	struct cant_vehicle cv;
	memset(&cv, 0, sizeof cv);
	struct imufreq_series *log = NULL;
	int status = CLI_EXIT_FAILURE;
	if (imufreq_rocket_load(&rocket, a.rocket, &err))
		return cli_fail(&err);
	if (!a.quiet) { /* aero: say which tables came from the geometry */
		char note[512];
		imufreq_aero_rocket_describe(rocket, note, sizeof note);
		if (note[0])
			fprintf(stderr, "imufreq: %s: %s\n", a.rocket, note);
	}
	struct imufreq_sim_vehicle veh;
	if (imufreq_sim_vehicle_from_rocket(&veh, rocket, &err) ||
	    (cant != 0 && cant_init(&cv, rocket, cant * M_PI / 180.0, &veh, &err))) {
		imufreq_error_prefix(&err, "%s: ", a.rocket);
		cli_fail(&err);
		goto out;
	}
	if (imufreq_rocket_has(rocket) & IMUFREQ_ROCKET_LAUNCH) {
		struct imufreq_launch_site ls;
		imufreq_rocket_launch(rocket, &ls);
		o.elevation_rad = ls.elevation_rad;
		o.azimuth_rad = ls.azimuth_rad;
		o.rail_length_m = ls.rail_length_m;
		o.site_alt_m = ls.altitude_m;
		memcpy(o.wind_ned_mps, ls.wind_ned_mps, sizeof o.wind_ned_mps);
	}
	if (a.have_wind) {
		/* Wind from FROM_DEG blows toward FROM_DEG + 180. */
		double to = (a.wind_from_deg + 180.0) * M_PI / 180.0;
		o.wind_ned_mps[0] = a.wind_speed * cos(to);
		o.wind_ned_mps[1] = a.wind_speed * sin(to);
		o.wind_ned_mps[2] = 0;
	}
	o.fin_misalignment_rad = finmis * M_PI / 180.0;
	o.thrust_misalignment_rad = thrmis * M_PI / 180.0;
	o.impulses = a.imp;
	o.n_impulses = a.n_imp;
	o.turb_seed = a.seed;
	o.rtol = o.atol = tol;
	if (a.to_ground)
		o.flags |= IMUFREQ_SIM_NO_APOGEE_STOP;
	if (a.exact)
		o.flags |= IMUFREQ_SIM_EXACT_OUTPUT;
	double t0 = now_s(CLOCK_MONOTONIC), c0 = now_s(CLOCK_PROCESS_CPUTIME_ID);
	if (imufreq_sim_run(&veh, &o, &res, &err)) {
		imufreq_error_prefix(&err, "%s: ", a.rocket);
		cli_fail(&err);
		goto out;
	}
	double ms = 1e3 * (now_s(CLOCK_MONOTONIC) - t0);
	double cpu_ms = 1e3 * (now_s(CLOCK_PROCESS_CPUTIME_ID) - c0);
	struct imufreq_imu_mount mount = {a.imu[0], a.imu[1], a.imu[2]};
	if (!a.have_imu) {
		struct imufreq_mass_props mp;
		imufreq_rocket_mass(rocket, 0.0, &mp);
		mount.x_m = mp.x_cg_m;
	}
	if (imufreq_sim_imu(res, &sensor, &mount, a.seed, &log, &err)) {
		cli_fail(&err);
		goto out;
	}
	status = write_outputs(&a, res, log);
	if (status == CLI_EXIT_OK && !a.quiet)
		print_summary(strcmp(a.out, "-") == 0 ? stderr : stdout, res, ms, cpu_ms);
out:
	imufreq_sim_vehicle_release(&veh);
	gsl_interp_free(cv.interp);
	gsl_interp_accel_free(cv.acc);
	imufreq_series_free(log);
	imufreq_sim_result_free(res);
	imufreq_rocket_free(rocket);
	return status;
}
