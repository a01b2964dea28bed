/*
 * spectral_internal.h: helpers shared by stft.c, peak.c and track.c (not installed).
 */
#ifndef IMUFREQ_SPECTRAL_INTERNAL_H
#define IMUFREQ_SPECTRAL_INTERNAL_H

#include <stddef.h>

/*
 * Allocate bytes for a large array that is written once, front to back (a spectrogram,
 * a peak table). Arrays of 2 MB and more are 2 MB aligned and advised for transparent
 * huge pages: on the virtual machines we measured, faulting in 4 kB pages cost about
 * 3 ms of CPU per MB, huge pages about 0.1 ms once the kernel has them. Smaller arrays
 * are 64-byte aligned. Free with free(). NULL on failure.
 */
void *imufreq_spectral_big_alloc(size_t bytes);

#endif
