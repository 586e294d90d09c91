/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: the no-slip boundary velocity (method.md 2).
   The per-boundary-particle record that fix rigid/noslip-boundary fills and
   pair sdpd/quintic reads, and the artificial velocity built from it.
   Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_BOUNDARY_H
#define SDPD_BOUNDARY_H

#include "sdpd_clones.h"

#include <cmath>

namespace SDPD {

// columns of a boundary particle's record
enum BoundaryColumn {
  B_CENTER = 0,    // 3: body centre R minus the particle position r_b
  B_RADIUS = 3,    // radius of curvature a of the surface (disk/sphere radius); < 0 for a plane
  B_NORMAL = 4,    // 3: plane: unit normal out of the solid
  B_DEPTH = 7,     // plane: distance d_b of r_b below the surface
  B_VEL = 8,       // 3: body velocity V
  B_OMEGA = 11,    // 3: body angular velocity Omega
  B_CURVE = 14,    // 3: centre of curvature C minus r_b (a disk/sphere's: C = R)
  B_NCOL = 17
};

// How the boundary particle's artificial velocity v_b is extrapolated from
// the fluid particle's v_f. With u(r) = V + Omega x (r - R) the solid's rigid
// velocity field, s the surface point closest to f and beta = 1 + d_b/d_f
// (capped at beta_max):
//   SURFACE (method.md 2, the published form): v_b = v_s - (beta - 1)(v_f - v_s),
//     v_s = u(s), so  v_f - v_b = beta (v_f - u(s));
//   RIGID: the velocity relative to the rigid motion, w = v - u, is what is
//     extrapolated: v_b = u(r_b) - (beta - 1) w_f, so
//     v_f - v_b = beta (v_f - u(r_f)) + u(r_f) - u(r_b).
// Both vanish on the tangent plane at s and agree for a translating solid and
// for b on the ray from the centre through f. They differ for a rotating solid:
// for a fluid co-rotating rigidly, SURFACE leaves a relative velocity (a
// spurious friction) where RIGID gives e.(v_f - v_b) = 0, and RIGID's friction
// couples f to the body's Omega through (r_b - R) x e both ways (symmetric, as
// fluctuation-dissipation needs); SURFACE's torque on a disk spinning in
// viscous fluid is 14 % low at dx = a/5 (validation B3), RIGID's 2 %.
enum Extrapolation { EXTRAPOLATE_RIGID = 0, EXTRAPOLATE_SURFACE = 1 };

// The extrapolation factor beta = 1 + d_b/d_f in three steps, so that the
// pair style can take the costly middle one (square root, division) for all
// fluid-boundary pairs of a particle in one vectorised batch.
// 1. The pair's geometry g = (a, g1, g2), del_fb = r_f - r_b: for a disk or
//    sphere of radius a (or the osculating circle/sphere of a general shape,
//    centre C), g1 = |r_f - C|^2 and g2 = (C - r_b).(r_f - C); for a plane
//    (a <= 0; also the tangent plane of a general shape without curvature)
//    g1 = d_f and g2 = d_b.
inline void noslip_geometry(const double del_fb[3], const double *b, double g[3])
{
  g[0] = b[B_RADIUS];
  if (g[0] > 0.0) {
    const double *c = b + B_CURVE;
    const double rel[3] = {del_fb[0] - c[0], del_fb[1] - c[1], del_fb[2] - c[2]};    // r_f - C
    g[1] = rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2];
    g[2] = c[0] * rel[0] + c[1] * rel[1] + c[2] * rel[2];
  } else {
    const double *n = b + B_NORMAL;
    g[2] = b[B_DEPTH];
    g[1] = del_fb[0] * n[0] + del_fb[1] * n[1] + del_fb[2] * n[2] - g[2];
  }
}

// 2. beta from the geometry, capped at beta_max (also when f is inside the
//    solid, d_f <= 0). For the disk/sphere d_b = a + (C - r_b).n and
//    d_f = |r_f - C| - a with n = (r_f - C)/|r_f - C|: both are taken times
//    |r_f - C|, so one division. Branch-free (it is the body of the batch).
inline double noslip_beta(double a, double g1, double g2, double beta_max)
{
  const bool round = a > 0.0;
  const double dist = std::sqrt(round ? g1 : 0.0);
  const double df = round ? dist - a : g1;
  const double num = round ? a * dist + g2 : g2;
  const double den = round ? dist * df : g1;
  const bool capped = !(df > 0.0 && num < (beta_max - 1.0) * den);
  return capped ? beta_max : 1.0 + num / (capped ? 1.0 : den);
}

// the same for n pairs, their geometry in three arrays
SDPD_CLONES inline void noslip_beta_batch(const double *__restrict a, const double *__restrict g1,
                                          const double *__restrict g2, int n, double beta_max,
                                          double *__restrict beta)
{
  for (int m = 0; m < n; ++m) beta[m] = noslip_beta(a[m], g1[m], g2[m], beta_max);
}

// 3. v_f - v_b = beta slip + shift for a fluid particle f and a boundary
//    particle b (see Extrapolation), in two parts that do not depend on beta,
//    so that the pair style reads b's record once, in its geometry loop:
//    SURFACE: slip = v_f - u(s), shift = 0;
//    RIGID: slip = v_f - u(r_f), shift = u(r_f) - u(r_b) = Omega x (r_f - r_b).
inline void noslip_velocity_parts(const double del_fb[3], const double *b, const double vf[3],
                                  double slip[3], double shift[3],
                                  Extrapolation mode = EXTRAPOLATE_RIGID)
{
  const double *V = b + B_VEL, *W = b + B_OMEGA;
  auto cross_omega = [W](const double arm[3], double out[3]) {    // Omega x arm
    out[0] = W[1] * arm[2] - W[2] * arm[1];
    out[1] = W[2] * arm[0] - W[0] * arm[2];
    out[2] = W[0] * arm[1] - W[1] * arm[0];
  };
  // the arm from R of the point whose rigid velocity is the reference: s or r_f
  double arm[3];
  if (mode == EXTRAPOLATE_SURFACE && b[B_RADIUS] > 0.0) {
    // s - R = (C - R) + a (r_f - C)/|r_f - C| on a circle/sphere
    const double *c = b + B_CURVE;
    const double relc[3] = {del_fb[0] - c[0], del_fb[1] - c[1], del_fb[2] - c[2]};
    const double dist = std::sqrt(relc[0] * relc[0] + relc[1] * relc[1] + relc[2] * relc[2]);
    const double scale = dist > 0.0 ? b[B_RADIUS] / dist : 0.0;
    for (int d = 0; d < 3; d++) arm[d] = c[d] - b[B_CENTER + d] + scale * relc[d];
  } else {
    for (int d = 0; d < 3; d++) arm[d] = del_fb[d] - b[B_CENTER + d];    // r_f - R
    if (mode == EXTRAPOLATE_SURFACE) {
      // s - R = (r_f - R) - d_f n on a plane
      const double *n = b + B_NORMAL;
      const double df = del_fb[0] * n[0] + del_fb[1] * n[1] + del_fb[2] * n[2] - b[B_DEPTH];
      for (int d = 0; d < 3; d++) arm[d] -= df * n[d];
    }
  }
  double w_arm[3];
  cross_omega(arm, w_arm);
  for (int d = 0; d < 3; d++) slip[d] = vf[d] - V[d] - w_arm[d];
  if (mode == EXTRAPOLATE_SURFACE)
    shift[0] = shift[1] = shift[2] = 0.0;
  else
    cross_omega(del_fb, shift);
}

// the same combined for the pair's beta: v_f - v_b into out
inline void noslip_velocity(const double del_fb[3], const double *b, const double vf[3],
                            double beta, double out[3], Extrapolation mode = EXTRAPOLATE_RIGID)
{
  double slip[3], shift[3];
  noslip_velocity_parts(del_fb, b, vf, slip, shift, mode);
  for (int d = 0; d < 3; d++) out[d] = beta * slip[d] + shift[d];
}

// Whether the point at r_b + rel is outside the solid of boundary particle b,
// by the surface model of b's record: outside the circle/sphere of radius a
// about the centre of curvature, or above the plane (the tangent plane of a
// general shape without curvature)
inline bool outside_solid(const double *b, const double rel[3])
{
  if (b[B_RADIUS] > 0.0) {
    const double *c = b + B_CURVE;
    const double d[3] = {rel[0] - c[0], rel[1] - c[1], rel[2] - c[2]};
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > b[B_RADIUS] * b[B_RADIUS];
  }
  const double *n = b + B_NORMAL;
  return rel[0] * n[0] + rel[1] * n[1] + rel[2] * n[2] > b[B_DEPTH];
}

// The three steps for one pair: v_f - v_b into out, returns beta. The pair's
// friction is beta times that of a fluid pair, so at T > 0 its random force
// must be sqrt(beta) times larger (fluctuation-dissipation).
inline double noslip_relative_velocity(const double del_fb[3], const double *b, const double vf[3],
                                       double beta_max, double out[3],
                                       Extrapolation mode = EXTRAPOLATE_RIGID)
{
  double g[3];
  noslip_geometry(del_fb, b, g);
  const double beta = noslip_beta(g[0], g[1], g[2], beta_max);
  noslip_velocity(del_fb, b, vf, beta, out, mode);
  return beta;
}

}    // namespace SDPD

#endif
