// Lubrication resistance, repulsion and the implicit pair update
// (sdpd_lubrication.h) against closed forms, lubrication theory and
// Brenner's exact sphere-wall series.
#include "sdpd_lubrication.h"

#include "gauss_legendre.h"

#include <gtest/gtest.h>
#include <cmath>

using SDPD::SqueezeResistance;

namespace {
const double PI = SqueezeResistance::pi;

// The exact gap between two circles (radii a1, a2; a2 <= 0: a plane) at
// surface gap s, a distance x from their line of centres
double gap_height(double a1, double a2, double s, double x)
{
  double g = s + a1 - std::sqrt(a1 * a1 - x * x);
  if (a2 > 0.0) g += a2 - std::sqrt(a2 * a2 - x * x);
  return g;
}

// int_0^X f(x) dx over the gap region, X = min radius / 4, in panels growing
// geometrically from a twentieth of its width sqrt(s a1)
template <class F> double gap_integral(F f, double a1, double a2, double s)
{
  const GaussLegendre gl(40);
  const double xmax = 0.25 * (a2 > 0.0 ? std::min(a1, a2) : a1);
  double sum = 0.0, lo = 0.0, hi = 0.05 * std::sqrt(s * a1);
  while (lo < xmax) {
    hi = std::min(hi, xmax);
    sum += gl.integrate(f, lo, hi);
    lo = hi;
    hi *= 1.5;
  }
  return sum;
}

// 2D Reynolds lubrication: squeeze force per unit length and approach speed of
// two circles at gap s, F/V = 24 eta int_0^X x^2/h^3 dx with the exact gap h(x)
double reynolds_2d(double eta, double a1, double a2, double s)
{
  return 24.0 * eta *
      gap_integral([&](double x) { return x * x / std::pow(gap_height(a1, a2, s, x), 3); }, a1, a2, s);
}

// Brenner (1961): exact resistance of a sphere moving normal to a plane wall,
// in units of 6 pi eta a
double brenner_perpendicular(double gap_over_a)
{
  const double al = std::acosh(1.0 + gap_over_a);
  double sum = 0.0;
  for (int n = 1; n < 20000; n++) {
    const double m = n + 0.5;
    const double num = 2.0 * std::sinh(2.0 * m * al) + (2.0 * n + 1.0) * std::sinh(2.0 * al);
    const double den = 4.0 * std::sinh(m * al) * std::sinh(m * al) -
        (2.0 * n + 1.0) * (2.0 * n + 1.0) * std::sinh(al) * std::sinh(al);
    const double term = n * (n + 1.0) / ((2.0 * n - 1.0) * (2.0 * n + 3.0)) * (num / den - 1.0);
    sum += term;
    if (std::fabs(term) < 1e-15 * std::fabs(sum)) break;
  }
  return 4.0 / 3.0 * std::sinh(al) * sum;
}
}    // namespace

TEST(Lubrication, EqualDisksClosedForm)
{
  const double eta = 8.46, a = 1.0;
  for (double s : {0.001, 0.01, 0.1}) {
    const double q = 2.0 * a / s;
    const double expect = 0.5 * eta * (3.3322 * std::pow(q, 1.5) + 12.829 * std::sqrt(q));
    EXPECT_NEAR(SqueezeResistance::disks(eta, a, a, s), expect, 2e-4 * expect);
  }
  EXPECT_NEAR(SqueezeResistance::A1, 3.0 * PI * std::sqrt(2.0) / 4.0, 1e-14);
  EXPECT_NEAR(SqueezeResistance::A2, 231.0 * PI * std::sqrt(2.0) / 80.0, 1e-13);
}

// the leading term is lubrication theory for equal disks, unequal disks and
// a disk at a wall: the ratio tends to 1 as s -> 0 (next term O(sqrt(s/R)))
TEST(Lubrication, DisksFollowReynoldsTheory)
{
  const double eta = 2.0;
  const double cases[3][2] = {{1.0, 1.0}, {1.0, 3.0}, {1.0, -1.0}};
  for (const auto &c : cases) {
    const double a1 = c[0], a2 = c[1];
    const double reduced = a2 > 0 ? a1 * a2 / (a1 + a2) : a1;
    for (double s : {1e-5, 1e-4}) {
      const double theory = reynolds_2d(eta, a1, a2, s);
      const double leading = 3.0 * std::sqrt(2.0) * PI * eta * std::pow(reduced / s, 1.5);
      EXPECT_NEAR(theory / leading, 1.0, 3.0 * std::sqrt(s / reduced)) << a1 << " " << a2 << " " << s;
      const double ours = SqueezeResistance::disks(eta, a1, a2, s);
      EXPECT_NEAR(ours / theory, 1.0, 5.0 * std::sqrt(s / reduced)) << a1 << " " << a2 << " " << s;
    }
  }
}

TEST(Lubrication, SpheresJeffreyOnishi)
{
  const double eta = 1.5, a = 2.0;
  for (double s : {0.002, 0.02, 0.2}) {
    const double xi = s / a;
    const double expect = 6.0 * PI * eta * a * (0.25 / xi + 9.0 / 40.0 * std::log(1.0 / xi));
    EXPECT_NEAR(SqueezeResistance::spheres(eta, a, a, s), expect, 1e-12 * expect);
    // unequal radii: the force on a equals the force on b
    EXPECT_NEAR(SqueezeResistance::spheres(eta, 1.0, 3.0, s),
                SqueezeResistance::spheres(eta, 3.0, 1.0, s), 1e-12 * expect);
  }
  // wall limit: the leading term of a very large sphere is the wall's
  const double big = SqueezeResistance::spheres(eta, 1.0, 1e7, 1e-5);
  const double wall = SqueezeResistance::spheres(eta, 1.0, -1.0, 1e-5);
  EXPECT_NEAR(big / wall, 1.0, 2e-4);
}

// sphere-wall: ours lacks only Brenner's O(1) constant 0.971 (Cox and Brenner 1967)
TEST(Lubrication, SphereWallAgainstBrenner)
{
  for (double s : {0.003, 0.01}) {
    const double exact = brenner_perpendicular(s);
    const double ours = SqueezeResistance::spheres(1.0, 1.0, -1.0, s) / (6.0 * PI);
    EXPECT_NEAR(exact - ours, 0.971, 0.03) << s;
  }
  // Brenner's series itself: lambda = 3.0361 at alpha = 1, 1.8375 at alpha = 1.5 (his table)
  EXPECT_NEAR(brenner_perpendicular(std::cosh(1.0) - 1.0), 3.0361, 2e-4);
  EXPECT_NEAR(brenner_perpendicular(std::cosh(1.5) - 1.0), 1.8375, 2e-4);
}

TEST(Lubrication, CorrectionVanishesAtCutoffAndIsPositiveBelow)
{
  for (int dim : {2, 3}) {
    const double sc = 0.15;
    EXPECT_EQ(SqueezeResistance::correction(dim, 1.0, 1.0, 1.0, sc, sc), 0.0);
    EXPECT_EQ(SqueezeResistance::correction(dim, 1.0, 1.0, 1.0, 0.3, sc), 0.0);
    double last = 0.0;
    for (double s = sc * 0.99; s > 1e-4; s *= 0.5) {
      const double c = SqueezeResistance::correction(dim, 1.0, 1.0, 1.0, s, sc);
      EXPECT_GT(c, last);
      last = c;
    }
  }
}

TEST(Lubrication, Repulsion)
{
  const double f0 = 0.9, tau = 100.0;
  EXPECT_NEAR(SDPD::repulsion(f0, tau, 0.01), f0 * tau * std::exp(-1.0) / (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(SDPD::repulsion(f0, tau, 1e-9) * 1e-9, f0, 1e-6);    // F0/s at contact
  EXPECT_LT(SDPD::repulsion(f0, tau, 5.0 / tau), 0.0068 * f0 * tau);
}

// the implicit update: equal and opposite impulses, tangential velocity
// untouched, the normal relative velocity divided by 1 + k/mu
TEST(Lubrication, ImplicitSqueezeUpdate)
{
  const double e[3] = {0.6, 0.8, 0.0};
  double va[4] = {1.0, -2.0, 0.5, 0.3}, vb[4] = {-0.3, 0.7, 0.1, -0.2};
  const double ma = 2.0, mb = 5.0, k = 37.0;
  const double ima[4] = {1 / ma, 1 / ma, 1 / ma, 1 / ma}, imb[4] = {1 / mb, 1 / mb, 1 / mb, 1 / mb};
  const SDPD::PairMode squeeze = SDPD::squeeze_mode(0, 1, e);
  const double p0[3] = {ma * va[0] + mb * vb[0], ma * va[1] + mb * vb[1], ma * va[2] + mb * vb[2]};
  const double u0 = (va[0] - vb[0]) * e[0] + (va[1] - vb[1]) * e[1];
  const double t0 = (va[0] - vb[0]) * e[1] - (va[1] - vb[1]) * e[0];
  SDPD::implicit_mode(squeeze, k, 0.0, va, ima, vb, imb);
  const double mu = ma * mb / (ma + mb);
  EXPECT_NEAR((va[0] - vb[0]) * e[0] + (va[1] - vb[1]) * e[1], u0 / (1.0 + k / mu), 1e-14);
  EXPECT_NEAR((va[0] - vb[0]) * e[1] - (va[1] - vb[1]) * e[0], t0, 1e-14);
  for (int d = 0; d < 3; d++) EXPECT_NEAR(ma * va[d] + mb * vb[d], p0[d], 1e-14);
  EXPECT_DOUBLE_EQ(va[3], 0.3);    // the squeeze leaves the spin alone
  EXPECT_DOUBLE_EQ(vb[3], -0.2);

  // against a wall (inverse mass 0): the wall keeps its velocity
  double vw[4] = {0.2, 0.0, 0.0, 0.0};
  const double zero[4] = {0.0, 0.0, 0.0, 0.0};
  SDPD::implicit_mode(squeeze, k, 0.0, va, ima, vw, zero);
  EXPECT_DOUBLE_EQ(vw[0], 0.2);
  EXPECT_DOUBLE_EQ(vw[1], 0.0);
}

// N implicit sub-steps converge to the exact exponential decay of the squeeze
// mode, u(t) = u0 exp(-c t/mu), at first order; explicit sub-steps diverge for
// c dt_s/mu > 2
// Lees-Edwards shear: b's image moves at V_b + dV. The squeeze then damps
// (V_a - V_b - dV).e, the relative velocity of a and that image, and conserves
// momentum as before; the explicit impulse sees the same velocity
TEST(Lubrication, ImageVelocityEntersTheModeVelocity)
{
  const double e[3] = {0.6, 0.8, 0.0}, dv[3] = {1.5, 0.0, 0.0};
  double va[4] = {1.0, -2.0, 0.0, 0.0}, vb[4] = {-0.3, 0.7, 0.0, 0.0};
  const double ma = 2.0, mb = 5.0, k = 37.0;
  const double ima[4] = {1 / ma, 1 / ma, 1 / ma, 1 / ma}, imb[4] = {1 / mb, 1 / mb, 1 / mb, 1 / mb};
  SDPD::PairMode squeeze = SDPD::squeeze_mode(0, 1, e);
  SDPD::set_image_velocity(squeeze, dv);
  auto relative = [&]() { return (va[0] - vb[0] - dv[0]) * e[0] + (va[1] - vb[1] - dv[1]) * e[1]; };
  const double u0 = relative(), p0x = ma * va[0] + mb * vb[0];
  EXPECT_NEAR(SDPD::explicit_mode(squeeze, k, va, vb), -k * u0, 1e-13);
  SDPD::implicit_mode(squeeze, k, 0.0, va, ima, vb, imb);
  EXPECT_NEAR(relative(), u0 / (1.0 + k * (ma + mb) / (ma * mb)), 1e-14);
  EXPECT_NEAR(ma * va[0] + mb * vb[0], p0x, 1e-13);
}

TEST(Lubrication, SubStepsConvergeToExponentialDecay)
{
  double c = 5.0;
  const double mu = 0.5, dt = 0.1, e[3] = {1.0, 0.0, 0.0};
  const double im[4] = {1.0, 1.0, 1.0, 1.0};    // two unit masses: mu = 1/2
  const SDPD::PairMode squeeze = SDPD::squeeze_mode(0, 1, e);
  const double exact = std::exp(-c * dt / mu);
  double last_err = 1e300;
  for (int n : {64, 128, 256, 512}) {
    double va[4] = {1.0, 0, 0, 0}, vb[4] = {0, 0, 0, 0};
    for (int k = 0; k < n; k++) SDPD::implicit_mode(squeeze, c * dt / n, 0.0, va, im, vb, im);
    const double err = std::fabs((va[0] - vb[0]) - exact);
    EXPECT_LT(err, last_err * 0.6);
    last_err = err;
  }
  EXPECT_LT(last_err, 0.02 * exact);

  auto explicit_run = [&](int n) {
    double va[4] = {1.0, 0, 0, 0}, vb[4] = {0, 0, 0, 0};
    for (int k = 0; k < n; k++) {
      const double impulse = SDPD::explicit_mode(squeeze, c * dt / n, va, vb);
      va[0] += impulse;
      vb[0] -= impulse;
    }
    return va[0] - vb[0];
  };
  c = 50.0;    // c dt/mu = 10
  EXPECT_GT(std::fabs(explicit_run(4)), 1.0);    // c dt_s/mu = 2.5: grows
  EXPECT_LT(std::fabs(explicit_run(8)), 0.01);   // 1.25: decays
  const double exact10 = std::exp(-10.0);
  EXPECT_NEAR(explicit_run(8192), exact10, 0.01 * exact10);
}

// Three solids in a row, A - B - C, A and B nearly touching (stiff pair), C
// approaching B through a soft pair. The coupled implicit sub-step is the
// linear system (M + K) v = M v0; a single pass taken in the order (AB, BC)
// leaves the stiff pair closing at a third of C's speed, the repeated passes
// solve it.
TEST(Lubrication, CoupledSubStepSolvesTheImplicitSystem)
{
  const double k1 = 1e6, k2 = 1.0;
  const double v0[12] = {0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0};    // A, B at rest, C at -1 along x
  const double im[12] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};     // unit masses
  const double x[3] = {1, 0, 0};
  const SDPD::CoupledPair pairs[2] = {{SDPD::squeeze_mode(1, 0, x), k1, 1e-13},
                                      {SDPD::squeeze_mode(2, 1, x), k2, 1e-13}};

  // direct solution of (M + K) v = M v0 along x (Cramer's rule)
  const double m[3][3] = {{1 + k1, -k1, 0}, {-k1, 1 + k1 + k2, -k2}, {0, -k2, 1 + k2}};
  const double rhs[3] = {v0[0], v0[4], v0[8]};
  auto det = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double exact[3];
  for (int c = 0; c < 3; c++) {
    double mc[3][3];
    for (int r = 0; r < 3; r++)
      for (int q = 0; q < 3; q++) mc[r][q] = (q == c) ? rhs[r] : m[r][q];
    exact[c] = det(mc) / det(m);
  }

  double v[12], held[2];
  std::copy(v0, v0 + 12, v);
  EXPECT_EQ(SDPD::solve_coupled_substep(pairs, 2, v, im, nullptr, 3, held, 1), -1);
  EXPECT_NEAR(v[4] - v[0], -1.0 / 3.0, 1e-5);    // the stiff pair closing after one pass

  std::copy(v0, v0 + 12, v);
  const int passes = SDPD::solve_coupled_substep(pairs, 2, v, im, nullptr, 3, held, 1000);
  EXPECT_GT(passes, 1);
  EXPECT_LT(passes, 100);
  for (int c = 0; c < 3; c++) EXPECT_NEAR(v[4 * c], exact[c], 1e-12);
  EXPECT_NEAR(v[4] - v[0], exact[1] - exact[0], 1e-12);
  EXPECT_LT(std::fabs(v[4] - v[0]), 1e-6);    // quasi-static: ~ the force over k1
  EXPECT_NEAR(v[0] + v[4] + v[8], -1.0, 1e-14);    // momentum
  // each pair's impulse satisfies its own implicit equation J = -k u~, to the
  // allowance times (1 + k/mu)/(1/mu)
  EXPECT_NEAR(held[0], -k1 * (v[4] - v[0]), 1e-13 * (1 + 2 * k1) / 2);
  EXPECT_NEAR(held[1], -k2 * (v[8] - v[4]), 1e-12);
}

// A disk pressed against a wall by a constant force F, the force given as one
// kick per step (as fix rigid does) either spread over the N sub-steps or all
// before them. Spread, the disk settles at the quasi-static velocity F/C for
// any N (the lubrication balancing the force); kick first, it settles at
// F dt/M / ((1 + C dt/(N M))^N - 1), which for N >= 2 is far below F/C.
TEST(Lubrication, SpreadKickGivesQuasiStaticApproach)
{
  const double mass = 2.0, c = 1e4, dt = 0.01, force = -3.0;
  const double im[8] = {1 / mass, 1 / mass, 1 / mass, 0, 0, 0, 0, 0};    // disk, wall (prescribed)
  const double x = c * dt / mass;                                          // 50: a stiff pair
  const double ex[3] = {1, 0, 0};
  for (int n : {1, 2, 4, 8}) {
    const SDPD::CoupledPair pair = {SDPD::squeeze_mode(0, 1, ex), c * dt / n, 0.0};
    const double kick[8] = {force * dt / (n * mass), 0, 0, 0, 0, 0, 0, 0};
    double spread[8] = {0}, first[8] = {0}, held;
    for (int step = 0; step < 200; step++) {
      for (int s = 0; s < n; s++) SDPD::solve_coupled_substep(&pair, 1, spread, im, kick, 2, &held, 1);
      first[0] += force * dt / mass;
      for (int s = 0; s < n; s++) SDPD::solve_coupled_substep(&pair, 1, first, im, nullptr, 2, &held, 1);
    }
    EXPECT_NEAR(spread[0], force / c, 1e-12 * std::fabs(force / c)) << n << " sub-steps";
    const double muted = force * dt / mass / (std::pow(1.0 + x / n, n) - 1.0);
    EXPECT_NEAR(first[0], muted, 1e-12 * std::fabs(muted)) << n << " sub-steps";
    if (n >= 2) EXPECT_LT(std::fabs(first[0]), 0.1 * std::fabs(force / c));
    EXPECT_EQ(spread[4], 0.0);    // the wall keeps its velocity
  }
}

namespace {
// Thin-gap (Reynolds) flow of tangential motion between two circles, radii a1
// (solid a) and a2 (solid b; a2 <= 0: a plane), at gap s with the exact gap
// h(y), e = x from b to a, t = y, over |y| < Y = min radius/4: surface speeds
// ua, ub along t in the frame of the gap point. The flux q makes the pressure
// vanish at both ends; shear on each surface from the Couette and Poiseuille
// parts, pressure along t through the surface tilt y/a (int p y dy =
// -1/2 int p' y^2 dy by parts), torques from the shear at the contact points.
struct GapLoads {
  double fa, fb, ta, tb;
};

GapLoads reynolds_tangential_2d(double eta, double a1, double a2, double s, double ua, double ub)
{
  auto h = [&](double y) { return gap_height(a1, a2, s, y); };
  auto integral = [&](auto f) { return 2.0 * gap_integral(f, a1, a2, s); };    // over |y| < Y, f even
  const double mean = 0.5 * (ua + ub);
  const double q = mean * integral([&](double y) { return std::pow(h(y), -2); }) /
      integral([&](double y) { return std::pow(h(y), -3); });
  auto dp = [&](double y) { return 12.0 * eta * (h(y) * mean - q) / std::pow(h(y), 3); };
  const double couette = eta * (ua - ub) * integral([&](double y) { return 1.0 / h(y); });
  const double poiseuille = 0.5 * integral([&](double y) { return h(y) * dp(y); });
  const double tilt = 0.5 * integral([&](double y) { return dp(y) * y * y; });
  const double shear_a = -couette - poiseuille, shear_b = couette - poiseuille;
  GapLoads out;
  out.fa = shear_a + tilt / a1;
  out.fb = shear_b + (a2 > 0.0 ? tilt / a2 : 0.0);
  out.ta = -a1 * shear_a;
  out.tb = a2 > 0.0 ? a2 * shear_b : 0.0;
  return out;
}
}    // namespace

// The sliding and pumping modes with TangentialResistance's coefficients give
// the forces and torques of the thin-gap flow near contact, for equal and
// unequal disks and a disk at a plane wall, from arbitrary translations and spins
TEST(Lubrication, TangentialModesFollowReynoldsTheory)
{
  using SDPD::TangentialResistance;
  // the next order is O(1) against O(s^-1/2): at s = 1e-5 it is still 2 %
  const double eta = 1.7, s = 1e-7, e[3] = {1.0, 0.0, 0.0};
  const double va = 0.7, wa = 0.3;    // V_a . t and a1 Omega_a
  for (const double *radii : {(const double[]){1.0, 1.0}, (const double[]){1.0, 2.5},
                              (const double[]){0.6, 1.0}, (const double[]){1.0, -1.0}}) {
    const double a1 = radii[0], a2 = radii[1];
    const bool wall = a2 <= 0.0;
    const double vb = wall ? 0.1 : -0.2, wb = wall ? 0.0 : -0.5;
    // the gap point moves with the disk at a wall, at (a2 V_a + a1 V_b)/(a1 + a2) between disks
    const double vg = wall ? va : (a2 * va + a1 * vb) / (a1 + a2);
    const GapLoads ref = reynolds_tangential_2d(eta, a1, a2, s, va - wa - vg, vb + wb - vg);

    const double xa[4] = {0.0, va, 0.0, wa}, xb[4] = {0.0, vb, 0.0, wb}, ones[4] = {1, 1, 1, 1};
    double ga[4] = {0, 0, 0, 0}, gb[4] = {0, 0, 0, 0};    // generalized forces -c u j
    const SDPD::PairMode modes[2] = {SDPD::sliding_mode(0, 1, e, wall), SDPD::pumping_mode(0, 1, e, a1, a2)};
    const double c[2] = {TangentialResistance::sliding(eta, a1, a2, s),
                         TangentialResistance::pumping(eta, a1, a2, s)};
    for (int m = 0; m < 2; m++) {
      double u, inv_mu;
      SDPD::mode_velocity(modes[m], xa, ones, xb, ones, u, inv_mu);
      for (int d = 0; d < 4; d++) {
        ga[d] -= c[m] * u * modes[m].ja[d];
        gb[d] -= c[m] * u * modes[m].jb[d];
      }
    }
    const double scale = c[0] * 1.5;    // the size of the loads (speeds ~1)
    EXPECT_NEAR(ga[1], ref.fa, 0.01 * scale) << "a1 " << a1 << " a2 " << a2;
    EXPECT_NEAR(gb[1], ref.fb, 0.01 * scale) << "a1 " << a1 << " a2 " << a2;
    EXPECT_NEAR(ga[3] * a1, ref.ta, 0.01 * scale * a1) << "a1 " << a1 << " a2 " << a2;
    if (!wall) EXPECT_NEAR(gb[3] * a2, ref.tb, 0.01 * scale * a2) << "a1 " << a1 << " a2 " << a2;
    EXPECT_NEAR(ga[1] + gb[1], 0.0, 1e-12 * scale);    // the pair's force balance in V
  }
  // equal disks sliding past each other at +-W without spin: 2 pi eta W (a/s)^1/2
  EXPECT_NEAR(TangentialResistance::sliding(eta, 1.0, 1.0, 0.01) * 2.0, 2.0 * PI * eta * 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(TangentialResistance::sliding_correction(eta, 1.0, 1.0, 0.5, 0.5), 0.0);
  EXPECT_GT(TangentialResistance::pumping_correction(eta, 1.0, 1.0, 0.2, 0.5), 0.0);
}

// The implicit sliding update of two free spinning disks: momentum kept, the
// sliding speed divided by 1 + k/mu with 1/mu over translation and spin, the
// squeeze and pumping speeds of equal disks (equal radii and masses) untouched
TEST(Lubrication, ImplicitSlidingUpdate)
{
  const double e[3] = {0.6, 0.8, 0.0};
  const double ma = 2.0, mb = 2.0, k = 11.0;
  // spin entry a Omega_z: inverse mass a^2/I_z = 2/M for a disk
  const double ima[4] = {1 / ma, 1 / ma, 1 / ma, 2 / ma}, imb[4] = {1 / mb, 1 / mb, 1 / mb, 2 / mb};
  double xa[4] = {0.4, -1.0, 0.0, 0.3}, xb[4] = {-0.6, 0.2, 0.0, 0.9};
  const SDPD::PairMode slide = SDPD::sliding_mode(0, 1, e, false);
  const SDPD::PairMode squeeze = SDPD::squeeze_mode(0, 1, e);
  const SDPD::PairMode pump = SDPD::pumping_mode(0, 1, e, 1.0, 1.0);
  double u0, inv_mu, n0, p0, dummy;
  SDPD::mode_velocity(slide, xa, ima, xb, imb, u0, inv_mu);
  SDPD::mode_velocity(squeeze, xa, ima, xb, imb, n0, dummy);
  SDPD::mode_velocity(pump, xa, ima, xb, imb, p0, dummy);
  EXPECT_NEAR(inv_mu, 1 / ma + 1 / mb + 2 / ma + 2 / mb, 1e-14);
  const double px = ma * xa[0] + mb * xb[0], py = ma * xa[1] + mb * xb[1];
  SDPD::implicit_mode(slide, k, 0.0, xa, ima, xb, imb);
  double u1, n1, p1;
  SDPD::mode_velocity(slide, xa, ima, xb, imb, u1, dummy);
  SDPD::mode_velocity(squeeze, xa, ima, xb, imb, n1, dummy);
  SDPD::mode_velocity(pump, xa, ima, xb, imb, p1, dummy);
  EXPECT_NEAR(u1, u0 / (1.0 + k * inv_mu), 1e-14);
  EXPECT_NEAR(n1, n0, 1e-14);
  EXPECT_NEAR(p1, p0, 1e-14);    // equal disks: the modes are independent
  EXPECT_NEAR(ma * xa[0] + mb * xb[0], px, 1e-14);
  EXPECT_NEAR(ma * xa[1] + mb * xb[1], py, 1e-14);
}
