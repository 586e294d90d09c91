"""B2 (2D): a disk started impulsively in a periodic fluid at rest; the long-time
tail of its velocity in the centre-of-mass frame, u(t) = V(t) - V_cm.

Once the start-up (a few a^2/nu) is over, the disk moves with the fluid around
it, and the momentum p0 = M V0 it was given spreads by diffusion. In unbounded
2D flow u(t) = p0 / (8 pi rho nu t) (the transverse half of a diffusing impulse):
exponent -1. In the periodic box of side L the same argument gives the lattice
sum u(t) = (p0 / (rho L^2)) sum_{k != 0} (1 - k_x^2/k^2) exp(-nu k^2 t), which
bends away from 1/t as t approaches L^2/(4 pi^2 nu) (the slowest mode).

Parameters as validation.md B2 (nu = 20, c = 100, V0 = 1, dx = 0.2) but L = 60
instead of 30: in the 30-box the periodic images bend the tail (the lattice sum
itself has exponent -1.2 to -1.3 there). The impulse also sends a sound pulse
round the periodic box that passes the disk every L/c = 0.6 and modulates u by
up to +-25 %, so the fit window spans two whole acoustic periods,
t = 0.6 ... 1.8 (= 12 ... 36 a^2/nu). 89 990 particles, 6756 steps, ~2 min on 2
ranks. Checks: the exponent of a power-law fit of u(t) over the window within
10 % of -1 (validation.md); the time integral of u over the window within 5 %
of the lattice sum's with the disk's form factor (below; no free parameter;
the lattice sum's own exponent over the window, about -1.08, is printed).

The disk's size (session 21): set moving at V0 in fluid at rest, the disk
(mass M = m_f = pi a^2 rho) carries p0 = M V0, and Stokes' unsteady drag on a
cylinder, m_f s V(s) [1 + 4 K1(x)/(x K0(x))] in Laplace space (x = a
sqrt(s/nu); the 1 is the added mass m_f), gives
V(s) = p0 / (m_f s [2 + 4 K1(x)/(x K0(x))]). Expanded for small s it is
p0/(4 pi eta) [l + l x^2/2 + x^2/4 + ...], l = -ln(x/2) - gamma, whose inverse
is the unbounded tail times 1 - a^2/(2 nu t) + O(t^-2) (disk_response inverts
it numerically: t nu (1 - V/tail) = 0.500 ... 0.504 over the window). As in 3D
(impulse3d, a^2/3 there) the lattice sum takes this first correction as the
form factor exp(-a^2 k^2/2) on every mode (spread), the point impulse started
a^2/(2 nu) earlier: within 0.2 % of the disk's exact unbounded response over
the window (printed).
Measured (session 4 run): exponent -1.003; integral 0.968 of the point-impulse
lattice sum's, 0.994 with the form factor (session 21).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, cell_mass, run, read_rows
from ..report import results_dir, save_png

NAME = "impulse2d"
SUMMARY = "B2 (2D): impulsively started disk, velocity tail ~ t^-1 (10 %) and the periodic-box theory"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.impulse2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
FIT = (0.6, 1.8)        # two acoustic periods L/c at L = 60, c = 100
SPREAD = 0.5            # a^2/2: the disk's form factor exp(-a^2 k^2/2) on every mode


def simulate(work, L=30.0, dx=0.2, nu=20.0, c=100.0, V0=1.0, tend=1.5, nprocs=2, dim=2):
    """Run (a finished run with the same settings is reused) and return t,
    u = V - V_cm and the impulse p0 = M V0 (M the full disk or sphere, rho = 1)"""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.disk" if dim == 2 else "data.sphere")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", str(dim), "--box"] + [str(L)] * dim
                   + ["--dx", str(dx), "--rc", str((4.5 if dim == 2 else 4.0) * dx), "--radius", "1",
                      "--at"] + [str(L / 2)] * dim + ["-o", data], check=True, capture_output=True)
    run(SCRIPT, work, dict(data=data, dim=dim, L=L, dx=dx, nu=nu, c=c, V0=V0, tend=tend), nprocs=nprocs,
        reuse=True)
    mass = math.pi if dim == 2 else 4.0 * math.pi / 3.0
    rows = np.array(read_rows(os.path.join(work, "velocity.dat")))
    p0 = mass * V0
    return rows[:, 0], rows[:, 1] - p0 / cell_mass(data, dx, dim, mass), p0


def lattice_sum(t, p0, L, nu, kmax=200, dim=2, sound=None, spread=0.0):
    """u(t) of a diffusing impulse p0 at its origin in a periodic box (rho = 1):
    the transverse part of each Fourier mode but the mean decays at nu k^2.
    sound = (c, Gamma) adds the longitudinal part, damped sound waves
    cos(c k t) exp(-Gamma k^2 t), Gamma = ((2 - 2/dim) nu + zeta/rho)/2.
    spread (a length squared) weights every mode by exp(-spread k^2): an
    impulse given and sampled over a finite body instead of a point."""
    n = 2 * np.pi * np.arange(-kmax, kmax + 1) / L
    k = np.meshgrid(*([n] * dim), indexing="ij")
    k2 = sum(ki * ki for ki in k)
    keep = k2 > 0
    k2 = k2[keep]
    along = k[0][keep] ** 2 / k2
    out = []
    for tt in np.atleast_1d(t):
        modes = (1.0 - along) * np.exp(-nu * k2 * tt)
        if sound:
            c, gamma = sound
            modes += along * np.cos(c * np.sqrt(k2) * tt) * np.exp(-gamma * k2 * tt)
        out.append(p0 / L ** dim * np.sum(modes * np.exp(-spread * k2)))
    return np.array(out)


def laplace_inverse(transform, t, terms=24):
    """f(t) from its Laplace transform (vectorised in s) by the fixed Talbot
    contour of Abate and Valko (2004), ~1e-10 relative in double precision"""
    theta = np.arange(1, terms) * np.pi / terms
    cot = 1.0 / np.tan(theta)
    sigma = theta + (theta * cot - 1.0) * cot
    out = []
    for tt in np.atleast_1d(t):
        r = 2.0 * terms / (5.0 * tt)
        s = r * theta * (cot + 1j)
        total = 0.5 * transform(np.array([r + 0j]))[0].real * math.exp(r * tt)
        total += np.sum((np.exp(tt * s) * transform(s) * (1.0 + 1j * sigma)).real)
        out.append(total * r / terms)
    return np.array(out)


def bessel_k(order, z, upper=12.0, points=60001):
    """K_order(z) for complex z with Re z > 0 (numpy has no complex Bessel
    functions): the integral of exp(-z cosh u) cosh(order u) over u >= 0"""
    u = np.linspace(0.0, upper, points)
    return np.trapz(np.exp(-np.outer(np.atleast_1d(z), np.cosh(u))) * np.cosh(order * u), u, axis=1)


def disk_response(t, nu):
    """V(t)/V0 of the neutrally buoyant disk (a = 1, rho = 1) started at V0 in
    unbounded incompressible 2D fluid: unsteady Stokes drag with added mass"""
    def transform(s):
        x = np.sqrt(s / nu)
        return 1.0 / (s * (2.0 + 4.0 * bessel_k(1, x) / (x * bessel_k(0, x))))
    return laplace_inverse(transform, t)


def unbounded(t, p0, nu):
    """u(t) of a point impulse p0 in unbounded 2D fluid (rho = 1): p0/(8 pi nu t)"""
    return p0 / (8 * math.pi * nu * t)


def fit_exponent(t, u, lo, hi):
    keep = (t >= lo) & (t <= hi) & (u > 0)
    return np.polyfit(np.log(t[keep]), np.log(u[keep]), 1)[0]


def window_ratio(t, u, expected, lo, hi):
    keep = (t >= lo) & (t <= hi)
    return float(np.trapz(u[keep], t[keep]) / np.trapz(expected[keep], t[keep]))


def quick(work, v):
    """L = 20 up to t = 0.65: the integral of u over two acoustic periods
    (t = 0.2 ... 0.6) against the periodic lattice sum with the disk's form
    factor, 5 % (measured 0.994; 0.904 against the point impulse, which this
    early the disk's size sets apart)."""
    L = 20.0
    t, u, p0 = simulate(work, L=L, tend=0.65)
    late = t >= 0.2
    v.check(NAME + "-quick", window_ratio(t[late], u[late], lattice_sum(t[late], p0, L, 20.0, spread=SPREAD), 0.2, 0.6),
            1.0, 5.0, what="integral of u(t) over t = 0.2 ... 0.6 / periodic-box diffusion theory with the disk's "
                            "form factor (L = 20)")


def full(work, v):
    """The 60-box run (a finished one in work is reused), checks, results"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    L, nu, tend = 60.0, 20.0, 1.9
    t, u, p0 = simulate(work, L=L, nu=nu, tend=tend)
    ref = lattice_sum(t, p0, L, nu, kmax=300, spread=SPREAD)
    point = lattice_sum(t, p0, L, nu, kmax=300)
    slope = fit_exponent(t, u, *FIT)
    v.check(NAME, slope, -1.0, 10.0,
            what=f"exponent of u(t) ~ t^p fitted over t = {FIT[0]} ... {FIT[1]} (2D tail -1)")
    print(f"{NAME}: the periodic-box lattice sum has exponent {fit_exponent(t, ref, *FIT):.3f} over the "
          f"same window (information)", flush=True)
    v.check(NAME, window_ratio(t, u, ref, *FIT), 1.0, 5.0,
            what=f"integral of u(t) over t = {FIT[0]} ... {FIT[1]} / the periodic-box lattice sum's with the "
                 "disk's form factor exp(-a^2 k^2/2)")
    sampled = (t > 0) & (np.arange(len(t)) % 5 == 0)        # the exact response costs ~0.1 s a point
    exact = np.full_like(t, np.nan)
    exact[sampled] = p0 * disk_response(t[sampled], nu) / math.pi
    window = sampled & (t >= FIT[0]) & (t <= FIT[1])
    shifted = unbounded(t[window] + SPREAD / nu, p0, nu)
    print(f"{NAME}: integral over the window / the point-impulse lattice sum's {window_ratio(t, u, point, *FIT):.4f}; "
          "the form factor in unbounded flow, the point tail at t + a^2/(2 nu), against the disk's exact response "
          f"there: at most {100 * np.max(np.abs(shifted / exact[window] - 1)):.2f} % apart (information)", flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "impulse2d.dat"), "w") as f:
        f.write("# time  u = V - V_cm (simulation)  p0/(8 pi rho nu t)  periodic lattice sum (L = 60)"
                "  disk, unbounded  periodic lattice sum with the form factor\n")
        for k in range(0, len(t), 5):
            if t[k] > 0:
                f.write(f"{t[k]:.5g} {u[k]:.6g} {unbounded(t[k], p0, nu):.6g} {point[k]:.6g} "
                        f"{exact[k]:.6g} {ref[k]:.6g}\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    pos = (t > 0) & (u > 0)
    ax.loglog(t[pos], u[pos], "b-", lw=1.2, zorder=5, label="SDPD disk, dx = 0.2, L = 60")
    ax.loglog(t[t > 0], unbounded(t[t > 0], p0, nu), "k:", label="p0/(8 pi rho nu t), unbounded")
    ax.loglog(t[sampled], exact[sampled], "g-.", lw=0.8, label="disk, unbounded (unsteady Stokes)")
    ax.loglog(t[t > 0.02], point[t > 0.02], "k--", lw=0.8, label="point impulse, periodic box")
    ax.loglog(t[t > 0.02], ref[t > 0.02], "k-", label="periodic box, disk form factor")
    ax.axvspan(*FIT, color="0.9", label="fit window (2 acoustic periods)")
    ax.set_xlabel("t")
    ax.set_ylabel("V - V_cm")
    ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "impulse2d.png"))
