"""B4's shear half in 2D: two disks sliding past each other, SPH alone against
the exact Stokes force on two non-rotating disks sliding past each other.

fix lubricate/split corrects only the squeeze by default (method.md section 3:
"shear and rotation are left to SPH (their divergence is logarithmic ...)"),
and with tangential yes (2D) also the sliding and pumping modes. The first holds
in 3D (slide3d: SPH alone within 3.3 % of Jeffrey & Onishi down to r_c/4). In
2D the sliding resistance of two cylinders diverges faster, as
2 pi eta W (a/s)^(1/2) (the gap's Couette stress; stokes2d.slide_force, which
tends to it, ratio 0.53 at s = 0.01 a), and the torque with it (-a F near
contact). This case measures how far down SPH alone carries both.

in.slide2d, with squeeze2d's fluid (a = 1, eta 10, c 20, the pair's default
beta_max 1.5, h = 1.5 dx, r_c = 3 h): the disks move at +-W (Re = 2 rho W a /
eta = 0.1) across their line of centres, not rotating, from an offset OFFSET
a apart across it; the force and the torque on each when they pass (offset 0,
interpolated) are the sliding resistance at that gap. Reference: the exact
unbounded Stokes force and torque (stokes2d.opposed_pair, multipoles with
Stokeslets and rotlets, no-slip error below 1e-9). Periodic images: every
gap at dx 0.2 in the 40 x 28 box (and, for the images, the 20 x 14 box of
squeeze2d, where they lower the force by 7 % at s = 2 a); dx 0.1 in the 20 x
14 box only (~5 min a gap), read beside the dx 0.2 pair of boxes.

Checks (validation.md B4, "SPH alone follows theory down to ... r_c/4
(shear)"): the sliding force of SPH alone at dx 0.2 in the wide box within
5 % of the exact one at s = 2 a ... r_c/4; with fix lubricate/split
tangential yes (its default sc_tangential 0.8 s_c) the same within 5 % at
r_c/4, 0.1 a and 0.05 a at dx 0.2 (where 0.8 was chosen) and at 0.1 a at
dx 0.1 (small box; not fitted). Printed: the torque, the small box, dx 0.1.
Cost: ~25 min on one core (dx 0.1 ~5 min a gap, the rest 0.5-2 min).

Measured with tangential yes (results/): shifted at s_c (session 38) the
corrected force at dx 0.2 was 1.011, 1.046, 1.086, 1.073 of the exact one at
0.3 a, r_c/4, 0.1 a, 0.05 a (dx 0.1 at 0.1 a: 1.072): SPH alone still gains
1.5-2 eta W between s_c and 0.1 a, which the shift at s_c counts again (the
best cutoff per gap was 0.43, 0.38, 0.30, 0.29 a). With sc_tangential 0.8 s_c
(session 39): 0.937, 0.981, 1.039, 1.039, the torque 0.821, 0.916, 1.026,
1.032; dx 0.1 at 0.1 a 1.005 and 0.999.

Measured (session 32, results/; 2 PASS / 3 FAIL): SPH alone at dx 0.2 is
within 5 % of the exact sliding force at s = 2 and 1 a (+0.2 %, -3.8 %), then
falls behind its (a/s)^1/2 growth: -8 % at 0.5 a, -13 % at 0.3 a, -18.5 % at
r_c/4, -36 % at 0.1 a, -51 % at 0.05 a (below ~0.1 a it hardly grows: the gap
holds no fluid particle). dx 0.1: -3 % at 2 a, -9 % at 0.225 a, -21 % at
0.1 a, so it converges. The torque is 24 % low already at 1-2 a (dx 0.1:
17 %), 37 % at r_c/4 and 56 % at 0.1 a; the held disk's torque in uniform
shear is within 2.5 % (torque2d), so this is the neighbour's non-uniform flow.
Unsteadiness: the pass at s = 1 a from an offset of 1 a instead of 2 (the
quick form) gives +2.4 %, at 0.5 a from 4 a instead of 2 -4 % (wide box);
at 2 a, Re 0.01 instead of 0.1 changes the force by -1.1 % and the torque by
+2.4 % (small box). The 20 x 14 box lowers the force by 5.5 % (2 a) to 1.6 %
(0.05 a).

The no-slip cap (CAP_GAPS, information): with beta_max 10 (drag2d's and
torque2d's) instead of the pair's default 1.5, SPH alone in the small box
carries 0.976, 0.969 and 0.988 of the force at 2, 0.5 a and r_c/4 (1.5:
0.947, 0.893, 0.800) and 0.86-0.98 of the torque (1.5: 0.63-0.75); at 0.1 a
0.77 and 0.64. So most of the deficit down to r_c/4 is the cap: a fluid
particle near the surface sees the boundary particles at depth d_b moving at
most 1.5 times its own slip, short of d_b/d_f + 1, and the shear stress
through the layer drops. The checks keep the default (two_disks and
squeeze2d run with it; squeeze2d found 1.5 the better cap for the squeeze
correction).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png, write_table
from .. import stokes2d
from .slide3d import crossing

NAME = "slide2d"
SUMMARY = "two disks sliding past each other: SPH alone vs the exact 2D Stokes force and torque"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.slide2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
OFFSET = 2.0
SMALL_BOX, WIDE_BOX = (20.0, 14.0), (40.0, 28.0)
GAPS = (2.0, 1.0, 0.5, 0.3, 0.225, 0.1, 0.05)     # 0.225 = r_c/4 at dx 0.2
FINE_GAPS = (2.0, 0.225, 0.1)                      # dx 0.1, small box
CAP_GAPS, CAP = (2.0, 0.5, 0.225, 0.1), 10.0       # the no-slip cap beta_max of drag2d/torque2d, small box
CHECK_DOWN_TO = 0.225


def rc(dx):
    return 4.5 * dx


# fix lubricate/split tangential yes: the gaps below s_c = r_c/2 (0.45 a at
# dx 0.2, 0.225 a at dx 0.1), wide box at dx 0.2 and small box at dx 0.1; its
# checks over r_c/4 ... 0.05 a, 5 % as squeeze2d's corrected squeeze. The
# default sc_tangential 0.8 s_c was chosen from the dx 0.2 runs of session 38
# (shifted at s_c); the dx 0.1 check below r_c/4 is the one it was not fitted to
CORRECTED_GAPS = tuple(s for s in GAPS if s < rc(0.2) / 2)
CORRECTED_FINE_GAPS = tuple(s for s in FINE_GAPS if s < rc(0.1) / 2)
FINE_CHECK_GAPS = tuple(s for s in CORRECTED_FINE_GAPS if s < rc(0.1) / 4)


def slide_run(work, box, s, dx=0.2, offset=OFFSET, nprocs=1, Re=0.1, beta_max=1.5, tangential=False):
    """One pass at gap s (a finished run is reused): (F/(eta W), torque on
    disk 1/(eta W a)) when the disks pass each other; tangential: with fix
    lubricate/split tangential yes"""
    wd = os.path.join(work, f"{box[0]:g}x{box[1]:g}_dx{dx:g}_s{s:g}_o{offset:g}" + (f"_Re{Re:g}" if Re != 0.1 else "")
                      + (f"_beta{beta_max:g}" if beta_max != 1.5 else "") + ("_tangential" if tangential else ""))
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.slide")
    x0, y0 = 0.5 * box[0] - 1.0 - 0.5 * s, 0.5 * box[1]
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", *map(str, box), "--dx", str(dx),
                    "--rc", f"{rc(dx):.10g}", "--radius", "1", "-o", data,
                    "--at", str(x0), str(y0 - 0.5 * offset), "--at", str(box[0] - x0), str(y0 + 0.5 * offset)],
                   check=True, capture_output=True)
    settings = dict(data=data, dx=dx, offset=offset, Re=Re, beta_max=beta_max)
    if tangential:
        settings["tangential"] = "yes"
    run(SCRIPT, wd, settings, nprocs=nprocs, reuse=True)
    rows = read_fix_ave_time(os.path.join(wd, "slide.dat"))
    offsets, gaps, lam, torque = rows[:, 1], rows[:, 2], rows[:, 4], rows[:, 5]
    at_crossing = crossing(offsets, gaps, s, NAME)
    return at_crossing(lam), at_crossing(torque)


def quick(work, v):
    """One pass at s = 1 a in the wide box at dx 0.2 from an offset of 1 a
    (~1 min), against the exact force, 5 %."""
    lam, _ = slide_run(work, WIDE_BOX, 1.0, offset=1.0)
    v.check(NAME + "-quick", lam, stokes2d.slide_force(1.0)[0], 5.0,
            what="sliding force/(eta W) at s = 1 a, SPH alone, dx 0.2, box 40x28, vs exact 2D Stokes")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    exact = {s: stokes2d.slide_force(s)[:2] for s in GAPS}
    wide = {s: slide_run(work, WIDE_BOX, s) for s in GAPS}
    small = {s: slide_run(work, SMALL_BOX, s) for s in GAPS}
    fine = {s: slide_run(work, SMALL_BOX, s, dx=0.1) for s in FINE_GAPS}
    capped = {s: slide_run(work, SMALL_BOX, s, beta_max=CAP) for s in CAP_GAPS}
    corrected = {s: slide_run(work, WIDE_BOX, s, tangential=True) for s in CORRECTED_GAPS}
    corrected_fine = {s: slide_run(work, SMALL_BOX, s, dx=0.1, tangential=True) for s in CORRECTED_FINE_GAPS}
    rows = []
    for s in GAPS:
        (F, T), (lam, tq) = exact[s], wide[s]
        what = "r_c/4" if abs(s - rc(0.2) / 4) < 1e-12 else f"{s:g} a"
        if s >= CHECK_DOWN_TO - 1e-12:
            v.check(NAME, lam, F, 5.0, what=f"sliding force/(eta W) at s = {what}, SPH alone, dx 0.2, box 40x28, "
                    "vs exact 2D Stokes (unbounded)")
        if s in corrected and s <= CHECK_DOWN_TO + 1e-12:
            v.check(NAME, corrected[s][0], F, 5.0, what=f"sliding force/(eta W) at s = {what}, SPH + lubricate/split "
                    "tangential yes (sc_tangential 0.8 s_c, calibrated here), dx 0.2, box 40x28, "
                    "vs exact 2D Stokes (unbounded)")
        if s in FINE_CHECK_GAPS:    # a subset of corrected_fine
            v.check(NAME, corrected_fine[s][0], F, 5.0, what=f"sliding force/(eta W) at s = {what}, SPH + "
                    "lubricate/split tangential yes (sc_tangential 0.8 s_c), dx 0.1, box 20x14, "
                    "vs exact 2D Stokes (unbounded)")
        variants = (("dx 0.1, box 20x14", fine), (f"beta_max {CAP:g}, dx 0.2, box 20x14", capped),
                    ("tangential yes, dx 0.2, box 40x28", corrected),
                    ("tangential yes, dx 0.1, box 20x14", corrected_fine))
        extra = "".join(f"; {label}: force {runs[s][0] / F:.3f}, torque {runs[s][1] / T:.3f}"
                        for label, runs in variants if s in runs)
        print(f"{NAME} s = {s:g} a: exact force {F:.4f}, torque {T:.4f}; SPH alone / exact, dx 0.2: box 40x28 force "
              f"{lam / F:.3f}, torque {tq / T:.3f}; box 20x14 force {small[s][0] / F:.3f}, torque "
              f"{small[s][1] / T:.3f}{extra} (information)", flush=True)
        nan2 = (math.nan,) * 2
        rows.append((s, F, T, lam, tq, small[s][0], small[s][1], *(fine.get(s, nan2)), *(capped.get(s, nan2)),
                     *(corrected.get(s, nan2)), *(corrected_fine.get(s, nan2))))
    out_dir = results_dir(NAME)
    write_table(os.path.join(out_dir, "slide2d.dat"),
                "gap/a  exact: F/(eta W) T/(eta W a)  SPH alone dx 0.2 box 40x28: F T  dx 0.2 box 20x14: F T  "
                "dx 0.1 box 20x14: F T  beta_max 10, dx 0.2, box 20x14: F T  SPH + lubricate/split tangential yes: "
                "dx 0.2 box 40x28: F T  dx 0.1 box 20x14: F T (nan: not run); T the torque on disk 1 "
                "(moving +y, the other at +x)", rows)
    rows = np.array(rows)
    fig, (ax, ratio_ax) = plt.subplots(1, 2, figsize=(13, 4.8))
    s_th = np.geomspace(0.02, 2.0, 40)
    th = np.array([stokes2d.slide_force(s)[:2] for s in s_th])
    ax.loglog(s_th, th[:, 0], "k-", lw=2, label="force, exact 2D Stokes")
    ax.loglog(s_th, -th[:, 1], "k--", lw=1.5, label="-torque, exact")
    ax.loglog(s_th, 2 * math.pi / np.sqrt(s_th), "k:", label="near field 2 pi (a/s)^1/2")
    ax.loglog(rows[:, 0], rows[:, 3], "bo", label="force, SPH alone dx 0.2 (box 40x28)")
    ax.loglog(rows[:, 0], -rows[:, 4], "bs", mfc="none", label="-torque, SPH alone dx 0.2 (box 40x28)")
    ax.loglog(rows[:, 0], rows[:, 7], "r^", label="force, SPH alone dx 0.1 (box 20x14)")
    ax.loglog(rows[:, 0], -rows[:, 8], "rv", mfc="none", label="-torque, SPH alone dx 0.1 (box 20x14)")
    ratio_ax.semilogx(rows[:, 0], rows[:, 3] / rows[:, 1], "bo-", label="force, dx 0.2, box 40x28")
    ratio_ax.semilogx(rows[:, 0], rows[:, 4] / rows[:, 2], "bs--", mfc="none", label="torque, dx 0.2, box 40x28")
    ratio_ax.semilogx(rows[:, 0], rows[:, 5] / rows[:, 1], "co:", mfc="none", label="force, dx 0.2, box 20x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 7] / rows[:, 1], "r^", label="force, dx 0.1, box 20x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 8] / rows[:, 2], "rv", mfc="none", label="torque, dx 0.1, box 20x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 9] / rows[:, 1], "gD", label=f"force, beta_max {CAP:g}, dx 0.2, box 20x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 10] / rows[:, 2], "gd", mfc="none",
                      label=f"torque, beta_max {CAP:g}, dx 0.2, box 20x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 11] / rows[:, 1], "m*-", label="force, tangential yes, dx 0.2, box 40x28")
    ratio_ax.semilogx(rows[:, 0], rows[:, 12] / rows[:, 2], "mx--", label="torque, tangential yes, dx 0.2, box 40x28")
    ratio_ax.semilogx(rows[:, 0], rows[:, 13] / rows[:, 1], "kP", label="force, tangential yes, dx 0.1, box 20x14")
    ax.loglog(rows[:, 0], rows[:, 11], "m*", label="force, SPH + tangential correction, dx 0.2 (box 40x28)")
    ratio_ax.axhspan(0.95, 1.05, color="0.9")
    ratio_ax.axhline(1.0, color="k", lw=0.8)
    for axis in (ax, ratio_ax):
        for dx in (0.2, 0.1):
            axis.axvline(rc(dx) / 4, color="grey", lw=0.8)
        axis.set_xlabel("gap s / a  (grey: r_c/4 at dx 0.1, 0.2)")
        axis.legend(fontsize=7)
    ax.set_ylabel("F / (eta W), -T / (eta W a)")
    ratio_ax.set_ylabel("simulated / exact")
    save_png(fig, os.path.join(out_dir, "slide2d.png"))
