"""Couette and Poiseuille flow between no-slip walls (2D and 3D): L2 error of the
steady velocity profile against the analytic one, limit 1 %.

Checked with viscous form A and beta_max = 10. Printed for information:
- form B: at T = 0 the fluid moves in ordered layers that slide past each other;
  the fourth moments that form B uses, averaged over the sliding, are 1.7 % below
  isotropic (2D, h = 1.5 dx), so B's shear viscosity is 1.7 % low at every
  resolution (a Couette wall stress 1.7 % low, a Poiseuille profile ~2 % high).
  A disordered (thermal) fluid does not have this; form A (second moments) never.
- beta_max = 1.5 (the default cap of Morris et al.): a slip of ~0.2 dx per wall.
"""
import os
import numpy as np

from ..lammps import TOP, run
from ..report import results_dir, save_png
from ..chunks import last_block

NAME = "channel"
SUMMARY = "Couette and Poiseuille flow between no-slip walls, 2D/3D: L2 profile error < 1 %"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.channel")
H, VMAX = 1.0, 0.1


def analytic(flow, y):
    if flow == "couette":
        return VMAX * (2 * y / H - 1)
    return 4 * VMAX * y * (H - y) / H ** 2


def one(work, v, case, flow, dim, n, limit, form="A", beta_max=10.0, tend=1.5):
    wd = os.path.join(work, f"{flow}{dim}d_n{n}_{form}_b{beta_max:g}")
    run(SCRIPT, wd, dict(flow=flow, dim=dim, n=n, tend=tend, beta_max=beta_max, viscous=form))
    prof = last_block(os.path.join(wd, "profile.dat"))
    # columns: chunk, bin centre, count, mean y, mean vx; compare at the mean y
    y, vx = prof[:, 3], prof[:, 4]
    ref = analytic(flow, y)
    l2 = np.sqrt(np.sum((vx - ref) ** 2) / np.sum(ref ** 2)) * 100
    what = f"{flow} {dim}D {n} rows form {form} beta_max {beta_max:g} L2 profile error (%)"
    if limit is None:
        print(f"{case} {what}: {l2:.3g} (information)", flush=True)
    else:
        v.check(case, l2, 0.0, limit, what=what, error_pct=l2)
    return y, vx, ref


def quick(work, v):
    for flow in ("couette", "poiseuille"):
        one(work, v, NAME + "-quick", flow, 2, 20, 1.5)


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.5))
    k = 0
    for dim, n in ((2, 40), (3, 32)):
        for flow in ("couette", "poiseuille"):
            y, vx, _ = one(work, v, NAME, flow, dim, n, 1.0)
            yb, vxb, _ = one(work, v, NAME, flow, dim, n, None, form="B")
            yy = np.linspace(0, H, 200)
            ax = axes[k]
            ax.plot(analytic(flow, yy), yy, "k-", label="analytic")
            ax.plot(vx, y, "o", ms=4, label="form A, beta_max 10")
            ax.plot(vxb, yb, "x", ms=4, label="form B, beta_max 10")
            if dim == 2:
                y15, vx15, _ = one(work, v, NAME, flow, dim, n, None, beta_max=1.5)
                ax.plot(vx15, y15, "+", ms=5, label="form A, beta_max 1.5")
            ax.set_title(f"{flow}, {dim}D, {n} rows")
            ax.set_xlabel("v_x")
            ax.legend(fontsize=7)
            k += 1
    axes[0].set_ylabel("y")
    save_png(fig, os.path.join(results_dir(NAME), "channel.png"))
