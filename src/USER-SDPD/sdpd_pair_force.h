/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: the SDPD pair force terms (method.md 1).
   Header-only, no LAMMPS types. Every term is the force on i due to j;
   the force on j is its negative (pairwise antisymmetric by construction).

   Notation: del = r_i - r_j, dv = v_i - v_j, F = -W'(r)/r,
   sF = (1/d_i^2 + 1/d_j^2) F, pt = p/d^2.
------------------------------------------------------------------------- */

#ifndef SDPD_PAIR_FORCE_H
#define SDPD_PAIR_FORCE_H

#include <cmath>

namespace SDPD {

struct PairForce {
  int dim = 3;
  double eta = 0.0;
  double viscB = 0.0;     // (D+2) eta
  double noiseA = 0.0;    // sqrt(2 kB T eta / dt)
  double noiseB = 0.0;    // sqrt(2 kB T (D+2) eta / dt)

  PairForce() = default;
  PairForce(int dim_, double eta_, double kT, double dt) :
      dim(dim_), eta(eta_), viscB((dim_ + 2) * eta_),
      noiseA(std::sqrt(2.0 * kT * eta_ / dt)), noiseB(std::sqrt(2.0 * kT * (dim_ + 2) * eta_ / dt))
  {
  }

  // (p_i/d_i^2 + p_j/d_j^2) F r e_ij, returned as the factor of del
  static double conservative(double F, double pti, double ptj) { return (pti + ptj) * F; }

  // form B: -(D+2) eta sF (e.dv) e, factor of del
  double viscous_B(double sF, double del_dot_dv, double inv_rsq) const
  {
    return -viscB * sF * del_dot_dv * inv_rsq;
  }
  // form B noise: sqrt(2 kB T (D+2) eta sF / dt) theta e, factor of del
  double random_B(double sF, double theta, double inv_r) const
  {
    return noiseB * std::sqrt(sF) * theta * inv_r;
  }

  // form A: -eta sF dv, factor of dv
  double viscous_A(double sF) const { return -eta * sF; }
  // form A noise: sqrt(2 kB T eta sF / dt) xi, xi a vector of unit Gaussians
  // drawn for the ordered pair (lower tag first); factor of xi on the lower tag
  double random_A(double sF) const { return noiseA * std::sqrt(sF); }
};

}    // namespace SDPD

#endif
