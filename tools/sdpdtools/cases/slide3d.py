"""B4, the shear half: two spheres sliding past each other, SPH alone against
Jeffrey & Onishi's exact two-sphere resistance Y^A_11 - Y^A_12.

validation.md B4: "SPH alone follows theory down to s ~ r_c/2 (squeeze) and
r_c/4 (shear)". fix lubricate/split corrects only the squeeze (method.md
section 3), so the tangential force is SPH's alone at every gap.

in.slide3d, with squeeze3d's fluid and resolution (a = 1, dx = 0.2, h = 0.3,
r_c = 0.9, beta_max 10, eta 10, c 20): the spheres move at +-W (Re = 2 rho W a
/ eta = 0.1) across their line of centres, not rotating, starting OFFSET = 1 a
apart across it; the force on each when they pass each other (offset 0,
interpolated), in units of 6 pi eta a W, is the sliding resistance at that
gap, Y^A_11 - Y^A_12 (tools/sdpdtools/jeffrey_onishi.py: JO's twin-multipole
series; near contact (1/3) ln(a/s) + 1.272). The crossing comes one time unit
after the start, ten times the box's viscous settling time. One run per gap.

Periodic images: every gap is run in squeeze3d's 10 x 7 x 7 box; two gaps also
in the box doubled in every direction (20 x 14 x 14, 490 000 particles), which
gives the unbounded value there (periodic_stokes: for opposite forces across
the line of centres the images are 3.5 (s = 2 a) to 6.5 (0.2 a) times weaker in
the wide box, and lower the force). At the other gaps the small box's images,
additive in 1/lambda, are the point-force estimate (periodic_stokes.
image_coefficient) scaled to the measured ones, interpolated between the two
wide gaps.

Checks: SPH alone, unbounded, within 5 % of Y^A_11 - Y^A_12 at s = 2, 1, 0.6,
0.45, 0.35, 0.3, 0.25 a and r_c/4 = 0.225 a. Printed: the small box alone, the
images, the force along the line of centres near the crossing (zero in
Stokes flow by symmetry), and at s = 0.45 a the change when the crossing comes
after two time units instead of one (the flow has settled if it is small).
Cost: ~3 min per gap in the small box and ~20 min per gap in the wide one, at
2 ranks (65 min in all).

Measured (session 22, results/; 8 of 8 PASS): SPH alone, unbounded, is 0.7 %
below Jeffrey & Onishi at s = 1-2 a, 2.0-2.6 % below for 0.3-0.6 a and 3.3 %
at 0.25 a and r_c/4: the tangential force follows theory down to r_c/4, as
validation.md says (the squeeze force of SPH alone is 13 % low there,
squeeze3d). The small box's images are -3.6 % (0.25 a) to -5.9 % (1 a), 1.04
and 1.54 times the point-force estimate at the two wide gaps (squeeze3d found
1.0-1.5 too). The crossing after two time units instead of one changes the
force by +0.17 % (s = 0.45 a): the flow has settled. The force along the line
of centres near the crossing, zero in Stokes flow, grows from 0.002 (2 a) to
0.05-0.09 (below 0.35 a, up to 5 % of the sliding force), a repulsion. It is
not static: the pair held at rest at 0.3 a (in.slide3d with W = 0, by hand)
feels -0.003 +- 0.003 in the same units. Session 23 traced it
(normal_force_study, results/normal_force.txt: passes at 0.3 a through the
crossing to the mirror of the start): the part of that force even in the
offset, which Stokes flow forbids, is 0.059 at c = 20, 0.030 at c = 40 and
0.011 at c = 80 (Re 0.1, the same time step). It is the weakly compressible
fluid's squeeze resistance lagging the motion by tau ~ 1.2-2 a/c (0.1 time
units at c = 20): the approach before the crossing is still being resisted.
The odd part, the squeeze resistance itself, rises with c too (slope 0.60,
0.68, 0.70 per unit offset): at c = 20 the squeeze resistance near 0.3 a is
14 % below its value at c = 80. The sliding force changes by +0.6 % (1.605,
1.613, 1.616).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png, write_table
from .. import jeffrey_onishi, periodic_stokes

NAME = "slide3d"
SUMMARY = "two spheres sliding past each other: SPH alone vs Jeffrey-Onishi's Y^A down to r_c/4"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.slide3d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
DX = 0.2
RC = 4.5 * DX           # r_c = 3 h, h = 1.5 dx
OFFSET = 1.0
BOX, WIDE_BOX = (10, 7, 7), (20, 14, 14)
GAPS = (2.0, 1.0, 0.6, 0.45, 0.35, 0.3, 0.25, RC / 4)
WIDE_GAPS = (1.0, 0.25)
SETTLE_GAP = 0.45       # also run with twice the offset: does the force still change at the crossing?


def pass_rows(work, box, s, offset=OFFSET, nprocs=2, **settings):
    """Run one pass at gap s in box (a finished run is reused; settings are
    further in.slide3d variables, e.g. c, Re, span) and return the columns of
    slide.dat: offset, gap, force across the line of centres, lambda, force
    along it."""
    tag = "".join(f"_{k}{v:g}" for k, v in sorted(settings.items()))
    wd = os.path.join(work, f"{'x'.join(map(str, box))}_s{s:g}" + (f"_offset{offset:g}" if offset != OFFSET else "")
                      + tag)
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.slide")
    x0, y0, z0 = 0.5 * box[0] - 1.0 - 0.5 * s, 0.5 * box[1], 0.5 * box[2]
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *map(str, box), "--dx", str(DX),
                    "--rc", f"{RC:.10g}", "--radius", "1", "-o", data,
                    "--at", str(x0), str(y0 - 0.5 * offset), str(z0),
                    "--at", str(box[0] - x0), str(y0 + 0.5 * offset), str(z0)], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, offset=offset, **settings), nprocs=nprocs, reuse=True)
    rows = read_fix_ave_time(os.path.join(wd, "slide.dat"))
    return tuple(rows[:, k] for k in range(1, 6))


def crossing(offsets, gaps, s, case=NAME):
    """The function y -> y at the crossing (offset 0, interpolated; the offsets
    of a pass decrease), after checking that the gap there is s"""
    at_crossing = lambda y: float(np.interp(0.0, offsets[::-1], y[::-1]))
    if abs(at_crossing(gaps) - s) > 1e-3 * max(s, 1.0):      # the 5-step means bend it by ~1e-4
        raise RuntimeError(f"{case}: the gap at the crossing is {at_crossing(gaps)}, not {s}")
    return at_crossing


def slide_run(work, box, s, offset=OFFSET, nprocs=2):
    """One pass at gap s in box (a finished run is reused): lambda = F/(6 pi eta
    a W) across the line of centres when the spheres pass each other, and the
    force along it then, in the same units."""
    offsets, gaps, force, lam, normal = pass_rows(work, box, s, offset, nprocs)
    at_crossing = crossing(offsets, gaps, s)
    # the normal force jumps as boundary particles pass fluid ones: its mean near the crossing
    near = (offsets > 0.0) & (offsets < 0.1 * offset)
    return at_crossing(lam), float(np.mean(normal[near])) * at_crossing(lam) / at_crossing(force)


def images(s, box):
    """the point-force estimate of box's images at gap s: their 1/lambda"""
    return periodic_stokes.image_coefficient(s, box, axis=1)


def quick(work, v):
    """One pass at s = 0.45 a in an 8 x 5 x 5 box from an offset of 0.6 a (~1 min),
    against Jeffrey-Onishi with that box's point-force image estimate (which
    lowers it by 11 %), 5 %."""
    box, s = (8, 5, 5), 0.45
    lam, _ = slide_run(work, box, s, offset=0.6)
    boxed = 1.0 / (1.0 / jeffrey_onishi.sliding_resistance(s) + images(s, box))
    v.check(NAME + "-quick", lam, boxed, 5.0, what=f"sliding force/(6 pi eta a W) at s = {s} a, SPH alone, "
            "box 8x5x5, vs Jeffrey-Onishi's Y^A_11 - Y^A_12 with the box's point-force images")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    small = {s: slide_run(work, BOX, s) for s in GAPS}
    wide = {s: slide_run(work, WIDE_BOX, s)[0] for s in WIDE_GAPS}
    # measured images of the small box at the wide gaps, over the point-force estimate
    scale = {}
    for s in WIDE_GAPS:
        ratio = periodic_stokes.image_ratio(s, BOX, WIDE_BOX, axis=1)
        free = periodic_stokes.unbounded(small[s][0], wide[s], ratio)
        scale[s] = (1.0 / small[s][0] - 1.0 / free) / images(s, BOX)
        print(f"{NAME} s = {s} a: SPH alone / theory: box 10x7x7 "
              f"{small[s][0] / jeffrey_onishi.sliding_resistance(s):.3f}, "
              f"box 20x14x14 {wide[s] / jeffrey_onishi.sliding_resistance(s):.3f}, unbounded "
              f"{free / jeffrey_onishi.sliding_resistance(s):.3f}; measured images / point-force estimate "
              f"{scale[s]:.2f} (information)", flush=True)
    # quasi-steady: twice the offset, so the crossing comes twice as late
    later = slide_run(work, BOX, SETTLE_GAP, offset=2 * OFFSET)[0]
    print(f"{NAME} s = {SETTLE_GAP} a, box 10x7x7: crossing after 2 time units instead of 1: force "
          f"{100 * (later / small[SETTLE_GAP][0] - 1):+.2f} % (information)", flush=True)
    known = sorted(WIDE_GAPS)
    rows = []
    for s in GAPS:
        ref = jeffrey_onishi.sliding_resistance(s)
        lam, normal = small[s]
        k = float(np.interp(s, known, [scale[g] for g in known]))
        free = 1.0 / (1.0 / lam - k * images(s, BOX))
        rows.append((s, ref, lam, free))
        what = "r_c/4" if s == RC / 4 else f"{s:g} a"
        v.check(NAME, free, ref, 5.0, what=f"sliding force/(6 pi eta a W) at s = {what}, SPH alone, unbounded "
                "(box 10x7x7 less its images), vs Jeffrey-Onishi's Y^A_11 - Y^A_12")
        print(f"{NAME} s = {s:g} a: Y^A_11 - Y^A_12 = {ref:.4f}; SPH alone / theory: box 10x7x7 {lam / ref:.3f}, "
              f"unbounded {free / ref:.3f} (images {100 * (lam / free - 1):+.1f} %, {k:.2f} x the point-force "
              f"estimate); force along the line of centres near the crossing {normal:+.3f} (information)", flush=True)
    out_dir = results_dir(NAME)
    write_table(os.path.join(out_dir, "slide3d.dat"), "gap/a  lambda = F/(6 pi eta a W) across the line of centres: "
                "Y^A_11-Y^A_12  sph_alone_box10x7x7  sph_alone_unbounded", rows)
    rows = np.array(rows)
    fig, (ax, ratio_ax) = plt.subplots(1, 2, figsize=(13, 4.8))
    s_th = np.logspace(-2, math.log10(2.0), 80)
    ax.semilogx(s_th, [jeffrey_onishi.sliding_resistance(s) for s in s_th], "k-", lw=2,
                label="Jeffrey & Onishi, $Y^A_{11} - Y^A_{12}$ (exact)")
    ax.semilogx(s_th, np.log(1 / s_th) / 3 + 1.272, "k:", label="near field (1/3) ln(a/s) + 1.272")
    ax.semilogx(rows[:, 0], rows[:, 2], "bs--", mfc="none", label="SPH alone, box 10x7x7")
    ax.semilogx(rows[:, 0], rows[:, 3], "bo-", label="SPH alone, unbounded")
    wide_gaps = np.array(sorted(wide))
    wide_lam = np.array([wide[s] for s in wide_gaps])
    wide_ref = np.array([jeffrey_onishi.sliding_resistance(s) for s in wide_gaps])
    ax.semilogx(wide_gaps, wide_lam, "b^", mfc="none", label="SPH alone, box 20x14x14")
    ratio_ax.semilogx(wide_gaps, wide_lam / wide_ref, "b^", mfc="none", label="box 20x14x14")
    ratio_ax.semilogx(rows[:, 0], rows[:, 2] / rows[:, 1], "bs--", mfc="none", label="box 10x7x7")
    ratio_ax.semilogx(rows[:, 0], rows[:, 3] / rows[:, 1], "bo-", label="unbounded")
    ratio_ax.axhspan(0.95, 1.05, color="0.9")
    ratio_ax.axhline(1.0, color="k", lw=0.8)
    for axis in (ax, ratio_ax):
        for sc in (RC / 2, RC / 4):
            axis.axvline(sc, color="grey", lw=0.8)
        axis.set_xlabel("gap s / a  (grey: r_c/2, r_c/4)")
        axis.legend(fontsize=8)
    ax.set_ylabel("F / (6 pi eta a W), across the line of centres")
    ratio_ax.set_ylabel("F / theory")
    save_png(fig, os.path.join(out_dir, "slide3d.png"))


# The force along the line of centres (zero at the crossing in Stokes flow):
# passes through the crossing to the mirror of the start at one gap, with the
# sound speed varied (in.slide3d's c 20 first; Re 0.1 throughout)
NORMAL_GAP = 0.3
NORMAL_SETTINGS = (dict(), dict(c=40.0), dict(c=80.0))
ETA = 10.0              # in.slide3d's


def normal_force_profile(work, s, nprocs=2, **settings):
    """One pass through the crossing (span 2) at gap s in the small box: the
    force along the line of centres split into its part odd in the offset
    (Stokes: the squeeze resistance to the approach and recession) and its even
    part (zero in Stokes flow), fitted near the crossing (|offset| < 0.25):
    odd ~ O1 offset, even ~ E0 + E2 offset^2, in units of 6 pi eta a W. Also
    the sliding force lambda at the crossing and the lag tau = E0/(2 W O1) that
    a force following the squeeze resistance late would have."""
    offsets, gaps, force, lam, normal = pass_rows(work, BOX, s, nprocs=nprocs, span=2.0, **settings)
    W = settings.get("Re", 0.1) * ETA / 2.0
    fn = normal / (6 * math.pi * ETA * W)
    grid = np.linspace(0.0, 0.25, 26)
    order = np.argsort(offsets)
    ahead = np.interp(grid, offsets[order], fn[order])
    behind = np.interp(-grid, offsets[order], fn[order])
    odd, even = 0.5 * (ahead - behind), 0.5 * (ahead + behind)
    O1 = float(np.polyfit(grid, odd, 1)[0])
    E2, _, E0 = np.polyfit(grid, even, 2)
    lam0 = float(np.interp(0.0, offsets[order], lam[order]))
    return dict(W=W, O1=O1, E0=float(E0), E2=float(E2), lam=lam0, tau=float(E0) / (2 * W * O1))


def normal_force_study(work, nprocs=2):
    """normal_force_profile at NORMAL_GAP for every NORMAL_SETTINGS (~8 min each
    at 2 ranks), written to results/normal_force.txt"""
    lines = [f"# slide3d: the force along the line of centres as the spheres pass at s = {NORMAL_GAP} a (box "
             f"{'x'.join(map(str, BOX))}, in.slide3d -var span 2), in units of 6 pi eta a W;",
             "# odd part ~ O1 offset (Stokes: the squeeze resistance), even part E0 + E2 offset^2 (zero in Stokes "
             "flow), fitted over |offset| < 0.25 a;",
             "# tau = E0/(2 W O1): the lag of a force that follows the squeeze late; lambda: the sliding force at "
             "the crossing.",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import slide3d; slide3d.normal_force_study('W')\" "
             "(PYTHONPATH=tools)",
             "# c     Re     Ma = W/c  O1       E0        E2        tau      tau c/a  tau nu/a^2  lambda"]
    for settings in NORMAL_SETTINGS:
        r = normal_force_profile(work, NORMAL_GAP, nprocs, **settings)
        c, Re = settings.get("c", 20.0), settings.get("Re", 0.1)
        lines.append(f"{c:<5g} {Re:<6g} {r['W'] / c:<9.4f} {r['O1']:<8.4f} {r['E0']:<+9.4f} {r['E2']:<+9.4f} "
                     f"{r['tau']:<8.4f} {r['tau'] * c:<8.3f} {r['tau'] * ETA:<11.3f} {r['lam']:.4f}")
        print(lines[-1], flush=True)
    with open(os.path.join(results_dir(NAME), "normal_force.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
