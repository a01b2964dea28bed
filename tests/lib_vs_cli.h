/*
 * lib_vs_cli.h: run the imufreq binary ($IMUFREQ) from a unit test, so that a test can
 * check that a library call gives what the CLI writes for the same inputs. Header-only,
 * for test_analyze.c and test_compare.c.
 */
#ifndef IMUFREQ_LIB_VS_CLI_H
#define IMUFREQ_LIB_VS_CLI_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The whole file at path (NUL-terminated, malloc'd), or NULL. */
static char *lvc_read_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0;
	char *buf = malloc(cap);
	while (buf) {
		n += fread(buf + n, 1, cap - n - 1, f);
		if (n + 1 < cap)
			break;
		char *g = realloc(buf, 2 * cap);
		if (!g) {
			free(buf);
			buf = NULL;
			break;
		}
		buf = g;
		cap *= 2;
	}
	int bad = ferror(f);
	fclose(f);
	if (!buf || bad) {
		free(buf);
		return NULL;
	}
	buf[n] = '\0';
	return buf;
}

/*
 * Run `$IMUFREQ ARGS` (args: a shell word list, already quoted) with stdout and stderr
 * to /dev/null; its exit status, or -1 when $IMUFREQ is not set.
 */
static int lvc_run(const char *args)
{
	const char *exe = getenv("IMUFREQ");
	if (!exe)
		return -1;
	size_t n = strlen(exe) + strlen(args) + 64;
	char *cmd = malloc(n);
	if (!cmd)
		return -1;
	snprintf(cmd, n, "'%s' %s >/dev/null 2>&1", exe, args);
	int st = system(cmd);
	free(cmd);
	return st;
}

/* Where the first difference of a and b is (for a diagnostic), or -1 when equal. */
static long lvc_first_diff(const char *a, const char *b)
{
	long i = 0;
	while (a[i] && a[i] == b[i])
		i++;
	return a[i] == b[i] ? -1 : i;
}

#endif
