/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: counter-based random numbers.

   Philox4x32-10 (Salmon et al., SC'11): a keyed bijection of a 128-bit
   counter, so the random numbers of a particle pair are a pure function of
   (seed, timestep, tag pair) and do not depend on which MPI rank computes
   the pair, on the neighbour-list order, or on newton on/off.
   Gaussians by the ziggurat method. Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_RANDOM_H
#define SDPD_RANDOM_H

#include "sdpd_clones.h"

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

// second key word of every pair stream (the first is the seed); further blocks
// of a stream use the next key values
constexpr uint32_t pair_stream_key1 = 0x5D9Du;

// uniform in the open interval (0,1)
static inline double uniform_open(uint32_t x)
{
  return (double(x) + 0.5) * (1.0 / 4294967296.0);
}

// Unit Gaussians by the ziggurat method (Marsaglia & Tsang, J. Stat. Softw. 5(8),
// 2000) with 256 layers: 64 random bits give a Gaussian in ~99 % of the draws
// with one table look-up and one compare; wedges and the tail take further
// random words from the stream. Much cheaper than Box-Muller's log, sqrt and cos.
struct Ziggurat {
  static constexpr int layers = 256;
  static constexpr double r = 3.6541528853610088;    // start of the tail
  static constexpr double area = 4.92867323399e-3;   // area of each layer
  double x[layers + 1];    // layer edges; x[0] = area / f(r) is the base strip with the tail
  double f[layers + 1];    // exp(-x^2/2) at the edges

  Ziggurat()
  {
    x[0] = area / std::exp(-0.5 * r * r);
    x[1] = r;
    for (int i = 1; i < layers - 1; ++i)
      x[i + 1] = std::sqrt(-2.0 * std::log(area / x[i] + std::exp(-0.5 * x[i] * x[i])));
    x[layers] = 0.0;
    for (int i = 0; i <= layers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }

  static const Ziggurat &table()
  {
    static const Ziggurat zig;
    return zig;
  }

  // the fast path alone: true (and g set) when the bits land inside a rectangle
  bool fast(uint64_t bits, double &g) const
  {
    const int i = int(bits & 255u);
    const double xx = double(int64_t(bits >> 11)) * (1.0 / 9007199254740992.0) * x[i];
    g = (bits & 256u) ? -xx : xx;
    return xx < x[i + 1];
  }

  // bits: 64 random bits (8 for the layer, 1 for the sign, 53 for the abscissa);
  // stream.next_word() supplies further 32-bit words for the rare slow paths
  template <class Stream> double draw(uint64_t bits, Stream &stream) const
  {
    for (;;) {
      const int i = int(bits & 255u);
      const double sign = (bits & 256u) ? -1.0 : 1.0;
      const double xx = double(int64_t(bits >> 11)) * (1.0 / 9007199254740992.0) * x[i];
      if (xx < x[i + 1]) return sign * xx;    // inside the rectangle under the curve
      if (i == 0) {                           // tail beyond r
        double t, y;
        do {
          t = -std::log(uniform_open(stream.next_word())) / r;
          y = -std::log(uniform_open(stream.next_word()));
        } while (2.0 * y < t * t);
        return sign * (r + t);
      }
      // wedge between the rectangle and the curve
      if (f[i + 1] + uniform_open(stream.next_word()) * (f[i] - f[i + 1]) <
          std::exp(-0.5 * xx * xx))
        return sign * xx;
      const uint64_t hi = stream.next_word();
      bits = hi << 32 | stream.next_word();
    }
  }
};

double first_gaussian_slow(uint32_t seed, uint64_t step, uint64_t ti, uint64_t tj);

// The first 64 bits of the streams of the pairs (ti, tj[k]), k < n, at one step:
// a branch-free loop the compiler vectorises (Philox is pure integer arithmetic);
// on x86-64 an AVX2 clone is picked at run time where the processor has it.
template <typename Tag>
inline void first_bits_loop(uint32_t seed, uint64_t step, Tag ti, const Tag *tj, int n,
                            uint64_t *bits)
{
  const uint32_t s0 = uint32_t(step), s1 = uint32_t(step >> 32), a = uint32_t(ti);
  for (int k = 0; k < n; ++k) {
    const uint32_t b = uint32_t(tj[k]);
    const Philox4x32 block(seed, pair_stream_key1, a < b ? a : b, a < b ? b : a, s0, s1);
    bits[k] = uint64_t(block.v[0]) << 32 | block.v[1];
  }
}

SDPD_CLONES inline void first_bits_batch(uint32_t seed, uint64_t step, int32_t ti,
                                         const int32_t *tj, int n, uint64_t *bits)
{
  first_bits_loop(seed, step, ti, tj, n, bits);
}
SDPD_CLONES inline void first_bits_batch(uint32_t seed, uint64_t step, int64_t ti,
                                         const int64_t *tj, int n, uint64_t *bits)
{
  first_bits_loop(seed, step, ti, tj, n, bits);
}

// The random stream of one unordered pair (tag_i, tag_j) at one time step.
// The first 128-bit block gives two Gaussians on the fast path; further blocks
// (same counter, next key) are computed only when a draw needs more words.
class PairStream {
 public:
  template <typename Tag, typename Step>
  PairStream(uint32_t seed, Step step, Tag ti, Tag tj) :
      seed_(seed), c0_(uint32_t(ti < tj ? ti : tj)), c1_(uint32_t(ti < tj ? tj : ti)),
      c2_(uint32_t(uint64_t(step))), c3_(uint32_t(uint64_t(step) >> 32))
  {
    refill();
  }

  uint32_t next_word()
  {
    if (used_ == 4) refill();
    return words_[used_++];
  }

  double gaussian()
  {
    const uint64_t hi = next_word();
    return Ziggurat::table().draw(hi << 32 | next_word(), *this);
  }

  // The first Gaussian of the stream of (seed, step, ti, tj), equal to
  // PairStream(seed, step, ti, tj).gaussian(), with the rare slow path out of line
  // so the pair loops keep only one Philox block and one compare.
  template <typename Tag, typename Step>
  static double first_gaussian(const Ziggurat &zig, uint32_t seed, Step step, Tag ti, Tag tj)
  {
    const Philox4x32 block(seed, key1_base, uint32_t(ti < tj ? ti : tj), uint32_t(ti < tj ? tj : ti),
                           uint32_t(uint64_t(step)), uint32_t(uint64_t(step) >> 32));
    return first_gaussian(zig, uint64_t(block.v[0]) << 32 | block.v[1], seed, step, ti, tj);
  }
  // the same from the first 64 bits of the stream (see first_bits_batch)
  template <typename Tag, typename Step>
  static double first_gaussian(const Ziggurat &zig, uint64_t bits, uint32_t seed, Step step, Tag ti,
                               Tag tj)
  {
    double g;
    if (zig.fast(bits, g)) return g;
    return first_gaussian_slow(seed, uint64_t(step), uint64_t(ti), uint64_t(tj));
  }

 private:
  void refill()
  {
    const Philox4x32 block(seed_, key1_base + nblock_++, c0_, c1_, c2_, c3_);
    for (int k = 0; k < 4; ++k) words_[k] = block.v[k];
    used_ = 0;
  }

  static constexpr uint32_t key1_base = pair_stream_key1;
  uint32_t seed_, c0_, c1_, c2_, c3_;
  uint32_t nblock_ = 0;
  uint32_t words_[4];
  int used_ = 4;
};

#if defined(__GNUC__)
__attribute__((noinline))
#endif
inline double first_gaussian_slow(uint32_t seed, uint64_t step, uint64_t ti, uint64_t tj)
{
  return PairStream(seed, step, ti, tj).gaussian();
}

}    // namespace SDPD

#endif
