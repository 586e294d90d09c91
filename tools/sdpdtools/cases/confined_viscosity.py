"""M2 (CPC 2014): viscosity of a confined 2D suspension in Couette flow.

Box 16 x 16 between no-slip walls moving at -+vw (gammadot = 0.10575), disks of
radius 1 (8 ... 56 of them: phi = 9.8 ... 68.7 %), dx = 0.2, eta = 8.46, c = 50,
repulsion F0 = 0.894645, 1/tau = 0.01, fix lubricate/split with tol 1e-3,
pair beta_max 1.5 (see examples/shear_thickening/in.shear). Disks start at
random (minimum gap 0.05) where random placement succeeds (phi <~ 0.5), else on
shifted rows 0.1 from the walls (tools/build_suspension --lattice hex); a
lattice start shears in layers and gives far too low a viscosity (2.9 instead
of 4.9 at phi = 0.491). Full runs: 4 strain units (7.1 at 68.7 %, 1e5 steps),
the first 1.5 discarded. Relative viscosity = wall shear stress / (eta * effective shear rate),
the shear rate fitted to the fluid velocity profile (fix ave/chunk, 32 layers)
over the central 3/4 of the channel. The statistical error is the standard
error of the mean of the wall stress over 5 blocks of the averaging window.

Checks: splitting and explicit sub-stepping (of the lubrication, 4096 per fluid
step) agree within two combined standard errors at every phi up to 58.9 %;
68.7 % runs stably with splitting for at least 1e5 steps. (Reduced from
validation.md for this machine: 4 strain units per point, one run each.)
Finished runs in the work folder are reused. Krieger-Dougherty (1 - phi/phimax)^(-2 phimax) with
phimax = pi/4 is printed and plotted for comparison (a bulk law: the 16-radius
channel layers the disks, so agreement is not expected at the highest phi).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run
from ..report import results_dir, save_png
from ..shear import block_mean, read_chunks, read_stress, shear_rate

NAME = "confined_viscosity"
SUMMARY = "M2: confined suspension viscosity, splitting vs explicit, stable at 68.7 %"
SCRIPT = os.path.join(TOP, "examples", "shear_thickening", "in.shear")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
ETA, GAMMADOT, LY = 8.46, 0.10575, 16.0


def krieger_dougherty(phi, phimax=math.pi / 4):
    return (1.0 - phi / phimax) ** (-2.0 * phimax)


def viscosity_run(work, count, mode, nstrain, skip, nsub=64, tol=1e-3, nprocs=1, lx=16.0):
    tag = f"n{count}_{mode}" + (f"{nsub}" if mode == "explicit" else "")
    wd = os.path.join(work, tag)
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.suspension")
    base = ["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(lx), str(LY), "--dx", "0.2",
            "--rc", "0.9", "--radius", "1", "--count", str(count), "--walls", "-o", data]
    # random placement where it is possible (phi <~ 0.5; a lattice start shears in
    # layers and gives a viscosity far too low, measured 2.9 instead of 4.9 at
    # phi = 0.491), shifted rows above
    placed = False
    for seed in range(1, 6):
        if subprocess.run(base + ["--gap", "0.05", "--seed", str(seed)], capture_output=True).returncode == 0:
            placed = True
            break
    if not placed:
        subprocess.run(base + ["--lattice", "hex", "--gap", "0.1"], check=True, capture_output=True)
    log = run(SCRIPT, wd, dict(data=data, mode=mode, nsub=nsub, tol=tol, nstrain=nstrain, skip=skip,
                               Lx=lx), nprocs=nprocs, reuse=True)
    rows = read_stress(os.path.join(wd, "stress.dat"))
    keep = rows[:, 1] >= skip
    sigma, se = block_mean(rows[keep, 2])
    prof = read_chunks(os.path.join(wd, "profile.dat"))
    y, vx = prof[:, 0], prof[:, 2]
    slope = shear_rate(y, vx, LY)[0]
    phi = count * math.pi / (lx * LY)
    if not np.all(np.isfinite(rows[:, 2])):
        raise RuntimeError(f"{wd}: the wall stress is not finite (the run blew up)")
    loop = [l for l in log.splitlines() if l.startswith("Loop time")]
    return dict(phi=phi, count=count, mode=mode, nsub=nsub, eta_r=sigma / (ETA * slope),
                se=se / (ETA * slope), slope=slope, sweeps=float(rows[keep, 3].mean()),
                min_gap=float(rows[:, 4].min()), steps=int(rows[-1, 0]),
                wall=float(loop[-1].split()[3]) if loop else float("nan"), y=y, vx=vx)


def report(v, case, r):
    print(f"{case} phi = {r['phi']:.3f} {r['mode']}{r['nsub'] if r['mode'] == 'explicit' else ''}: "
          f"eta_r = {r['eta_r']:.4g} +- {r['se']:.2g}, shear rate {r['slope']:.4g} "
          f"(imposed {GAMMADOT}), mean sweeps {r['sweeps']:.3g}, min gap {r['min_gap']:.3g}, "
          f"Krieger-Dougherty {krieger_dougherty(r['phi']):.4g}, {r['steps']} steps in "
          f"{r['wall']:.0f} s (information)", flush=True)


def agree(v, case, a, b):
    diff = abs(a["eta_r"] - b["eta_r"])
    allowed = 2.0 * math.hypot(a["se"], b["se"])
    v.check_abs(case, diff, allowed, what=f"phi = {a['phi']:.3f} |eta_r splitting - eta_r explicit "
                f"{b['nsub']}| (limit: two combined standard errors)")


def quick(work, v):
    # half the box (8 x 16, 12 disks, phi = 0.29), a quarter strain after a quarter:
    # the workflow runs and both integrators agree
    a = viscosity_run(work, 12, "implicit", 0.5, 0.25, lx=8.0)
    b = viscosity_run(work, 12, "explicit", 0.5, 0.25, nsub=32, lx=8.0)
    report(v, NAME + "-quick", a)
    report(v, NAME + "-quick", b)
    agree(v, NAME + "-quick", a, b)


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    counts = [8, 24, 40, 48, 56]
    nstrain, skip = 4.0, 1.5
    implicit = {}
    for n in counts:
        # 68.7 %: long enough for 1e5 steps
        strain = 7.1 if n == 56 else nstrain
        implicit[n] = viscosity_run(work, n, "implicit", strain, skip, nprocs=2)
        report(v, NAME, implicit[n])
    long = implicit[56]
    v.check_abs(NAME, max(0.0, 1e5 - long["steps"]), 0.0,
                what=f"phi = 0.687 with splitting: steps short of 1e5 (ran {long['steps']} stably)")
    explicit = {}
    # in-step sub-stepping of the lubrication alone (the fluid step is unchanged), with
    # counts well above c dt/(2 mu) at the smallest gaps these runs reach
    for n, nsub in ((8, 4096), (24, 4096), (40, 4096), (48, 4096)):
        explicit[n] = viscosity_run(work, n, "explicit", nstrain, skip, nsub=nsub, nprocs=2)
        report(v, NAME, explicit[n])
        agree(v, NAME, implicit[n], explicit[n])

    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "viscosity.dat"), "w") as f:
        f.write("# phi count mode nsub eta_r se shear_rate mean_sweeps min_gap steps wall_s KD\n")
        for r in list(implicit.values()) + list(explicit.values()):
            f.write(f"{r['phi']:.4f} {r['count']} {r['mode']} {r['nsub']} {r['eta_r']:.5g} {r['se']:.3g} "
                    f"{r['slope']:.5g} {r['sweeps']:.4g} {r['min_gap']:.4g} {r['steps']} {r['wall']:.0f} "
                    f"{krieger_dougherty(r['phi']):.5g}\n")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ph = np.linspace(0, 0.72, 100)
    ax.semilogy(ph, krieger_dougherty(ph), "k-", label="Krieger-Dougherty, phimax = pi/4")
    for res, mk, lab in ((implicit, "o", "splitting (tol 1e-3)"), (explicit, "x", "explicit sub-steps")):
        ax.errorbar([r["phi"] for r in res.values()], [r["eta_r"] for r in res.values()],
                    yerr=[2 * r["se"] for r in res.values()], fmt=mk, label=lab, capsize=3)
    ax.set_xlabel("phi")
    ax.set_ylabel("relative viscosity")
    ax.legend()
    for n in counts:
        r = implicit[n]
        bx.plot(r["vx"], r["y"], "-", label=f"phi = {r['phi']:.3f}")
    bx.plot([-0.5 * GAMMADOT * LY, 0.5 * GAMMADOT * LY], [0, LY], "k:", label="imposed")
    bx.set_xlabel("fluid vx")
    bx.set_ylabel("y")
    bx.legend(fontsize=7)
    save_png(fig, os.path.join(out_dir, "confined_viscosity.png"))
