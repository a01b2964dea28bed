/*
 * imufreq/dampfit.h: frequency and damping ratio of the oscillation that follows a
 * disturbance (rail exit, burnout, an impulse), from a window of uniformly sampled data.
 *
 * Usage:
 *
 *	struct imufreq_dampfit_options o;
 *	imufreq_dampfit_options_init(&o);
 *	struct imufreq_dampfit_result r;
 *	rc = imufreq_dampfit(q + j0, r_or_NULL + j0, n, fs, &o, &r, &err);
 *	r.mode[0].omega_n, r.mode[0].zeta, r.mode[0].sd_zeta, ...   (strongest mode first)
 *
 * Model (time t = j / fs from the first sample of the window):
 *   real input:    x(t) = d + sum_k A_k e^{-sigma_k t} cos(omega_k t + phi_k),  omega_k > 0
 *   complex input: x(t) = d + sum_k c_k e^{(-sigma_k + i omega_k) t},  omega_k signed, so a
 *                  two-mode complex signal (xi = beta + i alpha) gives both modes with signs
 * with a constant offset d (real or complex); with the trend option d + d' (t - t_ref).
 * With the drift option, the poles s = -sigma + i omega change linearly at one common
 * relative rate rho (the +-omega pair of a complex planar motion is one mode),
 * s(t) = s (1 + rho (t - t_ref)) about the window's centre t_ref: e^{-sigma t} cos(omega t)
 * becomes e^{-sigma u} cos(omega u), warped time u = tau + rho tau^2 / 2, tau = t - t_ref:
 * a natural frequency drifting at a relative rate rho at constant damping ratio (a
 * rocket's omega_n follows the dynamic pressure while zeta hardly changes; a
 * constant-frequency fit to such a chirp puts omega_n near the window's start, where
 * the amplitude is, and its envelope misfit into sigma).
 * sigma and omega are then the values at t_ref. Damping ratio zeta = sigma / omega_n,
 * omega_n = sqrt(sigma^2 + omega^2): a second-order system with poles
 * -zeta omega_n +- i omega_n sqrt(1 - zeta^2). freq_hz is the damped frequency.
 *
 * Method: the data's mean is removed; matrix pencil (Hua & Sarkar, IEEE TASSP 38(5), 1990)
 * on the Hankel matrix of the data (for complex input, the Hankel matrices of the real and
 * imaginary parts stacked, so GSL's real SVD applies; the poles then come in conjugate
 * pairs and the complex amplitudes, fitted by linear least squares, tell which member of
 * each pair is present). Model order = number of singular values >= sv_threshold times
 * the largest (or the fixed order), at most max_order; extra poles fit noise and are
 * removed by the selection that follows. Dropped: poles with less than half a cycle in
 * the window (|omega| T < pi: trends, offsets), above 0.4 fs, with |zeta| >= max_zeta,
 * real poles of real data, and modes whose RMS over the window is below
 * min_rel_amplitude of the strongest; modes are ordered by that RMS. Then, with refine
 * set, all parameters are refined by nonlinear least squares (gsl_multifit_nlinear, trust
 * region Levenberg-Marquardt, analytic Jacobian) and the standard deviations come from the
 * covariance (J^T J)^-1 scaled by the residual variance (white-noise assumption; they are
 * optimistic for coloured noise); with drift, a second NLS stage adds rho, started from
 * the constant fit (or the pencil's estimates when that did not converge), modes of the
 * same sign within 25 % of a stronger one left out (a constant fit stands in for a chirp
 * with such neighbours); it is kept when every pole keeps its sign over the window
 * (|rho| T < 1), stays oscillatory as above, and the residual is at most 1.5 times the
 * constant fit's; else the constant fit stands (drift_fitted = 0). Without refine, or if
 * refinement fails to converge (r.refined = 0, a normal outcome), the pencil estimates
 * are returned with NaN sd_*.
 *
 * Cost: a QR of the 2(N-L) x (L+1) Hankel matrix and an SVD of its (L+1)^2 R factor,
 * L = min(pencil_fraction N, max_pencil_len), plus the NLS (a few ms for N = 600).
 * Measured (tests/test_dampfit.c): 3.3 Hz, zeta 0.12, 600 samples at 200 Hz, SNR ~26 dB:
 * omega_n within 0.6 %, zeta within 4 % in 40 of 40 trials; RMS error / reported sd
 * 1.0 (omega_n) and 0.8 (zeta). A time-varying oscillator (RK4) whose omega_n falls 30 %
 * over 1.8 s, zeta 0.072, after a 0.15 s forcing pulse, with a trend: the constant fit
 * of the whole record gives zeta 0.59; imufreq_dampfit_free_start with drift and trend
 * omega_n within 0.5 % and zeta within 7 %.
 */
#ifndef IMUFREQ_DAMPFIT_H
#define IMUFREQ_DAMPFIT_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include "imufreq/error.h"

#define IMUFREQ_DAMPFIT_MAX_MODES 4

struct imufreq_dampfit_options {
	double sv_threshold;       /* relative singular value threshold, default 0.05 */
	size_t order;              /* fixed pencil order (poles), 0 = from the threshold */
	size_t max_order;          /* default 10 */
	double pencil_fraction;    /* L / N, default 1/3 */
	size_t max_pencil_len;     /* cap on L, default 100 (SVD cost grows as L^3) */
	double min_rel_amplitude;  /* drop modes whose RMS over the window is below this
	                              fraction of the strongest mode's; default 0.1 */
	double max_zeta;           /* drop poles with |zeta| >= this (not oscillations); 0.8 */
	int refine;                /* NLS refinement, default 1 */
	size_t max_iter;           /* NLS iterations, default 200 */
	int drift;                 /* 1: the refinement adds the modes' common drift rho
	                              (the model above); default 0 (constant parameters) */
	int trend;                 /* 1: the offset is a line d + d' (t - t_ref) (the drift
	                              of an integrated attitude from a gyro bias); default 0 */
};

IMUFREQ_API void imufreq_dampfit_options_init(struct imufreq_dampfit_options *o);

struct imufreq_damped_mode {
	double freq_hz;            /* damped frequency omega / (2 pi), signed for complex input */
	double omega;              /* damped angular frequency, rad/s (signed for complex) */
	double sigma;              /* decay rate, 1/s (> 0 decays) */
	double omega_n;            /* sqrt(sigma^2 + omega^2), rad/s */
	double zeta;               /* sigma / omega_n */
	double amplitude;          /* A_k (real) or |c_k| (complex) at the window's first sample */
	double rms;                /* amplitude x RMS of e^{-sigma t} over the window: the
	                              strength used to order and select modes */
	double phase;              /* phi_k or arg c_k, rad */
	double sd_freq_hz, sd_sigma, sd_omega_n, sd_zeta;   /* 1-sigma; NaN unless refined */
	double drift;              /* rho, 1/s (common to the modes): relative rate of
	                              change of the pole (of omega_n at constant zeta) at
	                              t_ref_s; 0 unless drift_fitted */
	double sd_drift;           /* its 1-sigma; NaN unless drift_fitted */
};

struct imufreq_dampfit_result {
	size_t n_modes;            /* modes found, strongest first */
	struct imufreq_damped_mode mode[IMUFREQ_DAMPFIT_MAX_MODES];
	size_t pencil_order;       /* poles kept by the singular value test */
	int refined;               /* 1 when the NLS refinement converged */
	size_t iterations;
	double rms_residual;       /* RMS of data - model (per real component) */
	double offset_re, offset_im;   /* d (after the mean removal, plus the mean); with
	                                  the trend, its value at t_ref_s */
	double slope_re, slope_im;     /* d', per second (0 without the trend) */
	double t_ref_s;            /* time from the first sample (the window's centre) that
	                              omega, sigma, omega_n and zeta describe when
	                              drift_fitted (constant otherwise) */
	int drift_fitted;          /* 1 when the drift stage converged (o->drift) */
};

/*
 * Fit n samples re[] (+ i im[], im NULL for real data) at fs_hz. ENODATA when n is too
 * small for the order (n < 12), when a sample is not finite, or no oscillatory mode is
 * found (r->n_modes = 0); EINVAL for bad options; ENUMERIC when the SVD or eigen solver
 * fails; ENOMEM.
 */
IMUFREQ_API int imufreq_dampfit(const double *re, const double *im, size_t n, double fs_hz,
                    const struct imufreq_dampfit_options *o,
                    struct imufreq_dampfit_result *r, struct imufreq_error *err);

/*
 * The same fit from the start of the free response: the record re/im[0..n) begins at a
 * disturbance whose forcing (an impulse's pulse, a thrust tail) may still act over its
 * first samples, and a forced stretch in the window corrupts every parameter (a pulse
 * shifts the oscillation's centre, and its end starts a new response). The modes are
 * fitted from sample max_skip on (assumed free); then, for each start j = 0, 1, ... below
 * max_skip, the amplitudes and offset of those modes (poles fixed) are fitted by linear
 * least squares to samples [j, n), and the first j whose fit raises the residual sum of
 * squares over [max_skip, n) above that of the fit to [max_skip, n) alone by at most tol
 * times the energy of [max_skip, n) about its mean is the free start: earlier samples
 * are then the same free response (the excess grows with the forced stretch taken in;
 * relative to the residual it would also grow with any small model error, relative to
 * the signal it does not). Coarse to fine: at most 16 starts, then single samples back
 * from the first accepted; each is a small linear least squares. The final fit is
 * imufreq_dampfit over [*skip, n). When the late fit finds no mode, *skip = 0.
 * EINVAL for max_skip >= n or tol <= 0; otherwise as imufreq_dampfit.
 */
IMUFREQ_API int imufreq_dampfit_free_start(const double *re, const double *im, size_t n, double fs_hz,
                               size_t max_skip, double tol,
                               const struct imufreq_dampfit_options *o, size_t *skip,
                               struct imufreq_dampfit_result *r, struct imufreq_error *err);

#endif
