/*
 * analyze_csv.c: the tables of an analysis (imufreq/analyze.h): the frequency track and
 * the estimator's time series, as CSV.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "imufreq/analyze.h"

/* EIO naming the failed write's error ("No space left on device", not just "error"). */
static int write_failed(int e, struct imufreq_error *err)
{
	return imufreq_error_set(err, IMUFREQ_EIO, "cannot write: %s",
	                         e ? strerror(e) : "write error");
}

int imufreq_analyze_write_angles_csv(FILE *fp, const struct imufreq_analysis *a,
                                     struct imufreq_error *err)
{
	errno = 0;
	errno = 0;
	const struct imufreq_estimate *e = &a->est;
	const double *t = imufreq_series_time(a->prep.uniform);
	const double r2d = 180.0 / M_PI;
	fputs("time_s,alpha_deg,beta_deg,aoa_total_deg,airspeed_mps,roll_angle_deg,p_rad_s,"
	      "q_rad_s,r_rad_s,vel_n_mps,vel_e_mps,vel_d_mps,alt_m,baro_alt_m\n", fp);
	for (size_t i = e->i0; i < e->i1; i++) {
		const double *v = e->vel_ned + 3 * i;
		fprintf(fp, "%.6f,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n",
		        t[i], e->alpha[i] * r2d, e->beta[i] * r2d, e->aoa_total[i] * r2d,
		        e->airspeed[i], e->phi[i] * r2d, e->p[i], e->q[i], e->r[i], v[0], v[1], v[2],
		        -e->pos_ned[3 * i + 2], e->baro_alt ? e->baro_alt[i] : (double)NAN);
	}
	return ferror(fp) ? write_failed(errno, err) : IMUFREQ_OK;
}

int imufreq_analyze_write_track_csv(FILE *fp, const struct imufreq_analysis *a,
                                    struct imufreq_error *err)
{
	double tl = a->prep.events[IMUFREQ_EV_LIFTOFF].t_s;
	fputs("t_s,t_from_liftoff_s,mode,freq_hz,omega_rad_s,amplitude,snr_db,crlb_sigma_hz,"
	      "low_snr,p_rad_s,omega_n_rad_s\n", fp);
	for (size_t f = 0; f < a->n_frames; f++)
		for (size_t m = 0; m < a->n_modes; m++) {
			const struct imufreq_analysis_point *tp = &a->track[m][f];
			const char *mode = !a->complex_signal ? "single" : m == 0 ? "positive" : "negative";
			if (tp->valid)
				fprintf(fp, "%.6f,%.6f,%s,%.9g,%.9g,%.9g,%.4g,%.6g,%d,%.9g,%.9g\n", tp->t_s,
				        tp->t_s - tl, mode, tp->freq_hz, 2 * M_PI * tp->freq_hz, tp->amplitude,
				        tp->snr_db, tp->crlb_hz, tp->low_snr, a->p_frame[f], a->omega_n[f]);
			else
				fprintf(fp, "%.6f,%.6f,%s,,,,,,,%.9g,\n", tp->t_s, tp->t_s - tl, mode,
				        a->p_frame[f]);
		}
	return ferror(fp) ? write_failed(errno, err) : IMUFREQ_OK;
}

