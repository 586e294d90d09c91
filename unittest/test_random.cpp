// Counter-based random numbers: known answers, pair symmetry, Gaussian quality.
#include "sdpd_random.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>

// Known-answer vectors of Philox4x32-10 (Random123's published test vectors)
TEST(Philox, KnownAnswers)
{
  const SDPD::Philox4x32 zero(0, 0, 0, 0, 0, 0);
  EXPECT_EQ(zero.v[0], 0x6627e8d5u);
  EXPECT_EQ(zero.v[1], 0xe169c58du);
  EXPECT_EQ(zero.v[2], 0xbc57ac4cu);
  EXPECT_EQ(zero.v[3], 0x9b00dbd8u);
  const SDPD::Philox4x32 pi(0xa4093822u, 0x299f31d0u, 0x243f6a88u, 0x85a308d3u, 0x13198a2eu,
                            0x03707344u);
  EXPECT_EQ(pi.v[0], 0xd16cfe09u);
  EXPECT_EQ(pi.v[1], 0x94fdccebu);
  EXPECT_EQ(pi.v[2], 0x5001e420u);
  EXPECT_EQ(pi.v[3], 0x24126ea1u);
}

TEST(PairStream, SymmetricInTagsAndDistinctAcrossSteps)
{
  SDPD::PairStream a(17, 1000L, 5, 9), b(17, 1000L, 9, 5), c(17, 1001L, 5, 9), d(18, 1000L, 5, 9);
  const double ga = a.gaussian(), gb = b.gaussian(), gc = c.gaussian(), gd = d.gaussian();
  EXPECT_EQ(ga, gb);
  EXPECT_NE(ga, gc);
  EXPECT_NE(ga, gd);
  // a stream keeps going past its first block and stays reproducible
  SDPD::PairStream e(17, 1000L, 5, 9), f(17, 1000L, 5, 9);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(e.gaussian(), f.gaussian());
}

namespace {
std::vector<double> draws(int n)
{
  std::vector<double> g;
  g.reserve(n);
  for (int i = 0; g.size() < size_t(n); ++i) {
    SDPD::PairStream rng(12345, i, 3, 4);
    g.push_back(rng.gaussian());
    g.push_back(rng.gaussian());
  }
  return g;
}
}    // namespace

TEST(Gaussian, Moments)
{
  // 4e5 samples: standard errors of mean, variance, 4th and 6th moment are
  // 1.6e-3, 2.2e-3, 1.5e-2 and 1.5e-1; limits are 5 standard errors
  const std::vector<double> g = draws(400000);
  double s1 = 0, s2 = 0, s4 = 0, s6 = 0;
  for (double x : g) {
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    s6 += x * x * x * x * x * x;
  }
  const double n = g.size();
  EXPECT_NEAR(s1 / n, 0.0, 5 * 1.6e-3);
  EXPECT_NEAR(s2 / n, 1.0, 5 * 2.2e-3);
  EXPECT_NEAR(s4 / n, 3.0, 5 * 1.5e-2);
  EXPECT_NEAR(s6 / n, 15.0, 5 * 1.5e-1);
}

TEST(Gaussian, KolmogorovSmirnov)
{
  // the empirical distribution against Phi(x); KS critical value at 0.1 % for
  // n = 2e5 is 1.95/sqrt(n) = 4.4e-3
  std::vector<double> g = draws(200000);
  std::sort(g.begin(), g.end());
  double dmax = 0.0;
  const double n = g.size();
  for (size_t i = 0; i < g.size(); ++i) {
    const double cdf = 0.5 * std::erfc(-g[i] / std::sqrt(2.0));
    dmax = std::max(dmax, std::max(std::fabs(cdf - i / n), std::fabs(cdf - (i + 1) / n)));
  }
  EXPECT_LT(dmax, 1.95 / std::sqrt(n));
}

TEST(Gaussian, TailIsPopulated)
{
  // P(|x| > 3.6541) = 2.58e-4: the ziggurat tail branch must be exercised
  const std::vector<double> g = draws(400000);
  const long tail = std::count_if(g.begin(), g.end(), [](double x) { return std::fabs(x) > 3.6541528853610088; });
  EXPECT_NEAR(tail / 400000.0, 2.58e-4, 5 * std::sqrt(2.58e-4 / 400000.0));
}

TEST(Gaussian, UniformNeverZeroOrOne)
{
  EXPECT_GT(SDPD::uniform_open(0u), 0.0);
  EXPECT_LT(SDPD::uniform_open(0xffffffffu), 1.0);
}

TEST(Ziggurat, LayersCloseAtTheTop)
{
  // the recurrence from r must end near x = 0 (equal areas all the way up)
  const auto &z = SDPD::Ziggurat::table();
  EXPECT_LT(z.x[255], 0.3);
  EXPECT_GT(z.x[255], 0.0);
  for (int i = 1; i < 256; ++i) EXPECT_GT(z.x[i], z.x[i + 1]);
}

TEST(PairStream, FirstGaussianShortcutMatchesStream)
{
  // the pair loop's shortcut must give exactly the stream's first Gaussian,
  // slow paths (wedges, tail) included: 2e5 draws hit them ~2000 times
  const auto &zig = SDPD::Ziggurat::table();
  for (long step = 0; step < 200000; ++step) {
    SDPD::PairStream rng(99, step, 7, 3);
    ASSERT_EQ(SDPD::PairStream::first_gaussian(zig, 99u, step, 3, 7), rng.gaussian()) << step;
  }
}
