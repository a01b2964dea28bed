/*
 * analyzeopts.h: the analysis options that `imufreq analyze` and `imufreq compare` share
 * (the signal, the STFT, the tracker, the events and the span), parsed once into a struct
 * imufreq_analyze_options, and the number parsers every command's table uses.
 *
 * Use: put CLI_ANALYZEOPTS_LONG_OPTIONS in the command's struct option table (beside
 * CLI_LOGOPTS_LONG_OPTIONS), and pass every option getopt_long returns to
 * cli_analyzeopts_handle() before the command's own switch. Each command documents the
 * options in its own usage text (compare says "as for analyze" where analyze has more).
 */
#ifndef IMUFREQ_CLI_ANALYZEOPTS_H
#define IMUFREQ_CLI_ANALYZEOPTS_H

#include <getopt.h>
#include "imufreq/analyze.h"
#include "imufreq/log.h"

enum {
	CLI_ANOPT_SIGNAL = 0x1800,
	CLI_ANOPT_WINDOW,
	CLI_ANOPT_TRIM_WINDOW,
	CLI_ANOPT_HOP,
	CLI_ANOPT_BAND,
	CLI_ANOPT_MIN_PFR,
	CLI_ANOPT_JUMP_COST,
	CLI_ANOPT_LIFTOFF,
	CLI_ANOPT_BURNOUT,
	CLI_ANOPT_APOGEE,
	CLI_ANOPT_END,
	CLI_ANOPT_LAUNCH_ALT,
	CLI_ANOPT_LAST
};

#define CLI_ANALYZEOPTS_LONG_OPTIONS                                        \
	{"signal", required_argument, NULL, CLI_ANOPT_SIGNAL},                  \
	{"window", required_argument, NULL, CLI_ANOPT_WINDOW},                  \
	{"trim-window", required_argument, NULL, CLI_ANOPT_TRIM_WINDOW},        \
	{"hop", required_argument, NULL, CLI_ANOPT_HOP},                        \
	{"band", required_argument, NULL, CLI_ANOPT_BAND},                      \
	{"min-pfr", required_argument, NULL, CLI_ANOPT_MIN_PFR},                \
	{"jump-cost", required_argument, NULL, CLI_ANOPT_JUMP_COST},            \
	{"liftoff", required_argument, NULL, CLI_ANOPT_LIFTOFF},                \
	{"burnout", required_argument, NULL, CLI_ANOPT_BURNOUT},                \
	{"apogee", required_argument, NULL, CLI_ANOPT_APOGEE},                  \
	{"end", required_argument, NULL, CLI_ANOPT_END},                        \
	{"launch-alt", required_argument, NULL, CLI_ANOPT_LAUNCH_ALT}

/*
 * Handle one option returned by getopt_long. Returns 1 when it was a shared analysis
 * option and was applied to *o, 0 when it is not one, -1 after printing a usage error for
 * cmd (the caller returns CLI_EXIT_USAGE).
 */
int cli_analyzeopts_handle(struct imufreq_analyze_options *o, int opt, const char *arg,
                           const char *cmd);

/*
 * What the log options decide for the analysis too (the gap factor of the preparation):
 * call once after the options are parsed.
 */
void cli_analyzeopts_finish(struct imufreq_analyze_options *o,
                            const struct imufreq_log_options *lo);

/*
 * The option arg of opt as a number >= lo into *out: 0, or CLI_EXIT_USAGE after printing
 * "OPT: 'ARG' is not a number >= LO" for cmd.
 */
int cli_opt_number(const char *cmd, const char *opt, const char *arg, double lo,
                   double *out);
/*
 * The option arg of opt as two numbers A:B: 0, or CLI_EXIT_USAGE after printing what is
 * wrong for cmd.
 */
int cli_opt_pair(const char *cmd, const char *opt, const char *arg, double *a, double *b);

#endif
