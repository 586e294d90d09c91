/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: the fluid fraction of a boundary particle's
   kernel, alpha_b = integral of W(r - r_b) over the space outside the solid,
   for the energy-conserving boundary pressure of pair sdpd/quintic
   (boundary_pressure hamiltonian). Header-only, no LAMMPS types.

   The surface near b is a circle/sphere of radius a about the centre of
   curvature C at distance rc_b = |C - r_b| < a (a disk, a sphere, or the
   osculating one of a general shape), or a plane at depth delta below which
   b lies. In polar coordinates about r_b the angular part is exact: the
   point at distance r and angle theta from the outward direction is outside
   where cos(theta) > k(r), with
     circle/sphere: k = (a^2 - rc_b^2 - r^2) / (2 rc_b r),   plane: k = delta / r;
   the outside share of the circle of radius r is acos(k)/pi (2D), of the
   sphere (1 - k)/2 (3D), k clamped to [-1, 1]. The radial integral is done
   by Gauss-Legendre on the pieces between the kinks of W (h, 2h) and of the
   angular share (where |k| = 1), to ~1e-9 (the unit test).
------------------------------------------------------------------------- */

#ifndef SDPD_FLUID_FRACTION_H
#define SDPD_FLUID_FRACTION_H

#include "sdpd_kernel.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace SDPD {

namespace FluidFractionDetail {
// 16-point Gauss-Legendre on [-1, 1], the non-negative nodes and their weights
constexpr int NHALF = 8;
constexpr double node[NHALF] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                0.9445750230732326, 0.9894009349916499};
constexpr double weight[NHALF] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                  0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                  0.0622535239386479, 0.0271524594117541};
}    // namespace FluidFractionDetail

// the outside share of the circle (2D) or sphere (3D) of radius r about b
inline double outside_share(int dim, double k)
{
  k = std::max(-1.0, std::min(1.0, k));
  return dim == 3 ? 0.5 * (1.0 - k) : std::acos(k) / QuinticKernel::pi;
}

// alpha_b: radius a > 0 with rc_b = |C - r_b|, or a <= 0 for a plane at depth
// delta (rc_b unused then); kernel k of the pair
inline double fluid_fraction(int dim, const QuinticKernel &kern, double a, double rcb, double delta)
{
  const double rc = QuinticKernel::support * kern.h;
  const bool round = a > 0.0;
  auto k_of = [&](double r) {
    if (round) return rcb > 0.0 ? (a * a - rcb * rcb - r * r) / (2.0 * rcb * r) : (r > a ? -2.0 : 2.0);
    return delta / r;
  };
  // the kinks inside (0, rc)
  double cut[6] = {0.0, kern.h, 2.0 * kern.h, 0.0, 0.0, rc};
  int ncut = 3;
  const double k1 = round ? a - rcb : delta, k2 = round ? a + rcb : -1.0;
  for (double r : {k1, k2})
    if (r > 0.0 && r < rc) cut[ncut++] = r;
  cut[ncut++] = rc;
  std::sort(cut, cut + ncut);

  double total = 0.0;
  for (int piece = 0; piece + 1 < ncut; piece++) {
    const double lo = cut[piece], hi = cut[piece + 1];
    if (hi <= lo) continue;
    // r = lo + (hi - lo)(1 - cos(pi s))/2, s in [0, 1]: the 2D share goes as
    // sqrt(r - r_kink) at a kink, which this map makes smooth
    for (int n = 0; n < FluidFractionDetail::NHALF; n++)
      for (double sign : {-1.0, 1.0}) {
        const double s = 0.5 * (1.0 + sign * FluidFractionDetail::node[n]);
        const double r = lo + (hi - lo) * 0.5 * (1.0 - std::cos(QuinticKernel::pi * s));
        const double drds = (hi - lo) * 0.5 * QuinticKernel::pi * std::sin(QuinticKernel::pi * s);
        const double shell = dim == 3 ? 4.0 * QuinticKernel::pi * r * r : 2.0 * QuinticKernel::pi * r;
        total += FluidFractionDetail::weight[n] * 0.5 * drds * shell * kern.W(r) * outside_share(dim, k_of(r));
      }
  }
  return total;
}

// alpha_b depends only on a boundary particle's place in its rigid solid, so a
// suspension has few distinct values (one per layer of a disk, one per depth
// of a wall): they are kept here, keyed by the geometry rounded to QUANTUM of
// the smoothing length and computed at the rounded values, so that a value
// depends on its key alone (an atom and its ghost copies get the same one on
// any rank; the rounding moves alpha by ~1e-10)
class FluidFractionTable {
 public:
  static constexpr double QUANTUM = 1e-9;
  static constexpr size_t MAX_SIZE = 1 << 16;    // general shapes: start over beyond this

  // alpha_b as fluid_fraction(dim, kern, a, rcb, delta); kernel: an index
  // that tells the kernels of a run apart
  double get(int dim, int kernel, const QuinticKernel &kern, double a, double rcb, double delta)
  {
    const double unit = QUANTUM * kern.h;
    const bool round = a > 0.0;    // rcb is used only by round surfaces, delta only by planes
    const Key key{kernel, std::llround(a / unit), round ? std::llround(rcb / unit) : 0,
                  round ? 0 : std::llround(delta / unit)};
    const auto found = table.find(key);
    if (found != table.end()) return found->second;
    if (table.size() >= MAX_SIZE) table.clear();
    const double alpha = fluid_fraction(dim, kern, key.a * unit, key.rcb * unit, key.delta * unit);
    table.emplace(key, alpha);
    return alpha;
  }
  void clear() { table.clear(); }
  size_t size() const { return table.size(); }

 private:
  struct Key {
    int kernel;
    long long a, rcb, delta;
    bool operator==(const Key &o) const
    {
      return kernel == o.kernel && a == o.a && rcb == o.rcb && delta == o.delta;
    }
  };
  struct KeyHash {
    size_t operator()(const Key &k) const
    {
      size_t h = std::hash<long long>()(k.a);
      for (long long v : {k.rcb, k.delta, (long long) k.kernel}) h = h * 1000003u ^ std::hash<long long>()(v);
      return h;
    }
  };
  std::unordered_map<Key, double, KeyHash> table;
};

}    // namespace SDPD

#endif
