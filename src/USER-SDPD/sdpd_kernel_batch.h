/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: the kernel of all neighbours of one particle
   in one branch-free batch over their squared distances, the arithmetic half
   of the density pass. Kept apart from the gather of positions and the
   scatter into the densities (neither vectorises) so that the compiler
   vectorises the square roots, divisions and quintics: four pairs at a time
   where the processor has AVX2 (a run-time clone), two with SSE2. This needs
   -fno-math-errno -fno-trapping-math on the including file (CMakeLists.txt
   sets them; they change no result); without them the loop stays scalar and
   gives the same numbers. Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_KERNEL_BATCH_H
#define SDPD_KERNEL_BATCH_H

#include "sdpd_clones.h"
#include "sdpd_kernel.h"

namespace SDPD {

// For the squared distances rsq[m], m < n, and one kernel k: W (0 beyond the
// cutoff), F = -W'/r, 1/r and 1.0 inside the cutoff, 0.0 outside. Rounded
// exactly as QuinticKernel::w_dw and the scalar pair loops.
inline void kernel_batch_loop(const double *__restrict rsq, int n, const QuinticKernel &k,
                              double cutsq, double *__restrict w, double *__restrict F,
                              double *__restrict inv_r, double *__restrict inside)
{
  const double inv_h = k.inv_h, wnorm = k.wnorm, fnorm = k.fnorm, h = k.h;
  for (int m = 0; m < n; ++m) {
    const double r = std::sqrt(rsq[m]);
    const double ir = 1.0 / r;
    double q = r * inv_h;
    q = q < QuinticKernel::support ? q : QuinticKernel::support;
    double wq, dwq;
    QuinticKernel::w_dw(q, wq, dwq);
    const double in = rsq[m] < cutsq ? 1.0 : 0.0;
    w[m] = in * wnorm * wq;
    F[m] = -fnorm * dwq * h * ir;
    inv_r[m] = ir;
    inside[m] = in;
  }
}

SDPD_CLONES inline void kernel_batch(const double *rsq, int n, const QuinticKernel &k,
                                     double cutsq, double *w, double *F, double *inv_r,
                                     double *inside)
{
  kernel_batch_loop(rsq, n, k, cutsq, w, F, inv_r, inside);
}

}    // namespace SDPD

#endif
