/*
 * mem.h (internal): hints for the large per-row arrays (a one-hour 1 kHz log is 29 MB a
 * channel).
 */
#ifndef IMUFREQ_MEM_H
#define IMUFREQ_MEM_H

#include <stddef.h>

/*
 * Ask for transparent huge pages on the whole 2 MB pages inside [p, p + bytes), when the
 * array is at least 4 MB and the system has them (Linux madvise(MADV_HUGEPAGE); elsewhere,
 * or when the kernel declines, nothing happens). Call it before the array is first
 * written. Why: on the shared VM imufreq is developed on, a first write to 600 MB of
 * fresh memory took 1.6-1.8 s of CPU time with 4 KB pages (a page fault each ~11 us) and
 * 0.07-0.3 s when the kernel had huge pages to give (512 times fewer faults); page faults
 * were 28 % of the CPU time of `bench/analyze.sh` before. The contents and the results are
 * unchanged.
 */
void imufreq_mem_hint_huge(void *p, size_t bytes);

#endif
