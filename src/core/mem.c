/*
 * mem.c: memory hints (mem.h). madvise and MADV_HUGEPAGE are not POSIX: the glibc/Linux
 * declarations are asked for here only.
 */
#define _DEFAULT_SOURCE 1
#include <stdint.h>
#include <sys/mman.h>
#include <unistd.h>

#include "mem.h"

void imufreq_mem_hint_huge(void *p, size_t bytes)
{
#ifdef MADV_HUGEPAGE
	const uintptr_t huge = (uintptr_t)2 << 20;
	if (!p || bytes < 2 * huge)
		return;
	uintptr_t a = ((uintptr_t)p + huge - 1) & ~(huge - 1);
	uintptr_t b = ((uintptr_t)p + bytes) & ~(huge - 1);
	if (b > a)
		(void)madvise((void *)a, (size_t)(b - a), MADV_HUGEPAGE);
#else
	(void)p;
	(void)bytes;
#endif
}
