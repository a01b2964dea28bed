/*
 * median.c: medians and quantiles (median.h).
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "imufreq/error.h"
#include "imufreq/series.h"
#include "median.h"
#include "mem.h"


/*
 * Order statistic r (0-based) when below values lie under lo, eq_lo equal lo, the nin in
 * buf lie strictly between lo and hi, and eq_hi equal hi; NaN when rank r is not there.
 */
static double rank_in_bracket(size_t r, size_t below, double lo, size_t eq_lo, double *buf,
                              size_t nin, double hi, size_t eq_hi)
{
	if (r < below)
		return IMUFREQ_MISSING;
	r -= below;
	if (r < eq_lo)
		return lo;
	r -= eq_lo;
	if (r < nin)
		return gsl_stats_select(buf, 1, nin, r);
	r -= nin;
	return r < eq_hi ? hi : IMUFREQ_MISSING;
}

static int median_copy(double (*val)(const void *, size_t), const void *ctx, size_t first,
                       size_t n, double *median, size_t *count)
{
	size_t len = n - first;
	double *d = malloc((len ? len : 1) * sizeof *d);
	if (!d)
		return IMUFREQ_ENOMEM;
	imufreq_mem_hint_huge(d, len * sizeof *d);
	size_t m = 0;
	for (size_t i = first; i < n; i++) {
		double v = val(ctx, i);
		if (!isnan(v))
			d[m++] = v;
	}
	*median = m ? gsl_stats_median(d, 1, m) : IMUFREQ_MISSING; /* quickselect, reorders d */
	if (count)
		*count = m;
	free(d);
	return IMUFREQ_OK;
}

int imufreq_median_of(double (*val)(const void *ctx, size_t i), const void *ctx, size_t first,
                      size_t n, double *median, size_t *count)
{
	enum { SAMPLE = 4096 };
	*median = IMUFREQ_MISSING;
	if (count)
		*count = 0;
	if (n <= first)
		return IMUFREQ_OK;
	size_t len = n - first;
	if (len <= 16 * SAMPLE)
		return median_copy(val, ctx, first, n, median, count);
	double smp[SAMPLE];
	size_t ns = 0, stride = len / SAMPLE + 1;
	for (size_t i = first; i < n && ns < SAMPLE; i += stride) {
		double v = val(ctx, i);
		if (!isnan(v))
			smp[ns++] = v;
	}
	if (ns < SAMPLE / 2)
		return median_copy(val, ctx, first, n, median, count);
	gsl_sort(smp, 1, ns);
	double lo = smp[ns * 45 / 100], hi = smp[ns * 55 / 100];
	/* One pass counts and keeps the values strictly inside (at most an eighth). */
	size_t cap = len / 8 + 1;
	double *buf = malloc(cap * sizeof *buf);
	if (!buf)
		return IMUFREQ_ENOMEM;
	size_t m = 0, below = 0, eq_lo = 0, eq_hi = 0, nin = 0;
	for (size_t i = first; i < n; i++) {
		double v = val(ctx, i);
		if (isnan(v))
			continue;
		m++;
		below += v < lo;
		eq_lo += v == lo;
		eq_hi += hi > lo && v == hi;
		if (v > lo && v < hi) {
			if (nin < cap)
				buf[nin] = v;
			nin++;
		}
	}
	size_t lhs = (m - 1) / 2, rhs = m / 2;
	if (!(m && nin <= cap && nin <= m / 8 && below <= lhs &&
	      rhs < below + eq_lo + nin + eq_hi)) {
		free(buf);
		return median_copy(val, ctx, first, n, median, count);
	}
	double a = rank_in_bracket(lhs, below, lo, eq_lo, buf, nin, hi, eq_hi);
	double b = lhs == rhs ? a : rank_in_bracket(rhs, below, lo, eq_lo, buf, nin, hi, eq_hi);
	free(buf);
	*median = lhs == rhs ? a : 0.5 * (a + b);
	if (count)
		*count = m;
	return IMUFREQ_OK;
}

/* Numerical Recipes' select (its partition, stopped at the lower middle). */
double imufreq_median_inplace(double *v, size_t n)
{
	size_t k = (n - 1) / 2, l = 0, ir = n - 1;
#define SWAPD(a, b) do { double t_ = (a); (a) = (b); (b) = t_; } while (0)
	for (;;) {
		if (ir <= l + 1) {
			if (ir == l + 1 && v[ir] < v[l])
				SWAPD(v[l], v[ir]);
			break;
		}
		size_t mid = (l + ir) / 2;
		SWAPD(v[mid], v[l + 1]);
		if (v[l] > v[ir])
			SWAPD(v[l], v[ir]);
		if (v[l + 1] > v[ir])
			SWAPD(v[l + 1], v[ir]);
		if (v[l] > v[l + 1])
			SWAPD(v[l], v[l + 1]);
		size_t i = l + 1, j = ir;
		double a = v[l + 1];
		for (;;) {
			do
				i++;
			while (v[i] < a);
			do
				j--;
			while (v[j] > a);
			if (j < i)
				break;
			SWAPD(v[i], v[j]);
		}
		v[l + 1] = v[j];
		v[j] = a;
		if (j >= k)
			ir = j - 1;
		if (j <= k)
			l = i;
	}
#undef SWAPD
	double lo = v[k];
	if (n % 2)
		return lo;
	double hi = v[k + 1];
	for (size_t i = k + 2; i < n; i++)
		if (v[i] < hi)
			hi = v[i];
	return 0.5 * (lo + hi);
}

double imufreq_median_finite(const double *v, size_t n, double *scratch)
{
	size_t m = 0;
	for (size_t i = 0; i < n; i++)
		if (isfinite(v[i]))
			scratch[m++] = v[i];
	return m ? imufreq_median_inplace(scratch, m) : IMUFREQ_MISSING;
}

double imufreq_quantile_inplace(double *v, size_t n, double q)
{
	if (!n)
		return IMUFREQ_MISSING;
	gsl_sort(v, 1, n);
	return gsl_stats_quantile_from_sorted_data(v, 1, n, q);
}
