/*
 * visibility.h: IMUFREQ_API marks the functions of libimufreq's public API. The library
 * is built with -fvisibility=hidden, so that only these are exported from the shared
 * object (nm -D --defined-only shows imufreq_ symbols only); everything else in src/ is
 * internal to the library, whatever its linkage inside it.
 */
#ifndef IMUFREQ_VISIBILITY_H
#define IMUFREQ_VISIBILITY_H

#if defined(__GNUC__) || defined(__clang__)
#define IMUFREQ_API __attribute__((visibility("default")))
#else
#define IMUFREQ_API
#endif

#endif
