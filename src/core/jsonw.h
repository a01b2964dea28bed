/*
 * jsonw.h (internal): building imufreq's JSON reports with cJSON, shared by every stage that
 * writes one (analyze, compare, theory, aero, inspect). cJSON stays inside the library: the
 * public API hands out report text or writes files, never cJSON trees.
 *
 * Conventions of every imufreq JSON report (imufreq-report(5)): keys carry their unit; key
 * order is the order of insertion; a value that is not defined is `null` with a sibling
 * `<key>_reason` string saying why, never 0 in its place. Adding an item hands its ownership
 * to the parent. Every add function returns IMUFREQ_OK or IMUFREQ_ENOMEM.
 */
#ifndef IMUFREQ_JSONW_H
#define IMUFREQ_JSONW_H

#include <stddef.h>
#include <stdio.h>
#include <cjson/cJSON.h>

#include "imufreq/error.h"

/* A finite v as a number; otherwise null plus "<key>_reason": reason (or "not defined"). */
int imufreq_report_add_number(cJSON *obj, const char *key, double v, const char *reason);
/* Like add_number, scaled (e.g. rad -> deg by 180/pi) when finite. */
int imufreq_report_add_scaled(cJSON *obj, const char *key, double v, double scale,
                              const char *reason);
/* A string; NULL becomes null with the reason. */
int imufreq_report_add_string(cJSON *obj, const char *key, const char *s, const char *reason);
int imufreq_report_add_bool(cJSON *obj, const char *key, int b);
int imufreq_report_add_count(cJSON *obj, const char *key, size_t n);
/* A new empty object or array under key (NULL on ENOMEM). Owned by obj. */
cJSON *imufreq_report_add_object(cJSON *obj, const char *key);
cJSON *imufreq_report_add_array(cJSON *obj, const char *key);
/* Append to an array: a new object (NULL on ENOMEM), a string. */
cJSON *imufreq_report_append_object(cJSON *arr);
int imufreq_report_append_string(cJSON *arr, const char *s);
/* Append a number, or null when not finite (arrays cannot carry reasons: the schema says
 * what a null element means). */
int imufreq_report_append_number(cJSON *arr, double v);
/* Print root (formatted, with a final newline) to fp. IMUFREQ_EIO on a write error. */
int imufreq_report_print(FILE *fp, const cJSON *root, struct imufreq_error *err);

/*
 * root printed (formatted) with a final newline into *text (malloc'd, the caller frees it
 * with free(); cJSON's allocator is never changed). IMUFREQ_ENOMEM with a message.
 */
int json_text(const cJSON *root, char **text, struct imufreq_error *err);
/* The same on one line (cJSON_PrintUnformatted), with the final newline. */
int json_text_compact(const cJSON *root, char **text, struct imufreq_error *err);

/* In a builder that returns IMUFREQ_ENOMEM: a failed add (x) or a NULL new item (p). */
#define JSON_TRY(x)                                                                           \
	do {                                                                                  \
		if ((x) != IMUFREQ_OK)                                                        \
			return IMUFREQ_ENOMEM;                                                \
	} while (0)
#define JSON_TRYP(p)                                                                          \
	do {                                                                                  \
		if (!(p))                                                                     \
			return IMUFREQ_ENOMEM;                                                \
	} while (0)

#endif
