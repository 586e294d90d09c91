// Gauss-Legendre nodes and weights on [a,b] (Newton iteration on P_n), for
// integrating the piecewise-polynomial kernel exactly in the unit tests.
#ifndef SDPD_TEST_GAUSS_LEGENDRE_H
#define SDPD_TEST_GAUSS_LEGENDRE_H

#include <cmath>
#include <vector>

struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) : x(n), w(n)
  {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
  template <class Fn> double integrate(Fn f, double a, double b) const
  {
    double s = 0.0;
    for (size_t i = 0; i < x.size(); ++i) s += w[i] * f(0.5 * (b - a) * x[i] + 0.5 * (a + b));
    return 0.5 * (b - a) * s;
  }
};

#endif
