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

// A resistance c(s) shifted by its value at s_c below s_c, so the part SPH
// resolves is not counted twice; zero at and beyond s_c
template <class Resistance> double shifted_below(double s, double sc, Resistance c)
{
  return s >= sc ? 0.0 : c(s) - c(sc);
}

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

  // the correction C(s) - C(s_c) below s_c (shifted_below)
  static double correction(int dim, double eta, double a1, double a2, double s, double sc)
  {
    return shifted_below(s, sc, [&](double gap) { return of(dim, eta, a1, a2, gap); });
  }
};

// DLVO-type repulsion F0 tau exp(-tau s)/(1 - exp(-tau s)) along e (pushing the
// solids apart), written with expm1 for accuracy at small tau s
inline double repulsion(double f0, double tau, double s)
{
  return f0 * tau / std::expm1(tau * s);
}

// 2D tangential resistances of two disks (per unit length; a2 <= 0: b is a
// plane wall), leading order of lubrication theory in the gap h = s + y^2/(2R),
// R = a1 a2/(a1 + a2) the reduced radius, int dy/h = pi sqrt(2R/s). Two modes
// dissipate independently (the derivation is in doc/fix_lubricate_split.rst):
// - sliding, U = (V_a - V_b).t - a1 Omega_a - a2 Omega_b, the relative speed of
//   the two surfaces in the gap (t = z x e): plane Couette flow, C_S = pi eta
//   sqrt(2R/s) (two equal disks sliding: 2 pi eta W (a/s)^1/2, stokes2d);
// - pumping, P = (u_a + u_b)/2 - V_g.t, the surfaces' mean speed in the frame
//   of the gap point, which moves at V_g = (a2 V_a + a1 V_b)/(a1 + a2): the
//   Poiseuille flow that carries it, C_P = 4 pi eta sqrt(2R/s). Its shear and
//   the tangential part of its pressure cancel on equal disks, which then feel
//   only equal and opposite torques.
// Like the squeeze, both diverge faster than SPH resolves in 2D (s^-1/2,
// against the logarithm of 3D spheres), so fix lubricate/split can add them.
struct TangentialResistance {
  static constexpr double pi = SqueezeResistance::pi;
  static double root(double a1, double a2, double s)
  {
    const double reduced = a2 > 0.0 ? a1 * a2 / (a1 + a2) : a1;
    return std::sqrt(2.0 * reduced / s);
  }
  static double sliding(double eta, double a1, double a2, double s) { return pi * eta * root(a1, a2, s); }
  static double pumping(double eta, double a1, double a2, double s) { return 4.0 * sliding(eta, a1, a2, s); }
  // C(s) - C(s_c) below s_c (shifted_below), as the squeeze's
  static double sliding_correction(double eta, double a1, double a2, double s, double sc)
  {
    return shifted_below(s, sc, [&](double gap) { return sliding(eta, a1, a2, gap); });
  }
  static double pumping_correction(double eta, double a1, double a2, double s, double sc)
  {
    return shifted_below(s, sc, [&](double gap) { return pumping(eta, a1, a2, gap); });
  }
};

// Each solid takes part in the pair updates with SOLID_DOF generalized
// velocities: V (3) and the surface speed a Omega_z of its spin about z (2D
// disks; its inverse "mass" is a^2/I_z). A pair mode is a velocity
// u = ja.x_a + jb.x_b of the two solids' generalized velocities x; its
// resistance acts as the generalized impulse lambda ja on a and lambda jb on b
// (for the spin entry: an angular impulse lambda j[3] a). Every mode has
// jb = -ja in V, so each impulse conserves momentum. u0 is the part of u that
// no impulse changes: b's periodic image moves at V_b + dV in Lees-Edwards
// shear (fix deform remap v), which adds jb.dV.
constexpr int SOLID_DOF = 4;

struct PairMode {
  int a, b;
  double ja[SOLID_DOF], jb[SOLID_DOF];
  double u0 = 0.0;
};

// the image velocity dV of b (3 components) into the mode's u0
inline void set_image_velocity(PairMode &m, const double dv[3])
{
  m.u0 = m.jb[0] * dv[0] + m.jb[1] * dv[1] + m.jb[2] * dv[2];
}

// the squeeze: u = (V_a - V_b).e, e the unit vector from b to a
inline PairMode squeeze_mode(int a, int b, const double e[3])
{
  return PairMode{a, b, {e[0], e[1], e[2], 0.0}, {-e[0], -e[1], -e[2], 0.0}};
}

// 2D sliding: U = (V_a - V_b).t - w_a - w_b with t = z x e and w = a Omega_z
// (a plane wall b does not spin: its spin entry stays 0)
inline PairMode sliding_mode(int a, int b, const double e[3], bool b_is_wall)
{
  const double t[2] = {-e[1], e[0]};
  return PairMode{a, b, {t[0], t[1], 0.0, -1.0}, {-t[0], -t[1], 0.0, b_is_wall ? 0.0 : -1.0}};
}

// 2D pumping: P = (delta (V_a - V_b).t - w_a + w_b)/2, delta = (a1 - a2)/(a1 + a2)
// (-1 for a wall b, a2 -> infinity)
inline PairMode pumping_mode(int a, int b, const double e[3], double a1, double a2)
{
  const double t[2] = {-e[1], e[0]};
  const bool wall = a2 <= 0.0;
  const double delta = wall ? -1.0 : (a1 - a2) / (a1 + a2);
  return PairMode{a, b, {0.5 * delta * t[0], 0.5 * delta * t[1], 0.0, -0.5},
                  {-0.5 * delta * t[0], -0.5 * delta * t[1], 0.0, wall ? 0.0 : 0.5}};
}

// the mode's velocity u and inverse reduced mass 1/mu = sum j^2/m over both
// solids' entries (x and inverse masses with SOLID_DOF entries per solid)
inline void mode_velocity(const PairMode &m, const double *xa, const double *ima, const double *xb,
                          const double *imb, double &u, double &inv_mu)
{
  u = m.u0;
  inv_mu = 0.0;
  for (int d = 0; d < SOLID_DOF; d++) {
    u += m.ja[d] * xa[d] + m.jb[d] * xb[d];
    inv_mu += m.ja[d] * m.ja[d] * ima[d] + m.jb[d] * m.jb[d] * imb[d];
  }
}

// gives the generalized impulse lambda (j on each solid) to the two solids
inline void apply_mode_impulse(const PairMode &m, double lambda, double *xa, const double *ima, double *xb,
                               const double *imb)
{
  for (int d = 0; d < SOLID_DOF; d++) {
    xa[d] += lambda * ima[d] * m.ja[d];
    xb[d] += lambda * imb[d] * m.jb[d];
  }
}

// Implicit update of one mode over a sub-step: k = c dt_s, inverse masses per
// entry (0 for prescribed motion), held the impulse this mode has already given
// in the sub-step (0 on the first pass). Solves the mode's implicit equation
// J = -k u~ for its total impulse J with the other modes' impulses fixed: the
// correction is -(held + k u)/(1 + k/mu); on the first pass u~ = u/(1 + k/mu).
// Returns the correction.
inline double implicit_mode(const PairMode &m, double k, double held, double *xa, const double *ima, double *xb,
                            const double *imb)
{
  double u, inv_mu;
  mode_velocity(m, xa, ima, xb, imb, u, inv_mu);
  const double impulse = -(held + k * u) / (1.0 + k * inv_mu);
  apply_mode_impulse(m, impulse, xa, ima, xb, imb);
  return impulse;
}

// The change of the mode's velocity the next implicit_mode would make (its
// residual in velocity units), without applying it
inline double mode_residual(const PairMode &m, double k, double held, const double *xa, const double *ima,
                            const double *xb, const double *imb)
{
  double u, inv_mu;
  mode_velocity(m, xa, ima, xb, imb, u, inv_mu);
  return (held + k * u) * inv_mu / (1.0 + k * inv_mu);
}

// One mode of the coupled sub-step problem below, k = c dt_s, and the largest
// change of its velocity still taken as converged
struct CoupledPair {
  PairMode mode;
  double k;
  double allowed;
};

// The implicit sub-step of modes coupled through shared solids, J_p = -k_p u~_p
// for every mode, by passes over the modes in sequence with the latest
// velocities (Gauss-Seidel; the system is symmetric positive definite, so the
// passes converge). x and inv_mass hold SOLID_DOF entries per solid; kick (the
// same layout, or null), the sub-step's share of the other forces, is added to
// x first. held[p] (n values) returns each mode's impulse. Stops when no mode's
// next correction exceeds its allowance, or after max_passes passes; returns
// the passes made, negated if not converged.
inline int solve_coupled_substep(const CoupledPair *pairs, int n, double *x, const double *inv_mass,
                                 const double *kick, int nsolid, double *held, int max_passes)
{
  if (kick)
    for (int k = 0; k < SOLID_DOF * nsolid; k++) x[k] += kick[k];
  for (int p = 0; p < n; p++) held[p] = 0.0;
  auto at = [](int solid) { return SOLID_DOF * solid; };
  for (int pass = 1;; pass++) {
    for (int p = 0; p < n; p++) {
      const CoupledPair &q = pairs[p];
      const int a = at(q.mode.a), b = at(q.mode.b);
      held[p] += implicit_mode(q.mode, q.k, held[p], &x[a], &inv_mass[a], &x[b], &inv_mass[b]);
    }
    bool converged = true;
    for (int p = 0; p < n && converged; p++) {
      const CoupledPair &q = pairs[p];
      const int a = at(q.mode.a), b = at(q.mode.b);
      const double du = mode_residual(q.mode, q.k, held[p], &x[a], &inv_mass[a], &x[b], &inv_mass[b]);
      converged = std::fabs(du) <= q.allowed;
    }
    if (converged) return pass;
    if (pass >= max_passes) return -pass;
  }
}

// Explicit (forward Euler) impulse of one mode from the current velocities:
// -k u; stable only for k/mu < 2
inline double explicit_mode(const PairMode &m, double k, const double *xa, const double *xb)
{
  double u = m.u0;
  for (int d = 0; d < SOLID_DOF; d++) u += m.ja[d] * xa[d] + m.jb[d] * xb[d];
  return -k * u;
}

}    // namespace SDPD

#endif
