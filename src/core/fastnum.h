/*
 * fastnum.h: a fast path for plain decimal numbers, exactly equal to strtod's result.
 *
 * Why hand-written: number conversion is most of the time of reading a large CSV log
 * (glibc strtod costs several times the rest of the loop; measured with perf, see
 * bench/csv_read.sh), and no library we use has a faster exact one. The method is
 * Clinger's fast path (W. D. Clinger, "How to read floating point numbers accurately",
 * PLDI 1990): when the decimal significand m fits in 53 bits and the decimal exponent e
 * satisfies |e| <= 22, both m and 10^|e| are exact doubles, so one IEEE multiplication or
 * division gives the correctly rounded value of m * 10^e, which is what a correctly
 * rounding strtod (glibc's is) returns. Everything else (more than 19 digits, m >= 2^53,
 * larger exponents, hex, inf/nan, malformed text) returns NULL so that the caller uses
 * strtod. This needs double arithmetic without excess precision (FLT_EVAL_METHOD 0, as
 * on x86-64 SSE and AArch64); elsewhere the fast path is disabled.
 */
#ifndef IMUFREQ_FASTNUM_H
#define IMUFREQ_FASTNUM_H

#include <float.h>
#include <stdint.h>

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define IMUFREQ_FASTNUM_ENABLED 1
#else
#define IMUFREQ_FASTNUM_ENABLED 0
#endif

static const double fastnum_pow10[23] = {
	1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/*
 * Parse [+-]digits[.digits][(e|E)[+-]digits] starting at p (no leading blanks). The text
 * must be followed, at or before end, by a character that cannot continue a number (NUL,
 * a separator, a blank): the digit loops stop on it rather than testing end each time.
 * On success stores the value and returns the first character after the number; returns
 * NULL when the text is not a plain decimal this path handles (the caller then uses strtod
 * on the same text).
 */
static inline const char *fastnum_parse(const char *p, const char *end, double *out)
{
#if IMUFREQ_FASTNUM_ENABLED
	(void)end;
	int neg = *p == '-';
	if (*p == '-' || *p == '+')
		p++;
	uint64_t m = 0;
	unsigned d;
	const char *s0 = p;
	while ((d = (unsigned)(*p - '0')) < 10u) {
		m = m * 10 + d;
		p++;
	}
	size_t nint = (size_t)(p - s0), nfrac = 0;
	if (*p == 'x' || *p == 'X')
		return 0; /* "0x1p3": strtod reads hexadecimal */
	if (*p == '.') {
		const char *s1 = ++p;
		while ((d = (unsigned)(*p - '0')) < 10u) {
			m = m * 10 + d;
			p++;
		}
		nfrac = (size_t)(p - s1);
	}
	/* 19 digits always fit in 64 bits; longer (even with leading zeros) goes to strtod. */
	if (nint + nfrac == 0 || nint + nfrac > 19)
		return 0;
	int e = -(int)nfrac;
	if (*p == 'e' || *p == 'E') {
		const char *q = p + 1;
		int eneg = *q == '-';
		if (*q == '-' || *q == '+')
			q++;
		int ex = 0;
		const char *qs = q;
		while ((d = (unsigned)(*q - '0')) < 10u && q - qs < 5) {
			ex = ex * 10 + (int)d;
			q++;
		}
		if (q == qs || (unsigned)(*q - '0') < 10u)
			return 0; /* "1e", "1e+" or a huge exponent: let strtod decide */
		e += eneg ? -ex : ex;
		p = q;
	}
	double v;
	if (m == 0) {
		v = 0.0;
	} else {
		if (m > ((uint64_t)1 << 53) || e < -22 || e > 22)
			return 0;
		v = (double)m;
		v = e < 0 ? v / fastnum_pow10[-e] : v * fastnum_pow10[e];
	}
	*out = neg ? -v : v;
	return p;
#else
	(void)p;
	(void)end;
	(void)out;
	return 0;
#endif
}

#endif
