/*
 * cli.h: what the imufreq command-line tool shares between its subcommands.
 *
 * Adding a subcommand is one row in commands.c and one file src/cli/cmd_<verb>.c that
 * defines `int cmd_<verb>(int argc, char **argv)` and `const char cmd_<verb>_usage[]`.
 * argv[0] is the subcommand's name; parse options with getopt_long (main() has not
 * touched optind). Return CLI_EXIT_OK, CLI_EXIT_FAILURE or CLI_EXIT_USAGE.
 */
#ifndef IMUFREQ_CLI_H
#define IMUFREQ_CLI_H

#include <stdio.h>
#include "imufreq/error.h"
#include "imufreq/outfile.h"

enum {
	CLI_EXIT_OK = 0,
	CLI_EXIT_FAILURE = 1, /* bad data, I/O */
	CLI_EXIT_USAGE = 2,   /* bad command line */
};

struct cli_command {
	const char *name;
	int (*run)(int argc, char **argv);
	const char *summary; /* one line for `imufreq --help` */
	const char *usage;   /* full text for `imufreq <command> --help` */
};

extern const struct cli_command cli_commands[];
extern const size_t cli_command_count;
const struct cli_command *cli_find_command(const char *name);

/*
 * fprintf, with the text escaped by imufreq_text_escape (terminal controls as \xHH):
 * for anything printed that quotes an input. cli_error, cli_warning and cli_usage_error
 * print through it.
 */
void cli_print_escaped(FILE *fp, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;
/* "imufreq: error: <msg>" on stderr. */
void cli_error(const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 1, 2)))
#endif
	;
/* "imufreq: warning: <msg>" on stderr. */
void cli_warning(const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 1, 2)))
#endif
	;
/* Print the library error (err->msg, or the status text) and return CLI_EXIT_FAILURE. */
int cli_fail(const struct imufreq_error *err);
/*
 * A usage error in subcommand cmd: prints the message and a hint to stderr, returns
 * CLI_EXIT_USAGE.
 */
int cli_usage_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;
/* Print cmd's usage to stdout and return CLI_EXIT_OK (for --help). */
int cli_print_usage(const char *cmd);

/* Whole-string number parsing: 0 on success, -1 when s is not a finite number. */
int cli_parse_double(const char *s, double *out);
int cli_parse_long(const char *s, long *out);

/*
 * Output files, all written or none. cli_output_open() opens through imufreq_outfile and
 * registers the temporary file so that a fatal signal (SIGINT, SIGTERM, SIGHUP, SIGQUIT,
 * SIGPIPE, SIGUSR1, SIGUSR2) removes it. cli_output_commit() finishes the file (written,
 * flushed, synced; a write error is returned and the temporary removed) but renames
 * nothing: main() calls cli_outputs_finish() with the command's status, which renames
 * every finished output into place when the command succeeded and removes them all when
 * it failed, so a run that fails after writing some outputs changes none. At most 16
 * outputs per run. Outputs written directly (stdout, devices, FIFOs) are not deferred.
 */
int cli_output_open(struct imufreq_outfile **of, const char *path, struct imufreq_error *err);
int cli_output_commit(struct imufreq_outfile *of, struct imufreq_error *err);
void cli_output_abort(struct imufreq_outfile *of);
/* Rename or remove every registered output (see above); returns the run's exit status. */
int cli_outputs_finish(int status);
/*
 * A usage error (returns CLI_EXIT_USAGE, message printed) when an output is the same file
 * as an input or as another output: the same path, or the same device and inode (hard
 * and symbolic links included), or, for files still to be created, the same directory
 * and name. NULL entries are skipped; "-", devices and FIFOs are never compared. Call it
 * once the options are parsed, with every file the command reads and writes.
 */
int cli_check_files(const char *cmd, const char *const *in, size_t n_in,
                    const char *const *out, size_t n_out);
void cli_install_signal_handlers(void);
/*
 * GSL's error handler for the CLI: like gsl_set_error_handler_off() (callers check every
 * status), except that GSL_ENOMEM removes the temporary outputs, prints
 * "imufreq: error: out of memory" and exits with status 1. GSL 2.7 allocates workspaces
 * inside routines such as gsl_linalg_SV_decomp and gsl_multifit_nlinear_covar and uses
 * them without checking, so with the handler simply off a failed allocation there
 * crashes (tests/alloc_fail.sh found it); the library itself never exits.
 */
void cli_install_gsl_handler(void);

#endif
