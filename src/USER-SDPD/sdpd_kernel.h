/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: quintic spline kernel (Morris et al. 1997).
   Header-only, no LAMMPS types, so it can be unit-tested on its own.
------------------------------------------------------------------------- */

#ifndef SDPD_KERNEL_H
#define SDPD_KERNEL_H

#include <cmath>

namespace SDPD {

// Quintic spline with support 3h; the cutoff r_c is 3h.
//   w(q) = (3-q)^5 - 6(2-q)^5 + 15(1-q)^5 ...,  W(r) = sigma_D w(r/h) / h^D
struct QuinticKernel {
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double support = 3.0;    // r_c = support * h

  // normalisation constants: integral of W over the plane / space is exactly 1
  static constexpr double sigma(int dim) { return dim == 3 ? 1.0 / (120.0 * pi) : 7.0 / (478.0 * pi); }

  // dimensionless shape w(q) for 0 <= q < 3, written without branches (the pair
  // loops see q in random order, so branches would mispredict)
  // max(x, 0) without a branch (GCC turns x > 0 ? x : 0 into a jump); exact:
  // x + |x| = 2x or 0
  static inline double positive(double x) { return 0.5 * (x + std::fabs(x)); }

  static inline double w(double q)
  {
    const double a = 3.0 - q, b = positive(2.0 - q), c = positive(1.0 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c;
  }

  // w'(q) for 0 <= q < 3, branch-free
  static inline double dw(double q)
  {
    const double a = 3.0 - q, b = positive(2.0 - q), c = positive(1.0 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return -5.0 * (a2 * a2 - 6.0 * b2 * b2 + 15.0 * c2 * c2);
  }

  // w(q) and w'(q) together (the density pass needs both; they share the
  // powers), rounded exactly as w() and dw()
  static inline void w_dw(double q, double &wq, double &dwq)
  {
    const double a = 3.0 - q, b = positive(2.0 - q), c = positive(1.0 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    wq = a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c;
    dwq = -5.0 * (a2 * a2 - 6.0 * b2 * b2 + 15.0 * c2 * c2);
  }

  // w'(q)/q, finite at q = 0 (the inner piece is expanded to avoid 0/0);
  // the pair loops use dw(q)/q instead, which loses only ~1e-15/q relative
  static inline double dw_over_q(double q)
  {
    if (q < 1.0) return -120.0 + q * q * (120.0 - 50.0 * q);
    return dw(q) / q;
  }

  double h = 1.0;        // smoothing length r_c / 3
  double inv_h = 1.0;
  double wnorm = 0.0;    // sigma_D / h^D
  double fnorm = 0.0;    // sigma_D / h^(D+2)

  QuinticKernel() = default;
  QuinticKernel(double cutoff, int dim) { set(cutoff, dim); }

  void set(double cutoff, int dim)
  {
    h = cutoff / support;
    inv_h = 1.0 / h;
    double hd = h * h;
    if (dim == 3) hd *= h;
    wnorm = sigma(dim) / hd;
    fnorm = wnorm * inv_h * inv_h;
  }

  double W(double r) const { return r < support * h ? wnorm * w(r * inv_h) : 0.0; }
  double dWdr(double r) const { return r < support * h ? wnorm * inv_h * dw(r * inv_h) : 0.0; }
  // F(r) = -W'(r)/r >= 0, the form the pair forces use
  double F(double r) const { return r < support * h ? -fnorm * dw_over_q(r * inv_h) : 0.0; }
};

}    // namespace SDPD

#endif
