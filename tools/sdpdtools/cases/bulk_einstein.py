"""Bulk shear (Lees-Edwards): the Einstein viscosity of dilute disks, 2D.

One free disk (radius a = 1) in a periodic square box of side L sheared by
Lees-Edwards boundaries (fix deform xy erate, remap v, flip yes; in.lees_edwards),
dx = 0.2, r_c = 0.9, eta = 1, c = 10, gammadot = 0.1 (Re = 0.1), T = 0, pair
isotropic yes. The viscosity is the virial one, eta = -Pxy/gammadot (pair
forces and the solid's internal stress, fix rigid/noslip-boundary), averaged
over one period of the fluid lattice's strain (10 time units) from t = 1 (a^2/nu)
on, and divided by that of the same box without the disk over the same window
(which cancels what is left of the lattice's strain dependence). The intrinsic
viscosity [eta] = (eta_s/eta_f - 1)/phi, phi = pi a^2/L^2, at L = 7.2, 10, 14.2
(phi = 0.061, 0.031, 0.016), is fitted by a line in phi; its value at phi -> 0 is
Einstein's coefficient for disks, 2 (the slope is the pair interaction of the
periodic images, O(phi^2) in eta).

Checks (no-slip cap beta_max 3): [eta] at phi -> 0 within 3 % of 2; [eta] at
each phi within 6 % of 2; the free disk's mean spin within 1 % of -gammadot/2
(simple shear) at every phi; the fluid's own viscosity within 0.5 % of its input.
Printed: the same with the pair's default cap beta_max 1.5, which weakens the
traction that makes the stresslet. Session 42: with beta_max 3 [eta] is 2.039,
2.029, 2.002 at phi 0.016, 0.031, 0.061, 2.053 at phi -> 0 (+2.7 %); with 1.5
1.887, 1.874, 1.851 and 1.899 (-5.0 %); the spin within 0.6 % of -1/2.
Quick form (in the test suite): L = 10 only. Cost: ~2 min on one core (full).
"""
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, thermo_blocks
from ..report import results_dir, save_png

NAME = "bulk_einstein"
SUMMARY = "bulk (Lees-Edwards) shear: Einstein coefficient 2 of dilute disks, free disk spin -gammadot/2"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.lees_edwards")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GDOT, DT = 0.1, 0.002
NRUN = int(round(1.0 / GDOT / DT))    # one strain unit
SIDES = (7.2, 10.0, 14.2)


def data(work, side, disk):
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, f"data.{'disk' if disk else 'fluid'}{side:g}")
    if not os.path.exists(path):
        cmd = ["/usr/bin/python3", BUILDER, "--dim", "2", "--box", repr(side), repr(side), "--dx", "0.2",
               "--rc", "0.9", "--radius", "1", "-o", path]
        cmd += ["--at", repr(side / 2), repr(side / 2)] if disk else ["--count", "0"]
        subprocess.run(cmd, check=True, capture_output=True)
    return path


def shear(work, side, disk, beta_max):
    """Thermo of one run: the fluid alone (disk False) or one disk at the centre."""
    name = f"{'disk' if disk else 'fluid'}_L{side:g}" + (f"_beta{beta_max:g}" if disk else "")
    variables = dict(data=data(work, side, disk), gdot=GDOT, dt=DT, nrun=NRUN, every=50,
                     pairextra="isotropic yes" + (f" beta_max {beta_max:g}" if disk else ""))
    if not disk:
        variables["solids"] = "no"
    return thermo_blocks(run(SCRIPT, os.path.join(work, name), variables, reuse=True))[-1]


def intrinsic(work, side, beta_max):
    """[eta], the disk's mean spin / gammadot and the fluid's mean viscosity at side L."""
    fluid, disk = shear(work, side, False, beta_max), shear(work, side, True, beta_max)
    late = disk["Step"] * DT >= 1.0
    phi = np.pi / side**2
    eta_f = float(np.mean(fluid["v_eta"][late]))
    return dict(phi=phi, eta=(float(np.mean(disk["v_eta"][late])) / eta_f - 1.0) / phi,
                spin=float(np.mean(disk["v_w"][late])), eta_f=float(np.mean(fluid["v_eta"][1:])))


def quick(work, v):
    r = intrinsic(work, 10.0, 3.0)
    v.check(NAME + "-quick", r["eta"], 2.0, 6.0, what="[eta] of one disk at phi 0.0314 (beta_max 3)")
    v.check(NAME + "-quick", r["spin"], -0.5, 1.0, what="mean spin of the free disk / gammadot")
    v.check(NAME + "-quick", r["eta_f"], 1.0, 0.5, what="viscosity of the fluid alone over one strain period")


def fit(rows, power):
    """[eta] = A + B phi^power through the rows of intrinsic(): (A, B)"""
    x = np.array([r["phi"] for r in rows]) ** power
    slope, at_zero = np.polyfit(x, np.array([r["eta"] for r in rows]), 1)
    return at_zero, slope


def write_intrinsic(path, sides, results):
    """intrinsic.dat: one row per cap and box side (results: cap -> rows of intrinsic())"""
    with open(path, "w") as f:
        f.write("# beta_max L phi [eta] spin/gammadot eta_fluid\n")
        for beta_max, rows in results.items():
            for side, r in zip(sides, rows):
                f.write(f"{beta_max:g} {side:g} {r['phi']:.6f} {r['eta']:.6f} {r['spin']:.6f} {r['eta_f']:.6f}\n")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    results = {b: [intrinsic(work, s, b) for s in SIDES] for b in (3.0, 1.5)}
    fits = {b: fit(rows, 1.0) for b, rows in results.items()}
    for beta_max, rows in results.items():
        line = ", ".join(f"phi {r['phi']:.4f}: [eta] {r['eta']:.4f}, spin {r['spin']:.4f}" for r in rows)
        print(f"{NAME} beta_max {beta_max:g}: {line}; [eta] at phi -> 0: {fits[beta_max][0]:.4f}, "
              f"slope {fits[beta_max][1]:.3g}", flush=True)
    v.check(NAME, fits[3.0][0], 2.0, 3.0, what="[eta] at phi -> 0 (line through phi 0.016-0.061, beta_max 3)")
    for r in results[3.0]:
        v.check(NAME, r["eta"], 2.0, 6.0, what=f"[eta] at phi {r['phi']:.4f} (beta_max 3)")
        v.check(NAME, r["spin"], -0.5, 1.0, what=f"mean spin / gammadot of the free disk at phi {r['phi']:.4f}")
    for side, r in zip(SIDES, results[3.0]):
        v.check(NAME, r["eta_f"], 1.0, 0.5, what=f"viscosity of the fluid alone over one strain period, L {side:g}")
    print(f"{NAME} with the default cap beta_max 1.5 (information): [eta] at phi -> 0 {fits[1.5][0]:.4f} "
          f"({100 * (fits[1.5][0] / 2 - 1):+.1f} %)", flush=True)

    out = results_dir(NAME)
    write_intrinsic(os.path.join(out, "intrinsic.dat"), SIDES, results)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    grid = np.linspace(0.0, 0.07, 50)
    ax.axhline(2.0, color="k", ls=":", label="Einstein, [eta] = 2 (disks)")
    for beta_max, marker in ((3.0, "o"), (1.5, "s")):
        rows = results[beta_max]
        ax.plot([r["phi"] for r in rows], [r["eta"] for r in rows], marker, label=f"SDPD, beta_max {beta_max:g}")
        at_zero, slope = fits[beta_max]
        ax.plot(grid, at_zero + slope * grid, "--", color=ax.lines[-1].get_color())
    ax.set_xlabel("phi (one disk per Lees-Edwards cell)")
    ax.set_ylabel("[eta] = (eta_s / eta_f - 1) / phi")
    ax.set_ylim(1.6, 2.3)
    ax.legend()
    save_png(fig, os.path.join(out, "bulk_einstein.png"))
