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
  const double reach = 2.0 * rmax + range;
  int ncell[3] = {1, 1, 1};
  double cell_len[3] = {1.0, 1.0, 1.0};
  for (int d = 0; d < box.dim; d++) {
    int n = (int) (box.len[d] / reach);
    if (n < 3) n = 1;    // fewer than 3 cells would visit a neighbour cell twice
    ncell[d] = n;
    cell_len[d] = box.len[d] / n;
  }
  const int ncells = ncell[0] * ncell[1] * ncell[2];
  std::vector<int> head(ncells, -1), next(solids.size(), -1), coords(3 * solids.size(), 0);
  // insert in reverse so every cell lists its solids in input order
  for (int k = (int) solids.size() - 1; k >= 0; k--) {
    const int ib = solids[k];
    int c[3];
    for (int d = 0; d < 3; d++) {
      int ic = (int) std::floor((x[ib][d] - box.lo[d]) / cell_len[d]);
      if (box.periodic[d]) ic = ((ic % ncell[d]) + ncell[d]) % ncell[d];
      c[d] = ic < 0 ? 0 : (ic >= ncell[d] ? ncell[d] - 1 : ic);
      coords[3 * k + d] = c[d];
    }
    const int cell = (c[2] * ncell[1] + c[1]) * ncell[0] + c[0];
    next[k] = head[cell];
    head[cell] = k;
  }
  const int span[3] = {ncell[0] > 1, ncell[1] > 1, ncell[2] > 1};
  for (int ka = 0; ka < (int) solids.size(); ka++) {
    const int a = solids[ka];
    for (int oz = -span[2]; oz <= span[2]; oz++)
      for (int oy = -span[1]; oy <= span[1]; oy++)
        for (int ox = -span[0]; ox <= span[0]; ox++) {
          const int off[3] = {ox, oy, oz};
          int c[3];
          bool inside = true;
          for (int d = 0; d < 3; d++) {
            c[d] = coords[3 * ka + d] + off[d];
            if (c[d] < 0 || c[d] >= ncell[d]) {
              if (!box.periodic[d]) inside = false;
              c[d] = (c[d] + ncell[d]) % ncell[d];
            }
          }
          if (!inside) continue;
          for (int kb = head[(c[2] * ncell[1] + c[1]) * ncell[0] + c[0]]; kb >= 0; kb = next[kb]) {
            if (kb <= ka) continue;
            const int b = solids[kb];
            double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
            box.minimum_image(del);
            const double r = std::sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
            const double gap = r - radius[a] - radius[b];
            if (gap < range) {
              const double e[3] = {del[0] / r, del[1] / r, del[2] / r};
              visit(a, b, e, gap);
            }
          }
        }
  }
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
