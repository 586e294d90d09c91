"""B4: two spheres squeezed along their line of centres at constant speed.

Radius a = 1, each sphere moves at V towards the other (relative speed 2V),
Re = rho 2V a/eta = 0.1, Ma = V/c = 0.025, in a periodic box 10 x 7 x 7
(dx = 0.2, r_c = 0.9, s_c = r_c/2 = 0.45). The force on each sphere, in units
of 6 pi eta a V, is compared with Brenner's (1961) exact solution for two
equal spheres approaching each other, whose near field is Jeffrey and
Onishi's a/(2s) + (9/20) ln(a/s) + 1.346. With fix lubricate/split the force
must follow it down to s = 0.01 a; SPH alone (no correction) is shown and
printed for comparison: it follows theory only down to about s ~ r_c/2.
The periodic images and the finite Reynolds number add a few per cent at
large gaps (the box is 10 radii long).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_fix_ave_time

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


def squeeze_run(work, box, centres, lub, s0, s1, nprocs=2):
    wd = os.path.join(work, "lub" if lub else "sph")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.squeeze")
    cmd = ["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *map(str, box), "--dx", "0.2",
           "--rc", "0.9", "--radius", "1", "-o", data]
    for c in centres:
        cmd += ["--at", *map(str, c)]
    subprocess.run(cmd, check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, lub="yes" if lub else "no", s0=s0, s1=s1), nprocs=nprocs)
    rows = read_fix_ave_time(os.path.join(wd, "squeeze.dat"))
    return np.array([r[1] for r in rows]), np.array([r[3] for r in rows])


def at_gap(gaps, lam, s):
    """lambda at gap s, interpolated (gaps decrease in time)."""
    return float(np.interp(s, gaps[::-1], lam[::-1]))


def quick(work, v):
    box = (8, 5, 5)
    gaps, lam = squeeze_run(work, box, [(2.85, 2.5, 2.5), (5.15, 2.5, 2.5)], True, 0.3, 0.05)
    for s in (0.1, 0.05):
        v.check(NAME + "-quick", at_gap(gaps, lam, s), brenner_two_spheres(s), 15.0,
                what=f"force/(6 pi eta a V) at s = {s} a with lubricate/split (small box)")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    box = (10, 7, 7)
    s0, s1 = 2.3, 0.01
    x0 = 0.5 * (box[0] - 2.0 - s0)
    centres = [(x0, 3.5, 3.5), (box[0] - x0, 3.5, 3.5)]
    res = {lub: squeeze_run(work, box, centres, lub, s0, s1) for lub in (True, False)}
    points = [2.0, 1.0, 0.5, 0.3, 0.2, 0.1, 0.05, 0.03, 0.02, 0.015]
    for s in points:
        ref = brenner_two_spheres(s)
        ours = at_gap(*res[True], s)
        v.check(NAME, ours, ref, 10.0, what=f"force/(6 pi eta a V) at s = {s} a with lubricate/split")
        plain = at_gap(*res[False], s)
        print(f"{NAME} s = {s} a: SPH alone {plain:.4g}, theory {ref:.4g}, "
              f"ratio {plain / ref:.3f} (information)", flush=True)
    out_dir = os.path.join(TOP, "examples", "validation", NAME, "results")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "squeeze3d.dat"), "w") as f:
        f.write("# gap/a  lambda_lubricate  lambda_sph_alone  lambda_brenner\n")
        g, lam = res[True]
        for s, l in zip(g[::4], lam[::4]):
            if s > 0:
                f.write(f"{s:.5g} {l:.5g} {at_gap(*res[False], s):.5g} {brenner_two_spheres(s):.5g}\n")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    s_th = np.logspace(-2, math.log10(2.0), 100)
    ax.loglog(s_th, [brenner_two_spheres(s) for s in s_th], "k-", label="Brenner (exact)")
    ax.loglog(s_th, 0.5 / s_th + 0.45 * np.log(1 / s_th) + 1.346, "k:", label="Jeffrey-Onishi near field")
    for lub, style, label in ((True, "r-", "SPH + lubricate/split"), (False, "b--", "SPH alone")):
        g, lam = res[lub]
        keep = g <= 2.05
        ax.loglog(g[keep], lam[keep], style, label=label)
    ax.axvline(0.45, color="grey", lw=0.8)
    ax.text(0.46, 1.2, "s_c = r_c/2", color="grey")
    ax.set_xlabel("gap s / a")
    ax.set_ylabel("F / (6 pi eta a V)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "squeeze3d.png"), dpi=110)
    plt.close(fig)
