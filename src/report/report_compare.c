/*
 * report_compare.c: compare's CSV tables and its JSON report written to a stream (the
 * comparison itself and its JSON text are compare/'s; writing is report/'s, DESIGN.md).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/compare.h"

static int put_num(FILE *f, double v)
{
	if (!isfinite(v))
		return fputc(',', f) == EOF ? -1 : 0;
	return fprintf(f, ",%.9g", v) < 0 ? -1 : 0;
}

int imufreq_compare_write_csv(FILE *f, const struct imufreq_compare_result *r,
                              size_t n_extra, const char *const *extra_names,
                              const double *const *extra, struct imufreq_error *err)
{
	int bad = fputs("time_s,phase,measured_hz,sigma_hz,theory_hz,diff_hz,rel_diff,"
	                "diff_sigmas,counted", f) == EOF;
	for (size_t k = 0; k < n_extra && !bad; k++)
		bad = fprintf(f, ",%s", extra_names[k]) < 0;
	bad = bad || fputc('\n', f) == EOF;
	for (size_t i = 0; i < r->n && !bad; i++) {
		const struct imufreq_compare_frame *fr = &r->frames[i];
		bad = fprintf(f, "%.9g,%s", fr->t, imufreq_compare_phase_name(fr->phase)) < 0;
		bad = bad || put_num(f, fr->measured) || put_num(f, fr->sigma) ||
		      put_num(f, fr->theory) || put_num(f, fr->diff) || put_num(f, fr->rel) ||
		      put_num(f, fr->sigmas) || fprintf(f, ",%d", fr->counted) < 0;
		for (size_t k = 0; k < n_extra && !bad; k++)
			bad = put_num(f, extra[k][i]);
		bad = bad || fputc('\n', f) == EOF;
	}
	if (bad || ferror(f))
		return imufreq_error_set(err, IMUFREQ_EIO, "compare: writing the CSV failed: %s",
		                         strerror(errno ? errno : EIO));
	return IMUFREQ_OK;
}


int imufreq_compare_write_json(FILE *f, const struct imufreq_compare_report *r,
                               struct imufreq_error *err)
{
	char *text;
	int rc = imufreq_compare_json(r, &text, err);
	if (rc)
		return rc;
	int bad = fputs(text, f) == EOF;
	free(text);
	if (bad)
		return imufreq_error_set(err, IMUFREQ_EIO, "compare: writing the report failed: %s",
		                         strerror(errno ? errno : EIO));
	return IMUFREQ_OK;
}

int imufreq_compare_write_overlay_csv(FILE *f, const struct imufreq_comparison *c,
                                      struct imufreq_error *err)
{
	size_t nf = c->freq.n;
	double *buf = malloc((nf ? 2 * nf : 1) * sizeof *buf);
	if (!buf)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory");
	double *p_hz = buf, *pc_hz = buf + nf;
	for (size_t i = 0; i < nf; i++) {
		p_hz[i] = fabs(c->analysis.p_frame[i]) / (2 * M_PI);
		pc_hz[i] = c->p_crit_rad_s[i] / (2 * M_PI);
	}
	const char *names[5] = {"snr_db", "mach", "roll_hz", "p_crit_hz", "sim_measured_hz"};
	const double *cols[5] = {c->snr_db, c->mach, p_hz, pc_hz, c->sim_freq_hz};
	int rc = imufreq_compare_write_csv(f, &c->freq, c->sim_freq_hz ? 5 : 4, names, cols, err);
	free(buf);
	return rc;
}
