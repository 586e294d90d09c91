// The cell-list pair search and union-find of sdpd_body_pairs.h against brute force.
#include "sdpd_body_pairs.h"

#include <gtest/gtest.h>
#include <algorithm>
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

TEST(BodyPairs, DisjointSets)
{
  SDPD::DisjointSets s(7);
  s.unite(0, 1);
  s.unite(2, 3);
  s.unite(1, 3);
  s.unite(5, 6);
  EXPECT_EQ(s.find(0), s.find(2));
  EXPECT_NE(s.find(0), s.find(4));
  EXPECT_EQ(s.size[s.find(3)], 4);
  EXPECT_EQ(s.size[s.find(6)], 2);
  EXPECT_EQ(s.size[s.find(4)], 1);
}
