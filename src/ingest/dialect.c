/*
 * dialect.c: decimal commas in ';'-separated logs (see dialect.h). A field is looked at
 * only when it is a number once a comma or a point is read as the decimal mark: a sign,
 * digits with one mark, an exponent. Text ("IMU0", a date "24.06.2022", a time
 * "15:17:16,25") is left alone.
 */
#include <ctype.h>
#include <string.h>

#include "dialect.h"

enum field_kind {
	FIELD_OTHER,   /* text, an integer, or not a plain number */
	FIELD_COMMA,   /* "1,5", "-0,25", ",5", "1,5e-3" */
	FIELD_POINT,   /* "1.5" */
	FIELD_GROUPED, /* "1.234,5", "1,234.5", "1,234,567": digit grouping */
};

/* The number in [b, e) (blanks and quotes around it already cut); *mark: its comma. */
static enum field_kind classify(const char *b, const char *e, const char **mark)
{
	const char *p = b;
	size_t commas = 0, points = 0, digits = 0;
	*mark = NULL;
	if (p < e && (*p == '+' || *p == '-'))
		p++;
	for (; p < e; p++) {
		if (isdigit((unsigned char)*p)) {
			digits++;
		} else if (*p == ',') {
			commas++;
			*mark = p;
		} else if (*p == '.') {
			points++;
		} else {
			break;
		}
	}
	/* An exponent may follow the mantissa. */
	if (p < e && (*p == 'e' || *p == 'E') && digits) {
		const char *q = p + 1;
		if (q < e && (*q == '+' || *q == '-'))
			q++;
		if (q < e && isdigit((unsigned char)*q)) {
			while (q < e && isdigit((unsigned char)*q))
				q++;
			p = q;
		}
	}
	if (p != e || !digits)
		return FIELD_OTHER;
	if (commas && (points || commas > 1))
		return FIELD_GROUPED;
	if (commas == 1)
		return isdigit((unsigned char)(*mark)[1]) ? FIELD_COMMA : FIELD_OTHER;
	return points == 1 ? FIELD_POINT : FIELD_OTHER;
}

/* The next field of the line from *p: [*b, *e) without blanks and quotes around it. */
static int next_field(char **p, char *end, char **b, char **e)
{
	if (*p > end)
		return 0;
	char *f = *p, *sep = memchr(f, ';', (size_t)(end - f));
	char *fe = sep ? sep : end;
	*p = fe + 1;
	while (f < fe && (*f == ' ' || *f == '\t' || *f == '"'))
		f++;
	while (fe > f && (fe[-1] == ' ' || fe[-1] == '\t' || fe[-1] == '"'))
		fe--;
	*b = f;
	*e = fe;
	return 1;
}

static int refuse(const char *name, long lineno, const char *b, const char *e,
                  const char *why, struct imufreq_error *err)
{
	return imufreq_error_set(err, IMUFREQ_EFORMAT, "%s:%ld: \"%.*s\": %s: cannot tell the "
	                         "decimal mark (fields are separated by ';', so a comma in a "
	                         "number would be one)", name, lineno, (int)(e - b > 40 ? 40 : e - b),
	                         b, why);
}

int log_dialect_line(struct log_dialect *d, struct imufreq_series *s, char *line,
                     size_t len, const char *name, long lineno, struct imufreq_error *err)
{
	if (d->mark == LOG_DECIMAL_POINT || (!memchr(line, ',', len) && !memchr(line, '.', len)))
		return IMUFREQ_OK;
	char *end = line + len, *p = line, *b, *e;
	const char *mark;
	size_t n_comma = 0, n_point = 0;
	const char *point_b = NULL, *point_e = NULL;
	while (next_field(&p, end, &b, &e)) {
		enum field_kind k = classify(b, e, &mark);
		if (k == FIELD_GROUPED)
			return refuse(name, lineno, b, e, "digit grouping", err);
		if (k == FIELD_POINT && !n_point++) {
			point_b = b;
			point_e = e;
		}
		n_comma += k == FIELD_COMMA;
	}
	if (n_point && (n_comma || d->mark == LOG_DECIMAL_COMMA))
		return refuse(name, lineno, point_b, point_e, n_comma ?
		              "decimal points and decimal commas in one row" :
		              "a decimal point where the rows above have decimal commas", err);
	if (d->mark == LOG_DECIMAL_UNKNOWN) {
		if (!n_point && !n_comma)
			return IMUFREQ_OK;
		d->mark = n_comma ? LOG_DECIMAL_COMMA : LOG_DECIMAL_POINT;
		d->decided_line = lineno;
		if (d->mark == LOG_DECIMAL_POINT)
			return IMUFREQ_OK;
		int rc = imufreq_series_set_meta(s, "decimal_mark", "comma", err);
		if (rc)
			return rc;
	}
	for (p = line; next_field(&p, end, &b, &e);)
		if (classify(b, e, &mark) == FIELD_COMMA)
			*(char *)mark = '.';
	return IMUFREQ_OK;
}
