"""Checks of the unsteady Stokes references of validation case B2 (impulse2d,
impulse3d): a neutrally buoyant disk or sphere (a = 1, rho = 1) started at V0
in unbounded fluid, V(t) from its Laplace transform.
- laplace_inverse (Talbot's contour) inverts transforms with known inverses;
- bessel_k (an integral, numpy having no complex Bessel functions) equals the
  power series of K0 and K1 at complex arguments;
- at short times both bodies start at the share of the impulse the added mass
  leaves them (2/3 for the sphere, 1/2 for the disk), less the Basset term:
  V = (2/3)(1 - 6 sqrt(nu t/pi)), V = (1/2)(1 - 4 sqrt(nu t/pi));
- at long times both reach the point-impulse tail as 1 - a^2/(2 nu t), the
  analytic first correction the cases' form factors use;
- the form factors' unbounded limit (the tail at t + a^2/(3 nu) in 3D,
  t + a^2/(2 nu) in 2D) stays within 0.5 % of V over the cases' fit windows.
Prints "unsteady_stokes: OK" when all hold."""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish  # noqa: E402
from sdpdtools.cases.impulse2d import bessel_k, disk_response, laplace_inverse  # noqa: E402
from sdpdtools.cases.impulse3d import sphere_response  # noqa: E402

t = np.array([0.1, 1.0, 5.0])
for name, transform, exact in (("1/(s + 1)", lambda s: 1 / (s + 1), np.exp(-t)),
                               ("1/sqrt(s)", lambda s: 1 / np.sqrt(s), 1 / np.sqrt(math.pi * t))):
    err = np.max(np.abs(laplace_inverse(transform, t) / exact - 1))
    expect(err < 1e-9, f"laplace_inverse of {name}: relative error {err:.1e}")


def series_k(order, z, terms=60):
    """K0 or K1 from their power series about 0"""
    w, euler = z * z / 4, 0.5772156649015329
    log = np.log(z / 2) + euler
    if order == 0:
        k = np.arange(terms)
        harmonic = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, terms))])
        coef = w ** k / np.array([math.factorial(int(n)) ** 2 for n in k], dtype=float)
        return np.sum(coef * (harmonic - log))
    k = np.arange(terms)
    harmonic = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, terms + 1))])
    coef = w ** k / np.array([math.factorial(int(n)) * math.factorial(int(n) + 1) for n in k], dtype=float)
    return 1 / z + (z / 2) * np.sum(coef * (log - 0.5 * (harmonic[k] + harmonic[k + 1])))


for z in (1.0 + 0j, 0.5 + 0.5j, 1.5 - 0.7j, 0.2 + 1.5j):
    for order in (0, 1):
        got, ref = bessel_k(order, z)[0], series_k(order, z)
        expect(abs(got / ref - 1) < 1e-9, f"bessel_k({order}, {z}) = {got:.10g}, series {ref:.10g}")

nu = 20.0
V = sphere_response([1e-4])[0]
ref = (2 / 3) * (1 - 6 * math.sqrt(1e-4 / math.pi))
expect(abs(V / ref - 1) < 2e-3, f"sphere at t = 1e-4: V/V0 = {V:.5f}, (2/3)(1 - 6 sqrt(t/pi)) = {ref:.5f}")
V = disk_response([1e-4 / nu], nu)[0]
ref = 0.5 * (1 - 4 * math.sqrt(1e-4 / math.pi))
expect(abs(V / ref - 1) < 2e-3, f"disk at nu t = 1e-4: V/V0 = {V:.5f}, (1/2)(1 - 4 sqrt(nu t/pi)) = {ref:.5f}")

sphere_tail = lambda t: (2 / 3) * (4 * math.pi / 3) / (4 * math.pi * t) ** 1.5   # nu = 1
disk_tail = lambda t: 1 / (8 * nu * t)
b = 200.0 * (1 - sphere_response([200.0])[0] / sphere_tail(200.0))
expect(abs(b - 0.5) < 5e-3, f"sphere at t = 200: t (1 - V/tail) = {b:.5f} (-> 1/2)")
b = 1000.0 * (1 - disk_response([1000.0 / nu], nu)[0] / disk_tail(1000.0 / nu))
expect(abs(b - 0.5) < 5e-3, f"disk at nu t = 1000: nu t (1 - V/tail) = {b:.5f} (-> 1/2)")

t3, t2 = np.linspace(6.0, 14.0, 9), np.linspace(0.6, 1.8, 7)
dev3 = np.max(np.abs(sphere_tail(t3 + 1 / 3) / sphere_response(t3) - 1))
dev2 = np.max(np.abs(disk_tail(t2 + 0.5 / nu) / disk_response(t2, nu) - 1))
expect(dev3 < 5e-3, f"sphere: the tail at t + a^2/(3 nu) within {100 * dev3:.2f} % of V over t = 6 ... 14")
expect(dev2 < 5e-3, f"disk: the tail at t + a^2/(2 nu) within {100 * dev2:.2f} % of V over t = 0.6 ... 1.8 (nu 20)")
finish("unsteady_stokes")
