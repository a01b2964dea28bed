/* report_util.c: the cJSON helpers of report_internal.h that the command reports share. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"

int report_append_item(cJSON *arr, cJSON *item)
{
	if (!item)
		return IMUFREQ_ENOMEM;
	if (!cJSON_AddItemToArray(arr, item)) {
		cJSON_Delete(item);
		return IMUFREQ_ENOMEM;
	}
	return IMUFREQ_OK;
}

int report_add_item(cJSON *obj, const char *key, cJSON *item)
{
	if (!item)
		return IMUFREQ_ENOMEM;
	if (!cJSON_AddItemToObject(obj, key, item)) {
		cJSON_Delete(item);
		return IMUFREQ_ENOMEM;
	}
	return IMUFREQ_OK;
}

int report_add_nullable(cJSON *obj, const char *key, double v)
{
	return report_add_item(obj, key, isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull());
}

int report_add_string_or_null(cJSON *obj, const char *key, const char *s)
{
	return report_add_item(obj, key, s ? cJSON_CreateString(s) : cJSON_CreateNull());
}
