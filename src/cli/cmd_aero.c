/*
 * imufreq aero: aerodynamic coefficient tables from the rocket file's geometry section.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "imufreq-config.h"
#include "imufreq/aero.h"
#include "imufreq/atmosphere.h"
#include "imufreq/plot.h"
#include "imufreq/rocket.h"

#define MAX_MACH_POINTS 100000

const char cmd_aero_usage[] =
	"usage: imufreq aero [options] ROCKET.json\n\n"
	"Aerodynamic coefficients of the rocket from the geometry section of its rocket file\n"
	"(imufreq-rocket(5)), over a Mach grid: a CSV table with units in the column names,\n"
	"or JSON in the shape of the rocket file's aero section. Tables in the file's aero\n"
	"section are ignored here (they override geometry only when the file is used).\n\n"
	"options:\n"
	"  -m, --mach A:B:S    Mach numbers A to B in steps of S, or one Mach number\n"
	"                      (default 0:4:0.05)\n"
	"  -o, --output FILE   output file, - for standard output (default -)\n"
	"  -f, --format FMT    csv or json (default: json when FILE ends in .json, else csv)\n"
	"      --cg X          moment reference for cm_q and cm_alphadot, m from the nose tip\n"
	"                      (default: the CG after burnout from the mass section)\n"
	"      --altitude Z    altitude in m for the Reynolds number (default: launch site)\n"
	"      --plot FILE     also draw the coefficients against Mach (.png or .svg); with\n"
	"                      --plot and no --output, no table is written\n"
	"  -h, --help          show this help\n";

static int parse_grid(const char *s, double **out, size_t *n)
{
	double a, b, st;
	char buf[128];
	if (strlen(s) >= sizeof buf)
		return -1;
	memcpy(buf, s, strlen(s) + 1);
	char *c1 = strchr(buf, ':');
	if (!c1) {
		if (cli_parse_double(buf, &a))
			return -1;
		b = a;
		st = 1.0;
	} else {
		*c1 = '\0';
		char *c2 = strchr(c1 + 1, ':');
		if (!c2)
			return -1;
		*c2 = '\0';
		if (cli_parse_double(buf, &a) || cli_parse_double(c1 + 1, &b) ||
		    cli_parse_double(c2 + 1, &st))
			return -1;
	}
	if (!(a >= 0.0 && b >= a && b <= IMUFREQ_AERO_MAX_MACH && st > 0.0))
		return -1;
	double count = floor((b - a) / st + 1e-9) + 1.0;
	if (count > MAX_MACH_POINTS)
		return -1;
	*n = (size_t)count;
	*out = malloc(*n * sizeof **out);
	if (!*out)
		return -1;
	for (size_t i = 0; i < *n; i++)
		(*out)[i] = a + st * (double)i;
	return 0;
}

static void write_csv(FILE *fp, const struct imufreq_aero_result *r, size_t n)
{
	fputs("mach,cn_alpha_per_rad,x_cp_m,cm_q_per_rad,cm_alphadot_per_rad,ca_on,ca_off,"
	      "cl_p_per_rad,cl_0,cl_delta_per_rad,cn_q_per_rad,cn_alphadot_per_rad,"
	      "cn_alpha_body_per_rad,cn_alpha_fins_per_rad,ca_friction,ca_base_off,ca_wave_nose,"
	      "ca_fins_pressure,x_ref_m\n", fp);
	for (size_t i = 0; i < n; i++) {
		const struct imufreq_aero_result *o = &r[i];
		fprintf(fp, "%.6g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,"
		            "%.8g,%.8g,%.8g,%.8g,%.8g\n",
		        o->mach, o->cn_alpha, o->x_cp_m, o->cm_q, o->cm_alphadot, o->ca_on, o->ca_off,
		        o->cl_p, o->cl_0, o->cl_delta, o->cn_q, o->cn_alphadot, o->cn_alpha_body,
		        o->cn_alpha_fins, o->ca_friction, o->ca_base_off, o->ca_wave_nose,
		        o->ca_fins_pressure, o->x_ref_m);
	}
}

/* Six significant digits: the model is not better, and the tables stay readable. */
static double round6(double v)
{
	char b[32];
	snprintf(b, sizeof b, "%.6g", v);
	return strtod(b, NULL);
}

static char *make_json(const struct imufreq_aero_result *r, size_t n, double alt)
{
	static const char *const keys[] = {"cn_alpha", "x_cp_m", "cm_q", "cm_alphadot",
	                                   "ca_on", "ca_off", "cl_p", "cl_0"};
	cJSON *root = cJSON_CreateObject(), *aero = cJSON_AddObjectToObject(root, "aero");
	if (!root || !aero)
		goto fail;
	char note[256];
	snprintf(note, sizeof note,
	         "computed by imufreq aero %s from the geometry; cm_q and cm_alphadot about "
	         "x = %.6g m; Reynolds number at %.6g m altitude", IMUFREQ_VERSION,
	         r[0].x_ref_m, alt);
	if (!cJSON_AddStringToObject(aero, "notes", note))
		goto fail;
	for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
		cJSON *arr = cJSON_AddArrayToObject(aero, keys[k]);
		if (!arr)
			goto fail;
		for (size_t i = 0; i < n; i++) {
			const struct imufreq_aero_result *o = &r[i];
			double v[] = {o->cn_alpha, o->x_cp_m, o->cm_q, o->cm_alphadot,
			              o->ca_on, o->ca_off, o->cl_p, o->cl_0};
			cJSON *pair = cJSON_CreateArray();
			if (!pair)
				goto fail;
			cJSON_AddItemToArray(arr, pair);
			cJSON *x = cJSON_CreateNumber(round6(o->mach)), *y = cJSON_CreateNumber(round6(v[k]));
			if (!x || !y) {
				cJSON_Delete(x);
				cJSON_Delete(y);
				goto fail;
			}
			cJSON_AddItemToArray(pair, x);
			cJSON_AddItemToArray(pair, y);
		}
	}
	char *text = cJSON_PrintUnformatted(root);
	cJSON_Delete(root);
	return text;
fail:
	cJSON_Delete(root);
	return NULL;
}

/* cJSON's unformatted text with one line per coefficient, for readable rocket files. */
static int write_json(FILE *fp, const char *text)
{
	for (const char *p = text; *p; p++) {
		fputc(*p, fp);
		if (p[0] == ']' && p[1] == ']' && p[2] == ',') {
			fputs("],\n ", fp);
			p += 2;
		}
	}
	fputc('\n', fp);
	return ferror(fp) ? -1 : 0;
}

/* The six panels of the paper's Fig. 4: drag, CN_alpha, Cm_alpha, Cl_p and the two
 * dynamic derivatives, against Mach. */
static int draw(const char *path, const char *name, const struct imufreq_aero_result *r,
                size_t n, struct imufreq_error *err)
{
	int rc = IMUFREQ_ENOMEM;
	struct imufreq_plot *p = NULL;
	double *x = malloc(n * sizeof *x), *y = malloc(6 * n * sizeof *y), *y2 = malloc(n * sizeof *y2);
	if (!x || !y || !y2) {
		imufreq_error_set(err, rc, "out of memory");
		goto out;
	}
	for (size_t i = 0; i < n; i++) {
		const struct imufreq_aero_result *o = &r[i];
		x[i] = o->mach;
		y[0 * n + i] = o->ca_off;
		y2[i] = o->ca_on;
		y[1 * n + i] = o->cn_alpha;
		y[2 * n + i] = -o->cn_alpha * (o->x_cp_m - o->x_ref_m) / o->l_ref_m;
		y[3 * n + i] = o->cl_p;
		y[4 * n + i] = o->cn_q + o->cn_alphadot;
		y[5 * n + i] = o->cm_q + o->cm_alphadot;
	}
	char title[256];
	const char *base = strrchr(name, '/');
	snprintf(title, sizeof title, "%s: aerodynamic coefficients (moments about x = %.4g m)",
	         base ? base + 1 : name, r[0].x_ref_m);
	if ((rc = imufreq_plot_alloc(&p, 1000, 1500, title, err)))
		goto out;
	static const char *const ylab[] = {
		"axial force coefficient", "CN_alpha (1/rad)", "Cm_alpha (1/rad)",
		"Cl_p (per p d/2V)", "CN_q + CN_alphadot", "Cm_q + Cm_alphadot"};
	for (size_t k = 0; k < 6; k++) {
		struct imufreq_plot_axes ax;
		imufreq_plot_axes_init(&ax);
		ax.xlabel = k == 5 ? "Mach number" : NULL;
		ax.ylabel = ylab[k];
		ax.legend = k == 0;
		size_t idx;
		if ((rc = imufreq_plot_panel_add(p, &ax, &idx, err)))
			goto out;
		struct imufreq_plot_style st;
		imufreq_plot_style_init(&st, 0x1f77b4, k == 0 ? "power off" : NULL);
		if ((rc = imufreq_plot_series(p, idx, x, y + k * n, n, NULL, NULL, &st, err)))
			goto out;
		if (k == 0) {
			imufreq_plot_style_init(&st, 0xd62728, "power on");
			st.dashed = 1;
			if ((rc = imufreq_plot_series(p, idx, x, y2, n, NULL, NULL, &st, err)))
				goto out;
		}
	}
	rc = imufreq_plot_write(p, path, err);
out:
	imufreq_plot_free(p);
	/* The only figure of the run: drop cairo's and fontconfig's caches so that leak
	 * checkers (the ASan build of cli_aero.sh) see a clean exit. */
	imufreq_plot_release_caches();
	free(x);
	free(y);
	free(y2);
	return rc;
}

int cmd_aero(int argc, char **argv)
{
	enum { OPT_CG = 256, OPT_ALT, OPT_PLOT };
	static const struct option opts[] = {
		{"mach", required_argument, NULL, 'm'},
		{"output", required_argument, NULL, 'o'},
		{"format", required_argument, NULL, 'f'},
		{"cg", required_argument, NULL, OPT_CG},
		{"altitude", required_argument, NULL, OPT_ALT},
		{"plot", required_argument, NULL, OPT_PLOT},
		{"help", no_argument, NULL, 'h'},
		{NULL, 0, NULL, 0},
	};
	const char *grid = "0:4:0.05", *output = NULL, *format = NULL, *plot = NULL;
	double cg = NAN, alt = NAN;
	int ch;
	while ((ch = getopt_long(argc, argv, "m:o:f:h", opts, NULL)) != -1) {
		switch (ch) {
		case 'm': grid = optarg; break;
		case 'o': output = optarg; break;
		case 'f':
			if (strcmp(optarg, "csv") && strcmp(optarg, "json"))
				return cli_usage_error("aero", "--format: '%s' is not csv or json", optarg);
			format = optarg;
			break;
		case OPT_CG:
			if (cli_parse_double(optarg, &cg))
				return cli_usage_error("aero", "--cg: '%s' is not a number", optarg);
			break;
		case OPT_ALT:
			if (cli_parse_double(optarg, &alt) || alt < -5000.0 || alt > 86000.0)
				return cli_usage_error("aero", "--altitude: '%s' is not an altitude "
				                       "from -5000 to 86000 m", optarg);
			break;
		case OPT_PLOT: plot = optarg; break;
		case 'h': return cli_print_usage("aero");
		default: return cli_usage_error("aero", "unknown option");
		}
	}
	if (optind != argc - 1)
		return cli_usage_error("aero", argc - optind < 1 ? "no rocket file given"
		                                                 : "more than one rocket file");
	double *mach = NULL;
	size_t n = 0;
	if (parse_grid(grid, &mach, &n))
		return cli_usage_error("aero", "--mach: '%s' is not A:B:S with 0 <= A <= B <= %g, "
		                       "S > 0 (at most %d points)", grid, IMUFREQ_AERO_MAX_MACH,
		                       MAX_MACH_POINTS);
	const char *files_in[] = {argv[optind]}, *files_out[] = {output, plot};
	if (cli_check_files("aero", files_in, 1, files_out, 2)) {
		free(mach);
		return CLI_EXIT_USAGE;
	}
	int want_table = output != NULL || plot == NULL;
	if (!output)
		output = "-";
	if (!format) {
		size_t l = strlen(output);
		format = l >= 5 && strcmp(output + l - 5, ".json") == 0 ? "json" : "csv";
	}

	int status = CLI_EXIT_FAILURE;
	struct imufreq_error err = {0};
	struct imufreq_rocket *r = NULL;
	struct imufreq_aero_result *res = NULL;
	struct imufreq_outfile *of = NULL;
	char *text = NULL;
	struct imufreq_aero_geometry g;
	if (imufreq_rocket_load(&r, argv[optind], &err)) {
		cli_fail(&err);
		goto out;
	}
	if (imufreq_aero_rocket_geometry(r, &g, &err)) {
		imufreq_error_prefix(&err, "%s: ", argv[optind]);
		cli_fail(&err);
		goto out;
	}
	struct imufreq_aero_conditions c;
	imufreq_aero_rocket_conditions(r, &c);
	if (isfinite(cg))
		c.x_ref_m = cg;
	if (!isfinite(c.x_ref_m)) {
		cli_error("%s: no mass section to take the CG from: give --cg", argv[optind]);
		goto out;
	}
	if (isfinite(alt)) {
		struct imufreq_atm atm;
		imufreq_atmosphere(alt, &atm);
		c.a_mps = atm.a_mps;
		c.nu_m2s = atm.nu_m2s;
	} else {
		struct imufreq_launch_site site;
		imufreq_rocket_launch(r, &site);
		alt = isfinite(site.altitude_m) ? site.altitude_m : 0.0;
	}
	res = malloc(n * sizeof *res);
	if (!res) {
		cli_error("out of memory");
		goto out;
	}
	if (imufreq_aero_table(&g, mach, n, &c, res, &err)) {
		imufreq_error_prefix(&err, "%s: geometry: ", argv[optind]);
		cli_fail(&err);
		goto out;
	}
	struct imufreq_rocket_reference ref;
	imufreq_rocket_reference(r, &ref);
	if (isfinite(ref.s_m2) && ref.s_m2 > 0.0 && isfinite(ref.l_m) && ref.l_m > 0.0)
		for (size_t i = 0; i < n; i++)
			imufreq_aero_rescale(&res[i], ref.s_m2, ref.l_m);
	if (plot && draw(plot, argv[optind], res, n, &err)) {
		imufreq_error_prefix(&err, "%s: ", plot);
		cli_fail(&err);
		goto out;
	}
	if (!want_table) {
		status = CLI_EXIT_OK;
		goto out;
	}
	if (strcmp(format, "json") == 0 && !(text = make_json(res, n, alt))) {
		cli_error("out of memory");
		goto out;
	}
	if (cli_output_open(&of, output, &err)) {
		cli_fail(&err);
		goto out;
	}
	FILE *fp = imufreq_outfile_stream(of);
	if (text)
		write_json(fp, text);
	else
		write_csv(fp, res, n);
	int rc = cli_output_commit(of, &err);
	of = NULL;
	if (rc) {
		cli_fail(&err);
		goto out;
	}
	status = CLI_EXIT_OK;
out:
	if (of)
		cli_output_abort(of);
	cJSON_free(text);
	free(res);
	free(mach);
	imufreq_rocket_free(r);
	if (plot) /* the figure is freed: let leak checkers see a clean exit */
		imufreq_plot_release_caches();
	return status;
}
