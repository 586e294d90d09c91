// Quintic kernel: normalisation, derivative, continuity, support.
#include "sdpd_kernel.h"
#include "gauss_legendre.h"

#include <gtest/gtest.h>
#include <cmath>

using SDPD::QuinticKernel;

namespace {
// integral of W over the plane (dim 2) or space (dim 3), piece by piece so the
// quadrature is exact for the polynomial pieces
double kernel_integral(const QuinticKernel &k, int dim)
{
  const GaussLegendre gl(12);
  double total = 0.0;
  for (int piece = 0; piece < 3; ++piece) {
    total += gl.integrate(
        [&](double r) {
          return (dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r) * k.W(r);
        },
        piece * k.h, (piece + 1) * k.h);
  }
  return total;
}
}    // namespace

TEST(QuinticKernel, NormalisedIn2D)
{
  for (double rc : {0.3, 1.0, 4.5}) {
    const QuinticKernel k(rc, 2);
    EXPECT_NEAR(kernel_integral(k, 2), 1.0, 1e-10) << "rc = " << rc;
  }
}

TEST(QuinticKernel, NormalisedIn3D)
{
  for (double rc : {0.3, 1.0, 4.0}) {
    const QuinticKernel k(rc, 3);
    EXPECT_NEAR(kernel_integral(k, 3), 1.0, 1e-10) << "rc = " << rc;
  }
}

TEST(QuinticKernel, OftenQuoted3DConstantIsWrong)
{
  // 3/(359 pi) is 0.3 % off the exact 1/(120 pi): the test must see the difference
  EXPECT_GT(std::fabs(3.0 / 359.0 * 120.0 - 1.0), 2e-3);
  EXPECT_DOUBLE_EQ(QuinticKernel::sigma(3), 1.0 / (120.0 * M_PI));
  EXPECT_DOUBLE_EQ(QuinticKernel::sigma(2), 7.0 / (478.0 * M_PI));
}

TEST(QuinticKernel, ShapeValues)
{
  EXPECT_DOUBLE_EQ(QuinticKernel::w(0.0), 66.0);    // 243 - 192 + 15
  EXPECT_DOUBLE_EQ(QuinticKernel::w(1.0), 26.0);    // 32 - 6
  EXPECT_DOUBLE_EQ(QuinticKernel::w(2.0), 1.0);
  EXPECT_DOUBLE_EQ(QuinticKernel::w(3.0), 0.0);
  EXPECT_DOUBLE_EQ(QuinticKernel(3.0, 2).W(3.5), 0.0);
  EXPECT_DOUBLE_EQ(QuinticKernel(3.0, 3).F(3.0), 0.0);
}

TEST(QuinticKernel, DerivativeMatchesFiniteDifference)
{
  const QuinticKernel k(1.5, 3);
  for (double r = 0.013; r < 1.5; r += 0.0371) {
    const double e = 1e-6;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dWdr(r), fd, 1e-7 * std::fabs(k.W(0.0)) + 1e-6 * std::fabs(fd)) << "r = " << r;
    EXPECT_NEAR(k.F(r), -k.dWdr(r) / r, 1e-12 * std::fabs(k.F(r))) << "r = " << r;
    EXPECT_GE(k.F(r), 0.0);
  }
}

TEST(QuinticKernel, SmoothAtPieceBoundaries)
{
  for (double q : {1.0, 2.0, 3.0}) {
    const double e = 1e-9;
    EXPECT_NEAR(QuinticKernel::w(q - e), QuinticKernel::w(q + e), 1e-6);
    EXPECT_NEAR(QuinticKernel::dw(q - e), QuinticKernel::dw(q + e), 1e-6);
  }
  // w'(q)/q is finite at the origin: the limit is w''(0) = -120
  EXPECT_DOUBLE_EQ(QuinticKernel::dw_over_q(0.0), -120.0);
  EXPECT_NEAR(QuinticKernel::dw_over_q(1e-8), -120.0, 1e-9);
}

TEST(QuinticKernel, SecondMomentOfGradient)
{
  // -int W'(r) r^(D+1) ... : the identity int (x . grad W) dV = -D fixes the
  // gradient normalisation that the pressure force relies on
  for (int dim : {2, 3}) {
    const QuinticKernel k(2.0, dim);
    const GaussLegendre gl(12);
    double s = 0.0;
    for (int piece = 0; piece < 3; ++piece)
      s += gl.integrate(
          [&](double r) {
            const double shell = dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r;
            return shell * r * k.dWdr(r);
          },
          piece * k.h, (piece + 1) * k.h);
    EXPECT_NEAR(s, -dim, 1e-10) << "dim " << dim;
  }
}

TEST(QuinticKernel, FastQuotientAgreesWithExact)
{
  // the pair loops use dw(q)/q; it must agree with the expanded form where pairs live
  for (double q = 0.05; q < 3.0; q += 0.0137)
    EXPECT_NEAR(QuinticKernel::dw(q) / q, QuinticKernel::dw_over_q(q),
                1e-13 * std::fabs(QuinticKernel::dw_over_q(q)) / q + 1e-13)
        << "q = " << q;
}

TEST(QuinticKernel, FusedValueAndDerivativeAreBitwiseTheSame)
{
  // the density pass evaluates both at once and hands w' to the force pass; the
  // forces must not depend on which function rounded them
  for (double q = 0.0; q < 3.0; q += 0.00731) {
    double wq, dwq;
    QuinticKernel::w_dw(q, wq, dwq);
    EXPECT_EQ(wq, QuinticKernel::w(q)) << "q = " << q;
    EXPECT_EQ(dwq, QuinticKernel::dw(q)) << "q = " << q;
  }
  // the density pass clamps q to the support beyond the cutoff: exactly zero there
  double wq, dwq;
  QuinticKernel::w_dw(QuinticKernel::support, wq, dwq);
  EXPECT_EQ(wq, 0.0);
  EXPECT_EQ(dwq, 0.0);
}
