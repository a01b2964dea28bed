/*
 * cmd_compare.c: `imufreq compare LOG --rocket ROCKET.json`: the pitching frequency
 * measured in the log (imufreq_analyze_run) against theory along a trajectory
 * (imufreq_theory_along), per flight phase, and the roll-resonance verdict
 * (imufreq/compare.h); JSON report, overlay CSV and the figure (imufreq/plot.h).
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/logopts.h"
#include "imufreq/analyze.h"
#include "imufreq/atmosphere.h"
#include "imufreq/compare.h"
#include "imufreq/log.h"
#include "imufreq/plot.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "imufreq/trajectory.h"

const char cmd_compare_usage[] =
	"usage: imufreq compare LOG --rocket ROCKET.json [options]\n\n"
	"Track the pitching frequency in the IMU log LOG (as imufreq analyze does), compute\n"
	"theory along a trajectory, and compare them frame by frame and per flight phase;\n"
	"compare the roll rate with p_crit and with the measured pitch frequency (roll\n"
	"resonance). Writes a JSON report (imufreq-report(5), compare report), an overlay\n"
	"CSV and a figure; a summary goes to standard output.\n\n"
	"inputs:\n"
	"  --rocket FILE           the rocket file (imufreq-rocket(5)); required\n"
	"  --trajectory SRC        a trajectory file (imufreq, OpenRocket or RocketPy CSV),\n"
	"                          'measured' (estimated from LOG: strapdown with baro aid;\n"
	"                          the default) or 'point-mass' (3-DOF from the rocket file)\n"
	"  --offset S              shift the trajectory by S s after aligning lift-offs\n"
	"  --sim-log FILE          the simulation's own IMU log: its measured frequency is\n"
	"                          compared and drawn too\n"
	"  --site-alt M            launch site altitude for trajectories given above ground\n"
	"                          (default: the rocket file's launch altitude)\n"
	"outputs:\n"
	"  -o, --output FILE       write the JSON report to FILE (- = stdout; summary then\n"
	"                          goes to stderr)\n"
	"  --plot FILE             write the figure (.png or .svg)\n"
	"  --csv FILE              write the per-frame overlay table\n"
	"  -q, --quiet             no summary\n"
	"comparison:\n"
	"  --quantity Q            theory quantity: auto (default: per frame from the line's\n"
	"                          label), or omega, omega_spin, omega_anti, omega_n, ...\n"
	"                          (imufreq(1))\n"
	"  --resonance-band F      'near resonance' is | |p|/ref - 1 | <= F (default 0.1)\n"
	"  --dwell S               near resonance for at least S s is dwelling (default 0.5)\n"
	"  --agree F               report the fraction of frames within F of theory\n"
	"                          (default 0.03)\n"
	"  --keep-transients       count frames whose window holds a disturbance (rail exit,\n"
	"                          burnout, impulse) in the statistics too\n"
	"  --min-cycles C          leave out frames with fewer than C periods in the window\n"
	"                          (default 2; a longer --window reaches lower frequencies)\n"
	"  --min-snr DB            compare only lines at least DB above the frame's noise\n"
	"                          floor (default 10)\n"
	"analysis (as imufreq analyze):\n"
	"  --signal S              beta|alpha|gx|gy|gz|ay|az|complex|rates|auto (default\n"
	"                          auto: rates)\n"
	"  --window S              STFT window length in seconds, used as given (default:\n"
	"                          sized from the signal, as for analyze)\n"
	"  --trim-window S         as for analyze (default auto; 0 keeps the trim)\n"
	"  --hop S                 frame step in seconds (default 0.1)\n"
	"  --band LO:HI            frequency band searched, Hz (default 0.5:30)\n"
	"  --min-pfr DB            peak-to-floor ratio a frame needs to be on the track and\n"
	"                          compared (default 10)\n"
	"  --jump-cost C           tracker cost of a frequency jump, dB per Hz (default 20)\n"
	"  --liftoff T, --burnout T, --apogee T   give event times (log time, s)\n"
	"  --end T                 end of the analysed span, log time (default apogee)\n"
	"  --launch-alt M          pad altitude above sea level (default: the rocket file's)\n"
	CLI_LOGOPTS_USAGE;

enum {
	OPT_ROCKET = 0x2000,
	OPT_TRAJECTORY,
	OPT_OFFSET,
	OPT_SIM_LOG,
	OPT_SITE_ALT,
	OPT_PLOT,
	OPT_CSV,
	OPT_QUANTITY,
	OPT_RES_BAND,
	OPT_DWELL,
	OPT_AGREE,
	OPT_MIN_CYCLES,
	OPT_MIN_SNR,
	OPT_KEEP_TRANSIENTS,
	OPT_SIGNAL,
	OPT_WINDOW,
	OPT_TRIM_WINDOW,
	OPT_HOP,
	OPT_BAND,
	OPT_MIN_PFR,
	OPT_JUMP_COST,
	OPT_LIFTOFF,
	OPT_BURNOUT,
	OPT_APOGEE,
	OPT_END,
	OPT_LAUNCH_ALT,
};

struct opts {
	const char *log, *rocket, *traj, *sim_log, *out, *plot, *csv;
	double offset_s, site_alt_m, agree, min_cycles, min_snr_db;
	int keep_transients;
	int quantity; /* -1 = auto */
	struct imufreq_resonance_params res;
	int quiet;
	struct imufreq_log_options lo;
	struct imufreq_analyze_options ao;
};

static int num(const char *opt, const char *arg, double lo, double *out)
{
	double v;
	if (cli_parse_double(arg, &v) || !(v >= lo))
		return cli_usage_error("compare", "%s: '%s' is not a number >= %g", opt, arg, lo);
	*out = v;
	return 0;
}

static int parse(int argc, char **argv, struct opts *o)
{
	static const struct option longopts[] = {
		{"rocket", required_argument, NULL, OPT_ROCKET},
		{"trajectory", required_argument, NULL, OPT_TRAJECTORY},
		{"offset", required_argument, NULL, OPT_OFFSET},
		{"sim-log", required_argument, NULL, OPT_SIM_LOG},
		{"site-alt", required_argument, NULL, OPT_SITE_ALT},
		{"output", required_argument, NULL, 'o'},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"csv", required_argument, NULL, OPT_CSV},
		{"quiet", no_argument, NULL, 'q'},
		{"quantity", required_argument, NULL, OPT_QUANTITY},
		{"resonance-band", required_argument, NULL, OPT_RES_BAND},
		{"dwell", required_argument, NULL, OPT_DWELL},
		{"agree", required_argument, NULL, OPT_AGREE},
		{"min-cycles", required_argument, NULL, OPT_MIN_CYCLES},
		{"min-snr", required_argument, NULL, OPT_MIN_SNR},
		{"keep-transients", no_argument, NULL, OPT_KEEP_TRANSIENTS},
		{"signal", required_argument, NULL, OPT_SIGNAL},
		{"window", required_argument, NULL, OPT_WINDOW},
		{"trim-window", required_argument, NULL, OPT_TRIM_WINDOW},
		{"hop", required_argument, NULL, OPT_HOP},
		{"band", required_argument, NULL, OPT_BAND},
		{"min-pfr", required_argument, NULL, OPT_MIN_PFR},
		{"jump-cost", required_argument, NULL, OPT_JUMP_COST},
		{"liftoff", required_argument, NULL, OPT_LIFTOFF},
		{"burnout", required_argument, NULL, OPT_BURNOUT},
		{"apogee", required_argument, NULL, OPT_APOGEE},
		{"end", required_argument, NULL, OPT_END},
		{"launch-alt", required_argument, NULL, OPT_LAUNCH_ALT},
		CLI_LOGOPTS_LONG_OPTIONS,
		{NULL, 0, NULL, 0},
	};
	memset(o, 0, sizeof *o);
	o->traj = "measured";
	o->offset_s = NAN;
	o->site_alt_m = NAN;
	o->quantity = -1;
	o->agree = 0.03;
	o->min_cycles = 2;
	o->min_snr_db = 10;
	imufreq_resonance_params_init(&o->res);
	imufreq_log_options_init(&o->lo);
	imufreq_analyze_options_init(&o->ao);
	o->ao.est.keep_position = 1; /* the measured trajectory's height */
	o->ao.keep_angles = 1;       /* and airspeed */
	o->ao.est.launch_alt_m = NAN; /* the rocket file's unless given */
	int c;
	while ((c = getopt_long(argc, argv, "o:q", longopts, NULL)) != -1) {
		int h = cli_logopts_handle(&o->lo, c, optarg, "compare");
		if (h < 0)
			return CLI_EXIT_USAGE;
		if (h > 0)
			continue;
		switch (c) {
		case OPT_ROCKET: o->rocket = optarg; break;
		case OPT_TRAJECTORY: o->traj = optarg; break;
		case OPT_SIM_LOG: o->sim_log = optarg; break;
		case 'o': o->out = optarg; break;
		case OPT_PLOT: {
			enum imufreq_plot_format fmt;
			struct imufreq_error err = {0};
			if (imufreq_plot_format_from_path(optarg, &fmt, &err))
				return cli_usage_error("compare", "--plot: %s", err.msg);
			o->plot = optarg;
			break;
		}
		case OPT_CSV: o->csv = optarg; break;
		case 'q': o->quiet = 1; break;
		case OPT_OFFSET:
			if (num("--offset", optarg, -HUGE_VAL, &o->offset_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_SITE_ALT:
			if (num("--site-alt", optarg, -HUGE_VAL, &o->site_alt_m)) return CLI_EXIT_USAGE;
			break;
		case OPT_QUANTITY:
			if (strcmp(optarg, "auto") == 0) {
				o->quantity = -1;
			} else if ((o->quantity = imufreq_compare_quantity_from_name(optarg)) < 0) {
				return cli_usage_error("compare", "--quantity: unknown quantity '%s'", optarg);
			}
			break;
		case OPT_RES_BAND:
			if (num("--resonance-band", optarg, 1e-9, &o->res.band) || !(o->res.band < 1))
				return cli_usage_error("compare", "--resonance-band: '%s' is not in (0, 1)",
				                       optarg);
			break;
		case OPT_AGREE:
			if (num("--agree", optarg, 1e-9, &o->agree)) return CLI_EXIT_USAGE;
			break;
		case OPT_KEEP_TRANSIENTS: o->keep_transients = 1; break;
		case OPT_MIN_CYCLES:
			if (num("--min-cycles", optarg, 0, &o->min_cycles)) return CLI_EXIT_USAGE;
			break;
		case OPT_MIN_SNR:
			if (num("--min-snr", optarg, -HUGE_VAL, &o->min_snr_db)) return CLI_EXIT_USAGE;
			break;
		case OPT_DWELL:
			if (num("--dwell", optarg, 0, &o->res.dwell_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_SIGNAL: {
			int s = imufreq_signal_from_name(optarg);
			if (s < 0)
				return cli_usage_error("compare", "--signal: unknown signal '%s'", optarg);
			o->ao.signal = (enum imufreq_signal)s;
			break;
		}
		case OPT_WINDOW:
			if (num("--window", optarg, 1e-6, &o->ao.window_s)) return CLI_EXIT_USAGE;
			o->ao.window_auto = 0; /* as given, never changed */
			break;
		case OPT_TRIM_WINDOW:
			if (num("--trim-window", optarg, 0, &o->ao.trim_window_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_HOP:
			if (num("--hop", optarg, 1e-6, &o->ao.hop_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_BAND: {
			const char *colon = strchr(optarg, ':');
			char left[64];
			size_t n = colon ? (size_t)(colon - optarg) : 0;
			if (!colon || n >= sizeof left)
				return cli_usage_error("compare", "--band: '%s' is not LO:HI", optarg);
			memcpy(left, optarg, n);
			left[n] = '\0';
			if (cli_parse_double(left, &o->ao.band_lo_hz) ||
			    cli_parse_double(colon + 1, &o->ao.band_hi_hz) ||
			    !(o->ao.band_lo_hz >= 0 && o->ao.band_hi_hz > o->ao.band_lo_hz))
				return cli_usage_error("compare", "--band: need 0 <= LO < HI, got '%s'",
				                       optarg);
			break;
		}
		case OPT_MIN_PFR:
			if (num("--min-pfr", optarg, -HUGE_VAL, &o->ao.min_pfr_db)) return CLI_EXIT_USAGE;
			break;
		case OPT_JUMP_COST:
			if (num("--jump-cost", optarg, 0, &o->ao.jump_cost_db_per_hz)) return CLI_EXIT_USAGE;
			break;
		case OPT_LIFTOFF:
			if (num("--liftoff", optarg, -HUGE_VAL, &o->ao.prep.liftoff_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_BURNOUT:
			if (num("--burnout", optarg, -HUGE_VAL, &o->ao.prep.burnout_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_APOGEE:
			if (num("--apogee", optarg, -HUGE_VAL, &o->ao.prep.apogee_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_END:
			if (num("--end", optarg, -HUGE_VAL, &o->ao.t_end_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_LAUNCH_ALT:
			if (num("--launch-alt", optarg, -HUGE_VAL, &o->ao.est.launch_alt_m))
				return CLI_EXIT_USAGE;
			break;
		default:
			return cli_usage_error("compare", "unknown option");
		}
	}
	if (optind + 1 != argc)
		return cli_usage_error("compare", optind >= argc ? "no log file given" :
		                       "exactly one log file is compared");
	if (!o->rocket)
		return cli_usage_error("compare", "--rocket is required");
	o->log = argv[optind];
	o->ao.prep.gap_factor = o->lo.gap_factor;
	const char *files_in[] = {o->log, o->rocket, o->traj, o->sim_log,
	                          o->lo.layout[0] ? o->lo.layout : NULL};
	const char *files_out[] = {o->out, o->csv, o->plot};
	return cli_check_files("compare", files_in, 5, files_out, 3);
}

/* Read and analyse one log. */
static int analyse(const char *path, const struct opts *o, struct imufreq_series **log,
                   struct imufreq_analysis *a, struct imufreq_error *err)
{
	int rc = imufreq_log_read(path, &o->lo, log, err);
	if (rc)
		return rc;
	rc = imufreq_analyze_run(*log, &o->ao, a, err);
	if (rc) {
		imufreq_series_free(*log);
		*log = NULL;
		return imufreq_error_prefix(err, "%s: ", path);
	}
	return IMUFREQ_OK;
}

/*
 * The trajectory the log itself gives (`--trajectory measured`): the estimator's
 * airspeed and height above the pad, the USSA76 atmosphere at pad altitude + height, and
 * the gyro roll rate, on the log's time base with ignition taken at lift-off.
 */
static int measured_trajectory(const struct imufreq_analysis *a, double pad_alt_m,
                               struct imufreq_trajectory **out, struct imufreq_error *err)
{
	const struct imufreq_estimate *e = &a->est;
	const double *ut = imufreq_series_time(a->prep.uniform);
	double tl = a->prep.events[IMUFREQ_EV_LIFTOFF].t_s;
	size_t i0 = e->i0, i1 = e->i1;
	/* From lift-off on: the pad rows have no airspeed. */
	while (i0 < i1 && ut[i0] < tl)
		i0++;
	if (i1 <= i0 + 1)
		return imufreq_error_set(err, IMUFREQ_ENODATA,
		                         "compare: the estimator gives no flight to build a "
		                         "measured trajectory from");
	int rc = imufreq_trajectory_alloc(out, i1 - i0, IMUFREQ_TRAJ_COL_P, err);
	if (rc)
		return rc;
	struct imufreq_trajectory *t = *out;
	t->source = IMUFREQ_TRAJ_IMUFREQ;
	t->t_ignition_s = tl;
	for (size_t i = i0; i < i1; i++) {
		size_t k = i - i0;
		double h = -e->pos_ned[3 * i + 2];
		struct imufreq_atm atm;
		imufreq_atmosphere(pad_alt_m + h, &atm);
		double v = e->airspeed[i];
		t->time_s[k] = ut[i];
		t->alt_m[k] = pad_alt_m + h;
		t->v_mps[k] = v;
		t->rho_kgm3[k] = atm.rho_kgm3;
		t->mach[k] = v / atm.a_mps;
		t->qbar_pa[k] = 0.5 * atm.rho_kgm3 * v * v;
		t->p_rad_s[k] = e->p[i];
	}
	imufreq_trajectory_add_event(t, IMUFREQ_EVENT_LIFTOFF, tl, "liftoff");
	snprintf(t->notes, sizeof t->notes,
	         "measured: estimator airspeed and height (%s), USSA76 at pad altitude %.1f m "
	         "+ height, gyro roll rate", e->vertical_aid ? e->vertical_aid : "no aid",
	         pad_alt_m);
	return IMUFREQ_OK;
}

/* Lift-off on a trajectory's time axis. */
static double traj_liftoff(const struct imufreq_trajectory *t)
{
	double v = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_LIFTOFF);
	if (!isfinite(v))
		v = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_IGNITION);
	if (!isfinite(v))
		v = t->t_ignition_s;
	return isfinite(v) ? v : 0.0;
}

/*
 * A trajectory without a roll rate gets the log's (aligned in time), so that the theory
 * modes and p_crit follow the rocket that flew.
 */
static int add_log_roll(struct imufreq_trajectory *t, const struct imufreq_analysis *a,
                        const struct imufreq_compare_alignment *al, struct imufreq_error *err)
{
	if (t->p_rad_s)
		return IMUFREQ_OK;
	const double *ut = imufreq_series_time(a->prep.uniform);
	const struct imufreq_estimate *e = &a->est;
	size_t n = e->i1 - e->i0;
	double *tt = malloc((n ? n : 1) * sizeof *tt), *p = malloc(t->n * sizeof *p);
	double *q = malloc(t->n * sizeof *q);
	if (!tt || !p || !q) {
		free(tt);
		free(p);
		free(q);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	}
	for (size_t i = 0; i < n; i++)
		tt[i] = imufreq_compare_to_traj(al, imufreq_compare_from_log(al, ut[e->i0 + i]));
	for (size_t k = 0; k < t->n; k++)
		q[k] = t->time_s[k];
	int rc = imufreq_compare_resample(tt, e->p + e->i0, n, q, p, t->n, err);
	free(tt);
	free(q);
	if (rc) {
		free(p);
		return rc;
	}
	t->p_rad_s = p;
	return IMUFREQ_OK;
}

static int line_ok(const struct imufreq_analysis_point *tp)
{
	return tp->valid && !tp->low_snr;
}

/* One frame's measured line and the theory quantity it corresponds to. */
struct pick {
	double f_hz, sigma_hz, snr_db;
	int quantity;          /* -1: nothing compared */
	int label;             /* enum imufreq_mode_label */
	const char *why;       /* why nothing is compared, or NULL */
};

static const char roll_line_why[] = "the line sits at the roll rate (a body-fixed trim, "
                                    "forced at p, or the fast mode unresolved from p): not "
                                    "a free mode";

static const char low_snr_why[] = "the line is less than --min-snr above the noise floor";

static void set_pick(struct pick *pk, const struct imufreq_analysis_point *tp, int quantity)
{
	pk->f_hz = fabs(tp->freq_hz);
	pk->sigma_hz = tp->crlb_hz;
	pk->snr_db = tp->snr_db;
	pk->quantity = quantity;
	pk->label = tp->label;
	pk->why = NULL;
}

/*
 * Like with like (refs/theory.md 2.1-2.3), from the label analyze gave the line
 * (imufreq_analyze_label): the non-rolling frame's line turning with the spin is the fast
 * mode (omega_spin), the one against it the slow mode (omega_anti); a line at the roll
 * rate is a forced trim, not compared; a rocket that does not roll has one mode, omega,
 * seen at +-omega (the stronger line is taken). A real body-axis line of a rolling
 * rocket is taken as the fast mode seen from the body, |omega_spin - p|: one real line
 * cannot tell the two apart. An explicit --quantity applies to the spin line of every
 * frame. which: 0 the primary comparison, 1 the other mode of a complex signal.
 */
static void pick_line(const struct opts *o, const struct imufreq_analysis *a, size_t i,
                      int which, struct pick *pk)
{
	memset(pk, 0, sizeof *pk);
	pk->f_hz = pk->sigma_hz = pk->snr_db = NAN;
	pk->quantity = -1;
	pk->label = IMUFREQ_MODE_NONE;
	size_t ms = a->n_modes > 1 && a->p_frame[i] < 0 ? 1 : 0;
	const struct imufreq_analysis_point *tp = &a->track[which ? 1 - ms : ms][i];
	if (which && a->n_modes < 2)
		return;
	if (o->quantity >= 0 && !which) {
		if (line_ok(tp) && tp->snr_db >= o->min_snr_db)
			set_pick(pk, tp, o->quantity);
		else if (line_ok(tp))
			pk->why = low_snr_why;
		return;
	}
	if (a->n_modes > 1 && !which && line_ok(&a->track[1 - ms][i]) &&
	    a->track[1 - ms][i].label == IMUFREQ_MODE_SHORT_PERIOD &&
	    (!line_ok(tp) || a->track[1 - ms][i].snr_db > tp->snr_db))
		tp = &a->track[1 - ms][i]; /* no roll: the stronger of +-omega */
	if (!line_ok(tp))
		return;
	if (!(tp->snr_db >= o->min_snr_db)) {
		pk->label = tp->label;
		pk->why = low_snr_why;
		return;
	}
	switch (tp->label) {
	case IMUFREQ_MODE_SHORT_PERIOD:
		if (!which)
			set_pick(pk, tp, IMUFREQ_Q_OMEGA);
		break;
	case IMUFREQ_MODE_NUTATION:
		set_pick(pk, tp, IMUFREQ_Q_OMEGA_SPIN);
		break;
	case IMUFREQ_MODE_PRECESSION:
		set_pick(pk, tp, IMUFREQ_Q_OMEGA_ANTI);
		break;
	case IMUFREQ_MODE_BODY_LINE:
		set_pick(pk, tp, IMUFREQ_Q_OMEGA_SPIN_BODY);
		break;
	case IMUFREQ_MODE_ROLL_LINE:
		pk->label = tp->label;
		pk->why = roll_line_why;
		break;
	default:
		break;
	}
}

static void measured_freq(const struct opts *o, const struct imufreq_analysis *a, size_t i,
                          double *f, double *s)
{
	struct pick pk;
	pick_line(o, a, i, 0, &pk);
	*f = pk.quantity >= 0 ? pk.f_hz : (double)NAN;
	*s = pk.quantity >= 0 ? pk.sigma_hz : (double)NAN;
}

/* The quantity most frames are compared with (the figure's label, the summary). */
static enum imufreq_compare_quantity pick_quantity(const struct opts *o,
                                                   const struct imufreq_analysis *a)
{
	if (o->quantity >= 0)
		return (enum imufreq_compare_quantity)o->quantity;
	size_t cnt[IMUFREQ_Q_COUNT] = {0};
	for (size_t i = 0; i < a->n_frames; i++) {
		struct pick pk;
		pick_line(o, a, i, 0, &pk);
		if (pk.quantity >= 0)
			cnt[pk.quantity]++;
	}
	int best = a->complex_signal && a->est.mean_abs_roll_rate_rad_s >= o->ao.roll_threshold_rad_s ?
	           IMUFREQ_Q_OMEGA_SPIN : IMUFREQ_Q_OMEGA;
	for (int q = 0; q < IMUFREQ_Q_COUNT; q++)
		if (cnt[q] > cnt[best])
			best = q;
	return (enum imufreq_compare_quantity)best;
}

struct run {
	struct imufreq_series *log, *sim_log;
	struct imufreq_analysis a, sa;
	int have_a, have_sa;
	struct imufreq_rocket *rk;
	struct imufreq_trajectory *traj;
	struct imufreq_theory_point *pts;
	double *buf[40];
	size_t n_buf;
	struct imufreq_compare_result cr, more_cr[2];
	size_t n_more;
	struct imufreq_resonance_result res_pc, res_pitch;
	int have_res_pc, have_res_pitch;
};

static double *alloc_buf(struct run *r, size_t n)
{
	if (r->n_buf >= sizeof r->buf / sizeof r->buf[0])
		return NULL;
	double *b = malloc((n ? n : 1) * sizeof *b);
	if (b)
		r->buf[r->n_buf++] = b;
	return b;
}

static void run_release(struct run *r)
{
	if (r->have_a)
		imufreq_analyze_release(&r->a);
	if (r->have_sa)
		imufreq_analyze_release(&r->sa);
	imufreq_series_free(r->log);
	imufreq_series_free(r->sim_log);
	imufreq_rocket_free(r->rk);
	imufreq_trajectory_free(r->traj);
	free(r->pts);
	for (size_t i = 0; i < r->n_buf; i++)
		free(r->buf[i]);
	imufreq_compare_result_release(&r->cr);
	imufreq_compare_result_release(&r->more_cr[0]);
	imufreq_compare_result_release(&r->more_cr[1]);
	if (r->have_res_pc)
		imufreq_resonance_result_release(&r->res_pc);
	if (r->have_res_pitch)
		imufreq_resonance_result_release(&r->res_pitch);
}

static const char *traj_source_name(int s)
{
	switch (s) {
	case IMUFREQ_TRAJ_IMUFREQ: return "imufreq";
	case IMUFREQ_TRAJ_OPENROCKET: return "OpenRocket";
	case IMUFREQ_TRAJ_ROCKETPY: return "RocketPy";
	case IMUFREQ_TRAJ_POINT_MASS: return "point-mass";
	}
	return "unknown";
}

static void print_stats(FILE *fp, const char *name, const struct imufreq_compare_stats *s)
{
	if (s->n == 0) {
		fprintf(fp, "  %-6s no frames with both a measurement and theory\n", name);
		return;
	}
	fprintf(fp, "  %-6s %3zu frames, %.1f..%.1f s: median %+.1f %%, %.0f %% of frames within "
	        "%.0f %%; mean %+.1f %%, RMS %.1f %%, max %.0f %%", name, s->n, s->t_first,
	        s->t_last, 100 * s->median_rel, 100 * s->frac_within, 100 * s->agree_rel,
	        100 * s->mean_rel, 100 * s->rms_rel, 100 * s->max_abs_rel);
	if (s->n_sigma)
		fprintf(fp, ", RMS %.1f sigma", s->rms_sigmas);
	if (isfinite(s->correlation))
		fprintf(fp, ", r = %.3f", s->correlation);
	fputc('\n', fp);
}

static int write_outputs(const struct opts *o, struct run *r,
                         const struct imufreq_compare_report *rep, const double *t_f,
                         const double *mach_f, const double *pcrit_f, const double *sim_f,
                         const double *snr_f, struct imufreq_error *err)
{
	int rc;
	if (o->out) {
		struct imufreq_outfile *of;
		if ((rc = cli_output_open(&of, o->out, err)))
			return rc;
		if ((rc = imufreq_compare_write_json(imufreq_outfile_stream(of), rep, err))) {
			cli_output_abort(of);
			return rc;
		}
		if ((rc = cli_output_commit(of, err)))
			return rc;
	}
	size_t nf = r->cr.n;
	if (o->csv) {
		double *p_hz = alloc_buf(r, nf), *pc_hz = alloc_buf(r, nf), *snr = alloc_buf(r, nf);
		if (!p_hz || !pc_hz || !snr)
			return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		for (size_t i = 0; i < nf; i++) {
			p_hz[i] = fabs(r->a.p_frame[i]) / (2 * M_PI);
			pc_hz[i] = pcrit_f[i] / (2 * M_PI);
			snr[i] = snr_f[i];
		}
		const char *names[5] = {"snr_db", "mach", "roll_hz", "p_crit_hz", "sim_measured_hz"};
		const double *cols[5] = {snr, mach_f, p_hz, pc_hz, sim_f};
		struct imufreq_outfile *of;
		if ((rc = cli_output_open(&of, o->csv, err)))
			return rc;
		if ((rc = imufreq_compare_write_csv(imufreq_outfile_stream(of), &r->cr, sim_f ? 5 : 4,
		                                    names, cols, err))) {
			cli_output_abort(of);
			return rc;
		}
		if ((rc = cli_output_commit(of, err)))
			return rc;
	}
	if (o->plot) {
		struct imufreq_plot_flight f;
		struct imufreq_plot_store st;
		char title[256];
		const char *lb = strrchr(imufreq_series_source(r->log), '/');
		const char *tb = strrchr(rep->trajectory, '/');
		snprintf(title, sizeof title, "%s: measured vs theory (trajectory: %s)",
		         lb ? lb + 1 : imufreq_series_source(r->log), tb ? tb + 1 : rep->trajectory);
		if ((rc = imufreq_plot_from_analysis(&f, &st, &r->a, &o->ao, title, err)))
			return rc;
		double *th = alloc_buf(r, nf);
		if (!th) {
			imufreq_plot_store_release(&st);
			return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		}
		double *mf = alloc_buf(r, nf), *ms = alloc_buf(r, nf);
		if (!mf || !ms) {
			imufreq_plot_store_release(&st);
			return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
		}
		/* The measured curve is the compared line of each frame (not every ridge). */
		for (size_t i = 0; i < nf; i++) {
			th[i] = r->cr.frames[i].theory;
			mf[i] = r->cr.frames[i].measured;
			ms[i] = r->cr.frames[i].sigma;
		}
		(void)t_f;
		f.freq_hz = mf;
		f.sigma_hz = ms;
		f.theory_hz = th;
		char tl[96];
		snprintf(tl, sizeof tl, "theory %s/2pi%s", imufreq_compare_quantity_name(rep->quantity),
		         rep->quantity_per_frame ? " (per frame)" : "");
		f.theory_label = tl;
		f.mach = mach_f;
		f.pcrit_rad_s = pcrit_f;
		f.sim_freq_hz = sim_f;
		/* Built in memory, then written through cli_output (SIGINT removes the temp). */
		struct imufreq_plot *fig = NULL;
		enum imufreq_plot_format fmt;
		struct imufreq_outfile *of = NULL;
		rc = imufreq_plot_format_from_path(o->plot, &fmt, err);
		if (!rc)
			rc = imufreq_plot_flight(&fig, &f, err);
		imufreq_plot_store_release(&st);
		if (!rc)
			rc = cli_output_open(&of, o->plot, err);
		if (!rc) {
			rc = imufreq_plot_write_stream(fig, imufreq_outfile_stream(of), fmt, err);
			if (rc)
				cli_output_abort(of);
			else
				rc = cli_output_commit(of, err);
		}
		imufreq_plot_free(fig);
		if (rc)
			return rc;
	}
	return IMUFREQ_OK;
}

int cmd_compare(int argc, char **argv)
{
	struct opts o;
	int rc = parse(argc, argv, &o);
	if (rc)
		return rc;
	struct imufreq_error err = {0};
	struct run r;
	memset(&r, 0, sizeof r);
	int status = CLI_EXIT_FAILURE;

	if ((rc = imufreq_rocket_load(&r.rk, o.rocket, &err)))
		goto fail;
	struct imufreq_launch_site site;
	imufreq_rocket_launch(r.rk, &site);
	if (!isfinite(o.ao.est.launch_alt_m))
		o.ao.est.launch_alt_m = site.altitude_m;
	if (!isfinite(o.site_alt_m))
		o.site_alt_m = site.altitude_m;
	if ((rc = analyse(o.log, &o, &r.log, &r.a, &err)))
		goto fail;
	r.have_a = 1;
	double t_lift_log = r.a.prep.events[IMUFREQ_EV_LIFTOFF].t_s;
	if (r.a.n_frames == 0) {
		imufreq_error_set(&err, IMUFREQ_ENODATA, "%s: no STFT frames to compare (%s)", o.log,
		                  r.a.n_warnings ? r.a.warnings[0] : "too short");
		goto fail;
	}
	/* The trajectory and its alignment. */
	if (strcmp(o.traj, "measured") == 0) {
		rc = measured_trajectory(&r.a, o.ao.est.launch_alt_m, &r.traj, &err);
	} else if (strcmp(o.traj, "point-mass") == 0) {
		struct imufreq_point_mass_options pmo;
		imufreq_point_mass_options_init(&pmo);
		rc = imufreq_trajectory_point_mass(&r.traj, r.rk, &pmo, &err);
	} else {
		rc = imufreq_trajectory_read(&r.traj, o.traj, o.site_alt_m, &err);
	}
	if (rc)
		goto fail;
	struct imufreq_compare_report rep;
	memset(&rep, 0, sizeof rep);
	if ((rc = imufreq_compare_align(t_lift_log, traj_liftoff(r.traj), o.offset_s, &rep.align,
	                                &err)))
		goto fail;
	if ((rc = add_log_roll(r.traj, &r.a, &rep.align, &err)))
		goto fail;
	struct imufreq_theory_options to;
	imufreq_theory_options_init(&to);
	if ((rc = imufreq_theory_along(r.rk, r.traj, &to, &r.pts, &err)))
		goto fail;
	rep.quantity = pick_quantity(&o, &r.a);

	/* Theory (every quantity), p_crit and Mach on the measured frames. */
	size_t nt = r.traj->n, nf = r.a.n_frames;
	double *th_t = alloc_buf(&r, nt), *pc_t = alloc_buf(&r, nt);
	double *t_f = alloc_buf(&r, nf), *tq = alloc_buf(&r, nf), *me = alloc_buf(&r, nf);
	double *sg = alloc_buf(&r, nf), *th_f = alloc_buf(&r, nf), *pc_f = alloc_buf(&r, nf);
	double *mach_f = alloc_buf(&r, nf), *p_f = alloc_buf(&r, nf), *wp_f = alloc_buf(&r, nf);
	double *snr_f = alloc_buf(&r, nf);
	double *th_q = nf <= SIZE_MAX / IMUFREQ_Q_COUNT ? alloc_buf(&r, nf * IMUFREQ_Q_COUNT) : NULL;
	struct pick *pk = malloc((nf ? nf : 1) * sizeof *pk);
	unsigned char *use = malloc(nf ? nf : 1);
	if (!th_t || !pc_t || !t_f || !tq || !me || !sg || !th_f || !pc_f || !mach_f || !p_f ||
	    !wp_f || !snr_f || !th_q || !pk || !use) {
		free(pk);
		free(use);
		imufreq_error_set(&err, IMUFREQ_ENOMEM, "out of memory");
		goto fail;
	}
	for (size_t i = 0; i < nf; i++) {
		t_f[i] = imufreq_compare_from_log(&rep.align, r.a.track[0][i].t_s);
		tq[i] = imufreq_compare_to_traj(&rep.align, t_f[i]);
		p_f[i] = r.a.p_frame[i];
	}
	for (int q = 0; q < IMUFREQ_Q_COUNT && !rc; q++) {
		for (size_t k = 0; k < nt; k++)
			th_t[k] = imufreq_compare_theory_value(&r.pts[k].sp,
			                                       (enum imufreq_compare_quantity)q) /
			          (2 * M_PI);
		rc = imufreq_compare_resample(r.traj->time_s, th_t, nt, tq, th_q + (size_t)q * nf,
		                              nf, &err);
	}
	for (size_t k = 0; k < nt && !rc; k++)
		pc_t[k] = r.pts[k].sp.p_crit;
	if (rc || (rc = imufreq_compare_resample(r.traj->time_s, pc_t, nt, tq, pc_f, nf, &err)) ||
	    (rc = imufreq_compare_resample(r.traj->time_s, r.traj->mach, nt, tq, mach_f, nf,
	                                   &err))) {
		free(pk);
		free(use);
		goto fail;
	}

	/* Phases on the log's events, relative to lift-off. */
	double t_burn = r.a.prep.events[IMUFREQ_EV_BURNOUT].t_s - t_lift_log;
	if (!isfinite(t_burn))
		t_burn = imufreq_rocket_burn_time(r.rk);
	double t_end = r.a.prep.events[IMUFREQ_EV_APOGEE].t_s - t_lift_log;
	if (!isfinite(t_end) && isfinite(r.a.est.apogee_t_s))
		t_end = r.a.est.apogee_t_s - t_lift_log;
	double win_s = (double)r.a.window_len / r.a.prep.rate_hz;
	size_t n_transient = 0, n_few = 0, n_roll_line = 0;
	/*
	 * which = 0: the primary comparison (the spin line, or omega); 1: the other mode of a
	 * rolling rocket's complex signal; 2: omega_n from the two modes.
	 */
	int n_cmp = r.a.complex_signal && o.quantity < 0 ? 3 : 1;
	for (int which = 0; which < n_cmp && !rc; which++) {
		size_t n_val = 0;
		for (size_t i = 0; i < nf; i++) {
			if (which < 2) {
				pick_line(&o, &r.a, i, which, &pk[i]);
			} else {
				struct pick a1, a2;
				pick_line(&o, &r.a, i, 0, &a1);
				pick_line(&o, &r.a, i, 1, &a2);
				memset(&pk[i], 0, sizeof pk[i]);
				pk[i].quantity = -1;
				pk[i].f_hz = pk[i].sigma_hz = pk[i].snr_db = NAN;
				if (a1.quantity == IMUFREQ_Q_OMEGA_SPIN && a2.quantity == IMUFREQ_Q_OMEGA_ANTI &&
				    isfinite(r.a.omega_n[i])) {
					pk[i].quantity = IMUFREQ_Q_OMEGA_N;
					pk[i].f_hz = r.a.omega_n[i] / (2 * M_PI);
					pk[i].sigma_hz = r.a.sigma_omega_n[i] / (2 * M_PI);
					pk[i].snr_db = fmin(a1.snr_db, a2.snr_db);
				}
			}
			me[i] = pk[i].quantity >= 0 ? pk[i].f_hz : (double)NAN;
			sg[i] = pk[i].quantity >= 0 ? pk[i].sigma_hz : (double)NAN;
			/* A frame with nothing compared still shows the main quantity's theory
			 * (figure, CSV), for the primary comparison. */
			th_f[i] = pk[i].quantity >= 0 ? th_q[(size_t)pk[i].quantity * nf + i] :
			          !which ? th_q[(size_t)rep.quantity * nf + i] : (double)NAN;
			n_val += pk[i].quantity >= 0;
			if (!which) {
				wp_f[i] = isfinite(me[i]) ? 2 * M_PI * me[i] : (double)NAN;
				snr_f[i] = pk[i].snr_db;
				n_roll_line += pk[i].label == IMUFREQ_MODE_ROLL_LINE;
			}
			/*
			 * Frames whose window holds a detected disturbance (rail exit, burnout, an
			 * impulse) see a forced response, not the free short-period oscillation
			 * theory describes: left out of the statistics unless --keep-transients.
			 * And frames with fewer than --min-cycles periods in the window: there the
			 * peak estimate is pulled by the tone's negative-frequency image (its Hann
			 * main lobe reaches 2/W from the peak; imufreq/peak.h), so low frequencies
			 * need a longer window.
			 */
			use[i] = 1;
			for (size_t k = 0; k < r.a.n_dist && !o.keep_transients; k++)
				if (fabs(r.a.dist[k].t_s - r.a.track[0][i].t_s) <= 0.5 * win_s)
					use[i] = 0;
			if (!which)
				n_transient += !use[i];
			if (use[i] && isfinite(me[i]) && me[i] * win_s < o.min_cycles) {
				use[i] = 0;
				n_few += !which;
			}
		}
		if (which && !n_val)
			break; /* the rocket never rolled: no second mode, no omega_n */
		struct imufreq_compare_result *res = which ? &r.more_cr[which - 1] : &r.cr;
		rc = imufreq_compare_frames(t_f, me, sg, th_f, use, nf, isfinite(t_burn) ? t_burn : 0,
		                            t_end, o.agree, res, &err);
		if (rc)
			break;
		if (which)
			r.n_more = (size_t)which;
		for (size_t i = 0; i < nf; i++) {
			res->frames[i].quantity = pk[i].quantity;
			res->frames[i].mode = imufreq_mode_label_name((enum imufreq_mode_label)pk[i].label);
			res->frames[i].why_not = pk[i].why;
		}
	}
	if (!rc) {
		/* The primary's per-frame values again, for the resonance and the plot. */
		for (size_t i = 0; i < nf; i++) {
			me[i] = r.cr.frames[i].measured;
			sg[i] = r.cr.frames[i].sigma;
		}
	}
	free(pk);
	free(use);
	if (rc)
		goto fail;
	if ((rc = imufreq_compare_resonance(t_f, p_f, pc_f, nf, &o.res, &r.res_pc, &err)))
		goto fail;
	r.have_res_pc = 1;
	if ((rc = imufreq_compare_resonance(t_f, p_f, wp_f, nf, &o.res, &r.res_pitch, &err)))
		goto fail;
	r.have_res_pitch = 1;

	/* The simulation's own measured frequency, on the same time since lift-off. */
	double *sim_f = NULL;
	if (o.sim_log) {
		if ((rc = analyse(o.sim_log, &o, &r.sim_log, &r.sa, &err)))
			goto fail;
		r.have_sa = 1;
		double stl = r.sa.prep.events[IMUFREQ_EV_LIFTOFF].t_s;
		size_t ns = r.sa.n_frames;
		double *st = alloc_buf(&r, ns), *sf = alloc_buf(&r, ns);
		sim_f = alloc_buf(&r, nf);
		if (!st || !sf || !sim_f) {
			imufreq_error_set(&err, IMUFREQ_ENOMEM, "out of memory");
			goto fail;
		}
		for (size_t i = 0; i < ns; i++) {
			double s2;
			st[i] = r.sa.track[0][i].t_s - stl;
			measured_freq(&o, &r.sa, i, &sf[i], &s2);
		}
		if (ns < 2 || imufreq_compare_resample(st, sf, ns, t_f, sim_f, nf, &err))
			for (size_t i = 0; i < nf; i++)
				sim_f[i] = NAN;
	}

	rep.log = o.log;
	rep.rocket = o.rocket;
	rep.trajectory = o.traj;
	rep.burnout_s = t_burn;
	rep.end_s = t_end;
	rep.end_event = isfinite(t_end) ? "apogee" : NULL;
	rep.signal = imufreq_signal_name(r.a.signal);
	rep.frame = r.a.complex_signal ? "non-rolling" : "body";
	rep.freq = &r.cr;
	rep.quantity_per_frame = o.quantity < 0;
	char compared[640];
	if (o.quantity >= 0)
		snprintf(compared, sizeof compared, "every frame: the %s line vs %s (--quantity)",
		         r.a.complex_signal ? "non-rolling-frame line turning with the spin" :
		         "body-frame", imufreq_compare_quantity_name(rep.quantity));
	else if (r.a.complex_signal)
		snprintf(compared, sizeof compared,
		         "per frame, from the measured line's label (non-rolling frame): the line "
		         "turning with the spin (nutation) vs omega_spin; the line against it "
		         "(precession) vs omega_anti and sqrt(-omega_1 omega_2) vs omega_n in "
		         "more_comparisons; a line within %.3g Hz of the roll rate (a body-fixed "
		         "trim, forced at p) is not compared (%zu frames); frames with |p| <= %.3g "
		         "rad/s: the stronger of the +-omega lines vs omega",
		         0.5 / o.ao.window_s, n_roll_line, o.ao.roll_threshold_rad_s);
	else
		snprintf(compared, sizeof compared,
		         "per frame (body frame): frames with |p| <= %.3g rad/s: the line vs omega; "
		         "rolling frames: the line taken as the fast mode seen from the body, "
		         "|omega_spin - p| (one real line cannot tell the two modes apart; "
		         "--signal complex or rates can)", o.ao.roll_threshold_rad_s);
	rep.compared = compared;
	struct imufreq_compare_more more[2] = {
		{"precession", "the non-rolling-frame line turning against the spin",
		 IMUFREQ_Q_OMEGA_ANTI, &r.more_cr[0]},
		{"omega_n", "sqrt(-omega_1 omega_2) from the two lines, independent of theory",
		 IMUFREQ_Q_OMEGA_N, &r.more_cr[1]},
	};
	rep.n_more = r.n_more;
	rep.more = more;
	char why[256];
	snprintf(why, sizeof why,
	         "%zu frames whose window holds a detected disturbance (forced response)%s; %zu "
	         "with fewer than %g periods in the %.3g s window", n_transient,
	         o.keep_transients ? ": kept (--keep-transients)" : "", n_few, o.min_cycles, win_s);
	rep.n_excluded = (o.keep_transients ? 0 : n_transient) + n_few;
	rep.excluded_reason = why;
	rep.res_params = o.res;
	rep.res_pcrit = &r.res_pc;
	rep.res_pitch = &r.res_pitch;
	rep.with_frames = 1;
	if ((rc = write_outputs(&o, &r, &rep, t_f, mach_f, pc_f, sim_f, snr_f, &err)))
		goto fail;
	if (!o.quiet) {
		FILE *fp = o.out && strcmp(o.out, "-") == 0 ? stderr : stdout;
		fprintf(fp, "compare: %s against %s (%s trajectory, %zu points)\n", o.log, o.traj,
		        traj_source_name(r.traj->source), r.traj->n);
		fprintf(fp, "  measured %s (%s frame) vs theory %s%s: %s\n", rep.signal, rep.frame,
		        imufreq_compare_quantity_name(rep.quantity),
		        rep.quantity_per_frame ? " (most frames; chosen per frame)" : "",
		        imufreq_compare_quantity_text(rep.quantity));
		if (n_roll_line)
			fprintf(fp, "  %zu frames whose line sits at the roll rate (trim): not compared\n",
			        n_roll_line);
		fprintf(fp, "  lift-off: log %.3f s, trajectory %.3f s, offset %.3f s (%s)\n",
		        rep.align.log_liftoff_s, rep.align.traj_liftoff_s, rep.align.offset_s,
		        rep.align.explicit_offset ? "--offset" : "none given");
		if (rep.n_excluded)
			fprintf(fp, "  not in the statistics: %s\n", why);
		print_stats(fp, "boost", &r.cr.phase[IMUFREQ_COMPARE_PHASE_BOOST]);
		print_stats(fp, "coast", &r.cr.phase[IMUFREQ_COMPARE_PHASE_COAST]);
		print_stats(fp, "flight", &r.cr.all);
		for (size_t k = 0; k < r.n_more; k++) {
			fprintf(fp, "  %s vs theory %s:\n", more[k].name,
			        imufreq_compare_quantity_name(more[k].quantity));
			print_stats(fp, "boost", &r.more_cr[k].phase[IMUFREQ_COMPARE_PHASE_BOOST]);
			print_stats(fp, "coast", &r.more_cr[k].phase[IMUFREQ_COMPARE_PHASE_COAST]);
		}
		fprintf(fp, "  roll rate vs p_crit: %s\n", r.res_pc.verdict_text);
		fprintf(fp, "  roll rate vs measured pitch frequency: %s\n",
		        r.res_pitch.verdict_text);
	}
	status = CLI_EXIT_OK;
	run_release(&r);
	imufreq_plot_release_caches();
	return status;
fail:
	run_release(&r);
	imufreq_plot_release_caches();
	return cli_fail(&err);
}
