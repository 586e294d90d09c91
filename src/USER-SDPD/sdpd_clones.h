/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: SDPD_CLONES marks the few loops written to be
   vectorised (random-number and kernel batches): on x86-64 with GCC they are
   compiled twice, for AVX2 and for the baseline, and the processor picks one
   at run time.
------------------------------------------------------------------------- */

#ifndef SDPD_CLONES_H
#define SDPD_CLONES_H

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define SDPD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SDPD_CLONES
#endif

#endif
