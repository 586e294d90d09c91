/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: lubrication correction, short-range
   repulsion and the implicit pairwise velocity update between solids
   (method.md sections 3-4; Bian and Ellero, Comput. Phys. Commun. 185,
   53, 2014). Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_LUBRICATION_H
#define SDPD_LUBRICATION_H

#include <cmath>

namespace SDPD {

// Squeeze resistance C(s) >= 0 of two solids at surface gap s: the force on
// solid a is F_a = -C(s) ((V_a - V_b).e) e, e the unit vector from b to a.
// A radius a2 <= 0 means b is a plane wall.
struct SqueezeResistance {
  static constexpr double pi = 3.14159265358979323846;
  // 2D equal disks: A1 = 3 pi sqrt(2)/4, A2 = 231 pi sqrt(2)/80
  static constexpr double A1 = 3.0 * pi * 1.41421356237309504880 / 4.0;
  static constexpr double A2 = 231.0 * pi * 1.41421356237309504880 / 80.0;

  // 2D, per unit length. The equal-disk form (eta/2)[A1 (2a/s)^1.5 + A2 (2a/s)^0.5]
  // written with the reduced radius R = a1 a2/(a1 + a2) (2a = 4R): the leading
  // term is then Reynolds' lubrication result 3 sqrt(2) pi eta (R/s)^1.5 for any
  // two disks, and for a wall (R = a1) that of a cylinder at a plane.
  static double disks(double eta, double a1, double a2, double s)
  {
    const double reduced = a2 > 0.0 ? a1 * a2 / (a1 + a2) : a1;
    const double q = 4.0 * reduced / s;
    const double root = std::sqrt(q);
    return 0.5 * eta * (A1 * q * root + A2 * root);
  }

  // 3D spheres, Jeffrey and Onishi's leading terms: lambda = a2/a1,
  // xi = 2 s/(a1 + a2), C = 6 pi eta a1 [g1/xi + g2 ln(1/xi)], symmetric in
  // (a1, a2). Wall: the lambda -> infinity limit, 6 pi eta a1 [a1/s + ln(a1/s)/5].
  static double spheres(double eta, double a1, double a2, double s)
  {
    if (a2 <= 0.0) return 6.0 * pi * eta * a1 * (a1 / s + 0.2 * std::log(a1 / s));
    const double lambda = a2 / a1, xi = 2.0 * s / (a1 + a2);
    const double l1 = 1.0 + lambda, l13 = l1 * l1 * l1;
    const double g1 = 2.0 * lambda * lambda / l13;
    const double g2 = lambda * (1.0 + 7.0 * lambda + lambda * lambda) / (5.0 * l13);
    return 6.0 * pi * eta * a1 * (g1 / xi - g2 * std::log(xi));
  }

  static double of(int dim, double eta, double a1, double a2, double s)
  {
    return dim == 2 ? disks(eta, a1, a2, s) : spheres(eta, a1, a2, s);
  }

  // the correction C(s) - C(s_c) below s_c, so the part SPH resolves is not
  // counted twice; zero at and beyond s_c
  static double correction(int dim, double eta, double a1, double a2, double s, double sc)
  {
    if (s >= sc) return 0.0;
    return of(dim, eta, a1, a2, s) - of(dim, eta, a1, a2, sc);
  }
};

// DLVO-type repulsion F0 tau exp(-tau s)/(1 - exp(-tau s)) along e (pushing the
// solids apart), written with expm1 for accuracy at small tau s
inline double repulsion(double f0, double tau, double s)
{
  return f0 * tau / std::expm1(tau * s);
}

// normal relative velocity u = (va - vb).e and inverse reduced mass 1/mu of a pair
inline void squeeze_mode(const double e[3], const double va[3], const double ima[3], const double vb[3],
                         const double imb[3], double &u, double &inv_mu)
{
  u = inv_mu = 0.0;
  for (int d = 0; d < 3; d++) {
    u += (va[d] - vb[d]) * e[d];
    inv_mu += e[d] * e[d] * (ima[d] + imb[d]);
  }
}

// Implicit squeeze update of one pair over a sub-step: k = c dt_s, e unit
// vector from b to a, inverse masses per component (0 for prescribed motion),
// held the impulse on a this pair has already given in the sub-step (0 on the
// first pass). Solves the pair's implicit equation J = -k u~ for its total
// impulse J with the other pairs' impulses fixed: with 1/mu = sum_d e_d^2 (ima_d
// + imb_d) the correction is -(held + k u)/(1 + k/mu), equal and opposite on the
// two solids; on the first pass u~ = u/(1 + k/mu). Returns the correction.
inline double implicit_squeeze(double k, double held, const double e[3], double va[3],
                               const double ima[3], double vb[3], const double imb[3])
{
  double u, inv_mu;
  squeeze_mode(e, va, ima, vb, imb, u, inv_mu);
  const double impulse = -(held + k * u) / (1.0 + k * inv_mu);
  for (int d = 0; d < 3; d++) {
    va[d] += impulse * ima[d] * e[d];
    vb[d] -= impulse * imb[d] * e[d];
  }
  return impulse;
}

// The change of the normal relative velocity the next implicit_squeeze of the
// pair would make (its residual in velocity units), without applying it
inline double squeeze_residual(double k, double held, const double e[3], const double va[3],
                               const double ima[3], const double vb[3], const double imb[3])
{
  double u, inv_mu;
  squeeze_mode(e, va, ima, vb, imb, u, inv_mu);
  return (held + k * u) * inv_mu / (1.0 + k * inv_mu);
}

// One pair of the coupled sub-step problem below: solids a and b (indices of
// 3-vectors), e the unit vector from b to a, k = c dt_s, and the largest change
// of its normal relative velocity still taken as converged
struct CoupledPair {
  int a, b;
  double e[3];
  double k;
  double allowed;
};

// The implicit sub-step of pairs coupled through shared solids, J_p = -k_p u~_p
// for every pair, by passes over the pairs in sequence with the latest
// velocities (Gauss-Seidel; the system is symmetric positive definite, so the
// passes converge). kick (3 per solid, or null), the sub-step's share of the
// other forces, is added to v first. held[p] (n values) returns each pair's
// impulse on a. Stops when no pair's next correction exceeds its allowance, or
// after max_passes passes; returns the passes made, negated if not converged.
inline int solve_coupled_substep(const CoupledPair *pairs, int n, double *v, const double *inv_mass,
                                 const double *kick, int nsolid, double *held, int max_passes)
{
  if (kick)
    for (int k = 0; k < 3 * nsolid; k++) v[k] += kick[k];
  for (int p = 0; p < n; p++) held[p] = 0.0;
  for (int pass = 1;; pass++) {
    for (int p = 0; p < n; p++) {
      const CoupledPair &q = pairs[p];
      held[p] += implicit_squeeze(q.k, held[p], q.e, &v[3 * q.a], &inv_mass[3 * q.a], &v[3 * q.b],
                                  &inv_mass[3 * q.b]);
    }
    bool converged = true;
    for (int p = 0; p < n && converged; p++) {
      const CoupledPair &q = pairs[p];
      const double du = squeeze_residual(q.k, held[p], q.e, &v[3 * q.a], &inv_mass[3 * q.a],
                                         &v[3 * q.b], &inv_mass[3 * q.b]);
      converged = std::fabs(du) <= q.allowed;
    }
    if (converged) return pass;
    if (pass >= max_passes) return -pass;
  }
}

// Explicit (forward Euler) squeeze impulse of one pair from the current
// velocities: -k u; stable only for k/mu < 2
inline double explicit_squeeze(double k, const double e[3], const double va[3], const double vb[3])
{
  double u = 0.0;
  for (int d = 0; d < 3; d++) u += (va[d] - vb[d]) * e[d];
  return -k * u;
}

}    // namespace SDPD

#endif
