// The fluid fraction alpha_b of a boundary particle's kernel (the energy-
// conserving boundary pressure): against symmetry, the plane limit and a
// direct integration in coordinates about the solid's centre.
#include "gauss_legendre.h"
#include "sdpd_fluid_fraction.h"

#include <gtest/gtest.h>
#include <cmath>

namespace {
// integral of W(|y - r_b|) over |y - C| > a by the midpoint rule in polar (2D)
// or axisymmetric spherical (3D) coordinates about C, b at distance rcb on the
// axis: the domain's edge is a coordinate line, so the rule converges as
// 1/n^2 and one Richardson step removes that
double midpoint(int dim, const SDPD::QuinticKernel &k, double a, double rcb, int nr)
{
  const double rc = 3.0 * k.h;
  const int nt = 2 * nr;
  const double dr = rc / nr, dt = M_PI / nt;
  double total = 0.0;
  for (int i = 0; i < nr; i++) {
    const double rho = a + (i + 0.5) * dr;
    for (int j = 0; j < nt; j++) {
      const double th = (j + 0.5) * dt;
      const double dist = std::sqrt(rho * rho + rcb * rcb - 2.0 * rho * rcb * std::cos(th));
      // both halves of the circle in 2D; the ring of the sphere in 3D
      const double measure = dim == 3 ? 2.0 * M_PI * rho * rho * std::sin(th) : 2.0 * rho;
      total += k.W(dist) * measure * dr * dt;
    }
  }
  return total;
}

double direct(int dim, const SDPD::QuinticKernel &k, double a, double rcb)
{
  return (4.0 * midpoint(dim, k, a, rcb, 1600) - midpoint(dim, k, a, rcb, 800)) / 3.0;
}
}    // namespace

TEST(FluidFraction, NodesAreGaussLegendre)
{
  GaussLegendre gl(16);
  for (int n = 0; n < SDPD::FluidFractionDetail::NHALF; n++) {
    bool found = false;
    for (int m = 0; m < 16; m++)
      if (std::fabs(gl.x[m] - SDPD::FluidFractionDetail::node[n]) < 1e-14) {
        EXPECT_NEAR(gl.w[m], SDPD::FluidFractionDetail::weight[n], 1e-14);
        found = true;
      }
    EXPECT_TRUE(found) << "node " << n;
  }
}

TEST(FluidFraction, PlaneHalfAtTheSurfaceNoneBelowTheCutoff)
{
  for (int dim : {2, 3}) {
    const SDPD::QuinticKernel k(0.9, dim);
    EXPECT_NEAR(SDPD::fluid_fraction(dim, k, -1.0, 0.0, 0.0), 0.5, 1e-12) << dim;
    EXPECT_EQ(SDPD::fluid_fraction(dim, k, -1.0, 0.0, 0.9), 0.0) << dim;
    // monotone in the depth
    double last = 0.5;
    for (double delta = 0.05; delta < 0.9; delta += 0.1) {
      const double alpha = SDPD::fluid_fraction(dim, k, -1.0, 0.0, delta);
      EXPECT_LT(alpha, last) << dim << " " << delta;
      EXPECT_GT(alpha, 0.0);
      last = alpha;
    }
  }
}

TEST(FluidFraction, RoundAgainstDirectIntegration)
{
  for (int dim : {2, 3}) {
    const SDPD::QuinticKernel k(0.9, dim);
    for (double depth : {0.1, 0.35, 0.7}) {
      const double a = 1.0, rcb = a - depth;
      const double alpha = SDPD::fluid_fraction(dim, k, a, rcb, 0.0);
      EXPECT_NEAR(alpha, direct(dim, k, a, rcb), 1e-8) << dim << " depth " << depth;
      // convex: more fluid than beside a plane at the same depth
      EXPECT_GT(alpha, SDPD::fluid_fraction(dim, k, -1.0, 0.0, depth)) << dim << " depth " << depth;
    }
    // a large radius is the plane
    EXPECT_NEAR(SDPD::fluid_fraction(dim, k, 1e4, 1e4 - 0.3, 0.0), SDPD::fluid_fraction(dim, k, -1.0, 0.0, 0.3),
                1e-5);
  }
}

// the table the pair keeps: the direct value to the rounding's ~1e-10, one
// entry per distinct geometry (round-off in the lab-frame geometry, or a
// plane's unused distance to its centre of curvature, makes no new entry), and
// a value that depends on the key alone (the order of the lookups does not matter)
TEST(FluidFraction, TableOfDistinctGeometries)
{
  for (int dim : {2, 3}) {
    const SDPD::QuinticKernel k(0.9, dim);
    SDPD::FluidFractionTable table;
    const double a = 1.0, rcb = 0.65;
    const double first = table.get(dim, 1, k, a, rcb, 0.0);
    EXPECT_NEAR(first, SDPD::fluid_fraction(dim, k, a, rcb, 0.0), 1e-9) << dim;
    EXPECT_EQ(table.get(dim, 1, k, a, rcb * (1.0 + 3e-15), 0.0), first) << dim;
    EXPECT_EQ(table.get(dim, 1, k, a, rcb * (1.0 - 3e-15), 0.0), first) << dim;
    const double wall = table.get(dim, 1, k, -1.0, 2.5, 0.3);
    EXPECT_NEAR(wall, SDPD::fluid_fraction(dim, k, -1.0, 0.0, 0.3), 1e-9) << dim;
    EXPECT_EQ(table.get(dim, 1, k, -1.0, 7.5, 0.3), wall) << dim;
    EXPECT_EQ(table.size(), 2u) << dim;
    // another kernel (a type with another h) is another entry
    const SDPD::QuinticKernel k2(0.6, dim);
    EXPECT_NEAR(table.get(dim, 2, k2, a, rcb, 0.0), SDPD::fluid_fraction(dim, k2, a, rcb, 0.0), 1e-9) << dim;
    EXPECT_EQ(table.size(), 3u) << dim;
    SDPD::FluidFractionTable other;
    other.get(dim, 1, k, -1.0, 0.0, 0.3);
    EXPECT_EQ(other.get(dim, 1, k, a, rcb * (1.0 + 3e-15), 0.0), first) << dim;
  }
}
