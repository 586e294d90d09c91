"""Checks of sdpdtools.lattice_viscosity, form B's viscosity on a sheared lattice
(the reference of the channel case's wall-stress check): the identities it must
satisfy whatever the kernel, and the continuum limit.
Usage: check_lattice_viscosity.py TOOLS_DIR"""
import sys

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish  # noqa: E402
from sdpdtools import lattice_viscosity as lv  # noqa: E402

# 2D: the trace of the fourth moments is the second moment, so form B's shear and
# extensional viscosities add up to twice form A's (exactly where the lattice's
# second moments are isotropic, as at rest; to 0.1 % when sheared); form A's is
# within 0.2 % of eta
for lattice in ("square", "hex"):
    for strain in (0.0, 0.37, 0.81):
        a, xy, ext = lv.viscosities(lattice, 1.5, strain)
        expect(abs(xy + ext - 2.0 * a) < (1e-9 if strain == 0.0 else 2e-3) and abs(a - 1.0) < 2e-3,
               f"{lattice} strain {strain}: eta_xy + eta_ext = {xy + ext:.8f} = 2 eta_A ({2 * a:.8f})")

# the hexagonal lattice is isotropic at rest (six-fold symmetry), the square one is not
a, xy, ext = lv.viscosities("hex", 1.5)
expect(abs(xy - a) < 1e-9 and abs(ext - a) < 1e-9, f"hex at rest: {xy:.6f}, {ext:.6f} (form A's {a:.6f})")
xy, _ = lv.form_b_viscosity("square", 1.5)
expect(xy < 0.98, f"square at rest, h = 1.5 dx: eta_xy {xy:.4f} below 0.98")

# the shear maps each lattice onto itself after its period
for lattice in ("square", "hex", "sc", "bcc"):
    a = lv.form_b_viscosity(lattice, 1.5, 0.0)[0]
    b = lv.form_b_viscosity(lattice, 1.5, lv.PERIOD[lattice])[0]
    c = lv.form_b_viscosity(lattice, 1.5, 0.5 * lv.PERIOD[lattice])[0]
    expect(abs(a - b) < 1e-9 and abs(a - c) > 1e-3,
           f"{lattice}: period {lv.PERIOD[lattice]:.4f} of the shear ({a:.5f} = {b:.5f}, half way {c:.5f})")

# more neighbours, closer to the continuum (isotropic, eta): about as (dx/h)^4 or faster
for lattice in ("square", "sc"):
    d = [1.0 - lv.sheared_mean(lattice, hdx)[0] for hdx in (1.5, 3.0)]
    expect(d[0] > 0 and 0.0 < d[1] < 0.002 and 10 < d[0] / d[1] < 50,
           f"{lattice}: sheared deficit {d[0]:.4f} at h = 1.5 dx, {d[1]:.5f} at 3 dx")
finish("lattice_viscosity")
