/*
 * test_median.c: the bracketed median (src/median.c) against a copy and gsl_stats_median,
 * the method it replaces, on data that exercise each path: clustered logged time spacings
 * (the bracket ends hold the middle), a continuous distribution (selection inside), even
 * and odd counts, left-out values, a bracket that misses the middle (fallback), short runs.
 * Equality is exact: the two must give the same double. The in-place median, the median of
 * the finite values and the quantile against gsl_stats_median and gsl_sort +
 * gsl_stats_quantile_from_sorted_data on copies.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <string.h>

#include "median.h"
#include "tap.h"

static double plain(const void *ctx, size_t i)
{
	const double *x = ctx;
	return x[i];
}

/* A small deterministic generator (xorshift64*), uniform in [0, 1). */
static double uni(uint64_t *s)
{
	*s ^= *s >> 12;
	*s ^= *s << 25;
	*s ^= *s >> 27;
	return (double)((*s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}

static double reference(const double *x, size_t n, size_t *count)
{
	double *d = malloc((n ? n : 1) * sizeof *d);
	size_t m = 0;
	for (size_t i = 0; i < n; i++)
		if (!isnan(x[i]))
			d[m++] = x[i];
	double r = m ? gsl_stats_median(d, 1, m) : (double)NAN;
	free(d);
	*count = m;
	return r;
}

static void check(const char *name, const double *x, size_t n)
{
	size_t mc = 0, mr = 0;
	double got = 0, want = reference(x, n, &mr);
	int rc = imufreq_median_of(plain, x, 0, n, &got, &mc);
	tap_ok(rc == 0 && mc == mr && (got == want || (isnan(got) && isnan(want))),
	       "%s (%zu values): median %.17g, copy and gsl_stats_median %.17g", name, mr, got,
	       want);
}

/* The buffer helpers on x[0..n) (x not changed), against GSL on copies. */
static void check_buffers(const char *name, const double *x, size_t n)
{
	double *a = malloc((n ? n : 1) * sizeof *a), *b = malloc((n ? n : 1) * sizeof *b);
	size_t m = 0;
	for (size_t i = 0; i < n; i++)
		if (isfinite(x[i]))
			b[m++] = x[i];
	double want = m ? gsl_stats_median(b, 1, m) : (double)NAN;
	double got = imufreq_median_finite(x, n, a);
	tap_ok(got == want || (isnan(got) && isnan(want)),
	       "%s: median of the %zu finite values %.17g, gsl_stats_median %.17g", name, m, got,
	       want);
	if (m) {
		memcpy(a, b, m * sizeof *a);
		got = imufreq_median_inplace(a, m);
		tap_ok(got == want, "%s: in-place median %.17g, gsl_stats_median %.17g", name, got,
		       want);
		const double qs[] = {0.25, 0.5, 0.75, 0.9};
		int same = 1;
		for (size_t k = 0; k < sizeof qs / sizeof *qs; k++) {
			for (size_t i = 0; i < m; i++)
				a[i] = b[m - 1 - i];
			got = imufreq_quantile_inplace(a, m, qs[k]);
			memcpy(a, b, m * sizeof *a);
			gsl_sort(a, 1, m);
			same &= got == gsl_stats_quantile_from_sorted_data(a, 1, m, qs[k]);
		}
		tap_ok(same, "%s: quantiles 0.25, 0.5, 0.75, 0.9 as gsl_sort + "
		       "gsl_stats_quantile_from_sorted_data", name);
	} else {
		tap_ok(isnan(imufreq_quantile_inplace(a, 0, 0.5)), "%s: no value, quantile NaN",
		       name);
	}
	free(a);
	free(b);
}

int main(void)
{
	gsl_set_error_handler_off();
	uint64_t s = 2385;
	size_t n = 300001;
	double *x = malloc((n + 1) * sizeof *x);
	/* Spacings of time stamps printed with 3 decimals: a few distinct doubles. */
	for (size_t i = 0; i < n; i++) {
		double a = floor((double)i * 1.0) / 1000.0 + 3000.0;
		double b = floor((double)(i + 1) * 1.0) / 1000.0 + 3000.0;
		x[i] = b - a;
	}
	check("clustered spacings, odd count", x, n);
	check("clustered spacings, even count", x, n - 1);
	for (size_t i = 0; i < n; i++)
		x[i] = -log(1 - uni(&s));
	check("exponential, odd count", x, n);
	check("exponential, even count", x, n - 1);
	for (size_t i = 0; i < n; i += 7)
		x[i] = NAN;
	check("exponential with values left out", x, n);
	/* The sample sees only the first values (evenly spaced rows, but a trend): still exact. */
	for (size_t i = 0; i < n; i++)
		x[i] = i < n / 2 ? uni(&s) : 10 + uni(&s);
	check("two clusters (middle between them)", x, n);
	check_buffers("two clusters, odd count", x, 2001);
	check_buffers("two clusters, even count", x, 2000);
	for (size_t i = 0; i < 64; i++)
		x[i] = floor(uni(&s) * 5) * 2.385; /* many ties */
	check_buffers("ties, even count", x, 64);
	check_buffers("ties, odd count", x, 63);
	x[3] = NAN;
	x[10] = INFINITY;
	x[11] = -INFINITY;
	check_buffers("ties with NaN and infinities left out", x, 64);
	check_buffers("one value", x, 1);
	check_buffers("two values", x, 2);
	x[0] = NAN;
	check_buffers("no finite value", x, 1);
	for (size_t i = 0; i < n; i++)
		x[i] = (double)(i % 3);
	check("three values", x, n);
	check("short run (plain copy)", x, 1001);
	check("one value", x, 1);
	for (size_t i = 0; i < n; i++)
		x[i] = NAN;
	check("no value", x, n);
	free(x);
	return tap_done();
}
