/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS: quintic spline kernel (Morris et al. 1997).
   Header-only, no LAMMPS types, so it can be unit-tested on its own.
------------------------------------------------------------------------- */

#ifndef SDPD_KERNEL_H
#define SDPD_KERNEL_H

namespace SDPD {

// Quintic spline with support 3h; the cutoff r_c is 3h.
//   w(q) = (3-q)^5 - 6(2-q)^5 + 15(1-q)^5 ...,  W(r) = sigma_D w(r/h) / h^D
struct QuinticKernel {
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double support = 3.0;    // r_c = support * h

  // normalisation constants: integral of W over the plane / space is exactly 1
  static constexpr double sigma(int dim) { return dim == 3 ? 1.0 / (120.0 * pi) : 7.0 / (478.0 * pi); }

  // dimensionless shape w(q)
  static inline double w(double q)
  {
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q, a2 = a * a, r = a2 * a2 * a;
    if (q >= 2.0) return r;
    const double b = 2.0 - q, b2 = b * b, s = b2 * b2 * b;
    if (q >= 1.0) return r - 6.0 * s;
    const double c = 1.0 - q, c2 = c * c;
    return r - 6.0 * s + 15.0 * c2 * c2 * c;
  }

  // w'(q)/q, finite at q = 0 (the inner piece is expanded to avoid 0/0)
  static inline double dw_over_q(double q)
  {
    if (q >= 3.0) return 0.0;
    if (q < 1.0) return -120.0 + q * q * (120.0 - 50.0 * q);
    const double a = 3.0 - q, a2 = a * a;
    double d = a2 * a2;
    if (q < 2.0) {
      const double b = 2.0 - q, b2 = b * b;
      d -= 6.0 * b2 * b2;
    }
    return -5.0 * d / q;
  }

  // w'(q)
  static inline double dw(double q) { return q * dw_over_q(q); }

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

  double W(double r) const { return wnorm * w(r * inv_h); }
  double dWdr(double r) const { return wnorm * inv_h * dw(r * inv_h); }
  // F(r) = -W'(r)/r >= 0, the form the pair forces use
  double F(double r) const { return -fnorm * dw_over_q(r * inv_h); }
};

}    // namespace SDPD

#endif
