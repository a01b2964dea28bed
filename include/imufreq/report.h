/*
 * imufreq/report.h: the report writers of the commands: the analyze report, the outputs of
 * theory, aero, inspect and simulate (JSON as text, CSV and terminal summaries to a FILE),
 * and the SHA-256 of an input. Each command's computation is one library call in its
 * module's header (imufreq_theory_run, imufreq_aero_run, imufreq_inspect_run,
 * imufreq_simulate_run); the writers here take its options and result.
 *
 * Conventions of every imufreq JSON report (imufreq-report(5)):
 *  - keys carry their unit (`t_s`, `freq_hz`, `alpha_deg`); key order is the order of
 *    insertion, so the same run always prints the same text;
 *  - a value that is not defined is `null`, and the object gets a sibling
 *    `<key>_reason` string saying why; never 0 in its place;
 *  - times say their base (the report's `time_base` field: log time or lift-off).
 * The library builds reports internally and hands them out as text (or writes them to a
 * FILE); the JSON library it uses is not part of the API.
 */
#ifndef IMUFREQ_REPORT_H
#define IMUFREQ_REPORT_H

#include "imufreq/visibility.h"

#include <stddef.h>
#include <stdio.h>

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

struct imufreq_analysis;
struct imufreq_analyze_options;
/*
 * The whole analyze report as JSON text with a final newline into *text (malloc'd; free
 * it with free()): schema, version, input, settings, time base, events, pad, estimator,
 * signal, stft, track, roll, rolling_modes (complex signal only), disturbances,
 * damped_fits, summary, warnings, in that order. IMUFREQ_ENOMEM with a message;
 * IMUFREQ_EIO when input_path cannot be hashed.
 */
IMUFREQ_API int imufreq_report_analyze_json(char **text, const char *input_path,
                                            const struct imufreq_series *log,
                                            const struct imufreq_analyze_options *o,
                                            const struct imufreq_analysis *a,
                                            struct imufreq_error *err);
/* The ten-second summary for a terminal. IMUFREQ_EIO on a write error. */
IMUFREQ_API int imufreq_report_analyze_summary(FILE *fp, const struct imufreq_analysis *a);

/* ---- imufreq theory (imufreq/theory.h: imufreq_theory_run) ---- */
struct imufreq_theory_run_options;
struct imufreq_theory_run_result;
/* The table as CSV: phase, the columns of imufreq-report(5) "theory table", undefined.
 * IMUFREQ_EIO on a write error. */
IMUFREQ_API int imufreq_report_theory_csv(FILE *fp, const struct imufreq_theory_run_result *r,
                                          struct imufreq_error *err);
/* The theory report (rocket, trajectory, summary, points column by column) as compact JSON
 * text with a final newline into *text (malloc'd; free()). IMUFREQ_ENOMEM with a message. */
IMUFREQ_API int imufreq_report_theory_json(char **text,
                                           const struct imufreq_theory_run_options *o,
                                           const struct imufreq_theory_run_result *r,
                                           struct imufreq_error *err);
/* The terminal summary: rocket, trajectory, frequency ranges, damping, resonance windows.
 * IMUFREQ_EIO on a write error. */
IMUFREQ_API int imufreq_report_theory_summary(FILE *fp,
                                              const struct imufreq_theory_run_options *o,
                                              const struct imufreq_theory_run_result *r);

/* ---- imufreq aero (imufreq/aero.h: imufreq_aero_run) ---- */
struct imufreq_aero_run_result;
/* The table as CSV, one row per Mach number (columns in imufreq(1), AERO). IMUFREQ_EIO on
 * a write error. */
IMUFREQ_API int imufreq_report_aero_csv(FILE *fp, const struct imufreq_aero_run_result *r,
                                        struct imufreq_error *err);
/* The table as JSON in the shape of the rocket file's aero section (six significant
 * digits, one line per coefficient) into *text (malloc'd; free()). IMUFREQ_ENOMEM. */
IMUFREQ_API int imufreq_report_aero_json(char **text, const struct imufreq_aero_run_result *r,
                                         struct imufreq_error *err);

/* ---- imufreq inspect (imufreq/events.h: imufreq_inspect_run) ---- */
struct imufreq_inspect_run_options;
struct imufreq_inspect_run_result;
/* The text report: rows, time base, gaps, channels, events, warnings. IMUFREQ_EIO on a
 * write error. */
IMUFREQ_API int imufreq_report_inspect_text(FILE *fp, const struct imufreq_inspect_run_options *o,
                                            const struct imufreq_inspect_run_result *r);
/* The JSON object of imufreq-report(5), inspect, formatted, with a final newline, into
 * *text (malloc'd; free()). IMUFREQ_ENOMEM with a message. */
IMUFREQ_API int imufreq_report_inspect_json(char **text,
                                            const struct imufreq_inspect_run_options *o,
                                            const struct imufreq_inspect_run_result *r,
                                            struct imufreq_error *err);

/* ---- imufreq simulate (imufreq/sim.h: imufreq_simulate_run) ---- */
struct imufreq_sim_result;
/*
 * The simulator's truth CSV: its events as "# event NAME T_S" lines, a header, then every
 * every-th sample (every >= 1; 0 counts as 1), columns in imufreq-rocket(5), "Simulator
 * truth". A valid trajectory input of `imufreq theory --trajectory`; the theory columns
 * come from imufreq_theory_short_period() at each state. IMUFREQ_EIO on a write error.
 */
struct imufreq_simulate_run_result;
/* The terminal summary: events, apogee, maximum Mach, rail exit speed, integration cost.
 * IMUFREQ_EIO on a write error. */
IMUFREQ_API int imufreq_report_simulate_summary(FILE *fp,
                                                const struct imufreq_simulate_run_result *r);
IMUFREQ_API int imufreq_report_truth_csv(FILE *fp, const struct imufreq_sim_result *r,
                                         size_t every, struct imufreq_error *err);

#endif
