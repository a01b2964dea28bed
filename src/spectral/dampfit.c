/*
 * dampfit.c: damped-oscillation fit by matrix pencil (GSL SVD + nonsymmetric eigen
 * solver) and nonlinear least squares (gsl_multifit_nlinear).
 *
 * Matrix pencil, total-least-squares form (Hua & Sarkar 1990; Sarkar & Pereira, IEEE
 * Antennas Propag. Mag. 37(1), 1995): Y = U S V^T of the Hankel matrix
 * Y[r][c] = y[r + c]; with V' the first M right singular vectors, V1 = V' without its
 * last row and V2 = V' without its first, the poles z are the eigenvalues of
 * pinv(V1) V2 (M x M, real). GSL has no complex SVD or complex general eigen solver, so
 * complex data enter as two real channels sharing the poles (rows of Re y and Im y
 * stacked): the poles are then real or conjugate pairs, and the complex least-squares
 * amplitudes decide which member of each pair the signal contains.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include "imufreq/dampfit.h"
#include "cmplx.h"

#define MAX_POLES 32

void imufreq_dampfit_options_init(struct imufreq_dampfit_options *o)
{
	o->sv_threshold = 0.05;
	o->order = 0;
	o->max_order = 10;
	o->pencil_fraction = 1.0 / 3.0;
	o->max_pencil_len = 100;
	o->min_rel_amplitude = 0.1;
	o->max_zeta = 0.8;
	o->refine = 1;
	o->max_iter = 200;
	o->drift = 0;
	o->trend = 0;
}

struct fitdata {
	const double *re, *im;   /* mean-removed data */
	size_t n;
	double fs;
	double t_ref;            /* time (s from the first sample) the parameters refer to */
	size_t nm;               /* modes */
	size_t npm;              /* parameters per mode (4) */
	int cplx;
	int trend;               /* the offset has a slope (per second about t_ref) */
	int drift;               /* the modes share the drift rho, parameter ri */
	size_t ri;
};

/*
 * The model's time base. With the drift rho (relative rate of change of the pole), the
 * pole s(t) = s_c (1 + rho tau), tau = t - t_ref, so the phase and the log-envelope are
 * s_c u with the warped time u = tau + rho tau^2 / 2: a natural frequency changing
 * linearly at constant damping ratio (a coasting rocket's omega_n follows the dynamic
 * pressure, zeta hardly changes).
 */
static double warped(const struct fitdata *d, const gsl_vector *x, double tau)
{
	double rho = d->drift ? gsl_vector_get(x, d->ri) : 0.0;
	return tau + 0.5 * rho * tau * tau;
}

/*
 * Residuals model - data; parameters per mode (p0, p1, sigma, omega[, rho]), then the
 * offset. Real: e^{-sigma u} (p0 cos omega u + p1 sin omega u); complex:
 * (p0 + i p1) e^{(-sigma + i omega) u}.
 */
static int fit_f(const gsl_vector *x, void *vp, gsl_vector *f)
{
	const struct fitdata *d = vp;
	for (size_t j = 0; j < d->n; j++) {
		double tau = (double)j / d->fs - d->t_ref;
		const size_t ob = d->npm * d->nm, sb = ob + (d->cplx ? 2 : 1);
		double mr = gsl_vector_get(x, ob), mi = d->cplx ? gsl_vector_get(x, ob + 1) : 0;
		if (d->trend) {
			mr += tau * gsl_vector_get(x, sb);
			if (d->cplx)
				mi += tau * gsl_vector_get(x, sb + 1);
		}
		for (size_t k = 0; k < d->nm; k++) {
			const size_t b = d->npm * k;
			double p0 = gsl_vector_get(x, b), p1 = gsl_vector_get(x, b + 1);
			double s = gsl_vector_get(x, b + 2), w = gsl_vector_get(x, b + 3);
			double u = warped(d, x, tau);
			double e = exp(-s * u), C = cos(w * u), S = sin(w * u);
			if (d->cplx) {
				mr += e * (p0 * C - p1 * S);
				mi += e * (p0 * S + p1 * C);
			} else {
				mr += e * (p0 * C + p1 * S);
			}
		}
		gsl_vector_set(f, j, mr - d->re[j]);
		if (d->cplx)
			gsl_vector_set(f, d->n + j, mi - d->im[j]);
	}
	return GSL_SUCCESS;
}

static int fit_df(const gsl_vector *x, void *vp, gsl_matrix *J)
{
	const struct fitdata *d = vp;
	gsl_matrix_set_zero(J);
	for (size_t j = 0; j < d->n; j++) {
		double tau = (double)j / d->fs - d->t_ref, du = 0.5 * tau * tau;
		for (size_t k = 0; k < d->nm; k++) {
			const size_t b = d->npm * k;
			double p0 = gsl_vector_get(x, b), p1 = gsl_vector_get(x, b + 1);
			double s = gsl_vector_get(x, b + 2), w = gsl_vector_get(x, b + 3);
			double u = warped(d, x, tau);
			double e = exp(-s * u), C = cos(w * u), S = sin(w * u);
			if (d->cplx) {
				double re = e * (p0 * C - p1 * S), im = e * (p0 * S + p1 * C);
				gsl_matrix_set(J, j, b, e * C);
				gsl_matrix_set(J, j, b + 1, -e * S);
				gsl_matrix_set(J, j, b + 2, -u * re);
				gsl_matrix_set(J, j, b + 3, -u * im);
				gsl_matrix_set(J, d->n + j, b, e * S);
				gsl_matrix_set(J, d->n + j, b + 1, e * C);
				gsl_matrix_set(J, d->n + j, b + 2, -u * im);
				gsl_matrix_set(J, d->n + j, b + 3, u * re);
				if (d->drift) { /* dm/du = (-s + i w) m, summed over the modes */
					*gsl_matrix_ptr(J, j, d->ri) += du * (-s * re - w * im);
					*gsl_matrix_ptr(J, d->n + j, d->ri) += du * (-s * im + w * re);
				}
			} else {
				double m = e * (p0 * C + p1 * S), mw = e * (-p0 * S + p1 * C);
				gsl_matrix_set(J, j, b, e * C);
				gsl_matrix_set(J, j, b + 1, e * S);
				gsl_matrix_set(J, j, b + 2, -u * m);
				gsl_matrix_set(J, j, b + 3, u * mw);
				if (d->drift)
					*gsl_matrix_ptr(J, j, d->ri) += du * (-s * m + w * mw);
			}
		}
		const size_t ob = d->npm * d->nm, sb = ob + (d->cplx ? 2 : 1);
		gsl_matrix_set(J, j, ob, 1.0);
		if (d->cplx)
			gsl_matrix_set(J, d->n + j, ob + 1, 1.0);
		if (d->trend) {
			gsl_matrix_set(J, j, sb, tau);
			if (d->cplx)
				gsl_matrix_set(J, d->n + j, sb + 1, tau);
		}
	}
	return GSL_SUCCESS;
}

static void fill_mode(struct imufreq_damped_mode *m, double amp, double phase, double sigma,
                      double omega)
{
	memset(m, 0, sizeof *m);
	m->omega = omega;
	m->freq_hz = omega / (2.0 * M_PI);
	m->sigma = sigma;
	m->omega_n = hypot(sigma, omega);
	m->zeta = sigma / m->omega_n;
	m->amplitude = amp;
	m->phase = phase;
	m->sd_freq_hz = m->sd_sigma = m->sd_omega_n = m->sd_zeta = NAN;
	m->drift = 0.0;
	m->sd_drift = NAN;
}

/*
 * G = Y^T Y of the stacked Hankel matrix Y[r][c] = y[r + c], r < n - L, c <= L (both
 * channels' rows when im): the first row by its sums, then down each diagonal by
 * G[r+1][c+1] = G[r][c] - y[r] y[c] + y[N+r] y[N+c] (N = n - L), O(n L) in all.
 */
static void hankel_gram(const double *re, const double *im, size_t n, size_t L, gsl_matrix *G)
{
	const size_t N = n - L, cols = L + 1;
	for (size_t c = 0; c < cols; c++) {
		double s = 0;
		for (size_t k = 0; k < N; k++)
			s += re[k] * re[k + c] + (im ? im[k] * im[k + c] : 0.0);
		gsl_matrix_set(G, 0, c, s);
	}
	for (size_t r = 0; r + 1 < cols; r++)
		for (size_t c = r; c + 1 < cols; c++) {
			double d = re[N + r] * re[N + c] - re[r] * re[c];
			if (im)
				d += im[N + r] * im[N + c] - im[r] * im[c];
			gsl_matrix_set(G, r + 1, c + 1, gsl_matrix_get(G, r, c) + d);
		}
	for (size_t r = 1; r < cols; r++)
		for (size_t c = 0; c < r; c++)
			gsl_matrix_set(G, r, c, gsl_matrix_get(G, c, r));
}

/*
 * The triangular R of the stacked Hankel matrix Y = Q R (into X, cols x cols) for
 * pencil_poles; 0 or -status. Only the singular values and V are needed: those of the
 * small square R (R = U' S V^T), so the tall U is never formed. R comes from the Cholesky
 * factor of the Gram matrix Y^T Y, which the Hankel structure gives in O(n L)
 * (hankel_gram): a QR of Y was most of an analysis's fitting time. Squaring the condition
 * number costs nothing that is used: the poles come from the singular vectors whose
 * values are at least sv_threshold of the largest, accurate to about eps (s0 / s_M)^2.
 * Where the Gram matrix is not numerically positive definite (a noise-free signal of few
 * modes: Y is rank-deficient), the QR of Y is taken.
 */
static int pencil_r(const double *re, const double *im, size_t n, size_t L, gsl_matrix *X,
                    struct imufreq_error *err)
{
	size_t nch = im ? 2 : 1, rows = nch * (n - L), cols = L + 1;
	hankel_gram(re, im, n, L, X);
	int chol = gsl_linalg_cholesky_decomp1(X);
	if (chol == GSL_SUCCESS) { /* G = L L^T with L in the lower triangle: R = L^T */
		for (size_t r = 0; r < cols; r++)
			for (size_t c = r + 1; c < cols; c++) {
				gsl_matrix_set(X, r, c, gsl_matrix_get(X, c, r));
				gsl_matrix_set(X, c, r, 0.0);
			}
		return 0;
	}
	int rc = 0;
	gsl_matrix *Y = gsl_matrix_alloc(rows, cols);
	gsl_vector *tau = NULL;
	if (!Y)
		goto nomem;
	for (size_t r = 0; r < n - L; r++)
		for (size_t c = 0; c < cols; c++) {
			gsl_matrix_set(Y, r, c, re[r + c]);
			if (im)
				gsl_matrix_set(Y, n - L + r, c, im[r + c]);
		}
	tau = gsl_vector_alloc(cols);
	if (!tau)
		goto nomem;
	if (gsl_linalg_QR_decomp(Y, tau)) {
		imufreq_error_set(err, IMUFREQ_ENUMERIC, "dampfit: QR decomposition failed");
		rc = -IMUFREQ_ENUMERIC;
		goto done;
	}
	for (size_t r = 0; r < cols; r++)
		for (size_t c = 0; c < cols; c++)
			gsl_matrix_set(X, r, c, c >= r ? gsl_matrix_get(Y, r, c) : 0.0);
	goto done;
nomem:
	imufreq_error_set(err, IMUFREQ_ENOMEM, "dampfit: out of memory");
	rc = -IMUFREQ_ENOMEM;
done:
	gsl_matrix_free(Y);
	gsl_vector_free(tau);
	return rc;
}

/* The model order: o->order, else the singular values S (of cols) at least sv_threshold
 * of the largest; at most max_order, L - 1 and MAX_POLES. */
static size_t pencil_order(const gsl_vector *S, size_t cols, size_t L,
                           const struct imufreq_dampfit_options *o)
{
	double s0 = gsl_vector_get(S, 0);
	size_t M = 0;
	if (o->order)
		M = o->order;
	else
		while (M < cols && gsl_vector_get(S, M) >= o->sv_threshold * s0 && s0 > 0)
			M++;
	if (M > o->max_order)
		M = o->max_order;
	if (M > L - 1)
		M = L - 1;
	if (M > MAX_POLES)
		M = MAX_POLES;
	return M;
}

/* The M poles z from the right singular vectors V (rows 0..L): the eigenvalues of
 * A = pinv(V1) V2 = (V1^T V1)^-1 V1^T V2 (V1^T V1 is SPD and well conditioned). M or
 * -status. */
static int pencil_eigen(const gsl_matrix *V, size_t L, size_t M, double complex *z,
                        struct imufreq_error *err)
{
	int rc = -IMUFREQ_ENOMEM;
	gsl_matrix *B = gsl_matrix_alloc(M, M);
	gsl_matrix *Cm = gsl_matrix_alloc(M, M);
	gsl_eigen_nonsymm_workspace *ew = gsl_eigen_nonsymm_alloc(M);
	gsl_vector_complex *ev = gsl_vector_complex_alloc(M);
	if (!B || !Cm || !ew || !ev) {
		imufreq_error_set(err, IMUFREQ_ENOMEM, "dampfit: out of memory");
		goto done;
	}
	gsl_matrix_const_view V1 = gsl_matrix_const_submatrix(V, 0, 0, L, M);
	gsl_matrix_const_view V2 = gsl_matrix_const_submatrix(V, 1, 0, L, M);
	gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, &V1.matrix, &V1.matrix, 0.0, B);
	gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, &V1.matrix, &V2.matrix, 0.0, Cm);
	if (gsl_linalg_cholesky_decomp1(B)) {
		imufreq_error_set(err, IMUFREQ_ENUMERIC, "dampfit: pencil matrix is singular");
		rc = -IMUFREQ_ENUMERIC;
		goto done;
	}
	for (size_t c = 0; c < M; c++) {
		gsl_vector_view col = gsl_matrix_column(Cm, c);
		gsl_linalg_cholesky_svx(B, &col.vector);
	}
	if (gsl_eigen_nonsymm(Cm, ev, ew)) {
		imufreq_error_set(err, IMUFREQ_ENUMERIC, "dampfit: eigenvalues did not converge");
		rc = -IMUFREQ_ENUMERIC;
		goto done;
	}
	for (size_t i = 0; i < M; i++) {
		gsl_complex e = gsl_vector_complex_get(ev, i);
		z[i] = CMPLX(GSL_REAL(e), GSL_IMAG(e));
	}
	rc = (int)M;
done:
	gsl_matrix_free(B);
	gsl_matrix_free(Cm);
	if (ew)
		gsl_eigen_nonsymm_free(ew);
	gsl_vector_complex_free(ev);
	return rc;
}

/* Matrix pencil poles of the stacked Hankel matrix; returns their count or -status. */
static int pencil_poles(const double *re, const double *im, size_t n,
                        const struct imufreq_dampfit_options *o, double complex *z,
                        size_t *order, struct imufreq_error *err)
{
	size_t L = (size_t)(o->pencil_fraction * (double)n);
	if (L > o->max_pencil_len)
		L = o->max_pencil_len;
	if (L < 3)
		L = 3;
	size_t nch = im ? 2 : 1, rows = nch * (n - L), cols = L + 1;
	if (rows < cols) {
		imufreq_error_set(err, IMUFREQ_EINVAL,
				  "dampfit: pencil %zu too long for %zu samples", L, n);
		return -IMUFREQ_EINVAL;
	}
	int rc = -IMUFREQ_ENOMEM;
	gsl_matrix *V = gsl_matrix_alloc(cols, cols);
	gsl_matrix *X = gsl_matrix_alloc(cols, cols);
	gsl_vector *S = gsl_vector_alloc(cols), *work = gsl_vector_alloc(cols);
	if (!V || !X || !S || !work) {
		imufreq_error_set(err, IMUFREQ_ENOMEM, "dampfit: out of memory");
		goto done;
	}
	if ((rc = pencil_r(re, im, n, L, X, err)))
		goto done;
	if (gsl_linalg_SV_decomp(X, V, S, work)) {
		imufreq_error_set(err, IMUFREQ_ENUMERIC, "dampfit: SVD failed");
		rc = -IMUFREQ_ENUMERIC;
		goto done;
	}
	size_t M = pencil_order(S, cols, L, o);
	*order = M;
	rc = M ? pencil_eigen(V, L, M, z, err) : 0;
done:
	gsl_matrix_free(V);
	gsl_matrix_free(X);
	gsl_vector_free(S);
	gsl_vector_free(work);
	return rc;
}

/* A linear least-squares problem of ne equations in nu unknowns and its GSL workspace
 * (ls_amplitudes, fixed_pole_rss); lsq_alloc leaves every member NULL or allocated. */
struct lsq {
	gsl_matrix *A, *cov;
	gsl_vector *y, *x;
	gsl_multifit_linear_workspace *w;
};

static void lsq_free(struct lsq *q)
{
	gsl_matrix_free(q->A);
	gsl_matrix_free(q->cov);
	gsl_vector_free(q->y);
	gsl_vector_free(q->x);
	if (q->w)
		gsl_multifit_linear_free(q->w);
}

static int lsq_alloc(struct lsq *q, size_t ne, size_t nu)
{
	q->A = gsl_matrix_alloc(ne, nu);
	q->cov = gsl_matrix_alloc(nu, nu);
	q->y = gsl_vector_alloc(ne);
	q->x = gsl_vector_alloc(nu);
	q->w = gsl_multifit_linear_alloc(ne, nu);
	return q->A && q->cov && q->y && q->x && q->w ? IMUFREQ_OK : IMUFREQ_ENOMEM;
}

/*
 * Complex least-squares amplitudes of y[j] = d + sum_i c_i z_i^j (d: pole z = 1), as a
 * real system of 2n equations in 2(P + 1) unknowns. c[P] receives d.
 */
static int ls_amplitudes(const double *re, const double *im, size_t n, const double complex *z,
                         size_t P, double complex *c, struct imufreq_error *err)
{
	size_t nu = 2 * (P + 1), ne = 2 * n;
	struct lsq q;
	int rc = lsq_alloc(&q, ne, nu);
	gsl_matrix *A = q.A;
	gsl_vector *y = q.y, *x = q.x;
	if (rc) {
		rc = imufreq_error_set(err, rc, "dampfit: out of memory");
		goto done;
	}
	for (size_t i = 0; i <= P; i++) {
		double complex zi = i < P ? z[i] : 1.0, pw = 1.0;
		for (size_t j = 0; j < n; j++) {
			/* c z^j = (a + i b)(u + i v): Re = a u - b v, Im = a v + b u. */
			double u = creal(pw), v = cimag(pw);
			gsl_matrix_set(A, j, 2 * i, u);
			gsl_matrix_set(A, j, 2 * i + 1, -v);
			gsl_matrix_set(A, n + j, 2 * i, v);
			gsl_matrix_set(A, n + j, 2 * i + 1, u);
			pw *= zi;
		}
	}
	for (size_t j = 0; j < n; j++) {
		gsl_vector_set(y, j, re[j]);
		gsl_vector_set(y, n + j, im ? im[j] : 0.0);
	}
	double chisq;
	if (gsl_multifit_linear(A, y, x, q.cov, &chisq, q.w)) {
		rc = imufreq_error_set(err, IMUFREQ_ENUMERIC, "dampfit: amplitude fit failed");
		goto done;
	}
	for (size_t i = 0; i <= P; i++)
		c[i] = CMPLX(gsl_vector_get(x, 2 * i), gsl_vector_get(x, 2 * i + 1));
done:
	lsq_free(&q);
	return rc;
}

/* Strongest first by RMS over the window (a heavily damped mode can start large). */
static int cmp_amp(const void *a, const void *b)
{
	const struct imufreq_damped_mode *x = a, *y = b;
	return (x->rms < y->rms) - (x->rms > y->rms);
}

/* RMS of e^{-sigma t} over the n samples (geometric sum of e^{-2 sigma j / fs}). */
static double window_rms(double sigma, double fs, size_t n)
{
	double q = exp(-2.0 * sigma / fs), sum;
	if (fabs(1.0 - q) < 1e-12)
		sum = (double)n;
	else
		sum = -expm1((double)n * log(q)) / (1.0 - q);
	return sqrt(sum / (double)n);
}

/* The NLS start x from r (parameters per mode at the centre t_ref, the drift, the offset
 * and slope). */
static void nls_start(const struct fitdata *d, const struct imufreq_dampfit_result *r,
                      size_t noff, gsl_vector *x)
{
	const size_t nm = d->nm, npm = d->npm;
	const double t_ref = d->t_ref;
	const int cplx = d->cplx, drift = d->drift;
	for (size_t k = 0; k < nm; k++) {
		const struct imufreq_damped_mode *m = &r->mode[k];
		/* From the first sample (u = u0) to the centre (u = 0). */
		double rho = drift ? m->drift : 0.0, u0 = -t_ref + 0.5 * rho * t_ref * t_ref;
		double ac = m->amplitude * exp(m->sigma * u0), phc = m->phase - m->omega * u0;
		const size_t b = npm * k;
		/* Real: A cos(w u + phi) = a cos w u + b sin w u, a = A cos phi, b = -A sin phi. */
		gsl_vector_set(x, b, ac * cos(phc));
		gsl_vector_set(x, b + 1, (cplx ? 1 : -1) * ac * sin(phc));
		gsl_vector_set(x, b + 2, m->sigma);
		gsl_vector_set(x, b + 3, m->omega);
	}
	if (drift)
		gsl_vector_set(x, d->ri, r->mode[0].drift);
	gsl_vector_set(x, npm * nm, r->offset_re);
	if (cplx)
		gsl_vector_set(x, npm * nm + 1, r->offset_im);
	if (d->trend) {
		gsl_vector_set(x, npm * nm + noff, r->slope_re);
		if (cplx)
			gsl_vector_set(x, npm * nm + noff + 1, r->slope_im);
	}
}

/* The converged parameters xs (covariance cov scaled by s2) back into r: per mode at the
 * first sample with its standard errors, the offset and slope. */
static void nls_results(const struct fitdata *d, const gsl_vector *xs, const gsl_matrix *cov,
                        double s2, size_t noff, struct imufreq_dampfit_result *r)
{
	const size_t nm = d->nm, npm = d->npm, ri = d->ri, n = d->n;
	const double t_ref = d->t_ref, fs = d->fs;
	const int cplx = d->cplx, drift = d->drift;
	for (size_t k = 0; k < nm; k++) {
		const size_t b = npm * k;
		double p0 = gsl_vector_get(xs, b), p1 = gsl_vector_get(xs, b + 1);
		double s = gsl_vector_get(xs, b + 2), om = gsl_vector_get(xs, b + 3);
		double rho = drift ? gsl_vector_get(xs, ri) : 0.0;
		double amp, ph;
		if (cplx) {
			amp = hypot(p0, p1);
			ph = atan2(p1, p0);
		} else {
			if (om < 0) { /* the same real oscillation with the sign of omega flipped */
				om = -om;
				p1 = -p1;
			}
			amp = hypot(p0, p1);
			ph = atan2(-p1, p0);
		}
		/* Back to the first sample for amplitude and phase. */
		double u0 = -t_ref + 0.5 * rho * t_ref * t_ref;
		struct imufreq_damped_mode *m = &r->mode[k];
		fill_mode(m, amp * exp(-s * u0), ph + om * u0, s, om);
		m->rms = m->amplitude * window_rms(s, fs, n);
		double vs = s2 * gsl_matrix_get(cov, b + 2, b + 2);
		double vw = s2 * gsl_matrix_get(cov, b + 3, b + 3);
		double cs = s2 * gsl_matrix_get(cov, b + 2, b + 3);
		double wn = m->omega_n, wn3 = wn * wn * wn;
		/* Gradients: d wn = (s ds + w dw)/wn; d zeta = (w^2 ds - s w dw)/wn^3. */
		double gs = s / wn, gw = om / wn, zs = om * om / wn3, zw = -s * om / wn3;
		m->sd_sigma = sqrt(vs);
		m->sd_freq_hz = sqrt(vw) / (2.0 * M_PI);
		m->sd_omega_n = sqrt(fmax(0.0, gs * gs * vs + gw * gw * vw + 2 * gs * gw * cs));
		m->sd_zeta = sqrt(fmax(0.0, zs * zs * vs + zw * zw * vw + 2 * zs * zw * cs));
		m->drift = rho;
		m->sd_drift = drift ? sqrt(s2 * gsl_matrix_get(cov, ri, ri)) : (double)NAN;
	}
	r->offset_re = gsl_vector_get(xs, npm * nm);
	r->offset_im = cplx ? gsl_vector_get(xs, npm * nm + 1) : 0.0;
	if (d->trend) {
		r->slope_re = gsl_vector_get(xs, npm * nm + noff);
		r->slope_im = cplx ? gsl_vector_get(xs, npm * nm + noff + 1) : 0.0;
	}
}

/*
 * One NLS stage over r->mode[0..n_modes-1] and the offset, the parameters referred to the
 * window's centre t_ref (the modes in r, as everywhere in the result, are referred to the
 * first sample for amplitude and phase): with drift, each mode's relative drift rho
 * too, started at r's drift. Returns IMUFREQ_ENOMEM, else OK with *ok = 1 when the
 * stage converged to finite values and r was replaced.
 */
static int nls_stage(const double *re, const double *im, size_t n, double fs,
                     const struct imufreq_dampfit_options *o, int drift,
                     struct imufreq_dampfit_result *r, int *ok)
{
	const int cplx = im != NULL;
	const size_t nm = r->n_modes, npm = 4, noff = cplx ? 2 : 1,
	             np = npm * nm + (o->trend ? 2 : 1) * noff + (drift ? 1 : 0),
	             nr = cplx ? 2 * n : n, ri = np - 1;
	*ok = 0;
	if (nr <= np + 2)
		return IMUFREQ_OK;
	const double t_ref = 0.5 * (double)(n - 1) / fs;
	struct fitdata d = {re, im, n, fs, t_ref, nm, npm, cplx, o->trend, drift, ri};
	gsl_vector *x = gsl_vector_alloc(np);
	gsl_matrix *cov = gsl_matrix_alloc(np, np);
	gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
	gsl_multifit_nlinear_workspace *w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust,
	                                                               &par, nr, np);
	int rc = IMUFREQ_OK;
	if (!x || !cov || !w) {
		rc = IMUFREQ_ENOMEM;
		goto done;
	}
	nls_start(&d, r, noff, x);
	gsl_multifit_nlinear_fdf fdf;
	fdf.f = fit_f;
	fdf.df = fit_df;
	fdf.fvv = NULL;
	fdf.n = nr;
	fdf.p = np;
	fdf.params = &d;
	if (gsl_multifit_nlinear_init(x, &fdf, w))
		goto done;
	int info;
	int st = gsl_multifit_nlinear_driver(o->max_iter, 1e-10, 1e-10, 0.0, NULL, NULL, &info, w);
	r->iterations += gsl_multifit_nlinear_niter(w);
	if (st != GSL_SUCCESS)
		goto done;
	const gsl_vector *xs = gsl_multifit_nlinear_position(w);
	const gsl_vector *fr = gsl_multifit_nlinear_residual(w);
	double chisq;
	gsl_blas_ddot(fr, fr, &chisq);
	if (gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov))
		goto done;
	double s2 = chisq / (double)(nr - np);
	for (size_t i = 0; i < np; i++)
		if (!isfinite(gsl_vector_get(xs, i)))
			goto done;
	nls_results(&d, xs, cov, s2, noff, r);
	r->rms_residual = sqrt(chisq / (double)nr);
	r->t_ref_s = t_ref;
	*ok = 1;
done:
	gsl_vector_free(x);
	gsl_matrix_free(cov);
	if (w)
		gsl_multifit_nlinear_free(w);
	return rc;
}

/*
 * NLS refinement; sets r->refined (and r->drift_fitted). With o->drift, a second stage
 * adds the modes' common drift, started from the constant-parameter fit (or from the
 * pencil when that did not converge); a chirp started from a constant-frequency estimate
 * converges that way. When the drift stage fails or is no better, the constant fit
 * stands.
 */
static int refine(const double *re, const double *im, size_t n, double fs,
                  const struct imufreq_dampfit_options *o, struct imufreq_dampfit_result *r)
{
	int ok;
	int rc = nls_stage(re, im, n, fs, o, 0, r, &ok);
	if (rc)
		return rc;
	r->refined = ok;
	/* Without convergence of the constant fit, the drift stage starts from the pencil. */
	if (!o->drift)
		return IMUFREQ_OK;
	/*
	 * A constant-parameter fit represents a chirp by neighbouring modes (4.8 and 4.2 Hz
	 * for a line drifting from 5.1 to 3.6 Hz); with the drift they are one mode and
	 * would make the problem degenerate. Modes of the same sign within 25 % of a
	 * stronger one are left out of the drift stage.
	 */
	struct imufreq_dampfit_result r2 = *r;
	r2.n_modes = 0;
	for (size_t k = 0; k < r->n_modes; k++) {
		const struct imufreq_damped_mode *m = &r->mode[k];
		int near = 0;
		for (size_t i = 0; i < r2.n_modes && !near; i++)
			near = m->omega * r2.mode[i].omega > 0 &&
			       fabs(m->omega / r2.mode[i].omega - 1) < 0.25;
		if (!near)
			r2.mode[r2.n_modes++] = *m;
	}
	rc = nls_stage(re, im, n, fs, o, 1, &r2, &ok);
	if (rc)
		return rc;
	/*
	 * Kept only when it is a better description of the same kind: each pole keeps its
	 * sign over the window (|rho| T / 2 < 0.5), stays oscillatory (as the pencil's
	 * selection), and the residual is at most half again the constant fit's (which may
	 * have more modes: the neighbours that stood in for the chirp).
	 */
	const double T = (double)n / fs;
	if (ok && fabs(r2.mode[0].drift) * T < 1.0 &&
	    (!r->refined || r2.rms_residual <= 1.5 * r->rms_residual)) {
		for (size_t k = 0; k < r2.n_modes && ok; k++) {
			const struct imufreq_damped_mode *m = &r2.mode[k];
			ok = fabs(m->omega) * T >= M_PI && fabs(m->omega) <= 0.8 * M_PI * fs &&
			     fabs(m->zeta) < o->max_zeta;
		}
		if (ok) {
			r2.drift_fitted = 1;
			r2.refined = 1;
			*r = r2;
		}
	}
	return IMUFREQ_OK;
}

/* The options and the sample count imufreq_dampfit needs (EINVAL, ENODATA). */
static int dampfit_check(size_t n, double fs_hz, const struct imufreq_dampfit_options *o,
                         struct imufreq_error *err)
{
	if (!(fs_hz > 0) || !(o->sv_threshold > 0 && o->sv_threshold < 1) ||
	    !(o->pencil_fraction > 0 && o->pencil_fraction < 1) || o->max_order < 1 ||
	    !(o->min_rel_amplitude >= 0 && o->min_rel_amplitude < 1) || !(o->max_zeta > 0))
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "dampfit: bad options (fs %g, threshold %g, fraction %g)",
		                         fs_hz, o->sv_threshold, o->pencil_fraction);
	if (n < 12)
		return imufreq_error_set(err, IMUFREQ_ENODATA,
		                         "dampfit: %zu samples are too few (need 12)", n);
	return IMUFREQ_OK;
}

/* The means of re and im (*mi = 0 without im); ENODATA at a missing sample. */
static int dampfit_means(const double *re, const double *im, size_t n, double *mr_out,
                         double *mi_out, struct imufreq_error *err)
{
	double mr = 0, mi = 0;
	for (size_t j = 0; j < n; j++) {
		if (!isfinite(re[j]) || (im && !isfinite(im[j])))
			return imufreq_error_set(err, IMUFREQ_ENODATA,
			                         "dampfit: sample %zu is missing (not finite)", j);
		mr += re[j];
		mi += im ? im[j] : 0.0;
	}
	*mr_out = mr / (double)n;
	*mi_out = mi / (double)n;
	return IMUFREQ_OK;
}

/* The slopes sum tau x / sum tau^2 (tau = t - tc) of re and im. */
static void dampfit_slopes(const double *re, const double *im, size_t n, double fs_hz,
                           double tc, double *br_out, double *bi_out)
{
	double stt = 0, br = 0, bi = 0;
	for (size_t j = 0; j < n; j++) {
		double tau = (double)j / fs_hz - tc;
		stt += tau * tau;
		br += tau * re[j];
		bi += im ? tau * im[j] : 0.0;
	}
	*br_out = br / stt;
	*bi_out = bi / stt;
}

/* Of the npole pencil poles z, the oscillatory ones (at least half a cycle in the
 * window of n samples) into keep; their count. */
static size_t oscillatory_poles(const double complex *z, int npole, int cplx, size_t n,
                                double fs_hz, const struct imufreq_dampfit_options *o,
                                double complex *keep)
{
	const double T = (double)n / fs_hz;
	size_t P = 0;
	for (int i = 0; i < npole; i++) {
		if (cabs(z[i]) == 0)
			continue;
		double complex s = clog(z[i]) * fs_hz;
		double w = fabs(cimag(s)), zeta = -creal(s) / cabs(s);
		if (w * T < M_PI || w > 0.8 * M_PI * fs_hz || !(fabs(zeta) < o->max_zeta))
			continue;
		/* Real data: one member of each conjugate pair (paired below); a real negative
		 * eigenvalue is no pair and no oscillation (it sits at Nyquist, dropped above). */
		if (!cplx && !(cimag(z[i]) > 1e-9 * cabs(z[i])))
			continue;
		keep[P++] = z[i];
	}
	return P;
}

/* The RMS residual of the pencil model: the nb basis poles with amplitudes cb and offset
 * cb[nb], against yr, yi. */
static double pencil_residual(const double *yr, const double *yi, size_t n,
                              const double complex *basis, size_t nb, const double complex *cb)
{
	double ss = 0;
	double complex pw[2 * MAX_POLES];
	for (size_t i = 0; i < nb; i++)
		pw[i] = 1.0;
	for (size_t j = 0; j < n; j++) {
		double complex m = cb[nb];
		for (size_t i = 0; i < nb; i++) {
			m += cb[i] * pw[i];
			pw[i] *= basis[i];
		}
		ss += gsl_pow_2(creal(m) - yr[j]) +
		      (yi ? gsl_pow_2(cimag(m) - yi[j]) : 0.0);
	}
	return sqrt(ss / (double)(yi ? 2 * n : n));
}

/* The modes of the P kept poles (r->mode, strongest first, those of at least
 * min_rel_amplitude of the strongest RMS), their amplitudes by linear least squares,
 * the offset and the residual. */
static int pencil_modes(const double *yr, const double *yi, size_t n, double fs_hz,
                        const struct imufreq_dampfit_options *o, const double complex *keep,
                        size_t P, struct imufreq_dampfit_result *r, struct imufreq_error *err)
{
	/* For real data the amplitude fit needs both members of each pair. */
	double complex basis[2 * MAX_POLES + 1];
	size_t nb = 0;
	for (size_t i = 0; i < P; i++) {
		basis[nb++] = keep[i];
		if (!yi)
			basis[nb++] = conj(keep[i]);
	}
	double complex cb[2 * MAX_POLES + 2];
	int rc = ls_amplitudes(yr, yi, n, basis, nb, cb, err);
	if (rc)
		return rc;
	struct imufreq_damped_mode modes[MAX_POLES];
	double rms[MAX_POLES], amax = 0;
	for (size_t i = 0; i < P; i++) {
		double complex s = clog(keep[i]) * fs_hz;
		double complex ci = yi ? cb[i] : cb[2 * i];
		double amp = yi ? cabs(ci) : 2.0 * cabs(ci);
		fill_mode(&modes[i], amp, carg(ci), -creal(s), cimag(s));
		rms[i] = amp * window_rms(-creal(s), fs_hz, n);
		modes[i].rms = rms[i];
		amax = fmax(amax, rms[i]);
	}
	r->offset_re = creal(cb[nb]);
	r->offset_im = cimag(cb[nb]);
	qsort(modes, P, sizeof modes[0], cmp_amp);
	for (size_t i = 0; i < P && r->n_modes < IMUFREQ_DAMPFIT_MAX_MODES; i++)
		if (modes[i].rms >= o->min_rel_amplitude * amax)
			r->mode[r->n_modes++] = modes[i];
	/* Residual of the pencil model (replaced by the refined one). */
	r->rms_residual = pencil_residual(yr, yi, n, basis, nb, cb);
	return IMUFREQ_OK;
}

int imufreq_dampfit(const double *re, const double *im, size_t n, double fs_hz,
                    const struct imufreq_dampfit_options *o,
                    struct imufreq_dampfit_result *r, struct imufreq_error *err)
{
	if (!re || !o || !r)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "dampfit: NULL argument");
	memset(r, 0, sizeof *r);
	double mr = 0, mi = 0;
	int rc = dampfit_check(n, fs_hz, o, err);
	if (rc || (rc = dampfit_means(re, im, n, &mr, &mi, err)))
		return rc;
	/* With the trend, the least-squares line about the centre (the mean and the slope
	 * sum tau x / sum tau^2, tau = t - t_c) comes out before the pencil. */
	const double tc = 0.5 * (double)(n - 1) / fs_hz;
	double br = 0, bi = 0;
	if (o->trend)
		dampfit_slopes(re, im, n, fs_hz, tc, &br, &bi);
	double *y = malloc(2 * n * sizeof *y);
	if (!y)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "dampfit: out of memory");
	double *yr = y, *yi = im ? y + n : NULL;
	for (size_t j = 0; j < n; j++) {
		double tau = (double)j / fs_hz - tc;
		yr[j] = re[j] - mr - br * tau;
		if (yi)
			yi[j] = im[j] - mi - bi * tau;
	}
	double complex z[MAX_POLES], keep[MAX_POLES + 1];
	int npole = pencil_poles(yr, yi, n, o, z, &r->pencil_order, err);
	if (npole < 0) {
		rc = -npole;
		goto done;
	}
	size_t P = oscillatory_poles(z, npole, im != NULL, n, fs_hz, o, keep);
	if (P == 0) {
		rc = imufreq_error_set(err, IMUFREQ_ENODATA,
		                       "dampfit: no oscillatory mode (pencil order %zu)",
		                       r->pencil_order);
		goto done;
	}
	if ((rc = pencil_modes(yr, yi, n, fs_hz, o, keep, P, r, err)))
		goto done;
	if (o->refine) {
		rc = refine(yr, yi, n, fs_hz, o, r);
		if (rc) {
			imufreq_error_set(err, rc, "dampfit: out of memory");
			goto done;
		}
		qsort(r->mode, r->n_modes, sizeof r->mode[0], cmp_amp);
	}
	r->offset_re += mr;
	r->offset_im += mi;
	r->slope_re += br;
	r->slope_im += bi;
	if (!r->drift_fitted)
		r->t_ref_s = 0.5 * (double)(n - 1) / fs_hz;
done:
	free(y);
	return rc;
}

/*
 * Residual sum of squares, over samples [c, n), of the least-squares fit of the modes of
 * r (poles, drifts and their reference time fixed; amplitudes and offset free) to the
 * samples [j, n) of y (mean-removed, y[0] is r's first sample; j <= c). A linear
 * problem: the design matrix is the NLS Jacobian's amplitude and offset columns.
 */
static int fixed_pole_rss(const double *re, const double *im, size_t n, double fs,
                          const struct imufreq_dampfit_result *r, int trend, size_t j,
                          size_t c, double *rss)
{
	const int cplx = im != NULL;
	const size_t m = n - j, noff = cplx ? 2 : 1, ob = 2 * r->n_modes,
	             nu = ob + (trend ? 2 : 1) * noff, ne = cplx ? 2 * m : m;
	*rss = HUGE_VAL;
	if (ne <= nu + 2)
		return IMUFREQ_OK;
	struct lsq q;
	int rc = lsq_alloc(&q, ne, nu);
	gsl_matrix *A = q.A;
	gsl_vector *y = q.y, *x = q.x;
	if (rc)
		goto done;
	gsl_matrix_set_zero(A);
	for (size_t i = 0; i < m; i++) {
		double tau = (double)(i + j) / fs - r->t_ref_s;
		for (size_t k = 0; k < r->n_modes; k++) {
			const struct imufreq_damped_mode *md = &r->mode[k];
			double u = tau + 0.5 * md->drift * tau * tau;
			double e = exp(-md->sigma * u), C = cos(md->omega * u), S = sin(md->omega * u);
			gsl_matrix_set(A, i, 2 * k, e * C);
			gsl_matrix_set(A, i, 2 * k + 1, cplx ? -e * S : e * S);
			if (cplx) {
				gsl_matrix_set(A, m + i, 2 * k, e * S);
				gsl_matrix_set(A, m + i, 2 * k + 1, e * C);
			}
		}
		gsl_matrix_set(A, i, ob, 1.0);
		if (trend)
			gsl_matrix_set(A, i, ob + noff, tau);
		gsl_vector_set(y, i, re[i + j]);
		if (cplx) {
			gsl_matrix_set(A, m + i, ob + 1, 1.0);
			if (trend)
				gsl_matrix_set(A, m + i, ob + noff + 1, tau);
			gsl_vector_set(y, m + i, im[i + j]);
		}
	}
	double chisq;
	if (gsl_multifit_linear(A, y, x, q.cov, &chisq, q.w))
		goto done;
	double ss = 0;
	for (size_t i = c - j; i < m; i++) {
		gsl_vector_const_view row = gsl_matrix_const_row(A, i);
		double f;
		gsl_blas_ddot(&row.vector, x, &f);
		ss += gsl_pow_2(f - gsl_vector_get(y, i));
		if (cplx) {
			gsl_vector_const_view ri = gsl_matrix_const_row(A, m + i);
			gsl_blas_ddot(&ri.vector, x, &f);
			ss += gsl_pow_2(f - gsl_vector_get(y, m + i));
		}
	}
	*rss = ss;
done:
	lsq_free(&q);
	return rc;
}

int imufreq_dampfit_free_start(const double *re, const double *im, size_t n, double fs_hz,
                               size_t max_skip, double tol,
                               const struct imufreq_dampfit_options *o, size_t *skip,
                               struct imufreq_dampfit_result *r, struct imufreq_error *err)
{
	if (!re || !o || !r || !skip)
		return imufreq_error_set(err, IMUFREQ_EINVAL, "dampfit: NULL argument");
	*skip = 0;
	if (!(tol > 0) || max_skip >= n)
		return imufreq_error_set(err, IMUFREQ_EINVAL,
		                         "dampfit: bad free-start search (skip %zu of %zu, tol %g)",
		                         max_skip, n, tol);
	/* The latest start: its fit describes the free response if any part does. */
	struct imufreq_dampfit_result late;
	late.n_modes = 0;
	int rc = max_skip ? imufreq_dampfit(re + max_skip, im ? im + max_skip : NULL,
	                                    n - max_skip, fs_hz, o, &late, NULL) : IMUFREQ_ENODATA;
	if (rc == IMUFREQ_ENOMEM)
		return imufreq_error_set(err, rc, "dampfit: out of memory");
	size_t best = 0;
	if (rc == IMUFREQ_OK && late.n_modes > 0) {
		/* Its modes referred to the whole record's first sample. */
		late.t_ref_s += (double)max_skip / fs_hz;
		double ref;
		rc = fixed_pole_rss(re, im, n, fs_hz, &late, o->trend, max_skip, max_skip, &ref);
		double en = 0, mr = 0, mi = 0;
		for (size_t i = max_skip; i < n; i++) {
			mr += re[i];
			mi += im ? im[i] : 0.0;
		}
		mr /= (double)(n - max_skip);
		mi /= (double)(n - max_skip);
		for (size_t i = max_skip; i < n; i++)
			en += gsl_pow_2(re[i] - mr) + (im ? gsl_pow_2(im[i] - mi) : 0.0);
		best = max_skip;
		/* The earliest start that keeps the common tail's residual within tol of its
		 * energy: a coarse pass (at most 16 starts), then one step back sample by
		 * sample (the excess grows with the forced stretch taken in). */
		size_t step = max_skip / 16 > 1 ? max_skip / 16 : 1, lo = 0;
		for (int pass = 0; pass < 2 && !rc && isfinite(ref); pass++) {
			const size_t by = pass ? 1 : step, hi = best;
			for (size_t j = lo; !rc && j < hi; j += by) {
				double ss;
				rc = fixed_pole_rss(re, im, n, fs_hz, &late, o->trend, j, max_skip, &ss);
				if (!rc && ss - ref <= tol * en) {
					best = j;
					break;
				}
				lo = j + 1; /* after the last start refused */
			}
			if (step == 1)
				break;
		}
		if (rc)
			return imufreq_error_set(err, rc, "dampfit: out of memory");
	}
	*skip = best;
	if (best == max_skip && max_skip > 0 && rc == IMUFREQ_OK && late.n_modes > 0) {
		/* The late fit is the fit from there (its reference time back to its own). */
		late.t_ref_s -= (double)max_skip / fs_hz;
		*r = late;
		return IMUFREQ_OK;
	}
	return imufreq_dampfit(re + best, im ? im + best : NULL, n - best, fs_hz, o, r, err);
}
