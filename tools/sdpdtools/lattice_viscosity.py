"""Shear viscosity of the SDPD viscous forms on a (sheared) particle lattice.

At T = 0 the fluid particles of a laminar flow keep the arrangement they started
from, sheared affinely with the flow. Form A's viscous stress involves the second
moments sum_j F(r_j) r_j r_j of a particle's neighbours, which a lattice gives
exactly (to exponential accuracy in h/dx); form B's involves the fourth moments
sum_j F(r_j) r_j^2 e e e e, which a lattice gives only to algebraic accuracy and
anisotropically. For a uniform velocity gradient the pair forces sum to the stress
exactly, so the effective viscosities of form B relative to eta follow from the
lattice sums alone (D = 2, 3; shear flow u_x = gammadot y):

    eta_A / eta    = sum F y^2 / d                               (form A)
    eta_xy / eta   = (D+2) sum F x^2 y^2 / r^2 / d               (B, shear along x, gradient y)
    eta_ext / eta  = (D+2)/4 sum F (x^2 - y^2)^2 / r^2 / d       (B, strain xx - yy)

with d = sum W the summation density (dx = 1). In 2D eta_xy + eta_ext = 2 eta_A
on any lattice (the trace of the fourth moments is the second moment): form B's
viscosity is anisotropic, not low on average. The
lattice shears with the flow, so eta_xy depends on the strain, periodically.
Used by the channel case (the Couette wall stress of form B on a lattice) and
quoted in doc/pair_sdpd_quintic.rst.
"""
import numpy as np

# per-particle volume 1 (dx = 1); shear along x with gradient along y
PERIOD = {"square": 1.0, "hex": 2.0 / np.sqrt(3.0), "sc": 1.0, "bcc": 2.0}


def kernel(r, h):
    """W(r) and F(r) = -W'(r)/r of the quintic kernel, up to their common
    normalisation (it cancels in the ratios below)"""
    q = r / h
    t3, t2, t1 = (np.clip(k - q, 0.0, None) for k in (3.0, 2.0, 1.0))
    w = t3 ** 5 - 6.0 * t2 ** 5 + 15.0 * t1 ** 5
    dw = -5.0 * t3 ** 4 + 30.0 * t2 ** 4 - 75.0 * t1 ** 4
    return w, -dw / (h * np.where(r > 0.0, r, 1.0))


def lattice_points(lattice, reach):
    """points of the lattice (one particle per unit volume) within about reach of
    the origin, as an (n, D) array; rows of hex along x, bcc and sc cubes axis-aligned"""
    n = int(np.ceil(reach)) + 3
    k = np.arange(-n, n + 1)
    if lattice in ("square", "hex"):
        i, j = (a.ravel().astype(float) for a in np.meshgrid(k, k))
        if lattice == "square":
            return np.column_stack([i, j])
        a = np.sqrt(2.0 / np.sqrt(3.0))
        return np.column_stack([a * (i + 0.5 * (j % 2)), a * np.sqrt(3.0) / 2.0 * j])
    i, j, m = (a.ravel().astype(float) for a in np.meshgrid(k, k, k))
    cube = np.column_stack([i, j, m])
    if lattice == "sc":
        return cube
    if lattice == "bcc":
        a = 2.0 ** (1.0 / 3.0)
        return a * np.vstack([cube, cube + 0.5])
    raise ValueError(f"unknown lattice {lattice!r} (square, hex, sc, bcc)")


def viscosities(lattice, hdx, strain=0.0):
    """(eta_A, eta_xy, eta_ext) / eta on the lattice sheared by strain (x -> x +
    strain y), kernel length h = hdx * dx: form A's viscosity, form B's for shear
    along x and for the strain xx - yy. The stress of a uniform velocity gradient
    over the viscosity is a neighbour sum over the summation density d = sum W."""
    p = lattice_points(lattice, 3.0 * hdx)
    dim = p.shape[1]
    x = p[:, 0] + strain * p[:, 1]
    y = p[:, 1]
    r2 = x * x + y * y + (p[:, 2] ** 2 if dim == 3 else 0.0)
    keep = r2 < (3.0 * hdx) ** 2
    x, y, r2 = x[keep], y[keep], r2[keep]
    w, f = kernel(np.sqrt(r2), hdx)
    density = np.sum(w)                       # the self term included
    pair = r2 > 0.0
    x, y, r2, f = x[pair], y[pair], r2[pair], f[pair]
    eta_a = np.sum(f * y * y) / density
    eta_xy = (dim + 2) * np.sum(f * x * x * y * y / r2) / density
    eta_ext = (dim + 2) / 4.0 * np.sum(f * (x * x - y * y) ** 2 / r2) / density
    return eta_a, eta_xy, eta_ext


def form_b_viscosity(lattice, hdx, strain=0.0):
    """(eta_xy, eta_ext) / eta of form B (viscosities above)"""
    return viscosities(lattice, hdx, strain)[1:]


def sheared_mean(lattice, hdx, samples=40):
    """eta_xy / eta of form B averaged over one period of the shear (strain 0 to
    the strain that maps the lattice onto itself), with its minimum and maximum"""
    s = PERIOD[lattice] * np.arange(samples) / samples
    v = np.array([form_b_viscosity(lattice, hdx, x)[0] for x in s])
    return float(v.mean()), float(v.min()), float(v.max())


if __name__ == "__main__":
    print("lattice  h/dx  eta_xy/eta at rest  eta_xy/eta sheared: mean (min .. max)")
    for lat, hs in (("square", (1.5, 2.0, 2.5)), ("hex", (1.5, 2.0, 2.5)), ("sc", (1.33, 1.5, 2.0)),
                    ("bcc", (1.33, 1.5, 2.0))):
        for hdx in hs:
            m, lo, hi = sheared_mean(lat, hdx)
            print(f"{lat:7s} {hdx:5.2f}  {form_b_viscosity(lat, hdx)[0]:.4f}  "
                  f"{m:.4f} ({lo:.4f} .. {hi:.4f})")
