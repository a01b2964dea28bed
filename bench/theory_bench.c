/*
 * Benchmark of the theory module (built by bench/theory.sh, not by meson): the point-mass
 * integration of a rocket file to apogee, and imufreq_theory_along on a trajectory file.
 * Prints the best of N runs in wall-clock and CPU time.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <gsl/gsl_errno.h>

#include "imufreq/aero.h"
#include "imufreq/rocket.h"
#include "imufreq/theory.h"
#include "imufreq/trajectory.h"

static double now(clockid_t c)
{
	struct timespec ts;
	clock_gettime(c, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

int main(int argc, char **argv)
{
	if (argc != 4) {
		fprintf(stderr, "usage: theory_bench ROCKET.json TRAJECTORY.csv RUNS\n");
		return 2;
	}
	gsl_set_error_handler_off();
	struct imufreq_error err = {0};
	struct imufreq_rocket *r;
	if (imufreq_aero_rocket_load(&r, argv[1], &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	int runs = atoi(argv[3]) > 0 ? (int)strtol(argv[3], NULL, 10) : 10;
	double best_w = 1e30, best_c = 1e30;
	size_t n = 0;
	for (int i = 0; i < runs; i++) {
		struct imufreq_trajectory *t;
		double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
		if (imufreq_trajectory_point_mass(&t, r, NULL, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 1;
		}
		double w = now(CLOCK_MONOTONIC) - w0, c = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
		n = t->n;
		if (w < best_w)
			best_w = w;
		if (c < best_c)
			best_c = c;
		imufreq_trajectory_free(t);
	}
	printf("point mass to apogee (%zu output points): best %.2f ms wall, %.2f ms CPU "
	       "(target < 20 ms)\n", n, best_w, best_c);

	struct imufreq_trajectory *t;
	if (imufreq_trajectory_read(&t, argv[2], 0, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	best_w = best_c = 1e30;
	for (int i = 0; i < runs; i++) {
		struct imufreq_theory_point *p;
		struct imufreq_theory_summary s;
		double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
		if (imufreq_theory_along(r, t, NULL, &p, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 1;
		}
		imufreq_theory_summarize(p, t->n, 0.1, &s);
		double w = now(CLOCK_MONOTONIC) - w0, c = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
		if (w < best_w)
			best_w = w;
		if (c < best_c)
			best_c = c;
		free(p);
	}
	printf("theory along %zu points (library): best %.2f ms wall, %.2f ms CPU "
	       "(target < 50 ms)\n", t->n, best_w, best_c);
	imufreq_trajectory_free(t);
	imufreq_rocket_free(r);
	return 0;
}
