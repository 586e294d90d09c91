"""B4: two spheres squeezed along their line of centres at constant speed.

Radius a = 1, each sphere moves at V towards the other (relative speed 2V),
Re = rho 2V a/eta = 0.1, Ma = V/c = 0.025, in a periodic box 10 x 7 x 7
(dx = 0.2, h = 0.3, r_c = 0.9, beta_max 10). The force on each sphere, in units
of 6 pi eta a V, is compared with Brenner's (1961) exact solution for two equal
spheres approaching each other, whose near field is Jeffrey and Onishi's
a/(2s) + (9/20) ln(a/s) + 1.346.

The motion is prescribed, so the fluid never feels the correction: one run gives
the force of SPH alone (the total minus the known correction) and the corrected
force for any s_c. Measured here: SPH alone follows theory within 3 % down to
s = 0.25 (about r_c/4, better than the r_c/2 of the 2012 paper) and falls below
it further in. The default s_c = r_c/2 therefore counts the range 0.15 < s < 0.45
twice (up to +37 %); with s_c = h/2 = 0.15, where SPH alone has dropped to
0.87 of theory, the corrected force follows theory within about 11 % down to
s = 0.01 a. Checks: SPH alone within 5 % for 0.25 <= s <= 0.45; corrected with
s_c = h/2 within 15 % for 0.012 <= s <= 0.25. With the pair's default cap
beta_max 1.5 (run too, printed and plotted) SPH alone falls below theory from
s ~ r_c/2 on, as in the 2012 paper, and the default s_c = r_c/2 is the right
one (within ~11 %). Not checked, visible in the plot: when the last fluid particles are squeezed out
of the gap (s = 0.035-0.045 a, about dx/5) SPH alone shows a transient spike of
up to +60 %; a smaller one at s = 0.33 a. At s >= 0.5 the periodic images
(box 10 radii long, 7 wide) add 5-18 %; those points are printed, not checked.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png

NAME = "squeeze3d"
SUMMARY = "two spheres squeezed together vs Brenner / Jeffrey-Onishi down to s = 0.01 a"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.squeeze3d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")


def brenner_two_spheres(s, a=1.0):
    """Force on each of two equal spheres approaching at equal speeds V, in units
    of 6 pi eta a V (Brenner 1961, bispherical coordinates)."""
    al = math.acosh(1.0 + s / (2.0 * a))
    total = 0.0
    for n in range(1, 200000):
        m = n + 0.5
        num = 4.0 * math.cosh(m * al) ** 2 + (2 * n + 1) ** 2 * math.sinh(al) ** 2
        den = 2.0 * math.sinh(2 * m * al) - (2 * n + 1) * math.sinh(2 * al)
        term = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1.0)
        total += term
        if abs(term) < 1e-14 * abs(total):
            break
    return 4.0 / 3.0 * math.sinh(al) * total


SC_RUN = 0.45          # s_c of the run (= r_c/2, the default)
SC_CHECK = 0.15        # h/2


def correction(s, sc):
    """C(s) - C(s_c) of fix lubricate/split for equal spheres, in units of 6 pi eta a V
    (relative speed 2V)."""
    c = lambda g: 2.0 * (0.25 / g + 0.225 * math.log(1.0 / g))
    return max(0.0, c(s) - c(sc)) if s < sc else 0.0


def squeeze_run(work, box, centres, lub, s0, s1, nprocs=2, beta_max=10):
    wd = os.path.join(work, f"lub_b{beta_max:g}" if lub else "sph")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.squeeze")
    cmd = ["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *map(str, box), "--dx", "0.2",
           "--rc", "0.9", "--radius", "1", "-o", data]
    for c in centres:
        cmd += ["--at", *map(str, c)]
    subprocess.run(cmd, check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, lub="yes" if lub else "no", s0=s0, s1=s1, beta_max=beta_max,
                         sc=SC_RUN), nprocs=nprocs)
    rows = read_fix_ave_time(os.path.join(wd, "squeeze.dat"))
    gaps = np.array([r[1] for r in rows])
    total = np.array([r[3] for r in rows])
    sph = np.array([t - correction(g, SC_RUN) for g, t in zip(gaps, total)])
    return gaps, sph


def corrected(gaps, sph, sc):
    return np.array([l + correction(g, sc) for g, l in zip(gaps, sph)])


def at_gap(gaps, lam, s):
    """lambda at gap s, interpolated (gaps decrease in time)."""
    return float(np.interp(s, gaps[::-1], lam[::-1]))


def quick(work, v):
    """Small box (8 x 5 x 5), from s = 0.6 a: a regression check, not the validation
    (the images of this box and the particle squeeze-out spikes make single points
    unreliable, so windows are compared: SPH alone over 0.3-0.4 a within 10 %, the
    corrected force with s_c = h/2 over 0.08-0.12 a within 20 %)."""
    box = (8, 5, 5)
    gaps, sph = squeeze_run(work, box, [(2.7, 2.5, 2.5), (5.3, 2.5, 2.5)], True, 0.6, 0.05)
    lam = corrected(gaps, sph, SC_CHECK)
    for lo, hi, values, limit, what in ((0.3, 0.4, sph, 10.0, "SPH alone"),
                                        (0.08, 0.12, lam, 20.0, "SPH + correction with s_c = h/2")):
        keep = (gaps >= lo) & (gaps <= hi)
        ratio = float(np.mean([l / brenner_two_spheres(g) for g, l in zip(gaps[keep], values[keep])]))
        v.check(NAME + "-quick", ratio, 1.0, limit,
                what=f"force / Brenner's, mean over {lo} <= s/a <= {hi}, {what} (small box)")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    box = (10, 7, 7)
    s0, s1 = 2.3, 0.01
    x0 = 0.5 * (box[0] - 2.0 - s0)
    centres = [(x0, 3.5, 3.5), (box[0] - x0, 3.5, 3.5)]
    gaps, sph = squeeze_run(work, box, centres, True, s0, s1)
    g15, sph15 = squeeze_run(work, box, centres, True, s0, s1, beta_max=1.5)
    default = corrected(gaps, sph, SC_RUN)
    tuned = corrected(gaps, sph, SC_CHECK)
    corrected15 = corrected(g15, sph15, SC_RUN)
    for s in (2.0, 1.0, 0.6, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02,
              0.015, 0.012):
        ref = brenner_two_spheres(s)
        plain = at_gap(gaps, sph, s)
        if 0.25 <= s <= 0.45:
            v.check(NAME, plain, ref, 5.0, what=f"force/(6 pi eta a V) at s = {s} a, SPH alone")
        if s <= 0.25:
            v.check(NAME, at_gap(gaps, tuned, s), ref, 15.0,
                    what=f"force/(6 pi eta a V) at s = {s} a, SPH + correction with s_c = h/2")
        print(f"{NAME} s = {s} a: theory {ref:.4g}; SPH alone {plain:.4g} ({plain / ref:.3f}); "
              f"corrected, s_c = r_c/2: {at_gap(gaps, default, s):.4g} ({at_gap(gaps, default, s) / ref:.3f}); "
              f"s_c = h/2: {at_gap(gaps, tuned, s):.4g} ({at_gap(gaps, tuned, s) / ref:.3f}); "
              f"beta_max 1.5: SPH alone {at_gap(g15, sph15, s) / ref:.3f}, corrected with s_c = r_c/2 "
              f"{at_gap(g15, corrected15, s) / ref:.3f} of theory (information)",
              flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "squeeze3d.dat"), "w") as f:
        f.write("# gap/a  lambda = F/(6 pi eta a V): brenner  sph_alone  corrected_sc_rc/2  "
                "corrected_sc_h/2  sph_alone_beta_max_1.5\n")
        for k in range(0, len(gaps), 4):
            s = gaps[k]
            if s > 0:
                f.write(f"{s:.5g} {brenner_two_spheres(s):.5g} {sph[k]:.5g} {default[k]:.5g} "
                        f"{tuned[k]:.5g} {at_gap(g15, sph15, s):.5g}\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    s_th = np.logspace(-2, math.log10(2.0), 100)
    ax.loglog(s_th, [brenner_two_spheres(s) for s in s_th], "k-", lw=2, label="Brenner (exact)")
    ax.loglog(s_th, 0.5 / s_th + 0.45 * np.log(1 / s_th) + 1.346, "k:", label="Jeffrey-Onishi near field")
    keep = gaps <= 2.05
    ax.loglog(gaps[keep], sph[keep], "b--", label="SPH alone")
    ax.loglog(gaps[keep], default[keep], "m-", label="SPH + lubricate/split, s_c = r_c/2")
    ax.loglog(gaps[keep], tuned[keep], "r-", label="SPH + lubricate/split, s_c = h/2")
    keep15 = g15 <= 2.05
    ax.loglog(g15[keep15], sph15[keep15], "c-.", label="SPH alone, beta_max 1.5")
    ax.loglog(g15[keep15], corrected15[keep15], "g-.", label="beta_max 1.5 + lubricate/split, s_c = r_c/2")
    for sc, lab in ((0.45, "r_c/2"), (0.15, "h/2")):
        ax.axvline(sc, color="grey", lw=0.8)
        ax.text(sc * 1.03, 1.1, lab, color="grey")
    ax.set_xlabel("gap s / a")
    ax.set_ylabel("F / (6 pi eta a V)")
    ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "squeeze3d.png"))
