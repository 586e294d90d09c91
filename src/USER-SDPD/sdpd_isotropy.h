/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: the isotropy weight of viscous form B in 2D
   (pair_style sdpd/quintic ... isotropic yes). Header-only, no LAMMPS types.

   Form B's viscous stress is built from the fourth moments of a particle's
   neighbours, sum_j F r^2 e e e e. On an ordered (lattice-like) arrangement
   their angular harmonic of order 4, P = sum_j F r^2 exp(4 i theta_j), is not
   zero and form B's viscosity is anisotropic (1-3 % at h = 1.5 dx, see the
   doc page). Each pair's friction is multiplied by a weight
       g(theta) = n (1 - alpha cos 4 theta - beta sin 4 theta)
   whose (alpha, beta) make the weighted order-4 harmonic of particle i vanish,
   and n keeps the weighted sum_j g F r^2 equal to sum_j F r^2. A pair uses the
   mean of its two particles' coefficients, so the weight is symmetric: the
   force stays central and antisymmetric (momentum and angular momentum are
   conserved) and the noise uses the same weight (fluctuation-dissipation).
------------------------------------------------------------------------- */

#ifndef SDPD_ISOTROPY_H
#define SDPD_ISOTROPY_H

#include <cmath>

namespace SDPD {

// the moments of a particle: sum F r^2 {1, cos 4t, sin 4t, cos 8t, sin 8t}
enum { MOM_M = 0, MOM_C4, MOM_S4, MOM_C8, MOM_S8, MOM_N };
// the coefficients of its weight
enum { ISO_N = 0, ISO_ALPHA, ISO_BETA, ISO_NCOEF };

// cos 4 theta and sin 4 theta of the pair direction (dx, dy), either sign
inline void harmonics4(double dx, double dy, double inv_rsq, double &c4, double &s4)
{
  const double c2 = (dx * dx - dy * dy) * inv_rsq, s2 = 2.0 * dx * dy * inv_rsq;
  c4 = c2 * c2 - s2 * s2;
  s4 = 2.0 * c2 * s2;
}

// the pair's contributions F r^2 {1, cos 4t, sin 4t, cos 8t, sin 8t} to the
// moments of both its particles (the same for e and -e)
inline void pair_moments(double dx, double dy, double F, double inv_rsq, double out[MOM_N])
{
  double c4, s4;
  harmonics4(dx, dy, inv_rsq, c4, s4);
  const double w = F * (dx * dx + dy * dy);
  out[MOM_M] = w;
  out[MOM_C4] = w * c4;
  out[MOM_S4] = w * s4;
  out[MOM_C8] = w * (c4 * c4 - s4 * s4);
  out[MOM_S8] = w * 2.0 * c4 * s4;
}

// (n, alpha, beta) from the moments: sum_j (1 - alpha c4 - beta s4) F r^2 exp(4 i t)
// = 0 is linear in (alpha, beta) (it brings in the order-8 harmonic); |(alpha,
// beta)| is capped at amax so that the weight stays positive in a disordered
// neighbourhood, where the order-4 harmonic is noise
inline void isotropy_coefficients(const double m[MOM_N], double amax, double out[ISO_NCOEF])
{
  out[ISO_N] = 1.0;
  out[ISO_ALPHA] = out[ISO_BETA] = 0.0;
  const double M = m[MOM_M], C = m[MOM_C4], S = m[MOM_S4], C8 = m[MOM_C8], S8 = m[MOM_S8];
  const double det = M * M - C8 * C8 - S8 * S8;
  if (!(M > 0.0) || !(det > 0.0)) return;
  double alpha = 2.0 * (C * (M - C8) - S * S8) / det;
  double beta = 2.0 * (S * (M + C8) - C * S8) / det;
  const double a = std::sqrt(alpha * alpha + beta * beta);
  if (a > amax) {
    alpha *= amax / a;
    beta *= amax / a;
  }
  const double weighted = M - alpha * C - beta * S;
  out[ISO_N] = M / weighted;
  out[ISO_ALPHA] = alpha;
  out[ISO_BETA] = beta;
}

// the weight of a pair in direction (dx, dy) with the coefficients c
inline double isotropy_weight(const double c[ISO_NCOEF], double dx, double dy, double inv_rsq)
{
  double c4, s4;
  harmonics4(dx, dy, inv_rsq, c4, s4);
  return c[ISO_N] * (1.0 - c[ISO_ALPHA] * c4 - c[ISO_BETA] * s4);
}

}    // namespace SDPD

#endif
