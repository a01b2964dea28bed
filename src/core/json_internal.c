#include <errno.h>

#include "json_internal.h"

cJSON *json_parse(const char *text, size_t len, const char **end, int *nomem)
{
	int saved = errno;
	errno = 0;
	cJSON *root = cJSON_ParseWithLengthOpts(text, len, end, 0);
	*nomem = !root && errno == ENOMEM;
	if (root)
		errno = saved;
	return root;
}

void json_line_col(const char *text, size_t off, long *line, long *col)
{
	*line = 1;
	*col = 1;
	for (size_t i = 0; i < off; i++) {
		if (text[i] == '\n') {
			(*line)++;
			*col = 1;
		} else {
			(*col)++;
		}
	}
}

long json_depth_at(const char *text, size_t off)
{
	long d = 0;
	int in_str = 0;
	for (size_t i = 0; i < off; i++) {
		char ch = text[i];
		if (in_str) {
			if (ch == '\\')
				i++;
			else if (ch == '"')
				in_str = 0;
		} else if (ch == '"') {
			in_str = 1;
		} else if (ch == '[' || ch == '{') {
			d++;
		} else if (ch == ']' || ch == '}') {
			d--;
		}
	}
	return d;
}
