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
Checks: the exponent of the measured tail with the box's share removed,
u(t) - [full theory - unbounded tail](t), fitted over the window, within 10 %
of -3/2 (validation.md); the time integral of u over the window within 5 % of
the full theory's; printed: the exponent of u itself beside the theory's, and
t (1 - u/theory), constant if u misses the leading-order tail by the next
order (a^2/(nu t) relative).
Measured (session 15): exponent -1.441 (3.9 %); integral 0.949 of the theory's
(5.07 %, just beyond the limit): u = theory (1 - b a^2/(nu t)) with b = 0.43 ...
0.48 from t = 4 to 11, the sphere's approach to the point-impulse tail, which
at t = 6 ... 14 still costs 3 ... 8 %. The sound term removes the +-15 %
modulation.
"""
import math
import os

import numpy as np

from ..report import results_dir, save_png
from .impulse2d import fit_exponent, lattice_sum, simulate

NAME = "impulse3d"
SUMMARY = "B2 (3D): impulsively started sphere, velocity tail ~ t^-3/2 (10 %) and the periodic-box theory"
NU, C_SOUND, V0 = 1.0, 5.0, 0.05
SOUND_DAMPING = 0.5 * (4.0 / 3.0 + 5.0 / 3.0) * NU     # Gamma, form B's bulk viscosity
L, PER_SIDE, TEND = 20.0, 84, 15.0
FIT = (6.0, 14.0)       # two acoustic periods L/c


def unbounded(t, p0, nu=NU):
    return (2.0 / 3.0) * p0 / (4.0 * math.pi * nu * t) ** 1.5


def theory(t, p0, box):
    return lattice_sum(t, p0, box, NU, kmax=int(box), dim=3, sound=(C_SOUND, SOUND_DAMPING))


def run_case(work, L, per_side, tend, nprocs=2):
    t, u, p0 = simulate(work, L=L, dx=L / per_side, nu=NU, c=C_SOUND, V0=V0, tend=tend, nprocs=nprocs, dim=3)
    return t, u / V0, p0 / V0          # per unit V0: linear response


def quick(work, v):
    """L = 9 (a/dx 4.2) up to t = 5.4 (~1.5 min on 2 ranks): the integral of u
    over one acoustic period (t = 3.6 ... 5.4) against the periodic theory
    with sound, 15 % (a regression check of the 3D set-up: before t ~ 3 the sphere's
    start-up keeps u below the point-impulse theory; measured 0.862)."""
    box = 9.0
    t, u, p0 = run_case(os.path.join(work, "quick"), box, 38, 5.4)
    lo, hi = 3.6, 5.4
    keep = (t >= lo) & (t <= hi)
    ratio = np.trapz(u[keep], t[keep]) / np.trapz(theory(t[keep], p0, box), t[keep])
    v.check(NAME + "-quick", float(ratio), 1.0, 15.0,
            what=f"integral of u(t) over t = {lo} ... {hi} / periodic-box theory with sound (L = {box:g})")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, u, p0 = run_case(os.path.join(work, "full"), L, PER_SIDE, TEND)
    late = t > 0.5
    S, S_T = np.zeros_like(t), np.zeros_like(t)
    S[late] = theory(t[late], p0, L)
    S_T[late] = lattice_sum(t[late], p0, L, NU, kmax=int(L), dim=3)
    U = np.where(late, unbounded(np.maximum(t, 1e-9), p0), 0.0)
    corrected = u - (S - U)
    keep = (t >= FIT[0]) & (t <= FIT[1])
    v.check(NAME, fit_exponent(t, corrected, *FIT), -1.5, 10.0,
            what=f"exponent of u(t) - [periodic theory with sound - unbounded tail](t) ~ t^p fitted over t = "
                 f"{FIT[0]:g} ... {FIT[1]:g} (3D tail -3/2)")
    print(f"{NAME}: exponent of u(t) itself {fit_exponent(t, u, *FIT):.3f}, of the periodic theory "
          f"{fit_exponent(t, S, *FIT):.3f} (without sound {fit_exponent(t, S_T, *FIT):.3f}) over the same "
          f"window (information)", flush=True)
    ratio = np.trapz(u[keep], t[keep]) / np.trapz(S[keep], t[keep])
    v.check(NAME, float(ratio), 1.0, 5.0,
            what=f"integral of u(t) over t = {FIT[0]:g} ... {FIT[1]:g} / the periodic theory's (with sound)")
    deficit = []
    for centre in (4.0, 8.0, 12.0):
        bin_ = (t > centre - 0.5) & (t < centre + 0.5)
        deficit.append(centre * (1 - np.trapz(u[bin_], t[bin_]) / np.trapz(S[bin_], t[bin_])))
    print(f"{NAME}: t (1 - u/theory) over unit bins at t = 4, 8, 12: "
          + ", ".join(f"{b:.3f}" for b in deficit)
          + " (constant: u approaches the leading-order tail as 1 - b a^2/(nu t), the next order t^-5/2; "
            "information)", flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "impulse3d.dat"), "w") as f:
        f.write(f"# L {L:g} a/dx {PER_SIDE / L:g} nu {NU:g} c {C_SOUND:g}; per unit V0\n"
                "# time  u = V - V_cm (simulation)  (2/3) p0/(rho (4 pi nu t)^1.5)  periodic theory with sound"
                "  without\n")
        for k in range(0, len(t), 5):
            if late[k]:
                f.write(f"{t[k]:.5g} {u[k]:.6g} {U[k]:.6g} {S[k]:.6g} {S_T[k]:.6g}\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    pos = late & (u > 0)
    ax.loglog(t[pos], u[pos], "b-", lw=1, label=f"SDPD sphere, a/dx = {PER_SIDE / L:g}, L = {L:g}")
    ax.loglog(t[late], U[late], "k:", label="(2/3) p0/(rho (4 pi nu t)^1.5), unbounded")
    ax.loglog(t[late], S[late], "k-", label="periodic box, diffusion and sound")
    ax.loglog(t[late], S_T[late], "k--", lw=0.8, label="periodic box, diffusion only")
    pos = late & (corrected > 0)
    ax.loglog(t[pos], corrected[pos], "r-", lw=0.8, label="u - (periodic - unbounded)")
    ax.axvspan(*FIT, color="0.9", label="fit window")
    ax.set_xlabel("t nu / a^2")
    ax.set_ylabel("(V - V_cm) / V0")
    ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "impulse3d.png"))
