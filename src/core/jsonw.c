/* jsonw.c: the JSON report helpers of jsonw.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jsonw.h"

int imufreq_report_add_number(cJSON *obj, const char *key, double v, const char *reason)
{
	if (isfinite(v))
		return cJSON_AddNumberToObject(obj, key, v) ? IMUFREQ_OK : IMUFREQ_ENOMEM;
	if (!cJSON_AddNullToObject(obj, key))
		return IMUFREQ_ENOMEM;
	char rk[128];
	snprintf(rk, sizeof rk, "%s_reason", key);
	return cJSON_AddStringToObject(obj, rk, reason ? reason : "not defined") ? IMUFREQ_OK :
	                                                                         IMUFREQ_ENOMEM;
}

int imufreq_report_add_scaled(cJSON *obj, const char *key, double v, double scale,
                              const char *reason)
{
	return imufreq_report_add_number(obj, key, isfinite(v) ? v * scale : v, reason);
}

int imufreq_report_add_string(cJSON *obj, const char *key, const char *s, const char *reason)
{
	if (s)
		return cJSON_AddStringToObject(obj, key, s) ? IMUFREQ_OK : IMUFREQ_ENOMEM;
	return imufreq_report_add_number(obj, key, (double)NAN, reason);
}

int imufreq_report_add_bool(cJSON *obj, const char *key, int b)
{
	return cJSON_AddBoolToObject(obj, key, b ? 1 : 0) ? IMUFREQ_OK : IMUFREQ_ENOMEM;
}

int imufreq_report_add_count(cJSON *obj, const char *key, size_t n)
{
	return cJSON_AddNumberToObject(obj, key, (double)n) ? IMUFREQ_OK : IMUFREQ_ENOMEM;
}

cJSON *imufreq_report_add_object(cJSON *obj, const char *key)
{
	return cJSON_AddObjectToObject(obj, key);
}

cJSON *imufreq_report_add_array(cJSON *obj, const char *key)
{
	return cJSON_AddArrayToObject(obj, key);
}

cJSON *imufreq_report_append_object(cJSON *arr)
{
	cJSON *o = cJSON_CreateObject();
	if (o && !cJSON_AddItemToArray(arr, o)) {
		cJSON_Delete(o);
		return NULL;
	}
	return o;
}

int imufreq_report_append_string(cJSON *arr, const char *s)
{
	cJSON *o = cJSON_CreateString(s);
	if (!o)
		return IMUFREQ_ENOMEM;
	if (!cJSON_AddItemToArray(arr, o)) {
		cJSON_Delete(o);
		return IMUFREQ_ENOMEM;
	}
	return IMUFREQ_OK;
}

int imufreq_report_append_number(cJSON *arr, double v)
{
	cJSON *o = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
	if (!o)
		return IMUFREQ_ENOMEM;
	if (!cJSON_AddItemToArray(arr, o)) {
		cJSON_Delete(o);
		return IMUFREQ_ENOMEM;
	}
	return IMUFREQ_OK;
}

/* root printed (formatted or not) with a final newline; cJSON allocates with malloc (its
 * hooks are never changed), so realloc may grow its text. */
static int print_line(const cJSON *root, int formatted, char **text, struct imufreq_error *err)
{
	*text = NULL;
	char *s = formatted ? cJSON_Print(root) : cJSON_PrintUnformatted(root);
	if (!s)
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory printing the report");
	size_t len = strlen(s);
	char *t = realloc(s, len + 2);
	if (!t) {
		cJSON_free(s);
		return imufreq_error_set(err, IMUFREQ_ENOMEM, "out of memory printing the report");
	}
	t[len] = '\n';
	t[len + 1] = '\0';
	*text = t;
	return IMUFREQ_OK;
}

int json_text(const cJSON *root, char **text, struct imufreq_error *err)
{
	return print_line(root, 1, text, err);
}

int json_text_compact(const cJSON *root, char **text, struct imufreq_error *err)
{
	return print_line(root, 0, text, err);
}
