/*
 * imufreq/atmosphere.h: U.S. Standard Atmosphere 1976, 0 to 86 km geometric altitude.
 *
 * Input is geometric altitude above mean sea level (m); the model converts it to
 * geopotential altitude H = r0 z / (r0 + z) (r0 = 6356766 m) and evaluates the seven
 * layers of the 1976 standard. Viscosity by Sutherland's law as in the standard.
 */
#ifndef IMUFREQ_ATMOSPHERE_H
#define IMUFREQ_ATMOSPHERE_H

#include "imufreq/visibility.h"

#include "imufreq/error.h"

struct imufreq_atm {
	double z_m;        /* geometric altitude, m */
	double h_m;        /* geopotential altitude, m' */
	double t_k;        /* temperature, K */
	double p_pa;       /* pressure, Pa */
	double rho_kgm3;   /* density, kg/m^3 */
	double a_mps;      /* speed of sound, m/s */
	double mu_pas;     /* dynamic viscosity, Pa s */
	double nu_m2s;     /* kinematic viscosity, m^2/s */
	double g_mps2;     /* gravity at altitude, g0 (r0/(r0+z))^2 */
};

/*
 * Atmosphere at geometric altitude z_m. Returns IMUFREQ_EINVAL (and leaves *out filled
 * with the nearest bound's values) when z is outside [-5 km, 86 km] or not finite.
 */
IMUFREQ_API int imufreq_atmosphere_e(double z_m, struct imufreq_atm *out);

/*
 * Convenience form for integrators: clamps below -5 km, and above 86 km continues the
 * last layer isothermally (pressure and density decay exponentially), documented as an
 * extrapolation. Never fails for finite z.
 */
IMUFREQ_API void imufreq_atmosphere(double z_m, struct imufreq_atm *out);

/* Geometric altitude (m) at which the standard pressure equals p_pa (inverse model). */
IMUFREQ_API int imufreq_atmosphere_altitude_e(double p_pa, double *z_m);

#endif
