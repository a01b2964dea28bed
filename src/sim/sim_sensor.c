/*
 * sim_sensor.c: the IMU and barometer a simulated rocket carries (imufreq/sim.h).
 *
 * Rigid-body kinematics gives the specific force at the sensor from the one at the CG:
 * f_s = f_cg + domega/dt x r + omega x (omega x r), r from the CG to the sensor (the
 * CG's own slow motion inside the body, ~x_cg_dot^2 / length, is neglected). The error
 * model is the usual one for MEMS and tactical parts (e.g. IEEE Std 952 / 1293 terms:
 * white noise as random walk density, fixed bias, scale factor, cross-axis misalignment),
 * followed by range saturation and ADC quantization.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "imufreq/sim.h"
#include "json_internal.h"

#define G0 9.80665
#define DEG (M_PI / 180.0)


/*
 * Presets. mems-16g: a typical consumer/industrial 6-axis MEMS part at +-16 g and
 * +-2000 dps with 16-bit outputs (ICM-42688 / BMI088 / LSM6DSO class: accel noise
 * ~150-200 ug/sqrt(Hz), gyro ~0.005-0.015 dps/sqrt(Hz), bias tens of mg and a few
 * tenths of dps after calibration, ~0.5 % scale, ~0.1 deg cross-axis); mems-32g: the
 * same at +-32 g (LSM6DSO32 class), for rockets that pull more than 16 g. tactical: an
 * HG1700/STIM300 class unit (gyro ARW 0.15 deg/sqrt(h), accel VRW 0.07 m/s/sqrt(h),
 * bias 1 mg and 1 deg/h, 300 ppm scale, 24-bit resolution, +-50 g, +-400 dps... we
 * use 1000 dps so a spinning rocket does not saturate it).
 */
int imufreq_sensor_preset(struct imufreq_sensor_model *m, const char *name,
                          struct imufreq_error *err)
{
	static const struct imufreq_sensor_model zero = {
		.accel = {.range = INFINITY}, .gyro = {.range = INFINITY},
		.accel_high = {.range = INFINITY},
	};
	*m = zero;
	if (!name || strcmp(name, "ideal") == 0) {
		snprintf(m->name, sizeof m->name, "ideal");
		return IMUFREQ_OK;
	}
	int mems32 = strcmp(name, "mems-32g") == 0;
	if (strcmp(name, "mems-16g") == 0 || mems32) {
		snprintf(m->name, sizeof m->name, "%s", name);
		struct imufreq_sensor_triad *a = &m->accel, *g = &m->gyro;
		a->noise_density = 180e-6 * G0;
		a->bias[0] = 0.031 * G0 * 0.5;
		a->bias[1] = -0.022 * G0 * 0.5;
		a->bias[2] = 0.027 * G0 * 0.5;
		a->scale_factor[0] = 0.004;
		a->scale_factor[1] = -0.003;
		a->scale_factor[2] = 0.005;
		a->misalignment[0] = 1.2e-3;
		a->misalignment[1] = -0.8e-3;
		a->misalignment[2] = 0.6e-3;
		a->misalignment[3] = 1.5e-3;
		a->misalignment[4] = -1.1e-3;
		a->misalignment[5] = 0.9e-3;
		a->range = (mems32 ? 32 : 16) * G0;
		a->resolution = 2 * a->range / 65536.0;
		g->noise_density = 0.008 * DEG;
		g->bias[0] = 0.25 * DEG;
		g->bias[1] = -0.31 * DEG;
		g->bias[2] = 0.18 * DEG;
		g->scale_factor[0] = -0.003;
		g->scale_factor[1] = 0.005;
		g->scale_factor[2] = 0.002;
		g->misalignment[0] = -0.9e-3;
		g->misalignment[1] = 1.3e-3;
		g->misalignment[2] = 0.7e-3;
		g->misalignment[3] = -1.2e-3;
		g->misalignment[4] = 1.0e-3;
		g->misalignment[5] = -0.6e-3;
		g->range = 2000 * DEG;
		g->resolution = 4000 * DEG / 65536.0;
		m->baro_noise_pa = 2.5;      /* MS5611 class at OSR 1024 */
		m->baro_resolution_pa = 1.0;
		return IMUFREQ_OK;
	}
	if (strcmp(name, "tactical") == 0) {
		snprintf(m->name, sizeof m->name, "tactical");
		struct imufreq_sensor_triad *a = &m->accel, *g = &m->gyro;
		a->noise_density = 0.07 / 60.0;
		a->bias_sigma = 1e-3 * G0;
		for (int i = 0; i < 3; i++) {
			a->scale_factor[i] = 300e-6 * (i == 1 ? -1 : 1);
			g->scale_factor[i] = 150e-6 * (i == 2 ? -1 : 1);
		}
		for (int i = 0; i < 6; i++) {
			a->misalignment[i] = 0.1e-3 * ((i % 2) ? -1 : 1);
			g->misalignment[i] = 0.1e-3 * ((i % 3) ? 1 : -1);
		}
		a->range = 50 * G0;
		a->resolution = 100 * G0 / 16777216.0;
		g->noise_density = 0.15 / 60.0 * DEG;
		g->bias_sigma = 1.0 / 3600.0 * DEG;
		g->range = 1000 * DEG;
		g->resolution = 2000 * DEG / 16777216.0;
		m->baro_noise_pa = 1.0;
		m->baro_resolution_pa = 0.1;
		return IMUFREQ_OK;
	}
	return imufreq_error_set(err, IMUFREQ_EINVAL,
	                         "unknown sensor preset '%s' (ideal, mems-16g, mems-32g, tactical)",
	                         name);
}

/* ---- sensor JSON ---- */

/*
 * Physical bounds of a sensor file's values, in the file's units: far beyond any real
 * sensor and still finite, so that a noise of 1e300 is refused where it enters rather
 * than filling the log with inf (issue 19). Noise densities up to 10 m/s^2/sqrt(Hz)
 * (1 g/sqrt(Hz); MEMS parts are 1e-3) and 100 deg/s/sqrt(Hz); biases and ranges up to
 * 1e5 m/s^2 (10,000 g) and 1e5 deg/s; scale factor errors and misalignments of at most 1
 * (100 %, 1 rad); barometer noise and resolution up to 1e5 Pa (one atmosphere).
 */
#define ACCEL_NOISE_MAX 10.0
#define GYRO_NOISE_MAX 100.0
#define ACCEL_MAX_MPS2 1e5
#define GYRO_MAX_DPS 1e5
#define FRACTION_MAX 1.0
#define BARO_MAX_PA 1e5
#define MOUNT_MAX_DEG 360.0

static int get_num(const cJSON *j, const char *path, double *out, int positive, double max,
                   struct imufreq_error *err)
{
	if (!cJSON_IsNumber(j) || !isfinite(j->valuedouble))
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: expected a number", path);
	if (positive && j->valuedouble < 0)
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: %g must not be negative", path,
		                         j->valuedouble);
	if (!(fabs(j->valuedouble) <= max))
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: %g is not physical (at most %g "
		                         "in magnitude)", path, j->valuedouble, max);
	*out = j->valuedouble;
	return IMUFREQ_OK;
}

/* A number (the same on every element) or an array of exactly n numbers, |v| <= max. */
static int get_vec(const cJSON *j, const char *path, double *out, int n, double scale,
                   double max, struct imufreq_error *err)
{
	if (cJSON_IsNumber(j)) {
		double v = 0;
		int rc = get_num(j, path, &v, 0, max, err);
		if (rc)
			return rc;
		for (int i = 0; i < n; i++)
			out[i] = v * scale;
		return IMUFREQ_OK;
	}
	if (!cJSON_IsArray(j) || cJSON_GetArraySize(j) != n)
		return imufreq_error_set(err, IMUFREQ_EFORMAT,
		                         "%s: expected a number or an array of %d numbers", path, n);
	for (int i = 0; i < n; i++) {
		char p[160];
		snprintf(p, sizeof p, "%s[%d]", path, i);
		double v = 0;
		int rc = get_num(cJSON_GetArrayItem(j, i), p, &v, 0, max, err);
		if (rc)
			return rc;
		out[i] = v * scale;
	}
	return IMUFREQ_OK;
}

static int parse_triad(const cJSON *obj, const char *sect, int gyro,
                       struct imufreq_sensor_triad *t, struct imufreq_error *err)
{
	if (!cJSON_IsObject(obj))
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: expected an object", sect);
	const double k = gyro ? DEG : 1.0;
	const double noise_max = gyro ? GYRO_NOISE_MAX : ACCEL_NOISE_MAX;
	const double max = gyro ? GYRO_MAX_DPS : ACCEL_MAX_MPS2;
	const char *u = gyro ? "dps" : "mps2";
	char kn[64], kb[64], ks[64], kr[64], kq[64];
	snprintf(kn, sizeof kn, "noise_density_%s_rthz", u);
	snprintf(kb, sizeof kb, "bias_%s", u);
	snprintf(ks, sizeof ks, "bias_sigma_%s", u);
	snprintf(kr, sizeof kr, "range_%s", u);
	snprintf(kq, sizeof kq, "resolution_%s", u);
	const cJSON *it;
	cJSON_ArrayForEach(it, obj) {
		char path[160];
		snprintf(path, sizeof path, "%s.%s", sect, it->string ? it->string : "?");
		int rc;
		double v = 0;
		const char *key = it->string ? it->string : "";
		if (strcmp(key, kn) == 0) {
			rc = get_num(it, path, &v, 1, noise_max, err);
			t->noise_density = v * k;
		} else if (strcmp(key, kb) == 0) {
			rc = get_vec(it, path, t->bias, 3, k, max, err);
		} else if (strcmp(key, ks) == 0) {
			rc = get_num(it, path, &v, 1, max, err);
			t->bias_sigma = v * k;
		} else if (strcmp(key, "scale_factor") == 0) {
			rc = get_vec(it, path, t->scale_factor, 3, 1.0, FRACTION_MAX, err);
		} else if (strcmp(key, "misalignment_rad") == 0) {
			rc = get_vec(it, path, t->misalignment, 6, 1.0, FRACTION_MAX, err);
		} else if (strcmp(key, kr) == 0) {
			rc = get_num(it, path, &v, 1, max, err);
			if (!rc && !(v > 0))
				rc = imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: must be > 0", path);
			t->range = v * k;
		} else if (strcmp(key, kq) == 0) {
			rc = get_num(it, path, &v, 1, max, err);
			t->resolution = v * k;
		} else {
			rc = imufreq_error_set(err, IMUFREQ_EFORMAT,
			                       "%s: unknown key (known: %s, %s, %s, scale_factor, "
			                       "misalignment_rad, %s, %s)", path, kn, kb, ks, kr, kq);
		}
		if (rc)
			return rc;
	}
	return IMUFREQ_OK;
}

int imufreq_sensor_parse(struct imufreq_sensor_model *m, const char *text, size_t len,
                         const char *name, struct imufreq_error *err)
{
	int rc = IMUFREQ_OK;
	int oom;
	cJSON *root = json_parse(text, len, NULL, &oom);
	if (!root && oom)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory reading the JSON",
		                         name);
	if (!root) {
		const char *ep = cJSON_GetErrorPtr();
		long off = (ep && ep >= text && ep <= text + len) ? (long)(ep - text) : -1;
		long line, col;
		json_line_col(text, off > 0 ? (size_t)off : 0, &line, &col);
		int deep = off >= 0 && json_depth_at(text, (size_t)off) >= CJSON_NESTING_LIMIT;
		if (deep)
			return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s:%ld:%ld: JSON nested deeper "
			                         "than %d", name, line, col, CJSON_NESTING_LIMIT);
		return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s:%ld:%ld: not valid JSON", name,
		                         line, col);
	}
	if (!cJSON_IsObject(root)) {
		rc = imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: expected a JSON object", name);
		goto out;
	}
	const cJSON *pre = cJSON_GetObjectItemCaseSensitive(root, "preset");
	if (pre && !cJSON_IsString(pre)) {
		rc = imufreq_error_set(err, IMUFREQ_EFORMAT, "%s: preset: expected a string", name);
		goto out;
	}
	rc = imufreq_sensor_preset(m, pre ? pre->valuestring : "ideal", err);
	if (rc) {
		imufreq_error_prefix(err, "%s: preset: ", name);
		goto out;
	}
	snprintf(m->name, sizeof m->name, "%s", name);
	const cJSON *it;
	cJSON_ArrayForEach(it, root) {
		const char *key = it->string ? it->string : "";
		if (strcmp(key, "preset") == 0)
			continue;
		if (strcmp(key, "name") == 0) {
			if (!cJSON_IsString(it)) {
				rc = imufreq_error_set(err, IMUFREQ_EFORMAT, "name: expected a string");
				break;
			}
			snprintf(m->name, sizeof m->name, "%s", it->valuestring);
		} else if (strcmp(key, "accel") == 0) {
			rc = parse_triad(it, "accel", 0, &m->accel, err);
		} else if (strcmp(key, "gyro") == 0) {
			rc = parse_triad(it, "gyro", 1, &m->gyro, err);
		} else if (strcmp(key, "accel_high") == 0) {
			rc = parse_triad(it, "accel_high", 0, &m->accel_high, err);
			m->has_accel_high = 1;
		} else if (strcmp(key, "baro") == 0) {
			if (!cJSON_IsObject(it)) {
				rc = imufreq_error_set(err, IMUFREQ_EFORMAT, "baro: expected an object");
				break;
			}
			const cJSON *b;
			cJSON_ArrayForEach(b, it) {
				const char *bk = b->string ? b->string : "";
				char path[96];
				snprintf(path, sizeof path, "baro.%s", bk);
				if (strcmp(bk, "noise_pa") == 0)
					rc = get_num(b, path, &m->baro_noise_pa, 1, BARO_MAX_PA, err);
				else if (strcmp(bk, "resolution_pa") == 0)
					rc = get_num(b, path, &m->baro_resolution_pa, 1, BARO_MAX_PA, err);
				else
					rc = imufreq_error_set(err, IMUFREQ_EFORMAT,
					                       "%s: unknown key (known: noise_pa, resolution_pa)", path);
				if (rc)
					break;
			}
		} else if (strcmp(key, "mount_deg") == 0) {
			if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 3)
				rc = imufreq_error_set(err, IMUFREQ_EFORMAT,
				                       "mount_deg: expected [roll, pitch, yaw]");
			else
				rc = get_vec(it, "mount_deg", m->mount_deg, 3, 1.0, MOUNT_MAX_DEG, err);
		} else {
			rc = imufreq_error_set(err, IMUFREQ_EFORMAT,
			                       "%s: unknown key (known: preset, name, accel, gyro, "
			                       "accel_high, baro, mount_deg)", key);
		}
		if (rc)
			break;
	}
	if (rc && err && strncmp(err->msg, name, strlen(name)) != 0)
		imufreq_error_prefix(err, "%s: ", name);
out:
	cJSON_Delete(root);
	return rc;
}

#define SENSOR_FILE_MAX (1 << 20)

int imufreq_sensor_load(struct imufreq_sensor_model *m, const char *path,
                        struct imufreq_error *err)
{
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return imufreq_error_set(err, IMUFREQ_EIO, "%s: %s", path, strerror(errno));
	char *buf = malloc(SENSOR_FILE_MAX + 1);
	if (!buf) {
		fclose(fp);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "%s: out of memory", path);
	}
	size_t n = fread(buf, 1, SENSOR_FILE_MAX + 1, fp);
	int bad = ferror(fp);
	fclose(fp);
	int rc;
	if (bad)
		rc = imufreq_error_set(err, IMUFREQ_EIO, "%s: read error", path);
	else if (n > SENSOR_FILE_MAX)
		rc = imufreq_error_set(err, IMUFREQ_ELIMIT, "%s: larger than %d bytes", path,
		                       SENSOR_FILE_MAX);
	else
		rc = imufreq_sensor_parse(m, buf, n, path, err);
	free(buf);
	return rc;
}

/* ---- the log ---- */

static void cross(const double a[3], const double b[3], double o[3])
{
	o[0] = a[1] * b[2] - a[2] * b[1];
	o[1] = a[2] * b[0] - a[0] * b[2];
	o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Sensor -> body rotation for ZYX roll, pitch, yaw (degrees). */
static void mount_matrix(const double deg[3], double c[3][3])
{
	double cr = cos(deg[0] * DEG), sr = sin(deg[0] * DEG);
	double cp = cos(deg[1] * DEG), sp = sin(deg[1] * DEG);
	double cy = cos(deg[2] * DEG), sy = sin(deg[2] * DEG);
	c[0][0] = cp * cy;
	c[0][1] = sr * sp * cy - cr * sy;
	c[0][2] = cr * sp * cy + sr * sy;
	c[1][0] = cp * sy;
	c[1][1] = sr * sp * sy + cr * cy;
	c[1][2] = cr * sp * sy - sr * cy;
	c[2][0] = -sp;
	c[2][1] = sr * cp;
	c[2][2] = cr * cp;
}

static double quantize(double x, double lsb)
{
	return lsb > 0 ? lsb * nearbyint(x / lsb) : x;
}

/* y = (I + E) x + b + n, saturated and quantised. noise[i] is a N(0,1) draw. */
static void apply_triad(const struct imufreq_sensor_triad *t, const double b[3],
                        const double x[3], const double noise[3], double sigma, double y[3])
{
	const double *e = t->misalignment;
	double E[3][3] = {{t->scale_factor[0], e[0], e[1]},
	                  {e[2], t->scale_factor[1], e[3]},
	                  {e[4], e[5], t->scale_factor[2]}};
	for (int i = 0; i < 3; i++) {
		double v = x[i] + E[i][0] * x[0] + E[i][1] * x[1] + E[i][2] * x[2] + b[i] +
		           sigma * noise[i];
		if (v > t->range)
			v = t->range;
		if (v < -t->range)
			v = -t->range;
		v = quantize(v, t->resolution);
		/* Rounding may step past the range: the ADC's extreme code is the largest
		 * multiple of the LSB within it. */
		if (fabs(v) > t->range) {
			double top = t->resolution > 0 ? t->resolution * floor(t->range / t->resolution)
			                               : t->range;
			v = v > 0 ? top : -top;
		}
		y[i] = v;
	}
}

int imufreq_sim_imu(const struct imufreq_sim_result *r, const struct imufreq_sensor_model *m,
                    const struct imufreq_imu_mount *pos, unsigned long seed,
                    struct imufreq_series **out, struct imufreq_error *err)
{
	*out = NULL;
	if (!r || r->n < 2)
		return imufreq_error_set(err, IMUFREQ_ENODATA, "simulated IMU: fewer than 2 samples");
	double dt = r->s[1].t_s - r->s[0].t_s;
	if (!(dt > 0))
		return imufreq_error_set(err, IMUFREQ_EINVAL, "simulated IMU: time step %g s", dt);
	double rate = 1.0 / dt;
	struct imufreq_series *s = imufreq_series_alloc("simulate");
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	int rc = IMUFREQ_OK;
	if (!s || !rng) {
		rc = imufreq_error_set(err, IMUFREQ_ENOMEM, "simulated IMU: out of memory");
		goto fail;
	}
	gsl_rng_set(rng, seed);
	static const struct {
		enum imufreq_channel ch;
		const char *col, *unit;
	} chans[] = {
		{IMUFREQ_CH_AX, "ax_mps2", "m/s^2"}, {IMUFREQ_CH_AY, "ay_mps2", "m/s^2"},
		{IMUFREQ_CH_AZ, "az_mps2", "m/s^2"}, {IMUFREQ_CH_GX, "gx_dps", "deg/s"},
		{IMUFREQ_CH_GY, "gy_dps", "deg/s"},  {IMUFREQ_CH_GZ, "gz_dps", "deg/s"},
		{IMUFREQ_CH_PRESSURE, "pressure_pa", "Pa"},
	};
	for (size_t i = 0; i < sizeof chans / sizeof chans[0]; i++) {
		rc = imufreq_series_add_channel(s, chans[i].ch, chans[i].col, chans[i].unit, err);
		if (rc)
			goto fail;
	}
	if (m->has_accel_high &&
	    (rc = imufreq_series_add_channel(s, IMUFREQ_CH_ACCEL_HIGH, "accel_high_mps2", "m/s^2",
	                                     err)))
		goto fail;
	rc = imufreq_series_reserve(s, r->n, err);
	if (rc)
		goto fail;
	char meta[64];
	snprintf(meta, sizeof meta, "%lu", seed);
	if ((rc = imufreq_series_set_meta(s, "logger", "imufreq simulate", err)) ||
	    (rc = imufreq_series_set_meta(s, "sensor", m->name, err)) ||
	    (rc = imufreq_series_set_meta(s, "seed", meta, err)))
		goto fail;

	/* Turn-on biases: drawn first, always six numbers, so the noise stream does not
	 * depend on which sigmas are zero. */
	double ba[3], bg[3];
	for (int i = 0; i < 3; i++)
		ba[i] = m->accel.bias[i] + gsl_ran_gaussian_ziggurat(rng, 1.0) * m->accel.bias_sigma;
	for (int i = 0; i < 3; i++)
		bg[i] = m->gyro.bias[i] + gsl_ran_gaussian_ziggurat(rng, 1.0) * m->gyro.bias_sigma;
	/* The high-g part's draws come after the others, so adding it leaves them alone. */
	double bh[3] = {0, 0, 0};
	if (m->has_accel_high)
		for (int i = 0; i < 3; i++)
			bh[i] = m->accel_high.bias[i] +
			        gsl_ran_gaussian_ziggurat(rng, 1.0) * m->accel_high.bias_sigma;
	double sh = m->accel_high.noise_density * sqrt(rate);
	double cm[3][3];
	mount_matrix(m->mount_deg, cm);
	/* Discrete white noise of a density N (unit/sqrt(Hz)) sampled at rate: N sqrt(rate). */
	double sa = m->accel.noise_density * sqrt(rate), sg = m->gyro.noise_density * sqrt(rate);

	for (size_t k = 0; k < r->n; k++) {
		const struct imufreq_sim_sample *x = &r->s[k];
		double rl[3] = {x->mass.x_cg_m - pos->x_m, pos->y_m - r->mass_offset_m, pos->z_m};
		double a1[3], a2[3], a3[3], fb[3];
		cross(x->omega_dot_rad_s2, rl, a1);
		cross(x->omega_rad_s, rl, a2);
		cross(x->omega_rad_s, a2, a3);
		for (int i = 0; i < 3; i++)
			fb[i] = x->specific_force_cg_mps2[i] + a1[i] + a3[i];
		double fs[3], ws[3];
		for (int i = 0; i < 3; i++) {
			/* body -> sensor is the transpose of the mount matrix */
			fs[i] = cm[0][i] * fb[0] + cm[1][i] * fb[1] + cm[2][i] * fb[2];
			ws[i] = cm[0][i] * x->omega_rad_s[0] + cm[1][i] * x->omega_rad_s[1] +
			        cm[2][i] * x->omega_rad_s[2];
		}
		double na[3], ng[3];
		for (int i = 0; i < 3; i++)
			na[i] = gsl_ran_gaussian_ziggurat(rng, 1.0);
		for (int i = 0; i < 3; i++)
			ng[i] = gsl_ran_gaussian_ziggurat(rng, 1.0);
		double nb = gsl_ran_gaussian_ziggurat(rng, 1.0);
		double v[IMUFREQ_CH_COUNT];
		for (int i = 0; i < IMUFREQ_CH_COUNT; i++)
			v[i] = NAN;
		apply_triad(&m->accel, ba, fs, na, sa, v + IMUFREQ_CH_AX);
		apply_triad(&m->gyro, bg, ws, ng, sg, v + IMUFREQ_CH_GX);
		v[IMUFREQ_CH_PRESSURE] =
			quantize(x->pressure_pa + m->baro_noise_pa * nb, m->baro_resolution_pa);
		if (m->has_accel_high) {
			double nh[3] = {gsl_ran_gaussian_ziggurat(rng, 1.0), 0, 0}, hy[3];
			apply_triad(&m->accel_high, bh, fs, nh, sh, hy);
			v[IMUFREQ_CH_ACCEL_HIGH] = hy[0];
		}
		rc = imufreq_series_push(s, x->t_s, v, err);
		if (rc)
			goto fail;
	}
	gsl_rng_free(rng);
	*out = s;
	return IMUFREQ_OK;
fail:
	gsl_rng_free(rng);
	imufreq_series_free(s);
	return rc;
}
