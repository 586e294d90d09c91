"""Checks of the two-cylinder Stokes reference of validation case M1
(tools/sdpdtools/stokes2d.py) against exact results:
- a lone free disk in shear u = (g y, 0) is carried with the flow and rotates at -g/2;
- two equal disks: U1 = -U2 about the centre (symmetry), the no-slip condition holds
  between the collocation points to 1e-4, the velocities converge with the number
  of terms, and far apart they move with the undisturbed flow;
- near contact on the extensional axis the pair separates at a speed ~ gap^(3/2)
  (squeeze lubrication of two cylinders: force ~ gap^(-3/2) against an O(1) strain force);
- two disks squeezed together: the force tends to the near-field form of fix lubricate/split;
- two disks sliding past each other: force and torque grow as 2 pi (a/s)^(1/2) near contact,
  and far apart the held torque is the free rotation's.
Prints "stokes2d: OK" when all hold."""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish  # noqa: E402
from sdpdtools import stokes2d  # noqa: E402



U, Om, res = stokes2d.solve([0.3 + 0.7j], [1.5], gammadot=2.0, nterms=12, residual=True)
expect(abs(U[0] - 2.0 * 0.7) < 1e-12 and abs(Om[0] + 1.0) < 1e-12 and res < 1e-12,
       f"lone disk: U = {U[0]:.3g} (1.4), Omega = {Om[0]:.12g} (-1), residual {res:.2g}")

r = 2.1 * np.exp(0.6j)
U, Om, res = stokes2d.solve([-r / 2, r / 2], [1.0, 1.0], nterms=40, residual=True)
expect(abs(U[0] + U[1]) < 1e-10 and abs(Om[0] - Om[1]) < 1e-10,
       f"two disks, symmetry: U1 + U2 = {abs(U[0] + U[1]):.2g}, Omega1 - Omega2 = {abs(Om[0] - Om[1]):.2g}")
expect(res < 1e-4, f"two disks at gap 0.1: no-slip residual {res:.2g} between collocation points")
U2, _ = stokes2d.solve([-r / 2, r / 2], [1.0, 1.0], nterms=80)
expect(abs(U2[1] - U[1]) < 1e-6, f"two disks at gap 0.1: 40 vs 80 terms differ by {abs(U2[1] - U[1]):.2g}")

far = 40.0 * np.exp(0.3j)
v = stokes2d.relative_velocity(far)
expect(abs(v - far.imag) < 0.01 * abs(far.imag),
       f"far apart: relative velocity {v:.4g} vs undisturbed {far.imag:.4g}")

ext = np.exp(0.25j * math.pi)
gaps = [0.04, 0.02, 0.01]
vr = [(stokes2d.relative_velocity(ext * (2 + g)) * np.conj(ext)).real for g in gaps]
slopes = [math.log(vr[k + 1] / vr[k]) / math.log(gaps[k + 1] / gaps[k]) for k in range(2)]
expect(all(abs(s - 1.5) < 0.15 for s in slopes) and all(x > 0 for x in vr),
       f"extensional axis: separation speed ~ gap^p, p = {slopes[0]:.3f}, {slopes[1]:.3f} (1.5)")

# squeeze: two disks pushed together; the Reynolds lubrication integral for two
# cylinders gives 3 sqrt(2) pi (a/2s)^(3/2) per unit relative speed, the form
# A1 (2a/s)^(3/2) + A2 (2a/s)^(1/2) per unit speed of each disk
near = lambda g: 3 * math.pi * math.sqrt(2) / 4 * (2 / g) ** 1.5 + 231 * math.pi * math.sqrt(2) / 80 * (2 / g) ** 0.5
for g in (0.3, 0.1):
    F, res = stokes2d.squeeze_force(g, residual=True)
    F2 = stokes2d.squeeze_force(g, nterms=int(1.5 * max(30, 20 / g ** 0.5)))
    expect(res < 1e-5 and abs(F2 - F) < 1e-9 * F, f"squeeze at gap {g}: residual {res:.2g}, more terms {F2 - F:.2g}")
F = stokes2d.squeeze_force(0.02)
expect(abs(F / near(0.02) - 1) < 0.006, f"squeeze at gap 0.02: {F:.6g} vs near field {near(0.02):.6g}")
expect(stokes2d.squeeze_force(0.5) < stokes2d.squeeze_force(0.3) < stokes2d.squeeze_force(0.1),
       "squeeze force grows as the gap closes")

# sliding: two non-rotating disks moving at +-1 across their line of centres.
# The gap's Couette stress eta 2V/h, h = s + y^2/a, integrates to 2 pi eta V
# (a/s)^(1/2) on each (no pressure: the surfaces' mean velocity is zero), and
# its torque on disk 1 to -a times that; the next terms are O(1), so the slope
# in (a/s)^(1/2) between two small gaps is the leading coefficient.
F, T, res = stokes2d.slide_force(0.1)
F2, T2, _ = stokes2d.slide_force(0.1, nterms=2 * int(max(30, 20 / 0.1 ** 0.5)))
expect(res < 1e-6 and abs(F2 - F) < 1e-9 * F and abs(T2 - T) < 1e-9 * abs(T),
       f"slide at gap 0.1: residual {res:.2g}, more terms {F2 - F:.2g} (force), {T2 - T:.2g} (torque)")
(Fa, Ta, _), (Fb, Tb, _) = stokes2d.slide_force(0.02), stokes2d.slide_force(0.01)
slope_F = (Fb - Fa) / (0.01 ** -0.5 - 0.02 ** -0.5)
slope_T = -(Tb - Ta) / (0.01 ** -0.5 - 0.02 ** -0.5)
expect(abs(slope_F / (2 * math.pi) - 1) < 0.01 and abs(slope_T / (2 * math.pi) - 1) < 0.01,
       f"slide near contact: d/d(a/s)^1/2 of the force {slope_F:.4f}, of -torque {slope_T:.4f} (2 pi)")
# far apart, holding a disk still takes the torque 4 pi eta a^2 Omega of the
# rotation Omega it has when free (the other disk's flow turns it)
_, T_held, _, _ = stokes2d.opposed_pair(30.0, 1j, "held")
_, _, Om_free, _ = stokes2d.opposed_pair(30.0, 1j, "free")
expect(abs(T_held / (4 * math.pi * Om_free) - 1) < 0.005,
       f"slide at gap 30: held torque {T_held:.5g} vs 4 pi Omega_free {4 * math.pi * Om_free:.5g}")

finish("stokes2d")
