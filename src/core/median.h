/*
 * median.h (internal): the exact median of a long run of values without copying them all.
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

#endif
