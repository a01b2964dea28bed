/*
 * U.S. Standard Atmosphere 1976 (NASA-TM-X-74335), 0 to 86 km geometric altitude.
 *
 * The standard is defined in geopotential altitude H = r0 z / (r0 + z) by seven layers of
 * constant molecular-scale temperature gradient; pressure follows the hydrostatic equation
 * in closed form per layer (standard, eqs. 33a/33b):
 *   T = Tb + L (H - Hb),  p = pb (Tb/T)^(g0 M0 / (R* L))  (L != 0),
 *   p = pb exp(-g0 M0 (H - Hb) / (R* Tb))                    (L == 0).
 * Above 80 km the standard distinguishes kinetic from molecular-scale temperature (M/M0 < 1);
 * we use the molecular-scale temperature throughout (0.04 % at 86 km, negligible for rocket
 * aerodynamics), so T, a and mu are the "TM" values there.
 */
#include <math.h>

#include "imufreq/atmosphere.h"

#define G0 9.80665            /* m/s^2 */
#define R0 6356766.0          /* m, effective earth radius of the 1976 standard */
#define RSTAR 8.31432         /* J/(mol K), the 1976 value (not CODATA) */
#define M0 28.9644e-3         /* kg/mol */
#define GMR (G0 * M0 / RSTAR) /* K/m: 34.163195 K/km */
#define RAIR (RSTAR / M0)     /* 287.053 J/(kg K) */
#define GAMMA 1.4
#define SUTH_BETA 1.458e-6    /* kg/(m s K^1/2) */
#define SUTH_S 110.4          /* K */

#define Z_MIN (-5000.0)
#define Z_MAX 86000.0

struct layer {
	double hb;  /* base geopotential altitude, m' */
	double lr;  /* dT/dH, K/m' */
	double tb;  /* base temperature, K */
	double pb;  /* base pressure, Pa */
};

/*
 * Base pressures chained from p0 = 101325 Pa through the layer equations with the constants
 * above (in double precision); they match the standard's printed p/p0 column
 * (2.233611e-1, 5.403295e-2, ...) to its 7 digits. tests/test_atmosphere.c checks continuity.
 */
static const struct layer layers[7] = {
	{0.0, -6.5e-3, 288.15, 101325.0},
	{11000.0, 0.0, 216.65, 22632.06397346292},
	{20000.0, 1.0e-3, 216.65, 5474.888669677776},
	{32000.0, 2.8e-3, 228.65, 868.0186847552283},
	{47000.0, 0.0, 270.65, 110.90630555496597},
	{51000.0, -2.8e-3, 270.65, 66.93887311868731},
	{71000.0, -2.0e-3, 214.65, 3.956420428040728},
};
/* Top of layer 6: H = 84852 m' (86 km geometric), T = 186.946 K. */
#define H_TOP 84852.0
#define T_TOP 186.946
#define P_TOP 0.3733835899762155

static double geopotential(double z)
{
	return R0 * z / (R0 + z);
}

static double geometric(double h)
{
	return R0 * h / (R0 - h);
}

static void fill_from_tp(double z, double h, double t, double p, struct imufreq_atm *out)
{
	out->z_m = z;
	out->h_m = h;
	out->t_k = t;
	out->p_pa = p;
	out->rho_kgm3 = p / (RAIR * t);
	out->a_mps = sqrt(GAMMA * RAIR * t);
	out->mu_pas = SUTH_BETA * t * sqrt(t) / (t + SUTH_S);
	out->nu_m2s = out->mu_pas / out->rho_kgm3;
	double f = R0 / (R0 + z);
	out->g_mps2 = G0 * f * f;
}

/* Standard layers; h above H_TOP continues isothermally (the documented extrapolation). */
static void eval_h(double z, double h, struct imufreq_atm *out)
{
	if (h >= H_TOP) {
		double p = P_TOP * exp(-GMR * (h - H_TOP) / T_TOP);
		fill_from_tp(z, h, T_TOP, p, out);
		return;
	}
	int i = 6;
	while (i > 0 && h < layers[i].hb)
		i--;
	const struct layer *l = &layers[i];
	double t, p;
	if (l->lr == 0.0) {
		t = l->tb;
		p = l->pb * exp(-GMR * (h - l->hb) / l->tb);
	} else {
		t = l->tb + l->lr * (h - l->hb);
		p = l->pb * pow(l->tb / t, GMR / l->lr);
	}
	fill_from_tp(z, h, t, p, out);
}

int imufreq_atmosphere_e(double z_m, struct imufreq_atm *out)
{
	int status = IMUFREQ_OK;
	double z = z_m;
	if (!isfinite(z) || z < Z_MIN || z > Z_MAX) {
		status = IMUFREQ_EINVAL;
		if (isnan(z))
			z = 0.0;
		z = z < Z_MIN ? Z_MIN : (z > Z_MAX ? Z_MAX : z);
	}
	eval_h(z, geopotential(z), out);
	return status;
}

void imufreq_atmosphere(double z_m, struct imufreq_atm *out)
{
	double z = z_m < Z_MIN ? Z_MIN : z_m;
	eval_h(z, geopotential(z), out);
}

int imufreq_atmosphere_altitude_e(double p_pa, double *z_m)
{
	if (!(p_pa > 0.0) || !isfinite(p_pa)) {
		*z_m = NAN;
		return IMUFREQ_EINVAL;
	}
	double h;
	if (p_pa <= P_TOP) {
		h = H_TOP - T_TOP * log(p_pa / P_TOP) / GMR;
	} else {
		int i = 6;
		while (i > 0 && p_pa > layers[i].pb)
			i--;
		const struct layer *l = &layers[i];
		if (l->lr == 0.0) {
			h = l->hb - l->tb * log(p_pa / l->pb) / GMR;
		} else {
			/* Invert p = pb (tb/t)^(GMR/L): t = tb (pb/p)^(L/GMR). */
			double t = l->tb * pow(l->pb / p_pa, l->lr / GMR);
			h = l->hb + (t - l->tb) / l->lr;
		}
	}
	double z = geometric(h);
	*z_m = z;
	return (z < Z_MIN || z > Z_MAX) ? IMUFREQ_EINVAL : IMUFREQ_OK;
}
