/*
 * report_internal.h (internal to src/report/): the cJSON blocks of the analyze report.
 * The public API (imufreq/report.h) hands out report text and writes files; cJSON trees
 * stay inside the library. Conventions of every block: include/imufreq/report.h. Adding
 * an item hands its ownership to the parent; every function returns IMUFREQ_OK or
 * IMUFREQ_ENOMEM (imufreq_report_input also IMUFREQ_EIO when the input cannot be hashed).
 */
#ifndef IMUFREQ_REPORT_INTERNAL_H
#define IMUFREQ_REPORT_INTERNAL_H

#include <stddef.h>
#include <cjson/cJSON.h>

#include "imufreq/error.h"
#include "imufreq/series.h"

struct imufreq_prepared;
struct imufreq_estimate;
struct imufreq_analysis;
struct imufreq_analyze_options;

/*
 * The "input" object: name, size_bytes, sha256 (null with the reason for stdin or a FIFO),
 * rows, the log's median rate, time span, channels (name -> source column and unit),
 * saturation and missing counts per channel, the reader's warnings (count and the kept ones).
 */
int imufreq_report_input(cJSON *parent, const char *path, const struct imufreq_series *log,
                         double median_dt_s, struct imufreq_error *err);
/* The "events" object (one entry per event: t_s, t_from_liftoff_s, method) and "pad". */
int imufreq_report_events(cJSON *parent, const struct imufreq_prepared *p);
/* The "time_base" object: segments, gaps, rate used. */
int imufreq_report_time_base(cJSON *parent, const struct imufreq_prepared *p);
/* The "estimator" summary: peaks, drift indicators, aids, saturation intervals. */
int imufreq_report_estimator(cJSON *parent, const struct imufreq_prepared *p,
                             const struct imufreq_estimate *e);
/*
 * The whole analyze report into root (an empty object): schema, version, input, settings,
 * time base, events, pad, estimator, signal, stft, track, roll, rolling_modes (complex
 * signal only), disturbances, damped_fits, summary, warnings — in that order.
 */
int imufreq_report_analyze(cJSON *root, const char *input_path, const struct imufreq_series *log,
                           const struct imufreq_analyze_options *o,
                           const struct imufreq_analysis *a, struct imufreq_error *err);

/*
 * Helpers of the command reports (theory, aero, inspect) whose schemas write a value that is
 * not defined as a bare null (the schema says what null means there), not null plus a
 * `_reason` sibling as analyze does. Each returns IMUFREQ_OK or IMUFREQ_ENOMEM.
 */
/* key: v when finite, else null. */
int report_add_nullable(cJSON *obj, const char *key, double v);
/* key: s, or null when s is NULL. */
int report_add_string_or_null(cJSON *obj, const char *key, const char *s);
/* Append item to arr; item NULL (a failed create) or a failed append is ENOMEM, and the
 * item is then freed. */
int report_append_item(cJSON *arr, cJSON *item);
/* key: item, with the same rule. */
int report_add_item(cJSON *obj, const char *key, cJSON *item);

#endif
