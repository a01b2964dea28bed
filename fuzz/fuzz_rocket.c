/*
 * Fuzz target: the rocket file parser (imufreq_rocket_parse), including the aero
 * module's geometry section (computed Mach tables) and the queries every command makes
 * on a parsed file. A "thrust_curve" names a file under a directory that does not exist,
 * so the target never reads the disk.
 */
#include <stdint.h>
#include <stddef.h>

#include "imufreq/aero.h"
#include "imufreq/rocket.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct imufreq_error err = {0};
	struct imufreq_rocket *r = NULL;
	if (imufreq_aero_rocket_parse(&r, (const char *)data, size, "fuzz.json",
	                         "/nonexistent-imufreq-fuzz", &err) != IMUFREQ_OK)
		return 0;
	static const double t[] = {-1, 0, 0.5, 3, 1e9};
	static const double mach[] = {-1, 0, 0.9, 1.0, 2.5, 50};
	struct imufreq_mass_props mp;
	struct imufreq_aero_coeffs ac;
	struct imufreq_launch_site ls;
	struct imufreq_rocket_reference ref;
	volatile double sink = 0;
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		imufreq_rocket_mass(r, t[i], &mp);
		sink += mp.mass_kg + imufreq_rocket_thrust(r, t[i]) + imufreq_rocket_impulse(r, t[i]);
	}
	for (size_t i = 0; i < sizeof mach / sizeof mach[0]; i++) {
		imufreq_rocket_aero(r, mach[i], &ac);
		sink += ac.cn_alpha;
	}
	imufreq_rocket_launch(r, &ls);
	imufreq_rocket_reference(r, &ref);
	sink += imufreq_rocket_burn_time(r) + imufreq_rocket_total_impulse(r) +
	        imufreq_rocket_propellant_mass(r) + ls.elevation_rad + ref.d_m;
	(void)sink;
	imufreq_rocket_free(r);
	return 0;
}
