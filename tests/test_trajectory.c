/* Trajectories: point-mass integrator against analytic solutions; every reader format. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>

#include "imufreq/atmosphere.h"
#include "imufreq/aero.h"
#include "imufreq/rocket.h"
#include "imufreq/trajectory.h"
#include "tap.h"

static struct imufreq_rocket *rocket(const char *json)
{
	struct imufreq_rocket *r = NULL;
	struct imufreq_error err = {0};
	if (imufreq_aero_rocket_parse(&r, json, strlen(json), "test.json", NULL, &err) != 0)
		tap_ok(0, "rocket parses: %s", err.msg);
	return r;
}

static struct imufreq_trajectory *parse(const char *text, double site, struct imufreq_error *e)
{
	struct imufreq_trajectory *t = NULL;
	imufreq_error_clear(e);
	imufreq_trajectory_parse(&t, text, strlen(text), "traj.csv", site, e);
	return t;
}

static void expect_error(const char *text, const char *msg)
{
	struct imufreq_error e;
	struct imufreq_trajectory *t = parse(text, 0, &e);
	tap_ok(t == NULL && strcmp(e.msg, msg) == 0, "error \"%s\" (got \"%s\")", msg, e.msg);
	imufreq_trajectory_free(t);
}

/* Vacuum, no thrust, constant g: z = v0 sin(el) t - g t^2/2, x = v0 cos(el) t. */
static void test_parabola(void)
{
	struct imufreq_rocket *r = rocket(
		"{\"mass\": {\"liftoff\": {\"mass_kg\": 3.7, \"x_cg_m\": 1, \"ix_kgm2\": 0.01, \"iy_kgm2\": 1}},"
		" \"launch\": {\"elevation_deg\": 61, \"azimuth_deg\": 30}}");
	if (!r)
		return;
	struct imufreq_point_mass_options o;
	imufreq_point_mass_options_init(&o);
	o.drag = 0;
	o.thrust = 0;
	o.v0_mps = 123.4;
	o.constant_gravity = 1;
	struct imufreq_trajectory *t = NULL;
	struct imufreq_error err = {0};
	int st = imufreq_trajectory_point_mass(&t, r, &o, &err);
	if (!tap_ok(st == 0 && t, "vacuum point mass runs (%s)", err.msg)) {
		imufreq_rocket_free(r);
		return;
	}
	const double g = 9.80665, el = 61 * M_PI / 180, az = 30 * M_PI / 180;
	double vz0 = 123.4 * sin(el), vh = 123.4 * cos(el);
	double worst = 0;
	for (size_t i = 0; i < t->n; i++) {
		double tt = t->time_s[i];
		double z = vz0 * tt - 0.5 * g * tt * tt;
		double e1 = fabs(t->alt_m[i] - z);
		double e2 = fabs(t->north_m[i] - vh * cos(az) * tt);
		double e3 = fabs(t->east_m[i] - vh * sin(az) * tt);
		double e4 = fabs(t->vz_mps[i] - (vz0 - g * tt));
		double m = fmax(fmax(e1, e2), fmax(e3, e4));
		if (m > worst)
			worst = m;
	}
	tap_ok(worst < 1e-6, "every point on the parabola (worst error %.3g m or m/s)", worst);
	double tap = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE);
	tap_close(tap, vz0 / g, 0, 1e-8, "apogee time v0 sin(el)/g");
	tap_close(t->alt_m[t->n - 1], vz0 * vz0 / (2 * g), 1e-10, 0, "apogee height (v0 sin el)^2/(2g)");
	tap_close(t->time_s[t->n - 1], tap, 0, 0, "the last point is apogee");
	tap_ok(t->time_s[1] == 0.01 && fabs(t->time_s[5] - 0.05) < 1e-15, "output every 0.01 s");
	tap_close(t->mach[0], 123.4 / 340.294, 1e-5, 0, "Mach at the site from USSA76");
	imufreq_trajectory_free(t);

	/* Without constant_gravity, g falls with altitude: apogee slightly higher. */
	o.constant_gravity = 0;
	st = imufreq_trajectory_point_mass(&t, r, &o, &err);
	tap_ok(st == 0 && t->alt_m[t->n - 1] > vz0 * vz0 / (2 * g) &&
	       t->alt_m[t->n - 1] < vz0 * vz0 / (2 * g) * 1.001,
	       "g(z) raises the apogee by less than 0.1 %%");
	imufreq_trajectory_free(t);
	imufreq_rocket_free(r);
}

/*
 * Vertical constant-thrust burn in vacuum, constant g: the rocket equation
 * v(t) = (F/mdot) ln(m0/(m0 - mdot t)) - g t, with the rail exit where the travelled
 * distance equals the rail length (s(t) = (F/mdot) [t - (m(t)/mdot) ln(m0/m(t))] - g t^2/2).
 */
static void test_rocket_equation(void)
{
	struct imufreq_rocket *r = rocket(
		"{\"mass\": {\"liftoff\": {\"mass_kg\": 27.3, \"x_cg_m\": 1.2, \"ix_kgm2\": 0.06, \"iy_kgm2\": 6},"
		" \"burnout\": {\"mass_kg\": 10.6, \"x_cg_m\": 1.1, \"ix_kgm2\": 0.03, \"iy_kgm2\": 4}},"
		" \"motor\": {\"thrust_n\": 5925, \"burn_time_s\": 4.25},"
		" \"launch\": {\"elevation_deg\": 90, \"rail_length_m\": 6}}");
	if (!r)
		return;
	struct imufreq_point_mass_options o;
	imufreq_point_mass_options_init(&o);
	o.drag = 0;
	o.constant_gravity = 1;
	struct imufreq_trajectory *t = NULL;
	struct imufreq_error err = {0};
	int st = imufreq_trajectory_point_mass(&t, r, &o, &err);
	if (!tap_ok(st == 0 && t, "vacuum burn runs (%s)", err.msg)) {
		imufreq_rocket_free(r);
		return;
	}
	const double F = 5925, m0 = 27.3, mdot = 16.7 / 4.25, g = 9.80665;
	double worst = 0;
	for (size_t i = 0; i < t->n && t->time_s[i] <= 4.25; i++) {
		double tt = t->time_s[i], m = m0 - mdot * tt;
		double v = F / mdot * log(m0 / m) - g * tt;
		double s = F / mdot * (tt - m / mdot * log(m0 / m)) - 0.5 * g * tt * tt;
		worst = fmax(worst, fmax(fabs(t->vz_mps[i] - v), fabs(t->alt_m[i] - s)));
	}
	tap_ok(worst < 1e-6, "rocket equation during the burn (worst %.3g)", worst);
	double tr = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_RAIL_EXIT);
	double m = m0 - mdot * tr;
	double s = F / mdot * (tr - m / mdot * log(m0 / m)) - 0.5 * g * tr * tr;
	tap_close(s, 6.0, 0, 1e-7, "rail exit where the travelled distance is the rail length");
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_BURNOUT), 4.25, 0, 0, "burnout");
	double vb = F / mdot * log(m0 / 10.6) - g * 4.25;
	double ta = 4.25 + vb / g;
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE), ta, 1e-9, 0,
	          "apogee after a vacuum coast v_b/g");
	double tm = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_MACH1_UP);
	size_t i = 0;
	while (i + 1 < t->n && t->time_s[i + 1] <= tm)
		i++;
	tap_ok(isfinite(tm) && t->time_s[i] == tm && fabs(t->mach[i] - 1) < 1e-7,
	       "Mach 1 event: a point with Mach %.9f at t = %.6f", t->mach[i], tm);
	tap_ok(isfinite(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_MACH1_DOWN)),
	       "Mach 1 crossed again on the way up");
	imufreq_trajectory_free(t);

	imufreq_rocket_free(r);

	/*
	 * Roll: I_x p' = qbar S l (Cl_0 + Cl_p p l/(2V)) has the quasi-steady solution
	 * p_ss = -(2V/l) Cl_0/Cl_p, approached with the time constant
	 * tau = 2 V I_x / (qbar S l^2 |Cl_p|) (about 0.05 s here): after burnout p follows p_ss
	 * to within a few tau times its rate of change.
	 */
	r = rocket(
		"{\"reference\": {\"diameter_m\": 0.12},"
		" \"mass\": {\"liftoff\": {\"mass_kg\": 27.3, \"x_cg_m\": 1.2, \"ix_kgm2\": 0.06, \"iy_kgm2\": 6},"
		" \"burnout\": {\"mass_kg\": 10.6, \"x_cg_m\": 1.1, \"ix_kgm2\": 0.03, \"iy_kgm2\": 4}},"
		" \"motor\": {\"thrust_n\": 5925, \"burn_time_s\": 4.25},"
		" \"aero\": {\"ca_off\": [[0, 0.45]], \"cl_0\": [[0, 0.02]], \"cl_p\": [[0, -20]]},"
		" \"launch\": {\"elevation_deg\": 85, \"rail_length_m\": 5}}");
	if (!r)
		return;
	imufreq_point_mass_options_init(&o);
	st = imufreq_trajectory_point_mass(&t, r, &o, &err);
	if (tap_ok(st == 0, "roll-rate run (%s)", err.msg)) {
		/* First order in the lag: p = p_ss - tau dp_ss/dt. */
		double dev = 0, dev0 = 0, s_ref = M_PI * 0.0036;
		for (size_t j = 1; j + 1 < t->n; j++) {
			if (t->time_s[j] < 5 || t->time_s[j] > 15)
				continue;
			double pss = 2 * t->v_mps[j] / 0.12 * 0.02 / 20;
			double dpss = 2 * (t->v_mps[j + 1] - t->v_mps[j - 1]) /
			              (t->time_s[j + 1] - t->time_s[j - 1]) / 0.12 * 0.02 / 20;
			double tau = 2 * t->v_mps[j] * 0.03 / (t->qbar_pa[j] * s_ref * 0.0144 * 20);
			dev = fmax(dev, fabs(t->p_rad_s[j] / (pss - tau * dpss) - 1));
			dev0 = fmax(dev0, fabs(t->p_rad_s[j] / pss - 1));
		}
		tap_ok(dev < 1e-3 && dev0 > 10 * dev, "coast roll rate follows p_ss - tau dp_ss/dt, "
		       "p_ss = -(2V/l) Cl_0/Cl_p (worst %.2g; %.2g without the lag)", dev, dev0);
		tap_ok(t->p_rad_s[1] == 0, "no roll on the rail");
		imufreq_trajectory_free(t);
	}
	imufreq_rocket_free(r);
}

static void test_paper_rocket(void)
{
	const char *src = getenv("IMUFREQ_SRC");
	char p[1024];
	snprintf(p, sizeof p, "%s/samples/paper-rocket.json", src ? src : ".");
	struct imufreq_rocket *r = NULL;
	struct imufreq_error err = {0};
	if (!tap_ok(imufreq_aero_rocket_load(&r, p, &err) == 0, "paper rocket loads (%s)", err.msg))
		return;
	struct imufreq_trajectory *t = NULL;
	int st = imufreq_trajectory_point_mass(&t, r, NULL, &err);
	tap_ok(st == 0, "paper rocket point mass (%s)", err.msg);
	if (t) {
		/* Energy bookkeeping: drag work is positive, so the apogee is below vacuum's. */
		double ta = imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE);
		tap_ok(t->vz_mps[t->n - 1] < 1e-6 && fabs(t->time_s[t->n - 1] - ta) < 1e-12 &&
		       t->alt_m[t->n - 1] > 5000 && t->alt_m[t->n - 1] < 40000,
		       "apogee %.0f m at %.2f s", t->alt_m[t->n - 1], ta);
		/* On the rail the path is straight at 83 degrees. */
		size_t i = 5;
		double ratio = t->alt_m[i] / hypot(t->north_m[i], t->east_m[i]);
		tap_close(ratio, tan(83 * M_PI / 180), 1e-9, 0, "rail path at 83 degrees");
		imufreq_trajectory_free(t);
	}
	imufreq_rocket_free(r);
}

static void test_imufreq_csv(void)
{
	struct imufreq_error e;
	struct imufreq_trajectory *t = parse(
		"# event burnout 1.5\n# event apogee 3\n"
		"time_s,alt_m,v_mps,p_rad_s,extra_col\n0,0,100,1,7\n1,1000,200,NaN,7\n3,5000,0,2,7\n",
		0, &e);
	if (tap_ok(t != NULL, "imufreq CSV reads (%s)", e.msg)) {
		struct imufreq_atm a;
		imufreq_atmosphere(1000, &a);
		tap_ok(t->n == 3 && t->source == IMUFREQ_TRAJ_IMUFREQ && t->p_rad_s && !t->mass_kg,
		       "3 rows, p column, no mass column, unknown column ignored");
		tap_close(t->rho_kgm3[1], a.rho_kgm3, 1e-15, 0, "density from USSA76");
		tap_close(t->mach[1], 200 / a.a_mps, 1e-15, 0, "Mach from USSA76");
		tap_close(t->qbar_pa[1], 0.5 * a.rho_kgm3 * 40000, 1e-15, 0, "qbar");
		tap_ok(isnan(t->p_rad_s[1]), "NaN kept as missing");
		tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_BURNOUT), 1.5, 0, 0,
		          "event line");
		tap_ok(strstr(t->notes, "USSA76") != NULL, "note says USSA76 was used: %s", t->notes);
		/* Round trip through the writer: exact with %.17g. */
		char *buf = NULL;
		size_t len = 0;
		FILE *mf = open_memstream(&buf, &len);
		int st = imufreq_trajectory_write_csv(mf, t, &e);
		fclose(mf);
		struct imufreq_trajectory *u = parse(buf, 0, &e);
		tap_ok(st == 0 && u && u->n == 3 && memcmp(u->rho_kgm3, t->rho_kgm3, 3 * sizeof(double)) == 0 &&
		       u->mach[2] == t->mach[2] && u->n_events == 2 && u->events[1].t_s == 3,
		       "write_csv and read back: identical");
		imufreq_trajectory_free(u);
		free(buf);
	}
	imufreq_trajectory_free(t);
	expect_error("time_s,alt_m,v_mps\n0,0,1\n1,2,1.2.3\n",
	             "traj.csv:3: v_mps: \"1.2.3\" is not a number");
	expect_error("time_s,alt_m,v_mps\n0,0,1\n1,2\n", "traj.csv:3: 2 fields, the header has 3");
	expect_error("time_s,alt_m,v_mps\n1,0,1\n0.5,2,3\n",
	             "traj.csv:3: time 0.5 goes backwards (previous 1)");
	expect_error("time_s,alt_m\n0,0\n",
	             "traj.csv:1: imufreq trajectory needs the columns time_s, alt_m and v_mps");
	expect_error("time_s,alt_m,v_mps\n", "traj.csv: no data rows");
	expect_error("a,b\n1,2\n", "traj.csv: not a trajectory: no \"time_s,...\" header "
	             "(imufreq), \"# Time (s),...\" header (OpenRocket, RocketPy)");
	expect_error("# event apogee soon\ntime_s,alt_m,v_mps\n0,0,1\n",
	             "traj.csv:1: expected \"# event NAME TIME_S\"");
}

static void test_openrocket(void)
{
	/* Imperial units, as a user with US preferences exports them. */
	static const char orc[] =
		"# My rocket (Up to date)\n# 3 data points written for 14 variables.\n#\n"
		"# Time (s),Altitude (ft),Total velocity (ft/s),Mach number (\xe2\x80\x8b),"
		"Roll rate (r/s),Mass (lb),Longitudinal moment of inertia (lb\xc2\xb7" "ft\xc2\xb2),"
		"Rotational moment of inertia (lb\xc2\xb7in\xc2\xb2),CG location (in),"
		"CP location (in),Angle of attack (\xc2\xb0),Normal force coefficient (\xe2\x80\x8b),"
		"Air temperature (\xc2\xb0" "F),Air pressure (mbar),Speed of sound (ft/s),"
		"Reference area (in\xc2\xb2)\n"
		"# Event IGNITION occurred at t=0 seconds\n"
		"0,0,0,0,0,60,40,100,50,NaN,0,NaN,59,1013.25,1116.4,10\n"
		"# Event LAUNCHROD occurred at t=0.5 seconds\n"
		"1,328.084,656.168,0.59,0.5,55,38,95,49,70,2,0.4,50,980,1110,10\n"
		"2,1000,800,0.72,1,50,36,90,48,71,0.03,0.006,45,950,1105,10\n";
	struct imufreq_error e;
	struct imufreq_trajectory *t = parse(orc, 1000, &e);
	if (!tap_ok(t != NULL, "OpenRocket export (imperial) reads (%s)", e.msg))
		return;
	tap_ok(t->source == IMUFREQ_TRAJ_OPENROCKET && t->n == 3, "detected as OpenRocket");
	tap_close(t->alt_m[1], 328.084 * 0.3048 + 1000, 1e-12, 0, "ft -> m, plus the site altitude");
	tap_close(t->v_mps[1], 0.59 * 1110 * 0.3048, 1e-12, 0, "airspeed = Mach x speed of sound");
	tap_close(t->p_rad_s[2], 2 * M_PI, 1e-12, 0, "r/s -> rad/s");
	tap_close(t->mass_kg[0], 60 * 0.45359237, 1e-12, 0, "lb -> kg");
	tap_close(t->iy_kgm2[0], 40 * 0.45359237 * 0.3048 * 0.3048, 1e-12, 0,
	          "longitudinal inertia lb ft^2 -> kg m^2 (I_y)");
	tap_close(t->ix_kgm2[0], 100 * 0.45359237 * 0.0254 * 0.0254, 1e-12, 0,
	          "rotational inertia lb in^2 -> kg m^2 (I_x)");
	tap_close(t->x_cg_m[0], 50 * 0.0254, 1e-12, 0, "CG in -> m");
	tap_close(t->rho_kgm3[1], 98000 / (287.053 * (273.15 + 10)), 1e-12, 0,
	          "density from pressure (mbar) and temperature (F)");
	tap_close(t->cn_alpha[1], 0.4 / (2 * M_PI / 180), 1e-12, 0, "CN_alpha = CN/alpha");
	tap_ok(isnan(t->cn_alpha[2]), "no CN_alpha estimate below 0.05 degree");
	tap_close(t->s_ref_m2, 10 * 0.0254 * 0.0254, 1e-12, 0, "reference area of the export");
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_RAIL_EXIT), 0.5, 0, 0,
	          "LAUNCHROD is the rail exit");
	tap_ok(strstr(t->notes, "CN_alpha estimated") != NULL, "says CN_alpha is estimated");
	imufreq_trajectory_free(t);
	expect_error("# Time (s),Altitude (furlong),Total velocity (m/s)\n0,0,0\n",
	             "traj.csv:1: column \"Altitude\": unknown length unit \"furlong\"");

	/* Semicolon separator. */
	t = parse("# Time (s);Altitude (m);Total velocity (m/s)\n0;10;5\n1;20;6\n", 0, &e);
	tap_ok(t && t->n == 2 && t->alt_m[1] == 20 && t->v_mps[1] == 6,
	       "semicolon-separated OpenRocket export (%s)", e.msg);
	imufreq_trajectory_free(t);

	/* The real export, when ../shared is present. */
	const char *shared = getenv("IMUFREQ_SHARED");
	char p[1024];
	snprintf(p, sizeof p, "%s/flights/psas_l12_2015/Launch-12_openrocket_sim.csv",
	         shared ? shared : "");
	if (shared == NULL || access(p, R_OK) != 0) {
		tap_ok(1, "# SKIP real OpenRocket export absent");
		return;
	}
	int st = imufreq_trajectory_read(&t, p, 0, &e);
	if (!tap_ok(st == 0, "Launch-12 OpenRocket export reads (%s)", e.msg))
		return;
	/* Numbers as printed in the file: 4050 rows (line 2), events, first row. */
	tap_ok(t->n == 4050, "4050 data points (the file says so)");
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_RAIL_EXIT), 0.346, 0, 0,
	          "LAUNCHROD at 0.346 s");
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_BURNOUT), 6.0902, 0, 0,
	          "BURNOUT at 6.0902 s");
	tap_close(imufreq_trajectory_event_time(t, IMUFREQ_EVENT_APOGEE), 31.34, 0, 0,
	          "APOGEE at 31.34 s");
	tap_close(t->mass_kg[0], 34.989, 0, 0, "lift-off mass 34.989 kg");
	tap_close(t->iy_kgm2[0], 54.266, 0, 0, "longitudinal inertia 54.266 kg m^2");
	tap_close(t->ix_kgm2[0], 0.10337, 0, 0, "rotational inertia 0.10337 kg m^2");
	tap_close(t->x_cg_m[0], 2.509, 1e-12, 0, "CG 250.9 cm");
	/* 857.26 mbar and 5.965 C in row 1: rho = p/(R T). */
	tap_close(t->rho_kgm3[0], 85726 / (287.053 * 279.115), 1e-12, 0, "density from p and T");
	size_t imax = 0;
	for (size_t i = 0; i < t->n; i++)
		if (t->alt_m[i] > t->alt_m[imax])
			imax = i;
	tap_ok(fabs(t->time_s[imax] - 31.34) < 0.2, "highest point near the apogee event (5 printed digits) (%.3f s)",
	       t->time_s[imax]);
	imufreq_trajectory_free(t);
}

static void test_rocketpy(void)
{
	/* numpy savetxt of Flight.solution: 14 values per row under an 11-name header. */
	static const char def[] =
		"# Time (s),X (m),Y (m),Z (m),E0,E1,E2,E3,W1 (rad/s),W2 (rad/s),W3 (rad/s)\n"
		"0.000000,0.000000,0.000000,1400.000000,1.0,0,0,0,0,0,0,0,0,0\n"
		"1.000000,3.000000,4.000000,1500.000000,30.000000,40.000000,120.000000,1.0,0,0,0,0.1,0.2,6.5\n";
	struct imufreq_error e;
	struct imufreq_trajectory *t = parse(def, 1400, &e);
	if (tap_ok(t != NULL, "RocketPy default export reads (%s)", e.msg)) {
		tap_ok(t->source == IMUFREQ_TRAJ_ROCKETPY && strstr(t->notes, "11 columns but rows have 14"),
		       "column-count mismatch detected and reported: %s", t->notes);
		tap_close(t->v_mps[1], 130, 1e-12, 0, "speed from vx, vy, vz (not from quaternions)");
		tap_close(t->alt_m[1], 1500, 0, 0, "Z is above sea level");
		tap_close(t->p_rad_s[1], 6.5, 0, 0, "W3 is the roll rate");
		tap_close(t->east_m[1], 3, 0, 0, "X is east");
	}
	imufreq_trajectory_free(t);
	/* A hand-edited default header over rows of a different width is refused. */
	expect_error("# Time (s),X (m),Y (m),Z (m),E0,E1,E2,E3,W1 (rad/s),W2 (rad/s),W3 (rad/s)\n"
	             "0,0,0,0,1,0,0,0,0,0,0,0\n",
	             "traj.csv:2: 12 fields but the header names 11 columns (RocketPy's default "
	             "export writes 14 solution columns under an 11-name header; this file matches "
	             "neither)");
	/* Variables chosen by the user. */
	t = parse("# Time (s), Altitude AGL (m), Speed - Velocity Magnitude (m/s), Mach Number, "
	          "Density (kg/m\xc2\xb3), \xcf\x89" "3 (rad/s)\n"
	          "0.000000,0.000000,0.000000,0.000000,1.1,0.0\n"
	          "0.500000,10.000000,50.000000,0.150000,1.09,0.25\n", 500, &e);
	if (tap_ok(t != NULL, "RocketPy export with variables reads (%s)", e.msg)) {
		tap_close(t->alt_m[1], 510, 0, 0, "altitude AGL + site");
		tap_close(t->rho_kgm3[1], 1.09, 0, 0, "density from the file");
		tap_close(t->qbar_pa[1], 0.5 * 1.09 * 2500, 1e-15, 0, "qbar from it");
		tap_close(t->mach[1], 0.15, 0, 0, "Mach from the file");
		tap_close(t->p_rad_s[1], 0.25, 0, 0, "omega3 is the roll rate");
		tap_ok(strstr(t->notes, "speed over ground") != NULL, "says speed is over ground");
	}
	imufreq_trajectory_free(t);
}

/* The event names the writer uses are the ones the reader knows (either way). */
static void test_event_names(void)
{
	static const char *const names[] = {"ignition", "liftoff", "rail_exit", "burnout",
	                                    "mach1_up", "mach1_down", "apogee"};
	int bad = 0;
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		int k = imufreq_trajectory_event_kind(names[i]);
		bad += k == IMUFREQ_EVENT_OTHER || strcmp(imufreq_trajectory_event_name(k), names[i]) != 0;
	}
	tap_ok(bad == 0, "event names: kind and back for the 7 known events (%d bad)", bad);
	tap_ok(imufreq_trajectory_event_kind("LaunchRod") == IMUFREQ_EVENT_RAIL_EXIT &&
	       imufreq_trajectory_event_kind("parachute") == IMUFREQ_EVENT_OTHER &&
	       strcmp(imufreq_trajectory_event_name(IMUFREQ_EVENT_OTHER), "event") == 0,
	       "OpenRocket's LAUNCHROD is rail_exit; unknown names and kinds");
}

int main(void)
{
	gsl_set_error_handler_off();
	test_event_names();
	test_parabola();
	test_rocket_equation();
	test_paper_rocket();
	test_imufreq_csv();
	test_openrocket();
	test_rocketpy();
	return tap_done();
}
