/*
 * imufreq/geometry.h: the outer shape of a finned rocket (nose, body sections, fin sets),
 * as the rocket file's "geometry" section gives it (imufreq-rocket(5)). Part of the rocket
 * model (imufreq/rocket.h reads it); the aero module (imufreq/aero.h) validates it with
 * imufreq_aero_geometry_check() and computes coefficients from it.
 *
 * Conventions: SI units, positions from the nose tip (aft positive), angles in radians.
 */
#ifndef IMUFREQ_GEOMETRY_H
#define IMUFREQ_GEOMETRY_H

#include "imufreq/visibility.h"

#include <stddef.h>

#define IMUFREQ_AERO_MAX_BODY 32 /* body tubes and transitions after the nose */
#define IMUFREQ_AERO_MAX_FINS 8  /* fin sets */

enum imufreq_aero_nose_shape {
	IMUFREQ_AERO_NOSE_CONE,
	IMUFREQ_AERO_NOSE_OGIVE,     /* tangent ogive */
	IMUFREQ_AERO_NOSE_ELLIPSOID, /* half prolate ellipsoid (blunt tip) */
	IMUFREQ_AERO_NOSE_POWER,     /* r = R (x/L)^n, 0 < n <= 1 (n = 1/2: parabolic-power) */
	IMUFREQ_AERO_NOSE_HAACK,     /* Haack series, C = 0 von Karman (LD-Haack), 1/3 LV-Haack */
};

struct imufreq_aero_nose {
	enum imufreq_aero_nose_shape shape;
	double length_m;   /* > 0 */
	double diameter_m; /* base diameter, > 0 */
	double param;      /* POWER: exponent n in (0, 1]; HAACK: C in [0, 2/3]; else unused */
};

enum imufreq_aero_body_kind {
	IMUFREQ_AERO_TUBE,       /* constant diameter d_aft_m */
	IMUFREQ_AERO_TRANSITION, /* conical frustum from the previous diameter to d_aft_m */
};

/* Body sections follow the nose in order; each starts where the previous one ends. */
struct imufreq_aero_body {
	enum imufreq_aero_body_kind kind;
	double length_m; /* > 0 */
	double d_aft_m;  /* diameter at the aft end, > 0 (a boattail is a transition that narrows) */
};

enum imufreq_aero_fin_section {
	IMUFREQ_AERO_FIN_FLAT,         /* flat plate, square leading and trailing edges */
	IMUFREQ_AERO_FIN_ROUNDED,      /* flat plate, rounded leading edge, square trailing edge */
	IMUFREQ_AERO_FIN_WEDGE,        /* sharp leading edge, thickening to t at a blunt TE */
	IMUFREQ_AERO_FIN_DOUBLE_WEDGE, /* sharp LE and TE, thickness t at mid-chord */
};

/* One set of identical fins, evenly spaced round the body, trapezoidal planform. */
struct imufreq_aero_fins {
	int count;              /* 1..16 */
	double root_chord_m;    /* > 0 */
	double tip_chord_m;     /* >= 0 */
	double span_m;          /* exposed semispan, root to tip, > 0 */
	double sweep_m;         /* axial offset of the tip LE behind the root LE (may be < 0) */
	double thickness_m;     /* maximum thickness, >= 0, < root chord */
	enum imufreq_aero_fin_section section;
	double cant_rad;        /* cant angle as built; > 0 gives a positive rolling moment */
	double x_le_m;          /* root leading edge from the nose tip */
};

/* Model choices (bit flags in imufreq_aero_geometry.models). */
enum imufreq_aero_models {
	/* Base drag by the paper's Eq. 6 at all Mach numbers; default: Eq. 6 up to M 1,
	 * McCoy's MC DRAG base-pressure fit above M 1.2, smoothly blended in between. */
	IMUFREQ_AERO_BASE_PAPER = 1 << 0,
	/* Supersonic fins by first-order (Ackeret) theory only; default adds the second-order
	 * (Busemann) thickness term of wedge sections, both surfaces counted. */
	IMUFREQ_AERO_FINS_LINEAR = 1 << 1,
};

struct imufreq_aero_geometry {
	struct imufreq_aero_nose nose;
	size_t n_body;
	struct imufreq_aero_body body[IMUFREQ_AERO_MAX_BODY];
	size_t n_fins;
	struct imufreq_aero_fins fins[IMUFREQ_AERO_MAX_FINS];
	double nozzle_exit_d_m; /* 0 when unknown: power-on base drag then equals power-off */
	double roughness_m;     /* equivalent sand-grain roughness, 0 = smooth */
	unsigned models;        /* enum imufreq_aero_models */
};

/* Zero the geometry (no body sections, no fins, default models). */
IMUFREQ_API void imufreq_aero_geometry_init(struct imufreq_aero_geometry *g);

#endif
