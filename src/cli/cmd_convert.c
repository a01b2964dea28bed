/*
 * imufreq convert IN OUT: read a log in any format imufreq reads and write it as
 * imufreq's CSV or binary (.imfb). CSV -> imfb -> CSV gives every sample back bit for
 * bit (imufreq-log(5)); the output is written whole or not at all.
 */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/logopts.h"
#include "imufreq/imfb.h"
#include "imufreq/log.h"
#include "imufreq/logwrite.h"
#include "imufreq/series.h"

const char cmd_convert_usage[] =
	"usage: imufreq convert [options] IN OUT\n\n"
	"Convert a log to imufreq's CSV or binary format (.imfb). IN may be any log imufreq\n"
	"reads (CSV, .imfb, a foreign binary log with --layout); '-' is stdin or stdout.\n\n"
	"options:\n"
	"  --to FORMAT             csv or imfb (default: OUT's extension; csv for '-')\n"
	"  -h, --help              show this help\n"
	CLI_LOGOPTS_USAGE;

enum out_format { FMT_NONE, FMT_CSV, FMT_IMFB };

static enum out_format format_named(const char *s)
{
	if (strcmp(s, "csv") == 0)
		return FMT_CSV;
	if (strcmp(s, "imfb") == 0)
		return FMT_IMFB;
	return FMT_NONE;
}

static enum out_format format_of_path(const char *path)
{
	if (strcmp(path, "-") == 0)
		return FMT_CSV;
	const char *dot = strrchr(path, '.');
	const char *slash = strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return FMT_NONE;
	if (strcmp(dot, ".csv") == 0 || strcmp(dot, ".CSV") == 0)
		return FMT_CSV;
	if (strcmp(dot, ".imfb") == 0)
		return FMT_IMFB;
	return FMT_NONE;
}

/* Warnings the reader attached (a truncated last block...): the user must see them. */
static void print_warnings(const struct imufreq_series *s)
{
	size_t kept = imufreq_series_warnings_kept(s), all = imufreq_series_warning_count(s);
	for (size_t i = 0; i < kept; i++)
		cli_warning("%s", imufreq_series_warning(s, i));
	if (all > kept)
		cli_warning("%s: %zu more warnings", imufreq_series_source(s), all - kept);
}

int cmd_convert(int argc, char **argv)
{
	static const struct option opts[] = {
		{"to", required_argument, NULL, 't'},
		{"help", no_argument, NULL, 'h'},
		CLI_LOGOPTS_LONG_OPTIONS,
		{NULL, 0, NULL, 0},
	};
	enum out_format fmt = FMT_NONE;
	struct imufreq_log_options lo;
	imufreq_log_options_init(&lo);
	int c;
	while ((c = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
		int h = cli_logopts_handle(&lo, c, optarg, "convert");
		if (h < 0)
			return CLI_EXIT_USAGE;
		if (h > 0)
			continue;
		switch (c) {
		case 't':
			if ((fmt = format_named(optarg)) == FMT_NONE)
				return cli_usage_error("convert", "--to: '%s' is not csv or imfb", optarg);
			break;
		case 'h':
			return cli_print_usage("convert");
		default:
			return cli_usage_error("convert", "bad option");
		}
	}
	if (argc - optind != 2)
		return cli_usage_error("convert", "need IN and OUT (got %d file names)", argc - optind);
	const char *inpath = argv[optind], *outpath = argv[optind + 1];
	if (fmt == FMT_NONE && (fmt = format_of_path(outpath)) == FMT_NONE)
		return cli_usage_error("convert",
		                       "cannot tell the output format from '%s': use --to csv|imfb",
		                       outpath);
	const char *files_in[] = {inpath, lo.layout[0] ? lo.layout : NULL}, *files_out[] = {outpath};
	if (cli_check_files("convert", files_in, 2, files_out, 1))
		return CLI_EXIT_USAGE;

	struct imufreq_error err = {0};
	struct imufreq_series *s = NULL;
	if (imufreq_log_read(inpath, &lo, &s, &err))
		return cli_fail(&err);
	print_warnings(s);

	struct imufreq_outfile *of = NULL;
	if (cli_output_open(&of, outpath, &err)) {
		imufreq_series_free(s);
		return cli_fail(&err);
	}
	FILE *fp = imufreq_outfile_stream(of);
	int rc = fmt == FMT_CSV ? imufreq_log_write_csv(fp, s, &err) : imufreq_imfb_write(fp, s, &err);
	imufreq_series_free(s);
	if (rc) {
		cli_output_abort(of);
		imufreq_error_prefix(&err, "%s: ", outpath);
		return cli_fail(&err);
	}
	if (cli_output_commit(of, &err))
		return cli_fail(&err);
	return CLI_EXIT_OK;
}
