/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: pairs of disks/spheres whose surface gap is
   below a range, with a cell list of the centres and the minimum image in
   periodic dimensions (linear in the number of solids). Used by fix
   lubricate/split and compute hydrocluster. Header-only, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef SDPD_BODY_PAIRS_H
#define SDPD_BODY_PAIRS_H

#include <cmath>
#include <utility>
#include <vector>

namespace SDPD {

struct PeriodicBox {
  double lo[3], len[3];
  bool periodic[3];
  int dim;

  void minimum_image(double d[3]) const
  {
    for (int k = 0; k < dim; k++)
      if (periodic[k]) d[k] -= len[k] * std::round(d[k] / len[k]);
  }
};

// A cell list of the centres of the listed solids, cells at least reach wide
// (one cell along a dimension shorter than three reaches)
class CentreGrid {
 public:
  CentreGrid(const PeriodicBox &box, const std::vector<int> &solids, const double *const *x, double reach) :
      head_(), next_(solids.size(), -1), coords_(3 * solids.size(), 0)
  {
    for (int d = 0; d < 3; d++) {
      ncell_[d] = 1;
      cell_len_[d] = 1.0;
      lo_[d] = box.lo[d];
      periodic_[d] = box.periodic[d];
    }
    // cells at least reach wide, but not many more cells than solids (a large
    // box of small solids would otherwise allocate a huge, empty grid)
    const double cells_max = 8.0 * (double) solids.size() + 27.0;
    double per_dim[3] = {1.0, 1.0, 1.0}, total = 1.0;
    for (int d = 0; d < box.dim; d++) {
      per_dim[d] = reach > 0.0 ? std::floor(box.len[d] / reach) : 1.0;
      if (!(per_dim[d] >= 1.0)) per_dim[d] = 1.0;
      total *= per_dim[d];
    }
    const double shrink = total > cells_max ? std::pow(total / cells_max, 1.0 / box.dim) : 1.0;
    for (int d = 0; d < box.dim; d++) {
      int n = (int) std::fmax(1.0, std::floor(per_dim[d] / shrink));
      if (n < 3) n = 1;    // fewer than 3 cells would visit a neighbour cell twice
      ncell_[d] = n;
      cell_len_[d] = box.len[d] / n;
    }
    head_.assign(ncell_[0] * ncell_[1] * ncell_[2], -1);
    // insert in reverse so every cell lists its solids in input order
    for (int k = (int) solids.size() - 1; k >= 0; k--) {
      int *c = &coords_[3 * k];
      cell_of(x[solids[k]], c);
      const int cell = index(c);
      next_[k] = head_[cell];
      head_[cell] = k;
    }
  }

  // the cell of a point (periodic dimensions wrapped, others clamped)
  void cell_of(const double *p, int c[3]) const
  {
    for (int d = 0; d < 3; d++) {
      int ic = (int) std::floor((p[d] - lo_[d]) / cell_len_[d]);
      if (periodic_[d]) ic = ((ic % ncell_[d]) + ncell_[d]) % ncell_[d];
      c[d] = ic < 0 ? 0 : (ic >= ncell_[d] ? ncell_[d] - 1 : ic);
    }
  }

  // the cell of the k-th listed solid
  const int *cell_of_solid(int k) const { return &coords_[3 * k]; }

  // visit(k) for every listed solid k in cell c and the cells next to it, each
  // once, in an order that depends only on the input
  template <class Visit> void around(const int c0[3], Visit visit) const
  {
    const int span[3] = {ncell_[0] > 1, ncell_[1] > 1, ncell_[2] > 1};
    for (int oz = -span[2]; oz <= span[2]; oz++)
      for (int oy = -span[1]; oy <= span[1]; oy++)
        for (int ox = -span[0]; ox <= span[0]; ox++) {
          const int off[3] = {ox, oy, oz};
          int c[3];
          bool inside = true;
          for (int d = 0; d < 3; d++) {
            c[d] = c0[d] + off[d];
            if (c[d] < 0 || c[d] >= ncell_[d]) {
              if (!periodic_[d]) inside = false;
              c[d] = (c[d] + ncell_[d]) % ncell_[d];
            }
          }
          if (!inside) continue;
          for (int k = head_[index(c)]; k >= 0; k = next_[k]) visit(k);
        }
  }

 private:
  int ncell_[3];
  double cell_len_[3], lo_[3];
  bool periodic_[3];
  std::vector<int> head_, next_, coords_;

  int index(const int c[3]) const { return (c[2] * ncell_[1] + c[1]) * ncell_[0] + c[0]; }
};

// For every pair (a, b), a < b, of the listed solids with surface gap
// |x_a - x_b| - r_a - r_b < range, call visit(a, b, e, gap) with e the unit
// vector from b to a (minimum image). Pairs come in an order that depends only
// on the input. Requires 2 max(r) + range < half of every periodic length.
template <class Visit>
void for_each_near_pair(const PeriodicBox &box, const std::vector<int> &solids,
                        const double *const *x, const double *radius, double range, Visit visit)
{
  double rmax = 0.0;
  for (int ib : solids) rmax = std::fmax(rmax, radius[ib]);
  const CentreGrid grid(box, solids, x, 2.0 * rmax + range);
  for (int ka = 0; ka < (int) solids.size(); ka++) {
    const int a = solids[ka];
    grid.around(grid.cell_of_solid(ka), [&](int kb) {
      if (kb <= ka) return;
      const int b = solids[kb];
      double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      box.minimum_image(del);
      const double r = std::sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
      const double gap = r - radius[a] - radius[b];
      if (gap < range) {
        const double e[3] = {del[0] / r, del[1] / r, del[2] / r};
        visit(a, b, e, gap);
      }
    });
  }
}

// For every listed solid whose surface is nearer to p than range (distance
// from the centre below radius + range, minimum image; negative inside),
// visit(ib, distance). The grid must have been built with reach >= max(r) + range.
template <class Visit>
void for_each_solid_near_point(const CentreGrid &grid, const PeriodicBox &box,
                               const std::vector<int> &solids, const double *const *x,
                               const double *radius, const double *p, double range, Visit visit)
{
  int c[3];
  grid.cell_of(p, c);
  grid.around(c, [&](int k) {
    const int ib = solids[k];
    double del[3] = {p[0] - x[ib][0], p[1] - x[ib][1], p[2] - x[ib][2]};
    box.minimum_image(del);
    const double dist = std::sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]) - radius[ib];
    if (dist < range) visit(ib, dist);
  });
}

// Union-find with path halving and union by size
struct DisjointSets {
  std::vector<int> parent, size;
  explicit DisjointSets(int n) : parent(n), size(n, 1)
  {
    for (int i = 0; i < n; i++) parent[i] = i;
  }
  int find(int i)
  {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  }
};

}    // namespace SDPD

#endif
