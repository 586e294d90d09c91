"""T3, reduced to T = 0: the mobility of a sphere near a no-slip wall.

validation.md's T3 is Brownian: D_par(s)/D0 = 1/lambda_par(s) and
D_perp(s)/D0 = 1/lambda_perp(s), for gaps s > r_c/2. Here the two friction
factors are measured directly, deterministically: the sphere (a = 1, a/dx 5)
is moved at constant velocity (V, -V, 0), along the wall and towards it at
once, from s = S0 to S1, without rotating (in.wall3d), and lambda = F/(6 pi
eta a V) per direction. Stokes flow is linear and the mirror x -> -x forbids
a cross term, so one run gives both. What is reduced: no thermal noise, so
the step from lambda to D is the Einstein relation D = kB T/(6 pi eta a
lambda), which T1 and T2 test on their own (in brownian3d D is within 2 % of
the Einstein value with the drag measured in the same thermal fluid).

References: Brenner's (1961) exact series for lambda_perp and Faxen's series
for lambda_par (validation.md; Faxen's is that of a sphere translating without
rotating, as here, an expansion in a/(a + s) that loses accuracy as the gap
closes). The channel
is closed by a second wall at y = Ly; its effect is added by linear
superposition, lambda = lambda(s) + lambda(s_top) - 1 with s_top = Ly - 2a - s
(the first reflection; +0.16 ... +0.19 normal to the wall, +0.07 ... +0.09
along it), and both columns are printed. The periodic images along the wall
(box 8 a) are not in the reference:
- normal to the wall a force is screened in a slit, but the volume the sphere
  sweeps must pass up through the cell, a mean upflow of V pi a^2/(Lx Lz) =
  0.05 V against the sphere (~+5 %, not added; the images measured below are
  larger than that);
- along the wall the fluid needs a condition far away. Left free, the sphere
  drags a plug flow through the periodic channel (lambda_par 25-30 % low in a
  6^3 box); in.wall3d removes the fluid's mean velocity instead (fix
  momentum: zero net flux, as next to one wall), which puts a backflow in its
  place. Neither is the isolated sphere, so lambda_par is printed and
  plotted, not checked.

Setup: box 8 x 10 x 8, dx 0.2 (h 0.3, r_c 0.9), cubic fluid, eta 10, c 60
(C_SOUND), V 0.5 (Re = V a/nu = 0.05, Ma 0.008), beta_max 10 (squeeze3d's B4 setting),
pb 0, T = 0; ~96 000 particles, ~7900 steps from s = 2.5 to 0.3 (~17 min on
2 ranks). The flow needs ~1 time unit (the channel's viscous time H^2/(pi^2
nu)) to settle after the start, in which the gap closes by 0.5, so the checks
start at s = 1.5.

Checks: lambda_perp within 5 % of Brenner's plus the upper wall at s = 0.45
(r_c/2), 0.6, 0.8, 1.0, 1.5; both factors printed down to 0.3.

Measured (session 16, results/): lambda_perp is 5.7-8.0 % below Brenner's plus
the upper wall over 0.45 <= s <= 1.5 (FAIL at 5 %), and within 1-4 % of
Brenner's single-wall value over the same range (-7 % at 0.3 a). With c = 20
it was 1-6 % lower still, more so the narrower the gap. lambda_par is
1.9-11 % above Faxen's single-wall value from s = 1.5 down to 0.5 and within
3 % below that. The lateral images are not small: the same run in a 6 x 10 x 6 box
(wall_run(W, (6, 10, 6), S0, S1)) gives lambda_perp +10.8 % (s = 1.5), +7.1 %
(1.0), +2.9 % (0.5) above the 8-box's, so the 8-box values hold a positive
image part of that order, and the isolated sphere's friction is further below
the reference than the check says. Settling it needs wider boxes (12 and 16
across, 2.3x and 4x the cost) and a taller one for the upper wall.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, read_fix_ave_time, run
from ..report import results_dir, save_png
from .squeeze3d import at_gap

NAME = "wall3d"
SUMMARY = "T3 at T = 0: a sphere near a wall, friction along and normal to it vs Faxen and Brenner"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.wall3d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
DX, RC = 0.2, 0.9
# sound speed: the lubrication pressure in the gap, ~3 eta V a/s^2, is 0.1-0.2
# rho c^2 at s ~ 0.45 with squeeze3d's c = 20, and the compressed gap fluid
# then carries less force (lambda_perp 4 % lower at s = 0.5, 6 % at 0.35);
# c = 60 costs nothing, as the viscous limit sets the step
C_SOUND = 60.0
S0, S1 = 2.5, 0.3
BOX = (8.0, 10.0, 8.0)
CHECK_GAPS = (0.45, 0.6, 0.8, 1.0, 1.5)
PRINT_GAPS = (2.0, 1.5, 1.2, 1.0, 0.8, 0.6, 0.5, 0.45, 0.4, 0.35, 0.3)
LIMIT = 5.0


def brenner_perp(s, a=1.0):
    """Brenner's (1961) friction factor of a sphere moving normal to a plane
    wall at gap s (validation.md T3)."""
    al = math.acosh(1.0 + s / a)
    total = 0.0
    for n in range(1, 200000):
        num = 2.0 * math.sinh((2 * n + 1) * al) + (2 * n + 1) * math.sinh(2 * al)
        den = 4.0 * math.sinh((n + 0.5) * al) ** 2 - (2 * n + 1) ** 2 * math.sinh(al) ** 2
        term = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1.0)
        total += term
        if abs(term) < 1e-14 * abs(total):
            break
    return 4.0 / 3.0 * math.sinh(al) * total


def faxen_par(s, a=1.0):
    """Faxen's friction factor of a sphere translating along a plane wall at gap s"""
    b = a / (a + s)
    return 1.0 / (1.0 - 9.0 / 16.0 * b + b ** 3 / 8.0 - 45.0 / 256.0 * b ** 4 - b ** 5 / 16.0)


def channel(form, s, Ly):
    """form at gap s from the lower wall plus the first reflection from the upper one"""
    return form(s) + form(Ly - 2.0 - s) - 1.0


def wall_run(work, box, s0, s1, nprocs=2):
    """The sphere moved from gap s0 to s1 (in.wall3d): arrays gap, lambda_par, lambda_perp."""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.wall")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *map(repr, box), "--walls",
                    "--dx", repr(DX), "--rc", repr(RC), "--radius", "1",
                    "--at", repr(0.5 * box[0]), repr(1.0 + s0), repr(0.5 * box[2]), "-o", data],
                   check=True, capture_output=True)
    run(SCRIPT, work, dict(data=data, dx=DX, Ly=box[1], s0=s0, s1=s1, c=C_SOUND), nprocs=nprocs, reuse=True)
    rows = read_fix_ave_time(os.path.join(work, "wall.dat"))
    return rows[:, 1], rows[:, 2], rows[:, 3]


def quick(work, v):
    """Box 6 x 6 x 6, from s = 1.2 a to 0.45 a (~2 min on 2 ranks): the mean
    ratio of lambda_perp to Brenner's plus the upper wall over 0.5 <= s <= 0.8,
    within 15 % (the smaller box's images and the shorter settling; set after
    a first run with c = 20 gave 0.878; with c = 60: 0.913). A regression check:
    the validation is full()."""
    box = (6.0, 6.0, 6.0)
    gaps, _, perp = wall_run(work, box, 1.2, 0.45)
    keep = (gaps >= 0.5) & (gaps <= 0.8)
    ratio = float(np.mean([x / channel(brenner_perp, s, box[1]) for s, x in zip(gaps[keep], perp[keep])]))
    v.check(NAME + "-quick", ratio, 1.0, 15.0,
            what="lambda_perp / Brenner's (+ upper wall), mean over 0.5 <= s/a <= 0.8 (box 6^3)")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    gaps, par, perp = wall_run(os.path.join(work, "run"), BOX, S0, S1)
    Ly = BOX[1]
    for s in PRINT_GAPS:
        row = []
        for values, form, name in ((par, faxen_par, "par"), (perp, brenner_perp, "perp")):
            measured, ref = at_gap(gaps, values, s), channel(form, s, Ly)
            if s in CHECK_GAPS and name == "perp":
                v.check(NAME, measured, ref, LIMIT, fmt=".4g",
                        what=f"lambda_{name} at s = {s} a (reference + upper wall at {Ly - 2 - s:g} a)")
            row.append(f"lambda_{name} {measured:.4g}: single wall {form(s):.4g} ({measured / form(s):.3f}), "
                       f"with the upper wall {ref:.4g} ({measured / ref:.3f})")
        print(f"{NAME} s = {s} a: " + "; ".join(row) + " (information)", flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "wall3d.dat"), "w") as f:
        f.write(f"# sphere near a wall, box {BOX}, dx {DX}; gap/a  lambda_par: measured faxen faxen+upper  "
                "lambda_perp: measured brenner brenner+upper\n")
        for k in range(0, len(gaps), 5):
            s = gaps[k]
            f.write(f"{s:.5g} {par[k]:.5g} {faxen_par(s):.5g} {channel(faxen_par, s, Ly):.5g} "
                    f"{perp[k]:.5g} {brenner_perp(s):.5g} {channel(brenner_perp, s, Ly):.5g}\n")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    s_th = np.linspace(S1, S0, 200)
    for ax, values, form, name in ((axes[0], par, faxen_par, "parallel, Faxen"),
                                   (axes[1], perp, brenner_perp, "perpendicular, Brenner")):
        ax.plot(s_th, [1 / form(s) for s in s_th], "k-", label=f"{name}, one wall")
        ax.plot(s_th, [1 / channel(form, s, Ly) for s in s_th], "k--", label="+ upper wall (superposed)")
        ax.plot(gaps, 1 / values, "r-", lw=1, label="SDPD, T = 0 (D/D0 = 1/lambda)")
        ax.axvline(RC / 2, color="grey", lw=0.8)
        if values is perp:                      # the checked range
            ax.axvspan(min(CHECK_GAPS), max(CHECK_GAPS), color="0.93")
        ax.text(RC / 2 * 1.02, 0.05, "r_c/2", color="grey")
        ax.set_xlabel("gap s / a")
        ax.set_ylabel("D / D0 = 1 / lambda")
        ax.set_ylim(0, 1)
        ax.set_title(f"sphere near a wall, {name}", fontsize=9)
        ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "wall3d.png"))
