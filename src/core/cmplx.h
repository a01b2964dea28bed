/*
 * cmplx.h: CMPLX (C11 7.3.9.3) for compilers whose <complex.h> lacks it. glibc defines it
 * only when __GNUC_PREREQ(4, 7), which clang (reporting GNUC 4.2) fails, so a clang build
 * (the fuzzers) left CMPLX as an undefined function and libimufreq.so would not load.
 * __builtin_complex is what glibc uses for gcc; clang has it too.
 */
#ifndef IMUFREQ_CMPLX_H
#define IMUFREQ_CMPLX_H

#include <complex.h>

#ifndef CMPLX
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

#endif
