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
closes, so lambda_par is checked from s = 0.6 a). Both are for one wall and
fluid at rest far away. The simulated sphere is in a channel closed by a
second wall at y = Ly and periodic along x and z (period L), and in.wall3d
holds the fluid's mean velocity at zero (fix momentum: without it the sphere
drags a plug flow through the periodic channel, lambda_par 25-30 % low in a
6^3 box). The reference adds, to the exact single-wall value, the upper wall,
the periodic images and the zero-flux condition at the level of the first
reflection, treating the sphere as a point force in the periodic slit
(slit_stokes.py, a lattice sum of the exact per-wavevector Stokes solutions
between the walls):
- normal to the walls the upper wall is screened by the lower one: it adds
  only +0.01 ... +0.02 to lambda_perp here, not the +0.16 ... +0.19 of adding
  its own Brenner term (linear superposition, printed as information). The
  images, on the other hand, are large in small boxes: +0.6 % (L 12), +6 %
  (L 8), +20 % (L 6) at s = 1.5 a, decaying exponentially once L exceeds Ly;
- along the walls the images and the backflow of the zero flux raise
  lambda_par by ~17 % at s = 1.5 a in the 8-box, and the far field is
  algebraic (Hele-Shaw), so no affordable box is free of it.
The point-force step carries the first reflection's error, O(a/d)^3 relative
to a correction that is itself small at the distance d of the upper wall and
the images.

Checks: lambda_perp within 5 % of the box reference at s = 0.45 (r_c/2), 0.6,
0.8, 1.0, 1.5 and lambda_par at 0.6, 0.8, 1.0, 1.5, in the widest box (12 x
10 x 12, where the corrections are smallest); and the images themselves:
three more widths (6, 7, 8), and the measured ratio lambda_perp(L 6) /
lambda_perp(L 12) at s = 1.0 and 1.5 against the reference's, within 3 %.

Setup: boxes L x 10 x L, dx 0.2 (h 0.3, r_c 0.9), cubic fluid, eta 10, c 60
(C_SOUND), V 0.5 (Re = V a/nu = 0.05, Ma 0.008), beta_max 10 (squeeze3d's B4 setting),
pb 0, T = 0; ~7900 steps from s = 2.5 to 0.3; 216 000 particles at L 12 (75
min on one core; L 6, 7, 8: 17, 24, 31 min). The flow needs ~1 time unit (the
channel's viscous time H^2/(pi^2 nu)) to settle after the start, in which the
gap closes by 0.5, so the checks start at s = 1.5.

Measured (session 17, results/): in the 12-wide box lambda_perp is 2.6-2.8 %
below the reference over 0.6 <= s/a <= 1.5 and 4.3 % at 0.45, lambda_par
3.7-4.9 % below over 0.6-1.5 (all PASS at 5 %); the drag of the same sphere in
a periodic array (drag3d) is 1-2 % low. measured/reference rises slowly with
the width (lambda_perp at s = 1.5: 0.949, 0.964, 0.969, 0.974 for L = 6, 7, 8,
12), so the point-force images are a little too strong in the narrow boxes;
the image ratio L 6/L 12 is 2.5-2.9 % below the reference's (PASS at 3 %).
Resolution: a/dx = 6 instead of 5 (6-box, from s = 1.7 a) raises lambda_perp by
~1 % and lambda_par by ~0.7 % at s = 0.7-1.0 a.
Session 16 compared the 8-box with linear superposition and found 6-8 % low:
that was mostly the reference (the upper wall overstated, the images left out).

Why not with noise (estimate, session 33): in the smallest box here (6 x 10 x
6, ~45 000 particles) a thermal run at 15 v_th takes 4500 steps per time unit,
~730 s on one core at the measured 3.6 us per particle-step. The short-time D
at one gap from the MSD at a lag of 0.2 (10 velocity relaxation times; the
sphere moves 0.05 a, well inside the gap) has a relative standard error of
about sqrt(2 lag/(3 T)) (Qian, Sheetz & Elson 1991), so 3 % normal to the wall
needs T ~ 150 time units: ~30 h per gap (with the sphere held near it by a
soft trap), over 100 h for the checked gaps, against the ~2 h of this case.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, read_fix_ave_time, run
from ..report import results_dir, save_png
from .. import slit_stokes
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
SETTLED = 2.0          # the flow has settled from the start by this gap
# the checks are made in the widest box, where the point-force corrections are
# smallest (normal to the wall +0.3 % at s = a); WIDTHS are the other runs
BOX = (12.0, 10.0, 12.0)
CHECK_GAPS = dict(perp=(0.45, 0.6, 0.8, 1.0, 1.5), par=(0.6, 0.8, 1.0, 1.5))
# the images: more widths, and lambda(narrowest)/lambda(widest) against the reference's
WIDTHS = (6.0, 7.0, 8.0)
IMAGE_GAPS, IMAGE_LIMIT = (1.0, 1.5), 3.0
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
    """form at gap s from the lower wall plus the upper wall's own term, by
    linear superposition (information only: the lower wall screens the upper
    one, see slit_stokes)"""
    return form(s) + form(Ly - 2.0 - s) - 1.0


SINGLE_WALL = dict(perp=brenner_perp, par=faxen_par)


def channel_box(L):
    """the simulated channel of width L: L x Ly x L"""
    return (L, BOX[1], L)


def reference(s, box, direction):
    """lambda at gap s in the periodic channel box (Lx = Lz): the single-wall
    value plus the upper wall, the images and the zero flux (slit_stokes)"""
    return slit_stokes.lambda_box(SINGLE_WALL[direction](s), s, box[1], box[0], direction)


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
    """Box 6 x 6 x 6, from s = 1.2 a to 0.45 a (~4 min on 2 ranks in CI): the mean
    ratio of lambda_perp to the box's reference over 0.5 <= s <= 0.8, within
    10 % (the shorter settling, and the point-force corrections are rougher
    in this box: upper wall and images 3-4 a away; measured 0.924 with
    c = 60, limit set after that run). A regression check: the validation is
    full()."""
    box = (6.0, 6.0, 6.0)
    gaps, _, perp = wall_run(work, box, 1.2, 0.45)
    keep = (gaps >= 0.5) & (gaps <= 0.8)
    ratio = float(np.mean([x / reference(s, box, "perp") for s, x in zip(gaps[keep], perp[keep])]))
    v.check(NAME + "-quick", ratio, 1.0, 10.0,
            what="lambda_perp / the box's reference, mean over 0.5 <= s/a <= 0.8 (box 6^3)")


def check_main_box(v, gaps, lam):
    """The checks in BOX at CHECK_GAPS, and every PRINT_GAPS point with the
    single-wall and superposition ratios as information."""
    Ly = BOX[1]
    for s in PRINT_GAPS:
        row = []
        for direction in ("par", "perp"):
            form, measured = SINGLE_WALL[direction], at_gap(gaps, lam[direction], s)
            ref = reference(s, BOX, direction)
            if s in CHECK_GAPS[direction]:
                v.check(NAME, measured, ref, LIMIT, fmt=".4g",
                        what=f"lambda_{direction} at s = {s} a vs {form.__name__} + upper wall + images "
                             f"(box {BOX[0]:g} x {Ly:g} x {BOX[2]:g}, point force)")
            row.append(f"lambda_{direction} {measured:.4g}: box reference {ref:.4g} ({measured / ref:.3f}), "
                       f"single wall {form(s):.4g} ({measured / form(s):.3f}), "
                       f"+ upper wall superposed {channel(form, s, Ly):.4g} ({measured / channel(form, s, Ly):.3f})")
        print(f"{NAME} s = {s} a: " + "; ".join(row) + " (information)", flush=True)


def check_images(v, runs):
    """Measured over reference per width (information), and the images'
    size: lambda_perp in the narrowest box over the widest, measured vs reference."""
    for L in sorted(runs):
        gaps, lam = runs[L]
        parts = [f"{d} {at_gap(gaps, lam[d], s) / reference(s, channel_box(L), d):.3f}"
                 for s in (1.5, 1.0, 0.8, 0.6) for d in ("perp", "par")]
        print(f"{NAME} box {L:g}: measured / reference at s = 1.5, 1.0, 0.8, 0.6: " + ", ".join(parts) +
              " (information)", flush=True)
    narrow, wide = min(runs), max(runs)
    (g_n, lam_n), (g_w, lam_w) = runs[narrow], runs[wide]
    for s in IMAGE_GAPS:
        measured = at_gap(g_n, lam_n["perp"], s) / at_gap(g_w, lam_w["perp"], s)
        ref = reference(s, channel_box(narrow), "perp") / reference(s, channel_box(wide), "perp")
        v.check(NAME, measured, ref, IMAGE_LIMIT, fmt=".4f",
                what=f"images: lambda_perp(L {narrow:g}) / lambda_perp(L {wide:g}) at s = {s} a vs the point-force "
                     "reference's")


def full(work, v):
    """The four widths (6, 7, 8, 12: 17, 24, 31 and 75 min on one core, about
    half that on two ranks); checks as the module's doc says; results/ gets
    wall3d.dat and wall3d.png."""
    runs = {}
    for L in sorted((BOX[0],) + WIDTHS):
        gaps, par, perp = wall_run(os.path.join(work, f"box{L:g}"), channel_box(L), S0, S1)
        runs[L] = (gaps, dict(par=par, perp=perp))
    check_main_box(v, *runs[BOX[0]])
    check_images(v, runs)
    write_results(runs)


def write_results(runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    gaps, lam = runs[BOX[0]]
    Ly = BOX[1]
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "wall3d.dat"), "w") as f:
        f.write(f"# sphere near a wall, box {BOX}, dx {DX}; gap/a, then for lambda_par and lambda_perp: measured, "
                "single wall (Faxen, Brenner), box reference (+ upper wall + images, point force)\n")
        for k in range(0, len(gaps), 5):
            s = gaps[k]
            cols = [f"{lam[d][k]:.5g} {SINGLE_WALL[d](s):.5g} {reference(s, BOX, d):.5g}" for d in ("par", "perp")]
            f.write(f"{s:.5g} " + " ".join(cols) + "\n")
    fig, axes = plt.subplots(1, 3, figsize=(17, 4.6))
    s_th = np.linspace(S1, S0, 80)
    for ax, d, name in ((axes[0], "par", "parallel, Faxen"), (axes[1], "perp", "perpendicular, Brenner")):
        form = SINGLE_WALL[d]
        ax.plot(s_th, [1 / form(s) for s in s_th], "k-", label=f"{name}, one wall")
        ax.plot(s_th, [1 / reference(s, BOX, d) for s in s_th], "k--",
                label=f"+ upper wall + images, box {BOX[0]:g} (point force)")
        ax.plot(s_th, [1 / channel(form, s, Ly) for s in s_th], "k:", lw=0.8, label="+ upper wall superposed")
        ax.plot(gaps, 1 / lam[d], "r-", lw=1, label="SDPD, T = 0 (D/D0 = 1/lambda)")
        ax.axvspan(min(CHECK_GAPS[d]), max(CHECK_GAPS[d]), color="0.93")
        ax.axvline(RC / 2, color="grey", lw=0.8)
        ax.text(RC / 2 * 1.02, 0.05, "r_c/2", color="grey")
        ax.set_xlabel("gap s / a")
        ax.set_ylabel("D / D0 = 1 / lambda")
        ax.set_ylim(0, 1)
        ax.set_title(f"sphere near a wall, {name}", fontsize=9)
        ax.legend(fontsize=8)
    ax = axes[2]
    for L, colour in zip(sorted(runs), ("C0", "C1", "C2", "C3", "C4")):
        g, lm = runs[L]
        pick = np.flatnonzero(g <= SETTLED)[::10]      # after the start's transient
        for d, style in (("perp", "-"), ("par", "--")):
            ratio = [lm[d][k] / reference(g[k], channel_box(L), d) for k in pick]
            ax.plot(g[pick], ratio, style, color=colour, label=f"L {L:g}, {d}")
    ax.axhspan(1 - LIMIT / 100, 1 + LIMIT / 100, color="0.93")
    ax.set_ylim(0.85, 1.1)
    ax.axvline(RC / 2, color="grey", lw=0.8)
    ax.set_xlabel("gap s / a")
    ax.set_ylabel("lambda measured / box reference")
    ax.set_title(f"every width L x {Ly:g} x L against its own reference", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    save_png(fig, os.path.join(out_dir, "wall3d.png"))
