#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "cli/cli.h"

void cli_error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("imufreq: error: ", stderr);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
}

void cli_warning(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("imufreq: warning: ", stderr);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
}

int cli_fail(const struct imufreq_error *err)
{
	if (err && err->msg[0])
		cli_error("%s", err->msg);
	else
		cli_error("%s", imufreq_strerror(err ? err->code : IMUFREQ_EIO));
	return CLI_EXIT_FAILURE;
}

int cli_usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("imufreq: ", stderr);
	if (cmd)
		fprintf(stderr, "%s: ", cmd);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
	if (cmd)
		fprintf(stderr, "try 'imufreq %s --help'\n", cmd);
	else
		fputs("try 'imufreq --help'\n", stderr);
	return CLI_EXIT_USAGE;
}

int cli_print_usage(const char *cmd)
{
	const struct cli_command *c = cli_find_command(cmd);
	if (!c)
		return cli_usage_error(NULL, "'%s' is not an imufreq command", cmd);
	fputs(c->usage, stdout);
	return CLI_EXIT_OK;
}

int cli_parse_double(const char *s, double *out)
{
	if (!s || !*s)
		return -1;
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	/*
	 * ERANGE is also set on underflow, for a subnormal such as 4.2e-320 or a value rounded
	 * to 0: both are numbers (C11 7.22.1.3); only an overflow (HUGE_VAL) is refused.
	 */
	if (*end != '\0' || end == s || !isfinite(v) || (errno == ERANGE && fabs(v) > DBL_MIN))
		return -1;
	*out = v;
	return 0;
}

int cli_parse_long(const char *s, long *out)
{
	if (!s || !*s)
		return -1;
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (*end != '\0' || errno == ERANGE)
		return -1;
	*out = v;
	return 0;
}

/*
 * Temporary output files open right now, for the signal handler. This is the CLI's only
 * global state: a signal handler cannot be given context any other way.
 */
#define MAX_OPEN_OUTPUTS 16
static volatile sig_atomic_t n_open;
static const char *volatile open_temps[MAX_OPEN_OUTPUTS];

static void remove_temps(void);

static void on_signal(int sig)
{
	remove_temps();
	signal(sig, SIG_DFL);
	raise(sig);
}

static void remove_temps(void)
{
	for (int i = 0; i < MAX_OPEN_OUTPUTS; i++) {
		const char *p = open_temps[i];
		if (p)
			unlink(p);
	}
}

static void on_gsl_error(const char *reason, const char *file, int line, int gsl_errno)
{
	(void)file;
	(void)line;
	if (gsl_errno != GSL_ENOMEM)
		return; /* the caller gets the status and reports it */
#if defined(__GNUC__)
	/*
	 * Store every callee-saved register in this frame (the technique of conservative
	 * collectors): a caller's block held only in a register, such as the first of two
	 * matrices when the second fails, would otherwise be reported "definitely lost" by
	 * valgrind, whose leak check at exit_group does not see it (tests/alloc_fail.sh under
	 * --setup=valgrind: dampfit's pencil and amplitude matrices).
	 */
	__builtin_unwind_init();
#endif
	remove_temps();
	fprintf(stderr, "imufreq: error: out of memory (%s)\n", reason ? reason : "GSL");
	_exit(CLI_EXIT_FAILURE);
}

void cli_install_gsl_handler(void)
{
	gsl_set_error_handler(on_gsl_error);
}

void cli_install_signal_handlers(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
}

static void forget(const struct imufreq_outfile *of)
{
	const char *t = imufreq_outfile_temp_path(of);
	for (int i = 0; t && i < MAX_OPEN_OUTPUTS; i++)
		if (open_temps[i] == t) {
			open_temps[i] = NULL;
			n_open--;
		}
}

/*
 * The signals that remove the temporaries are held while a temporary is created and
 * entered in the table, and while one is committed (flushed, renamed) and taken out of
 * it: a signal in between would otherwise find a temporary that is not in the table yet,
 * or no longer, and leave it behind. A signal held during a commit is acted on right
 * after it: the output is then whole (renamed) or, if the commit failed, removed.
 */
static void hold_signals(sigset_t *old)
{
	sigset_t set;
	sigemptyset(&set);
	sigaddset(&set, SIGINT);
	sigaddset(&set, SIGTERM);
	sigaddset(&set, SIGHUP);
	sigprocmask(SIG_BLOCK, &set, old);
}

static void release_signals(const sigset_t *old)
{
	sigprocmask(SIG_SETMASK, old, NULL);
}

int cli_output_open(struct imufreq_outfile **of, const char *path, struct imufreq_error *err)
{
	sigset_t old;
	hold_signals(&old);
	int rc = imufreq_outfile_open(of, path, err);
	if (!rc) {
		const char *t = imufreq_outfile_temp_path(*of);
		for (int i = 0; t && i < MAX_OPEN_OUTPUTS; i++)
			if (!open_temps[i]) {
				open_temps[i] = t;
				n_open++;
				break;
			}
	}
	release_signals(&old);
	return rc;
}

int cli_output_commit(struct imufreq_outfile *of, struct imufreq_error *err)
{
	sigset_t old;
	hold_signals(&old);
	forget(of);
	int rc = imufreq_outfile_commit(of, err);
	release_signals(&old);
	return rc;
}

void cli_output_abort(struct imufreq_outfile *of)
{
	if (!of)
		return;
	sigset_t old;
	hold_signals(&old);
	forget(of);
	imufreq_outfile_abort(of);
	release_signals(&old);
}
