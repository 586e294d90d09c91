// Isotropy weight of viscous form B (sdpd_isotropy.h): on the neighbourhood of
// a particle of a sheared square or hexagonal lattice the weighted fourth
// moments are isotropic, their trace is unchanged, and form B's shear and
// extensional viscosities (lattice sums, see tools/sdpdtools/lattice_viscosity.py)
// become equal.
#include "sdpd_isotropy.h"
#include "sdpd_kernel.h"

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

using SDPD::QuinticKernel;

namespace {
struct Neighbour {
  double x, y, F, rsq;
};

// neighbours within the cutoff of a lattice point (one particle per unit area),
// the lattice sheared by strain (x -> x + strain y)
std::vector<Neighbour> neighbours(bool hex, double strain, const QuinticKernel &k)
{
  std::vector<Neighbour> out;
  const double a = hex ? std::sqrt(2.0 / std::sqrt(3.0)) : 1.0;
  const double row = hex ? a * std::sqrt(3.0) / 2.0 : 1.0;
  const int n = 12;
  for (int j = -n; j <= n; j++)
    for (int i = -n; i <= n; i++) {
      const double y = row * j;
      const double x = a * (i + (hex && (j % 2 != 0) ? 0.5 : 0.0)) + strain * y;
      const double rsq = x * x + y * y;
      if (rsq == 0.0 || rsq >= 4.5 * 4.5) continue;
      const double r = std::sqrt(rsq);
      out.push_back({x, y, k.F(r), rsq});
    }
  return out;
}

// sum_j g F r^2 exp(4 i theta) and sum_j g F r^2, weight coefficients c
void weighted_moments(const std::vector<Neighbour> &nb, const double *c, double &p4re,
                      double &p4im, double &m0)
{
  p4re = p4im = m0 = 0.0;
  for (const auto &q : nb) {
    const double g = c ? SDPD::isotropy_weight(c, q.x, q.y, 1.0 / q.rsq) : 1.0;
    double c4, s4;
    SDPD::harmonics4(q.x, q.y, 1.0 / q.rsq, c4, s4);
    m0 += g * q.F * q.rsq;
    p4re += g * q.F * q.rsq * c4;
    p4im += g * q.F * q.rsq * s4;
  }
}

// form B's viscosities for shear along x and for the strain xx - yy, up to a
// common factor: (D+2) sum g F x^2 y^2 / r^2 and (D+2)/4 sum g F (x^2 - y^2)^2 / r^2
void viscosities(const std::vector<Neighbour> &nb, const double *c, double &shear, double &ext)
{
  shear = ext = 0.0;
  for (const auto &q : nb) {
    const double g = c ? SDPD::isotropy_weight(c, q.x, q.y, 1.0 / q.rsq) : 1.0;
    shear += 4.0 * g * q.F * q.x * q.x * q.y * q.y / q.rsq;
    ext += g * q.F * (q.x * q.x - q.y * q.y) * (q.x * q.x - q.y * q.y) / q.rsq;
  }
}

std::vector<double> coefficients(const std::vector<Neighbour> &nb, double cap)
{
  double m[SDPD::MOM_N] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (const auto &q : nb) {
    double p[SDPD::MOM_N];
    SDPD::pair_moments(q.x, q.y, q.F, 1.0 / q.rsq, p);
    for (int k = 0; k < SDPD::MOM_N; k++) m[k] += p[k];
  }
  std::vector<double> c(SDPD::ISO_NCOEF);
  SDPD::isotropy_coefficients(m, cap, c.data());
  return c;
}
}    // namespace

TEST(Isotropy, WeightedFourthMomentsAreIsotropicOnShearedLattices)
{
  const QuinticKernel k(4.5, 2);    // h = 1.5 dx
  for (bool hex : {false, true})
    for (double strain : {0.0, 0.3, 0.58, 0.81}) {
      const auto nb = neighbours(hex, strain, k);
      const auto c = coefficients(nb, 0.5);
      double re0, im0, m0, re, im, m;
      weighted_moments(nb, nullptr, re0, im0, m0);
      weighted_moments(nb, c.data(), re, im, m);
      // order-4 harmonic gone, trace kept
      EXPECT_LT(std::hypot(re, im), 1e-12 * m0) << "hex " << hex << " strain " << strain;
      EXPECT_NEAR(m, m0, 1e-12 * m0);
      // shear and extensional viscosity equal after weighting; before, the
      // square lattice at rest is 3 % anisotropic
      double shear0, ext0, shear, ext;
      viscosities(nb, nullptr, shear0, ext0);
      viscosities(nb, c.data(), shear, ext);
      EXPECT_NEAR(shear / ext, 1.0, 2e-3) << "hex " << hex << " strain " << strain;
      if (!hex && strain == 0.0) EXPECT_LT(shear0 / ext0, 0.95);
    }
}

TEST(Isotropy, IsotropicNeighbourhoodIsLeftAlone)
{
  // a ring of 24 equal neighbours: no order-4 harmonic, weight 1
  const QuinticKernel k(4.5, 2);
  std::vector<Neighbour> nb;
  for (int n = 0; n < 24; n++) {
    const double t = 2.0 * M_PI * n / 24, r = 1.7;
    nb.push_back({r * std::cos(t), r * std::sin(t), k.F(r), r * r});
  }
  const auto c = coefficients(nb, 0.5);
  EXPECT_NEAR(c[SDPD::ISO_N], 1.0, 1e-12);
  EXPECT_NEAR(c[SDPD::ISO_ALPHA], 0.0, 1e-12);
  EXPECT_NEAR(c[SDPD::ISO_BETA], 0.0, 1e-12);
}

TEST(Isotropy, CapKeepsTheWeightPositive)
{
  // four close neighbours on the axes and four far ones at 30 degrees from
  // them: strongly anisotropic, the uncapped alpha is near 1
  const QuinticKernel k(4.5, 2);
  std::vector<Neighbour> nb;
  for (int n = 0; n < 4; n++)
    for (auto ring : {std::make_pair(1.0, 0.0), std::make_pair(2.5, M_PI / 6)}) {
      const double r = ring.first, t = ring.second + n * M_PI / 2;
      nb.push_back({r * std::cos(t), r * std::sin(t), k.F(r), r * r});
    }
  const auto c = coefficients(nb, 0.5);
  EXPECT_NEAR(std::hypot(c[SDPD::ISO_ALPHA], c[SDPD::ISO_BETA]), 0.5, 1e-12);
  for (int n = 0; n < 64; n++) {
    const double t = 2.0 * M_PI * n / 64;
    EXPECT_GT(SDPD::isotropy_weight(c.data(), std::cos(t), std::sin(t), 1.0), 0.0);
  }
  // the pair weight is the same for both orders of the pair (e and -e)
  EXPECT_DOUBLE_EQ(SDPD::isotropy_weight(c.data(), 0.3, 0.7, 1.0 / 0.58),
                   SDPD::isotropy_weight(c.data(), -0.3, -0.7, 1.0 / 0.58));
}
