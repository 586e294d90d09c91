"""B2 (3D): a sphere (radius a = 1) started impulsively at V0 in a periodic fluid
at rest; the long-time tail of its velocity in the centre-of-mass frame,
u(t) = V(t) - V_cm (in.impulse2d with dim 3).

As in 2D (impulse2d), the momentum p0 = M V0 it was given (M the full sphere)
spreads by diffusion once the start-up is over. In unbounded 3D flow
u(t) = (2/3) p0 / (rho (4 pi nu t)^(3/2)) (the transverse two thirds of a
diffusing impulse): exponent -3/2. In the periodic box of side L the lattice sum
impulse2d.lattice_sum(dim=3) replaces it; for t << L^2/nu it differs from the
unbounded tail by the mean it lacks, (2/3) p0/(rho L^3), and by images of order
exp(-L^2/(4 nu t)). The longitudinal third leaves as sound, which comes round
the box every L/c and modulates u by +-15 % here; the same lattice sum with
sound=(c, Gamma) has it, damped sound waves with Gamma = ((4/3) nu + zeta)/2 =
1.5 nu, zeta = (1 + 2/D) eta the bulk viscosity of the central viscous form B
(its stress is eta [grad v + grad v^T + (div v) 1]). The full theory is thus the
compressible linear response of the box, with no free parameter.

Parameters: validation.md B2 scaled down to what 3D costs here: nu = 1 (a^2/nu
= 1), L = 20 a, 84 fluid particles per side (a/dx = 4.2, the coarsest the
builder takes: the boundary layer, r_c = 4 dx thick, must fit inside the
sphere; 592 704 sites), c = 5 (nu/(a c) = 0.2 as B2's 2D nu = 20, c = 100;
the time step is at the viscous limit), V0 = 0.05 (Re 0.05, Ma 0.01). The fit
window is t = 6 ... 14 a^2/nu (two acoustic periods), where the transverse
lattice sum is 0.92 ... 0.71 of the unbounded tail and itself has the exponent
-1.80. 2390 steps, 43 min on 1 rank.
The sphere's own response: set moving at V0 in fluid at rest, the sphere
(mass M = m_f, the fluid it displaces) carries the impulse p0 = M V0. In
unbounded incompressible flow Stokes' unsteady drag on it is, in Laplace space,
6 pi eta a (1 + a sqrt(s/nu) + a^2 s/(9 nu)) V(s) (the Basset memory force and,
as the last term, the added mass m_f/2), hence
V(s) = p0 / ((M + m_f/2) s + 6 pi eta a (1 + a sqrt(s/nu))). Its inverse
(sphere_response, numerically by Talbot's contour) tends to the point-impulse
tail above as 1 - a^2/(2 nu t) + O(t^-2): the sphere reaches that tail only
slowly, 8 % below it at t = 6 and 3.6 % at t = 14.
In the box this first correction is put on every Fourier mode of the lattice
sum as the form factor exp(-a^2 k^2/3) (spread): a finite body takes up and
gives off the impulse over its size (a Faxen-type k^2 term). For the diffusive
modes it is the point impulse started a^2/(3 nu) earlier, whose unbounded tail
has exactly the sphere's 1 - a^2/(2 nu t); over the window it is within 0.4 % of
the sphere's exact response (printed). No free parameter: a^2/3 is fixed by
the t^-5/2 term of V(s) (the disk of impulse2d has a^2/2).
Checks: the exponent of the measured tail with the box's share removed,
u(t) - [point-impulse theory - unbounded tail](t), fitted over the window,
within 10 % of -3/2 (validation.md; the sphere's exact unbounded response has
-1.444 there, its local exponent reaching -3/2 only as t grows); the time
integral of u over the window within 5 % of the periodic theory's with the
form factor; printed: the integral against the point-impulse theory.
Measured (session 15 run): exponent -1.441 (3.9 %); integral 0.949 of the
point-impulse theory's (5.07 %, the FAIL of sessions 15-20) and 1.0155 with the
form factor (session 21, the same run). The shortfall against the point
impulse was the sphere's size: t (1 - u/theory) was 0.43 ... 0.45 at t = 4 and 8,
against 1/2 for the sphere. The sound term removes the +-15 % modulation.
"""
import math
import os

import numpy as np

from ..report import results_dir, save_png
from .impulse2d import fit_exponent, laplace_inverse, lattice_sum, simulate, window_ratio

NAME = "impulse3d"
SUMMARY = "B2 (3D): impulsively started sphere, velocity tail ~ t^-3/2 (10 %) and the periodic-box theory"
NU, C_SOUND, V0 = 1.0, 5.0, 0.05
SOUND_DAMPING = 0.5 * (4.0 / 3.0 + 5.0 / 3.0) * NU     # Gamma, form B's bulk viscosity
L, PER_SIDE, TEND = 20.0, 84, 15.0
FIT = (6.0, 14.0)       # two acoustic periods L/c
SPREAD = 1.0 / 3.0      # a^2/3: the sphere's form factor exp(-a^2 k^2/3) on every mode


def unbounded(t, p0, nu=NU):
    return (2.0 / 3.0) * p0 / (4.0 * math.pi * nu * t) ** 1.5


def sphere_response(t, nu=NU):
    """V(t)/V0 of the neutrally buoyant sphere (a = 1, rho = 1) started at V0 in
    unbounded incompressible fluid: unsteady Stokes drag with added mass
    (V(t) itself: V - V_cm = V in unbounded flow)"""
    mass = 4.0 * math.pi / 3.0
    return laplace_inverse(lambda s: mass / (1.5 * mass * s + 6.0 * math.pi * nu * (1.0 + np.sqrt(s / nu))), t)


def theory(t, p0, box, spread=SPREAD):
    """The periodic box's linear response with sound; spread=0: a point impulse"""
    return lattice_sum(t, p0, box, NU, kmax=int(box), dim=3, sound=(C_SOUND, SOUND_DAMPING), spread=spread)


def run_case(work, L, per_side, tend, nprocs=2):
    t, u, p0 = simulate(work, L=L, dx=L / per_side, nu=NU, c=C_SOUND, V0=V0, tend=tend, nprocs=nprocs, dim=3)
    return t, u / V0, p0 / V0          # per unit V0: linear response


def quick(work, v):
    """L = 9 (a/dx 4.2) up to t = 5.4 (~2 min on 2 ranks): the integral of u
    over one acoustic period (t = 3.6 ... 5.4) against the periodic theory, 10 %
    (a regression check of the 3D set-up; measured 1.050, and 0.862 against the
    point-impulse theory: this early the sphere's size matters most)."""
    box = 9.0
    t, u, p0 = run_case(os.path.join(work, "quick"), box, 38, 5.4)
    lo, hi = 3.6, 5.4
    late = t >= lo
    v.check(NAME + "-quick", window_ratio(t[late], u[late], theory(t[late], p0, box), lo, hi), 1.0, 10.0,
            what=f"integral of u(t) over t = {lo} ... {hi} / periodic-box theory with sound, sphere form factor "
                 f"(L = {box:g})")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, u, p0 = run_case(os.path.join(work, "full"), L, PER_SIDE, TEND)
    late = t > 0.5
    R, S, S_T, V = (np.zeros_like(t) for _ in range(4))
    R[late] = theory(t[late], p0, L)
    S[late] = theory(t[late], p0, L, spread=0.0)
    S_T[late] = lattice_sum(t[late], p0, L, NU, kmax=int(L), dim=3)
    V[late] = sphere_response(t[late])
    U = np.where(late, unbounded(np.maximum(t, 1e-9), p0), 0.0)
    corrected = u - (S - U)
    v.check(NAME, fit_exponent(t, corrected, *FIT), -1.5, 10.0,
            what=f"exponent of u(t) - [point-impulse periodic theory with sound - unbounded tail](t) ~ t^p fitted "
                 f"over t = {FIT[0]:g} ... {FIT[1]:g} (3D tail -3/2)")
    print(f"{NAME}: exponent of u(t) itself {fit_exponent(t, u, *FIT):.3f}, of the periodic theory "
          f"{fit_exponent(t, R, *FIT):.3f} (point impulse {fit_exponent(t, S, *FIT):.3f}, without sound "
          f"{fit_exponent(t, S_T, *FIT):.3f}), of the sphere's unbounded response {fit_exponent(t, V, *FIT):.3f} "
          "over the same window (information)", flush=True)
    v.check(NAME, window_ratio(t, u, R, *FIT), 1.0, 5.0,
            what=f"integral of u(t) over t = {FIT[0]:g} ... {FIT[1]:g} / the periodic theory's (with sound and "
                 f"the sphere's form factor exp(-a^2 k^2/3))")
    keep = (t >= FIT[0]) & (t <= FIT[1])
    shifted = unbounded(t[keep] + SPREAD / NU, p0)
    print(f"{NAME}: integral over the window / the point-impulse theory's {window_ratio(t, u, S, *FIT):.4f}; "
          "the form factor in unbounded flow, the point tail at t + a^2/(3 nu), against the sphere's exact "
          f"response there: at most {100 * np.max(np.abs(shifted / V[keep] - 1)):.2f} % apart (information)",
          flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "impulse3d.dat"), "w") as f:
        f.write(f"# L {L:g} a/dx {PER_SIDE / L:g} nu {NU:g} c {C_SOUND:g}; per unit V0\n"
                "# time  u = V - V_cm (simulation)  (2/3) p0/(rho (4 pi nu t)^1.5)  periodic theory with sound"
                "  without  sphere, unbounded  periodic theory with sound and form factor\n")
        for k in range(0, len(t), 5):
            if late[k]:
                f.write(f"{t[k]:.5g} {u[k]:.6g} {U[k]:.6g} {S[k]:.6g} {S_T[k]:.6g} {V[k]:.6g} {R[k]:.6g}\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    pos = late & (u > 0)
    ax.loglog(t[pos], u[pos], "b-", lw=1.2, zorder=5, label=f"SDPD sphere, a/dx = {PER_SIDE / L:g}, L = {L:g}")
    ax.loglog(t[late], U[late], "k:", label="(2/3) p0/(rho (4 pi nu t)^1.5), unbounded")
    ax.loglog(t[late], V[late], "g-.", lw=0.8, label="sphere, unbounded (unsteady Stokes)")
    ax.loglog(t[late], S[late], "k--", lw=0.8, label="periodic box, point impulse, diffusion and sound")
    ax.loglog(t[late], R[late], "k-", label="periodic box, sphere form factor")
    pos = late & (corrected > 0)
    ax.loglog(t[pos], corrected[pos], "r-", lw=0.8, label="u - (periodic - unbounded)")
    ax.axvspan(*FIT, color="0.9", label="fit window")
    ax.set_xlabel("t nu / a^2")
    ax.set_ylabel("(V - V_cm) / V0")
    ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "impulse3d.png"))
