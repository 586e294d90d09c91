// The cell-list pair search and union-find of sdpd_body_pairs.h against brute force.
#include "sdpd_body_pairs.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace {
using PairSet = std::set<std::tuple<int, int>>;

PairSet brute_force(const SDPD::PeriodicBox &box, const std::vector<int> &solids,
                    const std::vector<double *> &x, const std::vector<double> &r, double range)
{
  PairSet out;
  for (size_t i = 0; i < solids.size(); i++)
    for (size_t j = i + 1; j < solids.size(); j++) {
      const int a = solids[i], b = solids[j];
      double d[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      box.minimum_image(d);
      if (std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - r[a] - r[b] < range)
        out.insert({std::min(a, b), std::max(a, b)});
    }
  return out;
}

// n solids at random in the box, radii r0 + dr u; every one listed except
// those with index % every == left_out (not every body takes part)
struct RandomSolids {
  std::vector<double> storage, r;
  std::vector<double *> x;
  std::vector<int> listed;
  double rmax = 0.0;
  RandomSolids(const SDPD::PeriodicBox &box, int n, double r0, double dr, int every, int left_out,
               std::mt19937 &rng) :
      storage(3 * n), r(n), x(n)
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < n; i++) {
      x[i] = &storage[3 * i];
      for (int d = 0; d < 3; d++) x[i][d] = box.lo[d] + (d < box.dim ? u(rng) * box.len[d] : 0.0);
      r[i] = r0 + dr * u(rng);
      rmax = std::max(rmax, r[i]);
      if (i % every != left_out) listed.push_back(i);
    }
  }
};
}    // namespace

// random polydisperse solids in boxes from 1 to many cells per side, periodic or
// not, 2D and 3D: the cell list finds exactly the brute-force pairs, once each
TEST(BodyPairs, CellListMatchesBruteForce)
{
  std::mt19937 rng(12345);
  for (int dim : {2, 3})
    for (double side : {5.0, 9.0, 23.0})
      for (bool periodic : {true, false}) {
        SDPD::PeriodicBox box{{-1.0, 2.0, 0.0}, {side, side * 1.1, dim == 3 ? side : 1.0},
                              {periodic, true, periodic}, dim};
        const int n = dim == 2 ? (int) (0.3 * side * side) : (int) (0.1 * side * side * side);
        const RandomSolids set(box, n, 0.3, 0.4, 7, 3, rng);
        const auto &x = set.x;
        const auto &r = set.r;
        const auto &solids = set.listed;
        const double range = 0.5;
        PairSet found;
        int visits = 0;
        SDPD::for_each_near_pair(box, solids, x.data(), r.data(), range,
                                 [&](int a, int b, const double *e, double gap) {
                                   visits++;
                                   found.insert({std::min(a, b), std::max(a, b)});
                                   EXPECT_NEAR(e[0] * e[0] + e[1] * e[1] + e[2] * e[2], 1.0, 1e-12);
                                   EXPECT_LT(gap, range);
                                 });
        const PairSet expect = brute_force(box, solids, x, r, range);
        EXPECT_EQ(found, expect) << dim << "D side " << side << " periodic " << periodic;
        EXPECT_EQ(visits, (int) expect.size());
      }
}

// points against the same kind of solids: the grid query finds exactly the
// solids whose surface is nearer than the range (inside: negative distance)
TEST(BodyPairs, PointQueryMatchesBruteForce)
{
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int dim : {2, 3})
    for (double side : {4.0, 11.0, 30.0})
      for (bool periodic : {true, false}) {
        SDPD::PeriodicBox box{{0.5, -3.0, 1.0}, {side * 1.2, side, dim == 3 ? side : 1.0},
                              {periodic, !periodic, true}, dim};
        const int n = dim == 2 ? (int) (0.2 * side * side) : (int) (0.05 * side * side * side) + 1;
        const RandomSolids set(box, n, 0.4, 0.6, 5, 1, rng);
        const auto &x = set.x;
        const auto &r = set.r;
        const auto &solids = set.listed;
        const double rmax = set.rmax;
        for (double range : {0.0, 0.3}) {
          const SDPD::CentreGrid grid(box, solids, x.data(), rmax + range);
          for (int t = 0; t < 200; t++) {
            double p[3];
            for (int d = 0; d < 3; d++) p[d] = box.lo[d] + (d < dim ? u(rng) * box.len[d] : 0.0);
            std::set<int> found, expect;
            SDPD::for_each_solid_near_point(grid, box, solids, x.data(), r.data(), p, range,
                                            [&](int ib, double dist) {
                                              EXPECT_TRUE(found.insert(ib).second);    // once each
                                              EXPECT_LT(dist, range);
                                            });
            for (int ib : solids) {
              double d[3] = {p[0] - x[ib][0], p[1] - x[ib][1], p[2] - x[ib][2]};
              box.minimum_image(d);
              if (std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - r[ib] < range) expect.insert(ib);
            }
            EXPECT_EQ(found, expect) << dim << "D side " << side << " range " << range;
          }
        }
      }
}

// a few small solids in a huge box: the grid stays small (it would otherwise
// have ~10^10 cells in 3D) and the pairs are still exactly the brute-force ones
TEST(BodyPairs, SparseBoxKeepsTheGridSmall)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SDPD::PeriodicBox box{{0.0, 0.0, 0.0}, {2000.0, 1500.0, 1800.0}, {true, false, true}, 3};
  const int n = 300;
  std::vector<double> storage(3 * n), r(n, 0.05);
  std::vector<double *> x(n);
  std::vector<int> solids;
  for (int i = 0; i < n; i++) {
    x[i] = &storage[3 * i];
    // in clumps, so that some pairs are near
    const int clump = i / 10;
    for (int d = 0; d < 3; d++)
      x[i][d] = std::fmod(37.0 * (clump + 1) * (d + 1), box.len[d]) + 0.3 * u(rng);
    solids.push_back(i);
  }
  PairSet found;
  SDPD::for_each_near_pair(box, solids, x.data(), r.data(), 0.1,
                           [&](int a, int b, const double *, double) { found.insert({a, b}); });
  const PairSet expect = brute_force(box, solids, x, r, 0.1);
  EXPECT_GT(expect.size(), 10u);
  EXPECT_EQ(found, expect);
}

// union-find: clusters and their sizes; a cluster joined to its own periodic
// image wraps around the box (a chain through the boundary along y, also in a
// tilted box, where the image above is shifted along x), a ring around a
// corner of the box across both boundaries does not
TEST(BodyPairs, WrappingSets)
{
  SDPD::PeriodicBox box{{0.0, 0.0, 0.0}, {10.0, 10.0, 1.0}, {true, true, false}, 2};
  auto link = [&](SDPD::WrappingSets &s, const std::vector<std::array<double, 2>> &p, int a, int b) {
    double d[3] = {p[a][0] - p[b][0], p[a][1] - p[b][1], 0.0};
    box.minimum_image(d);
    s.unite(a, b, d, box);
  };
  // 0-3: a chain along y through the boundary; 4-7: a ring around the corner; 8, 9: a pair; 10 alone
  const std::vector<std::array<double, 2>> p = {{5.0, 0.5}, {5.0, 3.5}, {5.0, 6.5}, {5.0, 9.5},
                                                {9.0, 9.0}, {1.0, 9.0}, {1.0, 1.0}, {9.0, 1.0},
                                                {3.0, 3.0}, {3.5, 3.0}, {7.0, 5.0}};
  SDPD::WrappingSets s(11);
  for (auto ab : {std::array<int, 2>{0, 1}, {1, 2}, {2, 3}, {4, 5}, {5, 6}, {6, 7}, {8, 9}}) link(s, p, ab[0], ab[1]);
  EXPECT_EQ(s.size(0), 4);
  EXPECT_EQ(s.wraps(0), 0u);    // an open chain so far
  link(s, p, 3, 0);             // closes through the boundary along y
  EXPECT_EQ(s.wraps(2), 2u);
  link(s, p, 7, 4);             // closes the ring
  EXPECT_EQ(s.size(6), 4);
  EXPECT_EQ(s.wraps(6), 0u);
  EXPECT_EQ(s.find(8), s.find(9));
  EXPECT_NE(s.find(8), s.find(0));
  EXPECT_EQ(s.size(10), 1);
  EXPECT_EQ(s.wraps(10), 0u);

  // tilted by xy = 2: the chain k (0.5, 2.5), k = 0..3, meets the image of 0 at b = (2, 10)
  box.tilt[2] = 2.0;
  const std::vector<std::array<double, 2>> q = {{1.0, 1.0}, {1.5, 3.5}, {2.0, 6.0}, {2.5, 8.5}};
  SDPD::WrappingSets t(4);
  for (int k = 0; k < 3; k++) link(t, q, k + 1, k);
  EXPECT_EQ(t.wraps(0), 0u);
  link(t, q, 0, 3);
  EXPECT_EQ(t.wraps(0), 2u);
  EXPECT_EQ(t.size(3), 4);
}

// ---- tilted (triclinic) boxes, as in Lees-Edwards shear -------------------
namespace {
SDPD::PeriodicBox tilted_box(int dim, double lx, double ly, double lz, double yz, double xz, double xy)
{
  SDPD::PeriodicBox box{{-1.0, 0.5, 2.0}, {lx, ly, dim == 3 ? lz : 1.0}, {true, true, dim == 3}, dim};
  box.tilt[0] = dim == 3 ? yz : 0.0;
  box.tilt[1] = dim == 3 ? xz : 0.0;
  box.tilt[2] = xy;
  return box;
}

// a point at fractional coordinates f
void point_at(const SDPD::PeriodicBox &box, const double f[3], double p[3])
{
  p[0] = box.lo[0] + f[0] * box.len[0] + f[1] * box.tilt[2] + f[2] * box.tilt[1];
  p[1] = box.lo[1] + f[1] * box.len[1] + f[2] * box.tilt[0];
  p[2] = box.lo[2] + f[2] * box.len[2];
}

double norm(const double d[3])
{
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
}    // namespace

// the minimum image of a tilted box is the shortest of all images (searched
// by brute force over 5^dim of them) whenever that is below half the smallest
// face width, and the image it reports is the lattice vector it took off
TEST(BodyPairs, TiltedMinimumImageIsTheShortest)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int dim : {2, 3})
    for (double tilt : {0.0, 0.3, -0.5}) {
      const auto box = tilted_box(dim, 6.0, 5.0, 7.0, 0.8 * tilt * 5.0, -0.6 * tilt * 6.0, tilt * 6.0);
      double wmin = box.width(0);
      for (int d = 1; d < dim; d++) wmin = std::min(wmin, box.width(d));
      for (int t = 0; t < 3000; t++) {
        double d0[3] = {12.0 * u(rng), 12.0 * u(rng), dim == 3 ? 12.0 * u(rng) : 0.0};
        double d[3] = {d0[0], d0[1], d0[2]};
        int image[3];
        box.minimum_image(d, image);
        double back[3];
        SDPD::PeriodicBox::lattice_vector(box.len, box.tilt, image, back);
        for (int k = 0; k < 3; k++) EXPECT_NEAR(d0[k] - back[k], d[k], 1e-12);
        double best = 1e300;
        for (int nz = (dim == 3 ? -3 : 0); nz <= (dim == 3 ? 3 : 0); nz++)
          for (int ny = -3; ny <= 3; ny++)
            for (int nx = -3; nx <= 3; nx++) {
              const int n[3] = {nx, ny, nz};
              double s[3];
              SDPD::PeriodicBox::lattice_vector(box.len, box.tilt, n, s);
              const double e[3] = {d0[0] - s[0], d0[1] - s[1], d0[2] - s[2]};
              best = std::min(best, norm(e));
            }
        if (best < 0.5 * wmin) {
          checked++;
          EXPECT_NEAR(norm(d), best, 1e-12) << dim << "D tilt " << tilt;
        }
      }
    }
  EXPECT_GT(checked, 1000);
}

// fractional coordinates invert the box vectors; the face widths are the
// volume over the area of the face (|b x c|, |c x a|, |a x b|); the wave
// vectors are the reciprocal lattice: k(n).(m a + ...) = 2 pi n.m
TEST(BodyPairs, TiltedFractionsWidthsAndWaveVectors)
{
  const auto box = tilted_box(3, 6.0, 5.0, 7.0, 1.5, -2.0, 2.5);
  const double f[3] = {0.3, -0.7, 1.4};
  double p[3], g[3];
  point_at(box, f, p);
  box.fraction(p, g);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(g[k], f[k], 1e-14);

  const double a[3] = {6.0, 0.0, 0.0}, b[3] = {2.5, 5.0, 0.0}, c[3] = {-2.0, 1.5, 7.0};
  auto cross = [](const double *x, const double *y, double *z) {
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
  };
  double bc[3], ca[3], ab[3];
  cross(b, c, bc);
  cross(c, a, ca);
  cross(a, b, ab);
  const double volume = 6.0 * 5.0 * 7.0;
  EXPECT_NEAR(box.width(0), volume / norm(bc), 1e-12);
  EXPECT_NEAR(box.width(1), volume / norm(ca), 1e-12);
  EXPECT_NEAR(box.width(2), volume / norm(ab), 1e-12);

  const int n[3] = {2, -1, 3}, m[3] = {-1, 4, 2};
  double k[3], s[3];
  box.wave_vector(n, k);
  SDPD::PeriodicBox::lattice_vector(box.len, box.tilt, m, s);
  const double two_pi = 6.283185307179586;
  EXPECT_NEAR(k[0] * s[0] + k[1] * s[1] + k[2] * s[2], two_pi * (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]),
              1e-10);

  const auto flat = tilted_box(2, 6.0, 5.0, 1.0, 0.0, 0.0, 2.5);
  EXPECT_NEAR(flat.width(1), 5.0, 1e-14);                                // across y: the height
  EXPECT_NEAR(flat.width(0), 6.0 * 5.0 / std::hypot(2.5, 5.0), 1e-12);    // across x: area / |b|
}

// the cell list in tilted boxes (cells are slices of the fractional
// coordinates) finds exactly the brute-force pairs of the tilted minimum image
TEST(BodyPairs, TiltedCellListMatchesBruteForce)
{
  std::mt19937 rng(4321);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int dim : {2, 3})
    for (double side : {7.0, 15.0, 24.0})
      for (double tilt : {0.2, -0.5, 0.5}) {
        const auto box = tilted_box(dim, side, side * 0.9, side * 1.1, tilt * side * 0.9, -tilt * side,
                                    tilt * side);
        const int n = dim == 2 ? (int) (0.5 * side * side) : (int) (0.08 * side * side * side);
        std::vector<double> storage(3 * n), r(n);
        std::vector<double *> x(n);
        std::vector<int> solids;
        for (int i = 0; i < n; i++) {
          x[i] = &storage[3 * i];
          const double f[3] = {u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
          point_at(box, f, x[i]);
          r[i] = 0.3 + 0.4 * u(rng);
          if (i % 6 != 2) solids.push_back(i);
        }
        PairSet found;
        int visits = 0;
        SDPD::for_each_near_pair(box, solids, x.data(), r.data(), 0.5, [&](int a, int b, const double *, double) {
          visits++;
          found.insert({std::min(a, b), std::max(a, b)});
        });
        const PairSet expect = brute_force(box, solids, x, r, 0.5);
        EXPECT_GT(expect.size(), 5u);
        EXPECT_EQ(found, expect) << dim << "D side " << side << " tilt " << tilt;
        EXPECT_EQ(visits, (int) expect.size());
      }
}
