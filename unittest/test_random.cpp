// Counter-based random numbers: known answers, pair symmetry, Gaussian moments.
#include "sdpd_random.h"

#include <gtest/gtest.h>
#include <cmath>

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
  const SDPD::PairStream a(17, 1000L, 5, 9), b(17, 1000L, 9, 5), c(17, 1001L, 5, 9),
      d(18, 1000L, 5, 9);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(a.bits.v[k], b.bits.v[k]);
  EXPECT_NE(a.bits.v[0], c.bits.v[0]);
  EXPECT_NE(a.bits.v[0], d.bits.v[0]);
}

TEST(Gaussian, Moments)
{
  // 4e5 samples: standard errors of mean, variance and 4th moment are
  // 1.6e-3, 2.2e-3 and 1.5e-2; limits are 5 standard errors
  const int n = 400000;
  double s1 = 0, s2 = 0, s4 = 0;
  for (int i = 0; i < n / 2; ++i) {
    const SDPD::PairStream rng(12345, i, 3, 4);
    double g1, g2;
    SDPD::gaussian_pair(rng.bits.v[0], rng.bits.v[1], g1, g2);
    for (double g : {g1, g2}) {
      s1 += g;
      s2 += g * g;
      s4 += g * g * g * g;
    }
  }
  EXPECT_NEAR(s1 / n, 0.0, 5 * 1.6e-3);
  EXPECT_NEAR(s2 / n, 1.0, 5 * 2.2e-3);
  EXPECT_NEAR(s4 / n, 3.0, 5 * 1.5e-2);
}

TEST(Gaussian, UniformNeverZeroOrOne)
{
  EXPECT_GT(SDPD::uniform_open(0u), 0.0);
  EXPECT_LT(SDPD::uniform_open(0xffffffffu), 1.0);
  EXPECT_TRUE(std::isfinite(SDPD::gaussian_one(0u, 0u)));
}
