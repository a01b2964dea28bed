/*
 * compare_internal.h: the parts of imufreq_compare_run shared between compare's files
 * (not installed).
 */
#ifndef IMUFREQ_COMPARE_INTERNAL_H
#define IMUFREQ_COMPARE_INTERNAL_H

#include "imufreq/analyze.h"
#include "imufreq/compare.h"

/* One frame's measured line and the theory quantity it corresponds to. */
struct imufreq_compare_pick {
	double f_hz, sigma_hz, snr_db;
	int quantity;          /* enum imufreq_compare_quantity; -1: nothing compared */
	int label;             /* enum imufreq_mode_label */
	const char *why;       /* why nothing is compared (static text), or NULL */
};

/*
 * Frame i's line of analysis a for comparison `which` (0: the primary comparison; 1: the
 * other mode of a complex signal) under options o (compare_pick.c says the rule).
 */
void imufreq_compare_pick_line(const struct imufreq_compare_options *o,
                               const struct imufreq_analysis *a, size_t i, int which,
                               struct imufreq_compare_pick *pk);

/* The quantity most frames are compared with (the figure's label, the summary). */
enum imufreq_compare_quantity imufreq_compare_pick_quantity(const struct imufreq_compare_options *o,
                                                            const struct imufreq_analysis *a);

/* c->report from the finished comparison c (compare_report.c). ENOMEM. */
int imufreq_compare_fill_report(const struct imufreq_compare_options *o,
                                struct imufreq_comparison *c, struct imufreq_error *err);

#endif
