/*
 * median.h (internal): medians and quantiles, one helper for every stage. The exact median
 * of a long run of values without copying them all (imufreq_median_of), the median of a
 * buffer the caller may reorder (imufreq_median_inplace), of the finite values of an array
 * (imufreq_median_finite) and a quantile (imufreq_quantile_inplace). All give exactly
 * gsl_stats_median's value: the mean 0.5 * (a + b) of the two middle order statistics for
 * an even count.
 */
#ifndef IMUFREQ_MEDIAN_H
#define IMUFREQ_MEDIAN_H

#include <stddef.h>

/*
 * The median of the values val(ctx, i) for i in [first, n) that are not NaN (NaN = left
 * out), exactly as gsl_stats_median of a copy of them gives it (the mean of the two middle
 * order statistics for an even count); NaN when there is none. *count (may be NULL)
 * receives the number of values. IMUFREQ_ENOMEM when memory runs out.
 *
 * Why not a copy and gsl_stats_median: for a one-hour 1 kHz log a copy is 29 MB of fresh
 * pages, on a virtual machine as costly as the rest of a stage. Instead: the quantiles
 * 0.45 and 0.55 of an evenly spaced sample of 4096 values bracket the median; one pass
 * counts the values below, equal to either end, and strictly inside, and keeps the inside
 * ones (a tenth of them for a continuous distribution, few for the clustered spacings of
 * logged time stamps) for a selection. When the middle ranks fall outside the
 * bracket, or more than an eighth of the values are inside it, all are copied as before.
 */
int imufreq_median_of(double (*val)(const void *ctx, size_t i), const void *ctx, size_t first,
                      size_t n, double *median, size_t *count);

/*
 * The median of v[0..n) (n >= 1, no NaN), reordering v. One quickselect (Numerical
 * Recipes' partition, which leaves v[k] with nothing larger before it and nothing smaller
 * after it) gives the lower middle; the upper one is then the least of what follows it,
 * where gsl_stats_median runs a second selection. Four medians a frame (two per half of a
 * two-sided spectrum) made GSL's selection 3-4 % of the analysis of the one-hour
 * benchmark log.
 */
double imufreq_median_inplace(double *v, size_t n);

/*
 * The median of the finite values among v[0..n) (NaN and infinities left out), copied to
 * scratch (room for n values; v is not changed); NaN when there is none.
 */
double imufreq_median_finite(const double *v, size_t n, double *scratch);

/*
 * The q-quantile (0 <= q <= 1) of v[0..n), sorted in place (no NaN), as
 * gsl_stats_quantile_from_sorted_data interpolates it; NaN when n is 0.
 */
double imufreq_quantile_inplace(double *v, size_t n, double q);

#endif
