/*
 * test_dampfit.c: matrix pencil + NLS against synthesised damped oscillations (the truth
 * is the generating omega_n, zeta): noiseless exactness of the pencil alone, a real
 * damped sinusoid with offset in noise over many seeded trials (omega_n within 1 %, zeta
 * within 10 %, and the reported standard deviations consistent with the scatter), the
 * complex two-mode case (signs of both modes), and error paths.
 */
#include <complex.h>

#include "cmplx.h" /* CMPLX for clang (the fuzzing build compiles the tests too) */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "imufreq/dampfit.h"
#include "tap.h"

static void damped(double *x, size_t n, double fs, double A, double wn, double zeta,
                   double phase, double offset, double noise, gsl_rng *r)
{
	double s = zeta * wn, wd = wn * sqrt(1 - zeta * zeta);
	for (size_t j = 0; j < n; j++) {
		double t = (double)j / fs;
		x[j] = offset + A * exp(-s * t) * cos(wd * t + phase) +
		       (noise > 0 ? gsl_ran_gaussian(r, noise) : 0.0);
	}
}

static void test_noiseless(void)
{
	const double fs = 200, wn = 2 * M_PI * 4.0, zeta = 0.08;
	const size_t n = 500;
	double *x = malloc(n * sizeof *x);
	damped(x, n, fs, 1.3, wn, zeta, 0.6, 0.25, 0, NULL);
	struct imufreq_dampfit_options o;
	imufreq_dampfit_options_init(&o);
	o.refine = 0;
	struct imufreq_dampfit_result r;
	struct imufreq_error err = {0};
	int rc = imufreq_dampfit(x, NULL, n, fs, &o, &r, &err);
	tap_ok(rc == 0 && r.n_modes == 1, "noiseless real: one mode (rc %d, %zu modes) %s", rc,
	       r.n_modes, err.msg);
	tap_close(r.mode[0].omega_n, wn, 1e-7, 0, "pencil omega_n exact");
	tap_close(r.mode[0].zeta, zeta, 1e-6, 0, "pencil zeta exact");
	tap_close(r.mode[0].amplitude, 1.3, 1e-6, 0, "pencil amplitude");
	tap_close(r.mode[0].phase, 0.6, 1e-6, 0, "pencil phase");
	tap_close(r.offset_re, 0.25, 1e-6, 1e-9, "pencil offset");
	tap_ok(isnan(r.mode[0].sd_zeta) && !r.refined, "no refinement: sd NaN");
	free(x);
}

static void test_real_noise(void)
{
	const double fs = 200, wn = 2 * M_PI * 3.3, zeta = 0.12;
	const size_t n = 600;
	const int trials = 40;
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 2385);
	double *x = malloc(n * sizeof *x);
	struct imufreq_dampfit_options o;
	imufreq_dampfit_options_init(&o);
	int all_ok = 1, all_refined = 1;
	double ew = 0, ez = 0, sw = 0, sz = 0, worst_w = 0, worst_z = 0;
	for (int t = 0; t < trials; t++) {
		damped(x, n, fs, 1.0, wn, zeta, 2 * M_PI * gsl_rng_uniform(rng), -0.4, 0.05, rng);
		struct imufreq_dampfit_result r;
		struct imufreq_error err = {0};
		int rc = imufreq_dampfit(x, NULL, n, fs, &o, &r, &err);
		if (rc || r.n_modes < 1) {
			all_ok = 0;
			tap_diag("trial %d: %s", t, err.msg);
			continue;
		}
		all_refined &= r.refined;
		if (getenv("DBG"))
			for (size_t k = 0; k < r.n_modes; k++)
				tap_diag("trial %d order %zu mode %zu: f %.3f wn %.3f zeta %.3f "
					 "amp %.3f refined %d",
					 t, r.pencil_order, k, r.mode[k].freq_hz, r.mode[k].omega_n,
					 r.mode[k].zeta, r.mode[k].amplitude, r.refined);
		double dw = r.mode[0].omega_n - wn, dz = r.mode[0].zeta - zeta;
		worst_w = fmax(worst_w, fabs(dw) / wn);
		worst_z = fmax(worst_z, fabs(dz) / zeta);
		ew += dw * dw;
		ez += dz * dz;
		sw += gsl_pow_2(r.mode[0].sd_omega_n);
		sz += gsl_pow_2(r.mode[0].sd_zeta);
	}
	tap_ok(all_ok && all_refined,
	       "real damped sinusoid, SNR ~26 dB: fitted and refined in all %d trials", trials);
	tap_ok(worst_w < 0.01, "omega_n within 1 %% in every trial (worst %.2e)", worst_w);
	tap_ok(worst_z < 0.10, "zeta within 10 %% in every trial (worst %.3f)", worst_z);
	double qw = sqrt(ew / sw), qz = sqrt(ez / sz);
	tap_ok(qw > 0.6 && qw < 1.6 && qz > 0.6 && qz < 1.6,
	       "RMS error / reported sd: omega_n %.2f, zeta %.2f (within 0.6..1.6)", qw, qz);
	gsl_rng_free(rng);
	free(x);
}

static void test_complex_two_mode(void)
{
	const double fs = 250;
	const size_t n = 750;
	const double w1 = 2 * M_PI * 5.0, s1 = 1.1, w2 = -2 * M_PI * 3.0, s2 = 0.7;
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 99);
	double *re = malloc(n * sizeof *re), *im = malloc(n * sizeof *im);
	for (size_t j = 0; j < n; j++) {
		double t = (double)j / fs;
		double complex x = cexp(CMPLX(-s1 * t, w1 * t)) +
				   0.5 * cexp(CMPLX(-s2 * t, w2 * t + 0.3)) + CMPLX(0.1, -0.2);
		re[j] = creal(x) + gsl_ran_gaussian(rng, 0.03);
		im[j] = cimag(x) + gsl_ran_gaussian(rng, 0.03);
	}
	struct imufreq_dampfit_options o;
	imufreq_dampfit_options_init(&o);
	struct imufreq_dampfit_result r;
	struct imufreq_error err = {0};
	int rc = imufreq_dampfit(re, im, n, fs, &o, &r, &err);
	tap_ok(rc == 0 && r.n_modes == 2 && r.refined, "complex: two modes, refined (%zu) %s",
	       r.n_modes, err.msg);
	tap_close(r.mode[0].omega, w1, 0.01, 0, "strong mode omega +5 Hz (signed)");
	tap_close(r.mode[1].omega, w2, 0.01, 0, "weak mode omega -3 Hz (signed)");
	tap_close(r.mode[0].zeta, s1 / hypot(s1, w1), 0.10, 0, "strong mode zeta");
	tap_close(r.mode[1].zeta, s2 / hypot(s2, w2), 0.10, 0, "weak mode zeta");
	tap_close(r.mode[1].amplitude, 0.5, 0.05, 0, "weak mode amplitude");
	tap_close(r.offset_re, 0.1, 0, 0.02, "complex offset re");
	tap_close(r.offset_im, -0.2, 0, 0.02, "complex offset im");

	/* Planar (non-rolling, P = 0) motion: xi = e^{-s t} cos(w t) (1 + 0.4 i) holds +w and
	 * -w with equal damping, i.e. both members of one conjugate pole pair. */
	const double w = 2 * M_PI * 4.0, sg = 0.9;
	for (size_t j = 0; j < n; j++) {
		double t = (double)j / fs, v = exp(-sg * t) * cos(w * t + 0.2);
		re[j] = v + gsl_ran_gaussian(rng, 0.02);
		im[j] = 0.4 * v + gsl_ran_gaussian(rng, 0.02);
	}
	rc = imufreq_dampfit(re, im, n, fs, &o, &r, &err);
	tap_ok(rc == 0 && r.n_modes == 2 && r.mode[0].omega * r.mode[1].omega < 0,
	       "planar complex motion: modes at +w and -w (%zu modes)", r.n_modes);
	tap_close(fabs(r.mode[0].omega), w, 0.01, 0, "planar |omega| first");
	tap_close(fabs(r.mode[1].omega), w, 0.01, 0, "planar |omega| second");
	tap_close(r.mode[0].sigma, sg, 0.1, 0, "planar decay rate");
	gsl_rng_free(rng);
	free(re);
	free(im);
}

/*
 * The time-varying oscillator x'' + 2 zeta w(t) x' + w(t)^2 x = f(t) (RK4, independent of
 * the fit's model), w(t) = w0 (1 + rho t) falling 30 % over the record like a coasting
 * rocket's omega_n through transonic deceleration, zeta constant, a constant forcing
 * (a pulse) over the first 0.15 s, a linear trend and white noise. The truth is w and
 * zeta at the fitted span's centre. The constant-parameter fit of the whole record
 * (the old behaviour of analyze) misses zeta by far more than 20 %; the free-start fit
 * with drift and trend finds where the pulse ends and gets omega_n within 2 % and zeta
 * within 15 % (the envelope of x also carries the adiabatic w^-1/2 factor, a few %).
 */
static void test_drift_free_start(void)
{
	const double fs = 200, w0 = 2 * M_PI * 5.0, rho = -0.16, zeta = 0.072, tp = 0.15;
	const size_t n = 360;
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 77);
	double *x = malloc(n * sizeof *x);
	double y = 0, v = 0;
	const int sub = 20; /* RK4 steps per sample */
	const double h = 1.0 / (fs * sub);
	for (size_t j = 0; j < n; j++) {
		double t = (double)j / fs;
		x[j] = y + 0.002 + 0.004 * t + gsl_ran_gaussian(rng, 0.0005);
		for (int k = 0; k < sub; k++) {
			double tt = t + k * h;
#define ACC(T, Y, V) (((T) < tp ? 0.05 * w0 * w0 : 0.0) - \
		      2 * zeta * w0 * (1 + rho * (T)) * (V) - gsl_pow_2(w0 * (1 + rho * (T))) * (Y))
			double k1y = v, k1v = ACC(tt, y, v);
			double k2y = v + 0.5 * h * k1v, k2v = ACC(tt + 0.5 * h, y + 0.5 * h * k1y, k2y);
			double k3y = v + 0.5 * h * k2v, k3v = ACC(tt + 0.5 * h, y + 0.5 * h * k2y, k3y);
			double k4y = v + h * k3v, k4v = ACC(tt + h, y + h * k3y, k4y);
#undef ACC
			y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
			v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
		}
	}
	struct imufreq_dampfit_options o;
	imufreq_dampfit_options_init(&o);
	struct imufreq_dampfit_result r;
	struct imufreq_error err = {0};
	/* The old behaviour: constant parameters over the whole record. */
	int rc = imufreq_dampfit(x, NULL, n, fs, &o, &r, &err);
	double tc = 0.5 * (double)(n - 1) / fs;
	tap_ok(rc == 0 && r.n_modes >= 1 &&
	       fabs(r.mode[0].zeta / zeta - 1) > 0.2, "constant fit over the pulse: zeta %.4g "
	       "off the truth %.4g by more than 20 %% (the case discriminates)",
	       r.n_modes ? r.mode[0].zeta : (double)NAN, zeta);
	o.drift = 1;
	o.trend = 1;
	size_t skip = 0;
	rc = imufreq_dampfit_free_start(x, NULL, n, fs, (size_t)(0.3 * (double)n), 0.01, &o, &skip,
	                                &r, &err);
	tap_ok(rc == 0 && r.n_modes >= 1 && r.drift_fitted, "free-start drift fit (rc %d, %zu "
	       "modes, drift %d) %s", rc, r.n_modes, r.drift_fitted, err.msg);
	double t0 = (double)skip / fs;
	tap_ok(t0 >= tp - 0.05 && t0 <= tp + 0.1, "free start %.3f s, the pulse ends at %.3f s "
	       "(within 0.05 s before to 0.1 s after)",
	       t0, tp);
	tc = t0 + r.t_ref_s;
	double wt = w0 * (1 + rho * tc);
	tap_diag("span centre %.3f s", tc);
	tap_close(r.mode[0].omega_n, wt, 0.02, 0, "omega_n at the span centre");
	tap_close(r.mode[0].zeta, zeta, 0.15, 0, "zeta of the drifting oscillator");
	tap_close(r.mode[0].drift, rho / (1 + rho * tc), 0.3, 0, "relative drift at the centre");
	tap_ok(isfinite(r.mode[0].sd_zeta) && isfinite(r.mode[0].sd_drift), "sigmas reported");
	tap_ok(imufreq_dampfit_free_start(x, NULL, n, fs, n, 0.01, &o, &skip, &r, &err) ==
	       IMUFREQ_EINVAL, "free start: max_skip >= n refused");
	free(x);
	gsl_rng_free(rng);
}

static void test_errors(void)
{
	double x[200];
	struct imufreq_dampfit_options o;
	imufreq_dampfit_options_init(&o);
	struct imufreq_dampfit_result r;
	struct imufreq_error err = {0};
	for (int j = 0; j < 200; j++)
		x[j] = 1.5;
	tap_ok(imufreq_dampfit(x, NULL, 200, 100, &o, &r, &err) == IMUFREQ_ENODATA,
	       "constant signal: no oscillatory mode (%s)", err.msg);
	tap_ok(imufreq_dampfit(x, NULL, 8, 100, &o, &r, &err) == IMUFREQ_ENODATA,
	       "too few samples");
	x[50] = NAN;
	tap_ok(imufreq_dampfit(x, NULL, 200, 100, &o, &r, &err) == IMUFREQ_ENODATA,
	       "missing sample rejected");
	o.sv_threshold = 0;
	tap_ok(imufreq_dampfit(x, NULL, 200, 100, &o, &r, &err) == IMUFREQ_EINVAL, "bad threshold");
}

int main(void)
{
	gsl_set_error_handler_off();
	test_noiseless();
	test_real_noise();
	test_complex_two_mode();
	test_drift_free_start();
	test_errors();
	return tap_done();
}
