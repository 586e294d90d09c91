/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: counter-based random numbers.

   Philox4x32-10 (Salmon et al., SC'11): a keyed bijection of a 128-bit
   counter, so the random numbers of a particle pair are a pure function of
   (seed, timestep, tag pair) and do not depend on which MPI rank computes
   the pair, on the neighbour-list order, or on newton on/off.
   Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_RANDOM_H
#define SDPD_RANDOM_H

#include <cmath>
#include <cstdint>

namespace SDPD {

struct Philox4x32 {
  uint32_t v[4];

  Philox4x32(uint32_t key0, uint32_t key1, uint32_t c0, uint32_t c1, uint32_t c2, uint32_t c3)
  {
    uint32_t k0 = key0, k1 = key1;
    v[0] = c0;
    v[1] = c1;
    v[2] = c2;
    v[3] = c3;
    for (int round = 0; round < 10; ++round) {
      const uint64_t p0 = uint64_t(0xD2511F53u) * v[0];
      const uint64_t p1 = uint64_t(0xCD9E8D57u) * v[2];
      const uint32_t hi0 = uint32_t(p0 >> 32), lo0 = uint32_t(p0);
      const uint32_t hi1 = uint32_t(p1 >> 32), lo1 = uint32_t(p1);
      v[0] = hi1 ^ v[1] ^ k0;
      v[1] = lo1;
      v[2] = hi0 ^ v[3] ^ k1;
      v[3] = lo0;
      k0 += 0x9E3779B9u;    // Weyl sequence on the key
      k1 += 0xBB67AE85u;
    }
  }
};

// uniform in the open interval (0,1)
static inline double uniform_open(uint32_t x)
{
  return (double(x) + 0.5) * (1.0 / 4294967296.0);
}

// Box-Muller: two independent unit Gaussians from two 32-bit words
static inline void gaussian_pair(uint32_t a, uint32_t b, double &g1, double &g2)
{
  constexpr double two_pi = 6.28318530717958647692;
  const double rad = std::sqrt(-2.0 * std::log(uniform_open(a)));
  const double phi = two_pi * uniform_open(b);
  g1 = rad * std::cos(phi);
  g2 = rad * std::sin(phi);
}

static inline double gaussian_one(uint32_t a, uint32_t b)
{
  constexpr double two_pi = 6.28318530717958647692;
  return std::sqrt(-2.0 * std::log(uniform_open(a))) * std::cos(two_pi * uniform_open(b));
}

// The random stream of one unordered pair (tag_i, tag_j) at one time step.
struct PairStream {
  Philox4x32 bits;
  template <typename Tag, typename Step>
  PairStream(uint32_t seed, Step step, Tag ti, Tag tj) :
      bits(seed, 0x5D9Du, uint32_t(ti < tj ? ti : tj), uint32_t(ti < tj ? tj : ti),
           uint32_t(uint64_t(step)), uint32_t(uint64_t(step) >> 32))
  {
  }
};

}    // namespace SDPD

#endif
