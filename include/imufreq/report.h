/*
 * imufreq/report.h: JSON report writing (shared by analyze and compare) and the parts of
 * the analyze report that come from preparation and the estimator.
 *
 * Conventions of every imufreq JSON report (imufreq-report(5)):
 *  - keys carry their unit (`t_s`, `freq_hz`, `alpha_deg`); key order is the order of
 *    insertion, so the same run always prints the same text;
 *  - a value that is not defined is `null`, and the object gets a sibling
 *    `<key>_reason` string saying why; never 0 in its place;
 *  - times say their base (the report's `time_base` field: log time or lift-off).
 * Objects are cJSON trees (<cjson/cJSON.h>). Adding an item hands its ownership to the
 * parent. Every add function returns IMUFREQ_OK or IMUFREQ_ENOMEM.
 */
#ifndef IMUFREQ_REPORT_H
#define IMUFREQ_REPORT_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdio.h>
#include <cjson/cJSON.h>

#include "imufreq/error.h"
#include "imufreq/series.h"

/* Version of the analyze report schema (the `schema` key), bumped on incompatible change. */
#define IMUFREQ_REPORT_ANALYZE_SCHEMA "imufreq-analyze-report/1"

/*
 * SHA-256 of a file's bytes as 64 lowercase hex digits plus NUL, and its size. Only a
 * regular file can be read twice: "-" (stdin), a FIFO or a device give IMUFREQ_EINVAL
 * (without waiting for a FIFO's writer).
 */
IMUFREQ_API int imufreq_report_sha256_file(const char *path, char hex[65], unsigned long long *size,
                               struct imufreq_error *err);
/* SHA-256 of a buffer (FIPS 180-4), for tests and small inputs. */
IMUFREQ_API void imufreq_report_sha256(const void *data, size_t len, unsigned char digest[32]);

/*
 * The "input" object: name, size_bytes, sha256 (null with the reason for stdin or a FIFO),
 * rows, the log's median rate, time span, channels (name -> source column and unit),
 * saturation and missing counts per channel, the reader's warnings (count and the kept ones).
 */
struct imufreq_prepared;
struct imufreq_estimate;
IMUFREQ_API int imufreq_report_input(cJSON *parent, const char *path, const struct imufreq_series *log,
                         double median_dt_s, struct imufreq_error *err);

/* The "events" object (one entry per event: t_s, t_from_liftoff_s, method) and "pad". */
IMUFREQ_API int imufreq_report_events(cJSON *parent, const struct imufreq_prepared *p);
/* The "time_base" object: segments, gaps, rate used. */
IMUFREQ_API int imufreq_report_time_base(cJSON *parent, const struct imufreq_prepared *p);
/* The "estimator" summary: peaks, drift indicators, aids, saturation intervals. */
IMUFREQ_API int imufreq_report_estimator(cJSON *parent, const struct imufreq_prepared *p,
                             const struct imufreq_estimate *e);

/*
 * The whole analyze report into root (an empty object): schema, version, input, settings,
 * time base, events, pad, estimator, signal, stft, track, roll, rolling_modes (complex
 * signal only), disturbances, damped_fits, summary, warnings — in that order.
 */
struct imufreq_analysis;
struct imufreq_analyze_options;
IMUFREQ_API int imufreq_report_analyze(cJSON *root, const char *input_path, const struct imufreq_series *log,
                           const struct imufreq_analyze_options *o,
                           const struct imufreq_analysis *a, struct imufreq_error *err);
/*
 * The analyze report of imufreq_report_analyze as JSON text with a final newline into *text
 * (malloc'd; free it with free()). IMUFREQ_ENOMEM with a message.
 */
IMUFREQ_API int imufreq_report_analyze_json(char **text, const char *input_path,
                                            const struct imufreq_series *log,
                                            const struct imufreq_analyze_options *o,
                                            const struct imufreq_analysis *a,
                                            struct imufreq_error *err);
/* The ten-second summary for a terminal. IMUFREQ_EIO on a write error. */
IMUFREQ_API int imufreq_report_analyze_summary(FILE *fp, const struct imufreq_analysis *a);

#endif
