/*
 * imufreq: the command-line tool. main() handles only --help, --version and the lookup of
 * the subcommand; everything else is the subcommand's (see cli.h).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli/cli.h"
#include "cli/commands.h"
#include "imufreq/error.h"

static void print_help(FILE *fp)
{
	fputs("usage: imufreq <command> [options] [files]\n"
	      "       imufreq --help | --version\n"
	      "       imufreq <command> --help\n\n"
	      "Pitching (short-period) frequency of sounding rockets from IMU logs.\n\n"
	      "commands:\n",
	      fp);
	for (size_t i = 0; i < cli_command_count; i++)
		fprintf(fp, "  %-10s %s\n", cli_commands[i].name, cli_commands[i].summary);
	fputs("\nexit status: 0 success, 1 failure (bad data, I/O), 2 usage error.\n"
	      "See imufreq(1), imufreq-log(5), imufreq-rocket(5), imufreq-report(5).\n",
	      fp);
}

const char cmd_help_usage[] =
	"usage: imufreq help [<command>]\n\n"
	"Without a command, list the commands; with one, print its usage.\n";

int cmd_help(int argc, char **argv)
{
	if (argc > 2)
		return cli_usage_error("help", "too many arguments");
	if (argc == 2) {
		if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)
			return cli_print_usage("help");
		return cli_print_usage(argv[1]);
	}
	print_help(stdout);
	return CLI_EXIT_OK;
}

/* A run that cannot write its results to stdout has failed (full disk, closed pipe). */
static int close_stdout(int status)
{
	if (fflush(stdout) != 0 || ferror(stdout)) {
		cli_error("cannot write to standard output: %s", strerror(errno));
		return CLI_EXIT_FAILURE;
	}
	if (fclose(stdout) != 0) {
		cli_error("cannot write to standard output: %s", strerror(errno));
		return CLI_EXIT_FAILURE;
	}
	return status;
}

int main(int argc, char **argv)
{
	cli_install_gsl_handler();
	cli_install_signal_handlers();
	if (argc < 2) {
		print_help(stderr);
		return CLI_EXIT_USAGE;
	}
	const char *arg = argv[1];
	if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
		print_help(stdout);
		return close_stdout(CLI_EXIT_OK);
	}
	if (strcmp(arg, "--version") == 0 || strcmp(arg, "-V") == 0) {
		printf("imufreq %s\n", imufreq_version());
		return close_stdout(CLI_EXIT_OK);
	}
	if (arg[0] == '-')
		return cli_usage_error(NULL, "unknown option '%s'", arg);
	const struct cli_command *c = cli_find_command(arg);
	if (!c)
		return cli_usage_error(NULL, "'%s' is not an imufreq command", arg);
	/* `imufreq <command> --help` is answered here so that every command has it alike. */
	if (argc == 3 && (strcmp(argv[2], "--help") == 0 || strcmp(argv[2], "-h") == 0))
		return close_stdout(cli_print_usage(c->name));
	/*
	 * The output files are renamed into place (or all removed) only now, once the command
	 * and its writes to stdout succeeded: a failed run changes no file.
	 */
	return cli_outputs_finish(close_stdout(c->run(argc - 1, argv + 1)));
}
