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

// The simulation box: origin lo, edge lengths len (LAMMPS's xprd, yprd, zprd)
// and tilts (LAMMPS's yz, xz, xy), i.e. the box vectors a = (lx, 0, 0),
// b = (xy, ly, 0), c = (xz, yz, lz); all tilts 0 for an orthogonal box.
struct PeriodicBox {
  double lo[3], len[3];
  bool periodic[3];
  int dim;
  double tilt[3] = {0.0, 0.0, 0.0};    // yz, xz, xy

  // n[0] a + n[1] b + n[2] c, for box vectors of edge lengths e and tilts t
  // (also the velocity of image n when e and t are the box's rates of change)
  static void lattice_vector(const double e[3], const double t[3], const int n[3], double out[3])
  {
    out[0] = n[0] * e[0] + n[1] * t[2] + n[2] * t[1];
    out[1] = n[1] * e[1] + n[2] * t[0];
    out[2] = n[2] * e[2];
  }

  // d minus the lattice vector n a + ... that makes it shortest along the
  // periodic dimensions, z first, then y, then x (as LAMMPS's
  // Domain::minimum_image; exact for |d| below half of every face width);
  // image, if given, receives n
  void minimum_image(double d[3], int image[3] = nullptr) const
  {
    int n[3] = {0, 0, 0};
    for (int k = dim - 1; k >= 0; k--) {
      if (!periodic[k]) continue;
      n[k] = (int) std::round(d[k] / len[k]);
      if (k == 2) {
        d[0] -= n[2] * tilt[1];
        d[1] -= n[2] * tilt[0];
      } else if (k == 1) {
        d[0] -= n[1] * tilt[2];
      }
      d[k] -= n[k] * len[k];
    }
    if (image)
      for (int k = 0; k < 3; k++) image[k] = n[k];
  }

  // fractional coordinates f of p along the box vectors (p = lo + f0 a + f1 b + f2 c)
  void fraction(const double *p, double f[3]) const
  {
    f[2] = dim == 3 ? (p[2] - lo[2]) / len[2] : 0.0;
    f[1] = (p[1] - lo[1] - f[2] * tilt[0]) / len[1];
    f[0] = (p[0] - lo[0] - f[1] * tilt[2] - f[2] * tilt[1]) / len[0];
  }

  // the gradient of the fractional coordinate f_d (the row d of the inverse box matrix)
  void fraction_gradient(int d, double g[3]) const
  {
    const double lx = len[0], ly = len[1], lz = len[2];
    const double yz = tilt[0], xz = tilt[1], xy = tilt[2];
    g[0] = d == 0 ? 1.0 / lx : 0.0;
    g[1] = d == 0 ? -xy / (lx * ly) : (d == 1 ? 1.0 / ly : 0.0);
    g[2] = d == 0 ? (xy * yz - ly * xz) / (lx * ly * lz) : (d == 1 ? -yz / (ly * lz) : 1.0 / lz);
  }

  // the distance between the two faces of the box across dimension d (its
  // edge length when orthogonal): the largest sphere fits in min width
  double width(int d) const
  {
    double g[3];
    fraction_gradient(d, g);
    if (dim == 2) g[2] = 0.0;
    return 1.0 / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  }

  // the lattice vector nearest to the displacement d, as counts n of box vectors
  void image_of(const double d[3], int n[3]) const
  {
    const double p[3] = {lo[0] + d[0], lo[1] + d[1], lo[2] + d[2]};
    double f[3];
    fraction(p, f);
    for (int k = 0; k < 3; k++) n[k] = k < dim && periodic[k] ? (int) std::lround(f[k]) : 0;
  }

  // the wave vector 2 pi sum_d n_d grad f_d of wave numbers n (a reciprocal lattice vector)
  void wave_vector(const int n[3], double k[3]) const
  {
    const double two_pi = 6.283185307179586476925;
    k[0] = k[1] = k[2] = 0.0;
    for (int d = 0; d < dim; d++) {
      double g[3];
      fraction_gradient(d, g);
      for (int c = 0; c < dim; c++) k[c] += two_pi * n[d] * g[c];
    }
  }
};

// A cell list of the centres of the listed solids, cells at least reach wide
// (one cell along a dimension shorter than three reaches)
class CentreGrid {
 public:
  CentreGrid(const PeriodicBox &box, const std::vector<int> &solids, const double *const *x, double reach) :
      box_(box), head_(), next_(solids.size(), -1), coords_(3 * solids.size(), 0)
  {
    for (int d = 0; d < 3; d++) {
      ncell_[d] = 1;
      periodic_[d] = box.periodic[d];
    }
    // cells at least reach wide, but not many more cells than solids (a large
    // box of small solids would otherwise allocate a huge, empty grid)
    const double cells_max = 8.0 * (double) solids.size() + 27.0;
    double per_dim[3] = {1.0, 1.0, 1.0}, total = 1.0;
    for (int d = 0; d < box.dim; d++) {
      per_dim[d] = reach > 0.0 ? std::floor(box.width(d) / reach) : 1.0;
      if (!(per_dim[d] >= 1.0)) per_dim[d] = 1.0;
      total *= per_dim[d];
    }
    const double shrink = total > cells_max ? std::pow(total / cells_max, 1.0 / box.dim) : 1.0;
    for (int d = 0; d < box.dim; d++) {
      int n = (int) std::fmax(1.0, std::floor(per_dim[d] / shrink));
      if (n < 3) n = 1;    // fewer than 3 cells would visit a neighbour cell twice
      ncell_[d] = n;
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

  // the cell of a point (periodic dimensions wrapped, others clamped); the
  // cells are slices of the fractional coordinates, each at least reach wide
  // between its faces, also in a tilted box
  void cell_of(const double *p, int c[3]) const
  {
    double f[3];
    box_.fraction(p, f);
    for (int d = 0; d < 3; d++) {
      int ic = (int) std::floor(f[d] * ncell_[d]);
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
  PeriodicBox box_;
  int ncell_[3];
  bool periodic_[3];
  std::vector<int> head_, next_, coords_;

  int index(const int c[3]) const { return (c[2] * ncell_[1] + c[1]) * ncell_[0] + c[0]; }
};

// For every pair (a, b), a < b, of the listed solids with surface gap
// |x_a - x_b| - r_a - r_b < range, call visit(a, b, e, gap) with e the unit
// vector from b to a (minimum image). Pairs come in an order that depends only
// on the input. Requires 2 max(r) + range < half of every periodic face width.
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

// Union-find (union by size, path compression) that also keeps each solid's displacement from its root in the
// cluster's unwrapped frame, so that a cluster joined to its own periodic
// image (a pair whose minimum-image displacement disagrees with the path
// through the cluster by a lattice vector) is seen: it wraps around the box
// along the dimensions of that lattice vector (bit d of wraps(root)).
class WrappingSets {
 public:
  explicit WrappingSets(int n) : parent_(n), size_(n, 1), wraps_(n, 0u), offset_(3 * (size_t) n, 0.0)
  {
    for (int i = 0; i < n; i++) parent_[i] = i;
  }
  int find(int i)
  {
    const int p = parent_[i];
    if (p == i) return i;
    const int root = find(p);    // union by size keeps the depth logarithmic
    for (int d = 0; d < 3; d++) offset_[3 * i + d] += offset_[3 * p + d];
    parent_[i] = root;
    return root;
  }
  int size(int i) { return size_[find(i)]; }
  unsigned wraps(int i) { return wraps_[find(i)]; }
  // a and b are near, with the displacement x_a - x_b = d (minimum image)
  void unite(int a, int b, const double d[3], const PeriodicBox &box)
  {
    int ra = find(a), rb = find(b);
    const double *oa = &offset_[3 * a], *ob = &offset_[3 * b];
    if (ra == rb) {
      const double mismatch[3] = {oa[0] - ob[0] - d[0], oa[1] - ob[1] - d[1], oa[2] - ob[2] - d[2]};
      int n[3];
      box.image_of(mismatch, n);
      for (int k = 0; k < 3; k++)
        if (n[k] != 0) wraps_[ra] |= 1u << k;
      return;
    }
    // root rb goes under ra (or the other way, then with the opposite displacement)
    double shift[3] = {oa[0] - d[0] - ob[0], oa[1] - d[1] - ob[1], oa[2] - d[2] - ob[2]};
    if (size_[ra] < size_[rb]) {
      std::swap(ra, rb);
      for (double &c : shift) c = -c;
    }
    parent_[rb] = ra;
    for (int k = 0; k < 3; k++) offset_[3 * rb + k] = shift[k];
    size_[ra] += size_[rb];
    wraps_[ra] |= wraps_[rb];
  }

 private:
  std::vector<int> parent_, size_;
  std::vector<unsigned> wraps_;
  std::vector<double> offset_;    // 3 per solid: its position minus its parent's
};

}    // namespace SDPD

#endif
