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

// Implicit squeeze update of one pair over a sub-step: k = c dt_s, e unit
// vector from b to a, inverse masses per component (0 for prescribed motion).
// The new normal relative velocity is u/(1 + k/mu) with
// 1/mu = sum_d e_d^2 (ima_d + imb_d); the impulses are equal and opposite.
// Returns the impulse on a along e (-k times the new relative velocity).
inline double implicit_squeeze(double k, const double e[3], double va[3], const double ima[3],
                               double vb[3], const double imb[3])
{
  double u = 0.0, inv_mu = 0.0;
  for (int d = 0; d < 3; d++) {
    u += (va[d] - vb[d]) * e[d];
    inv_mu += e[d] * e[d] * (ima[d] + imb[d]);
  }
  const double impulse = -k * u / (1.0 + k * inv_mu);
  for (int d = 0; d < 3; d++) {
    va[d] += impulse * ima[d] * e[d];
    vb[d] -= impulse * imb[d] * e[d];
  }
  return impulse;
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
