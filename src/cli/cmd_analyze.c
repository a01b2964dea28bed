/*
 * cmd_analyze.c: `imufreq analyze LOG`: the pitching frequency over a flight, the angles
 * of attack, roll resonance, and the JSON report. The work is imufreq_analyze_run(); this
 * file parses options and writes the outputs.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <gsl/gsl_math.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/logopts.h"
#include "imufreq/analyze.h"
#include "imufreq/log.h"
#include "imufreq/plot.h"
#include "imufreq/report.h"
#include "imufreq/rocket.h"
#include "imufreq/stft.h"

const char cmd_analyze_usage[] =
	"usage: imufreq analyze LOG [options]\n\n"
	"Estimate the angles of attack and sideslip from the IMU log LOG, track the pitching\n"
	"(short-period) frequency through the flight, find roll resonance, and write a JSON\n"
	"report (imufreq-report(5), analyze report). A summary goes to standard output.\n\n"
	"outputs:\n"
	"  -o, --output FILE       the JSON report (- = stdout, the summary to stderr)\n"
	"  --csv FILE              write the frequency track as CSV\n"
	"  --angles FILE           write the estimator's time series (alpha, beta, ...) as CSV\n"
	"  --plot FILE             draw the spectrogram with the ridge, roll rate and events,\n"
	"                          and the frequency with its uncertainty (.png or .svg)\n"
	"  -q, --quiet             no summary\n"
	"  --timing                print stage CPU times to stderr\n"
	"spectral tracking:\n"
	"  --signal S              beta|alpha|gx|gy|gz|ay|az|complex|rates|auto (default\n"
	"                          auto: rates, q + i r in the non-rolling frame)\n"
	"  --trim-window S         complex signals: take a body-frame moving average over S\n"
	"                          out (trim, forced at the roll rate; 0 never; default auto)\n"
	"  --window S              STFT window in seconds, as given (default: auto)\n"
	"  --hop S                 frame step in seconds (default 0.1)\n"
	"  --window-fn NAME        hann|hamming|blackman|blackman-harris|rect|flattop|kaiser\n"
	"  --zero-pad N            FFT length = window x N (default 4)\n"
	"  --band LO:HI            frequency band searched, Hz (default 0.5:30)\n"
	"  --min-cycles N          periods per window a line needs (default 2)\n"
	"  --detrend D             auto|mean|linear|none (default auto)\n"
	"  --min-pfr DB            peak-to-floor ratio for the track (default 10; else low_snr)\n"
	"  --jump-cost C           tracker cost of a frequency jump, dB per Hz (default 20)\n"
	"  --fit-window S          damped fit span after a disturbance (default 2)\n"
	"  --roll-threshold R      mean |p| in rad/s above which frames count as rolling\n"
	"                          (their lines labelled nutation/precession; default 1)\n"
	"  --resonance-tol F       roll rate within F of the pitch frequency (default 0.1)\n"
	"  --rail-length M         rail length for rail exit (default: --rocket's, or rates)\n"
	"  --end T                 end of the analysed span, log time (default apogee)\n"
	"events and estimator:\n"
	"  --liftoff T, --burnout T, --apogee T   give event times (log time, s)\n"
	"  --rate HZ               resample at HZ (default the log's median rate)\n"
	"  --azimuth DEG           launch azimuth (default magnetometer, else assumed 0)\n"
	"  --declination DEG       magnetic declination added to a magnetometer heading\n"
	"  --min-airspeed MPS      angles masked below this airspeed (default 20)\n"
	"  --peak-margin S         peak angles up to apogee minus S (default 25 % of the climb)\n"
	"  --wind SPEED:FROM       constant wind, m/s and direction it blows from, deg\n"
	"  --launch-alt M          pad altitude above sea level (default 0)\n"
	"  --no-baro               do not use pressure or baro altitude\n"
	"  --imu-position X        IMU X m from the nose tip: the accelerometers are moved to\n"
	"                          the CG (lever arm; needs --cg or --rocket)\n"
	"  --cg X                  CG X m from the nose tip (constant)\n"
	"  --rocket FILE           rocket file: x_cg(t), the aerodynamic-zero gain\n"
	"  --no-aero-zero          no bias fit to the lateral force (a trimmed rocket)\n"
	CLI_LOGOPTS_USAGE;

enum {
	OPT_CSV = 0x2000,
	OPT_ANGLES,
	OPT_PLOT,
	OPT_TIMING,
	OPT_SIGNAL,
	OPT_WINDOW,
	OPT_TRIM_WINDOW,
	OPT_HOP,
	OPT_WINDOW_FN,
	OPT_ZERO_PAD,
	OPT_BAND,
	OPT_MIN_PFR,
	OPT_JUMP_COST,
	OPT_FIT_WINDOW,
	OPT_ROLL_THRESHOLD,
	OPT_RES_TOL,
	OPT_RAIL,
	OPT_END,
	OPT_LIFTOFF,
	OPT_BURNOUT,
	OPT_APOGEE,
	OPT_RATE,
	OPT_AZIMUTH,
	OPT_DECLINATION,
	OPT_MIN_AIRSPEED,
	OPT_PEAK_MARGIN,
	OPT_WIND,
	OPT_LAUNCH_ALT,
	OPT_NO_BARO,
	OPT_IMU_POSITION,
	OPT_CG,
	OPT_ROCKET,
	OPT_NO_AERO_ZERO,
	OPT_MIN_CYCLES,
	OPT_DETREND,
};

static int num(const char *opt, const char *arg, double lo, double *out)
{
	double v;
	if (cli_parse_double(arg, &v) || !(v >= lo))
		return cli_usage_error("analyze", "%s: '%s' is not a number >= %g", opt, arg, lo);
	*out = v;
	return 0;
}

static int pair(const char *opt, const char *arg, double *a, double *b)
{
	const char *c = strchr(arg, ':');
	if (!c)
		return cli_usage_error("analyze", "%s: '%s' is not A:B", opt, arg);
	char left[64];
	size_t n = (size_t)(c - arg);
	if (n >= sizeof left)
		return cli_usage_error("analyze", "%s: '%s' is too long", opt, arg);
	memcpy(left, arg, n);
	left[n] = '\0';
	if (cli_parse_double(left, a) || cli_parse_double(c + 1, b))
		return cli_usage_error("analyze", "%s: '%s' is not two numbers A:B", opt, arg);
	return 0;
}

/* The estimator's series over its integrated span, degrees for angles. */
static int write_angles(FILE *fp, const struct imufreq_analysis *a)
{
	const struct imufreq_estimate *e = &a->est;
	const double *t = imufreq_series_time(a->prep.uniform);
	const double r2d = 180.0 / M_PI;
	fputs("time_s,alpha_deg,beta_deg,aoa_total_deg,airspeed_mps,roll_angle_deg,p_rad_s,"
	      "q_rad_s,r_rad_s,vel_n_mps,vel_e_mps,vel_d_mps,alt_m,baro_alt_m\n", fp);
	for (size_t i = e->i0; i < e->i1; i++) {
		const double *v = e->vel_ned + 3 * i;
		fprintf(fp, "%.6f,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n",
		        t[i], e->alpha[i] * r2d, e->beta[i] * r2d, e->aoa_total[i] * r2d,
		        e->airspeed[i], e->phi[i] * r2d, e->p[i], e->q[i], e->r[i], v[0], v[1], v[2],
		        -e->pos_ned[3 * i + 2], e->baro_alt ? e->baro_alt[i] : (double)NAN);
	}
	return ferror(fp) ? -1 : 0;
}

static int write_table(const char *path, int (*fn)(FILE *, const struct imufreq_analysis *),
                       const struct imufreq_analysis *a, struct imufreq_error *err)
{
	struct imufreq_outfile *of = NULL;
	int rc = cli_output_open(&of, path, err);
	if (rc)
		return rc;
	errno = 0;
	if (fn(imufreq_outfile_stream(of), a)) {
		int e = errno; /* the failed write's: say "No space left on device", not just "error" */
		cli_output_abort(of);
		return imufreq_error_set(err, IMUFREQ_EIO, "%s: cannot write: %s", path,
		                         e ? strerror(e) : "write error");
	}
	return cli_output_commit(of, err);
}

static int write_csv(FILE *fp, const struct imufreq_analysis *a)
{
	double tl = a->prep.events[IMUFREQ_EV_LIFTOFF].t_s;
	fputs("t_s,t_from_liftoff_s,mode,freq_hz,omega_rad_s,amplitude,snr_db,crlb_sigma_hz,"
	      "low_snr,p_rad_s,omega_n_rad_s\n", fp);
	for (size_t f = 0; f < a->n_frames; f++)
		for (size_t m = 0; m < a->n_modes; m++) {
			const struct imufreq_analysis_point *tp = &a->track[m][f];
			const char *mode = !a->complex_signal ? "single" : m == 0 ? "positive" : "negative";
			if (tp->valid)
				fprintf(fp, "%.6f,%.6f,%s,%.9g,%.9g,%.9g,%.4g,%.6g,%d,%.9g,%.9g\n", tp->t_s,
				        tp->t_s - tl, mode, tp->freq_hz, 2 * M_PI * tp->freq_hz, tp->amplitude,
				        tp->snr_db, tp->crlb_hz, tp->low_snr, a->p_frame[f], a->omega_n[f]);
			else
				fprintf(fp, "%.6f,%.6f,%s,,,,,,,%.9g,\n", tp->t_s, tp->t_s - tl, mode,
				        a->p_frame[f]);
		}
	return ferror(fp) ? -1 : 0;
}

int cmd_analyze(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"output", required_argument, NULL, 'o'},
		{"quiet", no_argument, NULL, 'q'},
		{"csv", required_argument, NULL, OPT_CSV},
		{"angles", required_argument, NULL, OPT_ANGLES},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"timing", no_argument, NULL, OPT_TIMING},
		{"signal", required_argument, NULL, OPT_SIGNAL},
		{"window", required_argument, NULL, OPT_WINDOW},
		{"trim-window", required_argument, NULL, OPT_TRIM_WINDOW},
		{"hop", required_argument, NULL, OPT_HOP},
		{"window-fn", required_argument, NULL, OPT_WINDOW_FN},
		{"zero-pad", required_argument, NULL, OPT_ZERO_PAD},
		{"band", required_argument, NULL, OPT_BAND},
		{"min-pfr", required_argument, NULL, OPT_MIN_PFR},
		{"jump-cost", required_argument, NULL, OPT_JUMP_COST},
		{"fit-window", required_argument, NULL, OPT_FIT_WINDOW},
		{"roll-threshold", required_argument, NULL, OPT_ROLL_THRESHOLD},
		{"resonance-tol", required_argument, NULL, OPT_RES_TOL},
		{"rail-length", required_argument, NULL, OPT_RAIL},
		{"end", required_argument, NULL, OPT_END},
		{"liftoff", required_argument, NULL, OPT_LIFTOFF},
		{"burnout", required_argument, NULL, OPT_BURNOUT},
		{"apogee", required_argument, NULL, OPT_APOGEE},
		{"rate", required_argument, NULL, OPT_RATE},
		{"azimuth", required_argument, NULL, OPT_AZIMUTH},
		{"declination", required_argument, NULL, OPT_DECLINATION},
		{"min-airspeed", required_argument, NULL, OPT_MIN_AIRSPEED},
		{"peak-margin", required_argument, NULL, OPT_PEAK_MARGIN},
		{"wind", required_argument, NULL, OPT_WIND},
		{"launch-alt", required_argument, NULL, OPT_LAUNCH_ALT},
		{"no-baro", no_argument, NULL, OPT_NO_BARO},
		{"imu-position", required_argument, NULL, OPT_IMU_POSITION},
		{"cg", required_argument, NULL, OPT_CG},
		{"rocket", required_argument, NULL, OPT_ROCKET},
		{"no-aero-zero", no_argument, NULL, OPT_NO_AERO_ZERO},
		{"min-cycles", required_argument, NULL, OPT_MIN_CYCLES},
		{"detrend", required_argument, NULL, OPT_DETREND},
		CLI_LOGOPTS_LONG_OPTIONS,
		{NULL, 0, NULL, 0},
	};
	struct imufreq_log_options lo;
	imufreq_log_options_init(&lo);
	struct imufreq_analyze_options o;
	imufreq_analyze_options_init(&o);
	const char *out_path = NULL, *csv_path = NULL, *angles_path = NULL, *plot_path = NULL;
	const char *rocket_path = NULL;
	int quiet = 0, timing = 0, c;
	while ((c = getopt_long(argc, argv, "o:q", longopts, NULL)) != -1) {
		int h = cli_logopts_handle(&lo, c, optarg, "analyze");
		if (h < 0)
			return CLI_EXIT_USAGE;
		if (h > 0)
			continue;
		switch (c) {
		case 'o': out_path = optarg; break;
		case 'q': quiet = 1; break;
		case OPT_CSV: csv_path = optarg; break;
		case OPT_ANGLES: angles_path = optarg; break;
		case OPT_PLOT: plot_path = optarg; break;
		case OPT_TIMING: timing = 1; break;
		case OPT_SIGNAL: {
			int s = imufreq_signal_from_name(optarg);
			if (s < 0)
				return cli_usage_error("analyze", "--signal: unknown signal '%s'", optarg);
			o.signal = (enum imufreq_signal)s;
			break;
		}
		case OPT_WINDOW_FN: {
			int w = imufreq_window_from_name(optarg);
			if (w < 0)
				return cli_usage_error("analyze", "--window-fn: unknown window '%s'", optarg);
			o.window = w;
			break;
		}
		case OPT_ZERO_PAD: {
			long n;
			if (cli_parse_long(optarg, &n) || n < 1 || n > 64)
				return cli_usage_error("analyze", "--zero-pad: '%s' is not 1 to 64", optarg);
			o.zero_pad = (unsigned)n;
			break;
		}
		case OPT_BAND:
			if (pair("--band", optarg, &o.band_lo_hz, &o.band_hi_hz))
				return CLI_EXIT_USAGE;
			if (!(o.band_lo_hz >= 0 && o.band_hi_hz > o.band_lo_hz))
				return cli_usage_error("analyze", "--band: need 0 <= LO < HI, got '%s'", optarg);
			break;
		case OPT_WIND:
			if (pair("--wind", optarg, &o.est.wind_speed_mps, &o.est.wind_from_deg))
				return CLI_EXIT_USAGE;
			if (!(o.est.wind_speed_mps >= 0))
				return cli_usage_error("analyze", "--wind: negative speed '%s'", optarg);
			break;
		case OPT_NO_BARO: o.est.use_baro = 0; break;
		case OPT_ROCKET: rocket_path = optarg; break;
		case OPT_NO_AERO_ZERO: o.est.aero_zero = 0; break;
		case OPT_MIN_CYCLES:
			if (num("--min-cycles", optarg, 0, &o.min_cycles)) return CLI_EXIT_USAGE;
			break;
		case OPT_DETREND:
			if (strcmp(optarg, "auto") == 0)
				o.detrend = -1;
			else if (strcmp(optarg, "mean") == 0)
				o.detrend = IMUFREQ_DETREND_MEAN;
			else if (strcmp(optarg, "linear") == 0)
				o.detrend = IMUFREQ_DETREND_LINEAR;
			else if (strcmp(optarg, "none") == 0)
				o.detrend = IMUFREQ_DETREND_NONE;
			else
				return cli_usage_error("analyze", "--detrend: '%s' is not auto, mean, "
				                       "linear or none", optarg);
			break;
		case OPT_IMU_POSITION:
			if (num("--imu-position", optarg, -HUGE_VAL, &o.est.imu_x_m)) return CLI_EXIT_USAGE;
			break;
		case OPT_CG:
			if (num("--cg", optarg, -HUGE_VAL, &o.est.cg_x_m)) return CLI_EXIT_USAGE;
			break;
		case OPT_WINDOW:
			if (num("--window", optarg, 1e-6, &o.window_s)) return CLI_EXIT_USAGE;
			o.window_auto = 0;
			break;
		case OPT_TRIM_WINDOW:
			if (num("--trim-window", optarg, 0, &o.trim_window_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_HOP:
			if (num("--hop", optarg, 1e-6, &o.hop_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_MIN_PFR:
			if (num("--min-pfr", optarg, -HUGE_VAL, &o.min_pfr_db)) return CLI_EXIT_USAGE;
			break;
		case OPT_JUMP_COST:
			if (num("--jump-cost", optarg, 0, &o.jump_cost_db_per_hz)) return CLI_EXIT_USAGE;
			break;
		case OPT_FIT_WINDOW:
			if (num("--fit-window", optarg, 1e-3, &o.fit_window_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_ROLL_THRESHOLD:
			if (num("--roll-threshold", optarg, 0, &o.roll_threshold_rad_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_RES_TOL:
			if (num("--resonance-tol", optarg, 1e-9, &o.resonance_tol)) return CLI_EXIT_USAGE;
			break;
		case OPT_RAIL:
			if (num("--rail-length", optarg, 0, &o.rail_length_m)) return CLI_EXIT_USAGE;
			break;
		case OPT_END:
			if (num("--end", optarg, -HUGE_VAL, &o.t_end_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_LIFTOFF:
			if (num("--liftoff", optarg, -HUGE_VAL, &o.prep.liftoff_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_BURNOUT:
			if (num("--burnout", optarg, -HUGE_VAL, &o.prep.burnout_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_APOGEE:
			if (num("--apogee", optarg, -HUGE_VAL, &o.prep.apogee_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_RATE:
			if (num("--rate", optarg, 1e-3, &o.prep.rate_hz)) return CLI_EXIT_USAGE;
			break;
		case OPT_AZIMUTH:
			if (num("--azimuth", optarg, -HUGE_VAL, &o.prep.azimuth_deg)) return CLI_EXIT_USAGE;
			break;
		case OPT_DECLINATION:
			if (num("--declination", optarg, -HUGE_VAL, &o.prep.declination_deg)) return CLI_EXIT_USAGE;
			break;
		case OPT_MIN_AIRSPEED:
			if (num("--min-airspeed", optarg, 0, &o.est.min_airspeed_mps)) return CLI_EXIT_USAGE;
			break;
		case OPT_PEAK_MARGIN:
			if (num("--peak-margin", optarg, 0, &o.est.peak_margin_s)) return CLI_EXIT_USAGE;
			break;
		case OPT_LAUNCH_ALT:
			if (num("--launch-alt", optarg, -HUGE_VAL, &o.est.launch_alt_m)) return CLI_EXIT_USAGE;
			break;
		default:
			return cli_usage_error("analyze", "unknown option");
		}
	}
	if (optind + 1 != argc)
		return cli_usage_error("analyze", optind >= argc ? "no log file given" :
		                       "exactly one log file is analysed");
	const char *path = argv[optind];
	const char *files_in[] = {path, rocket_path, lo.layout[0] ? lo.layout : NULL};
	const char *files_out[] = {out_path, csv_path, angles_path, plot_path};
	if (cli_check_files("analyze", files_in, 3, files_out, 4))
		return CLI_EXIT_USAGE;
	if (plot_path && strcmp(plot_path, "-") != 0) {
		/* Refuse a bad extension before the analysis, not after it. */
		enum imufreq_plot_format fmt;
		struct imufreq_error perr = {0};
		if (imufreq_plot_format_from_path(plot_path, &fmt, &perr))
			return cli_usage_error("analyze", "--plot: %s", perr.msg);
	}
	o.prep.gap_factor = lo.gap_factor;
	o.est.keep_navigation = angles_path != NULL; /* velocity and aoa_total columns */
	o.est.keep_position = angles_path != NULL;   /* the alt_m column */
	o.keep_angles = angles_path != NULL || plot_path != NULL; /* columns, figure */
	if (isfinite(o.est.imu_x_m) && !isfinite(o.est.cg_x_m) && !rocket_path)
		return cli_usage_error("analyze", "--imu-position needs --cg or --rocket");
	if (isfinite(o.est.cg_x_m) && !isfinite(o.est.imu_x_m))
		return cli_usage_error("analyze", "--cg is used only with --imu-position");

	struct imufreq_error err = {0};
	struct imufreq_rocket *rocket = NULL;
	if (rocket_path) {
		if (imufreq_rocket_load(&rocket, rocket_path, &err))
			return cli_fail(&err);
		o.est.rocket = rocket;
	}
	struct imufreq_series *log = NULL;
	struct timespec ts0, ts1;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts0);
	int rc = imufreq_log_read(path, &lo, &log, &err);
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts1);
	double t_read = (double)(ts1.tv_sec - ts0.tv_sec) + 1e-9 * (double)(ts1.tv_nsec - ts0.tv_nsec);
	if (rc) {
		imufreq_rocket_free(rocket);
		return cli_fail(&err);
	}
	/*
	 * From here on, freed memory stays with the process for the next stage: glibc gives
	 * every array of 128 kB and more back to the kernel when it is freed, and the next
	 * stage's array is then fresh pages again, which on the VMs we measured cost 1.3 to
	 * 1.6 ms of CPU per MB to fault in (40 times a write to mapped memory). The stages'
	 * temporaries (the event detector's, the aerodynamic-zero fit's, the disturbance
	 * detector's, the spectral signal, the report's tree) take up the pages the earlier
	 * ones left: 0.1 to 0.3 s of system time less on the one-hour benchmark log
	 * (bench/analyze.sh). Set after the log is read, so that the growing arrays of a log
	 * read from a pipe are still moved by mremap, not copied (peak RSS on the benchmark
	 * read from stdin: 544 MB either way, 586 MB with the setting made before the read).
	 */
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
	mallopt(M_MMAP_THRESHOLD, 1 << 30);
	mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
	struct imufreq_analysis a;
	rc = imufreq_analyze_run(log, &o, &a, &err);
	if (rc) {
		imufreq_series_free(log);
		imufreq_rocket_free(rocket);
		return cli_fail(&err);
	}
	int status = CLI_EXIT_OK;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts0);
	if (out_path) {
		char *text = NULL;
		struct imufreq_outfile *of = NULL;
		rc = imufreq_report_analyze_json(&text, path, log, &o, &a, &err);
		if (!rc)
			rc = cli_output_open(&of, out_path, &err);
		if (!rc) {
			FILE *fp = imufreq_outfile_stream(of);
			size_t len = strlen(text);
			if (fwrite(text, 1, len, fp) != len)
				rc = imufreq_error_set(&err, IMUFREQ_EIO, "writing the report: %s",
				                       strerror(errno));
			if (rc)
				cli_output_abort(of);
			else
				rc = cli_output_commit(of, &err);
		}
		free(text);
		if (rc)
			status = cli_fail(&err);
	}
	if (status == CLI_EXIT_OK && csv_path && write_table(csv_path, write_csv, &a, &err))
		status = cli_fail(&err);
	if (status == CLI_EXIT_OK && angles_path && write_table(angles_path, write_angles, &a, &err))
		status = cli_fail(&err);
	if (status == CLI_EXIT_OK && plot_path) {
		if (imufreq_plot_analysis(&a, &o, plot_path, &err))
			status = cli_fail(&err);
		/* fontconfig's process-wide caches, so that leak checkers see a clean exit */
		imufreq_plot_release_caches();
	}
	if (status == CLI_EXIT_OK && !quiet) {
		FILE *fp = out_path && strcmp(out_path, "-") == 0 ? stderr : stdout;
		imufreq_report_analyze_summary(fp, &a);
	}
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts1);
	double t_out = (double)(ts1.tv_sec - ts0.tv_sec) + 1e-9 * (double)(ts1.tv_nsec - ts0.tv_nsec);
	if (timing) {
		fprintf(stderr, "timing: %-18s %.3f s\n", "read", t_read);
		static const char *names[] = {"prepare", "estimate", "stft", "peaks+track",
		                              "disturbances+fits", "total (library)"};
		for (int k = 0; k < 6; k++)
			fprintf(stderr, "timing: %-18s %.3f s\n", names[k], a.stage_s[k]);
		/* report: the JSON (with the input's SHA-256), tables, plot and summary */
		fprintf(stderr, "timing: %-18s %.3f s\n", "report+outputs", t_out);
	}
	imufreq_analyze_release(&a);
	imufreq_series_free(log);
	imufreq_rocket_free(rocket);
	return status;
}
