/*
 * trajectory_check.c: a trajectory row must be physically possible. A negative Mach
 * number, dynamic pressure, density, airspeed or mass is a broken export, not a flight:
 * accepted, it came out as `mach_max: -5` in the theory report (issue 19).
 */
#include <math.h>

#include "trajectory_check.h"

/*
 * Upper bounds, far beyond any sounding rocket and still finite so that products of them
 * stay finite: Mach 100 (re-entry speeds are about Mach 25-30), 1e9 Pa (10,000 atm),
 * 1000 kg/m^3 (water; air at sea level is 1.2), 1e5 m/s (escape speed is 1.1e4), 1e7 kg
 * and 1e10 kg m^2 (a Saturn V is 3e6 kg).
 */
#define MACH_MAX 100.0
#define QBAR_MAX_PA 1e9
#define RHO_MAX_KGM3 1000.0
#define SPEED_MAX_MPS 1e5
#define MASS_MAX_KG 1e7
#define INERTIA_MAX_KGM2 1e10

struct bound {
	const char *name, *unit;
	double max;
	int positive; /* 0 must be excluded too (a mass) */
};

static int out_of_range(double v, const struct bound *b)
{
	if (isnan(v))
		return 0;
	return !(b->positive ? v > 0 : v >= 0) || !(v <= b->max);
}

int trajectory_check_row(const struct imufreq_trajectory *t, size_t r, const char *name,
                         long line, struct imufreq_error *err)
{
	const struct bound b[] = {
		{"mach", "", MACH_MAX, 0},
		{"qbar_pa", " Pa", QBAR_MAX_PA, 0},
		{"rho_kgm3", " kg/m^3", RHO_MAX_KGM3, 0},
		{"v_mps (airspeed)", " m/s", SPEED_MAX_MPS, 0},
		{"mass_kg", " kg", MASS_MAX_KG, 1},
		{"ix_kgm2", " kg m^2", INERTIA_MAX_KGM2, 1},
		{"iy_kgm2", " kg m^2", INERTIA_MAX_KGM2, 1},
	};
	const double *col[] = {t->mach, t->qbar_pa, t->rho_kgm3, t->v_mps, t->mass_kg,
	                       t->ix_kgm2, t->iy_kgm2};
	for (size_t i = 0; i < sizeof b / sizeof b[0]; i++) {
		if (!col[i] || !out_of_range(col[i][r], &b[i]))
			continue;
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s:%ld: %s %g%s is not physical (%s 0 to %g%s)", name, line,
		                         b[i].name, col[i][r], b[i].unit,
		                         b[i].positive ? "above" : "from", b[i].max, b[i].unit);
	}
	return IMUFREQ_OK;
}
