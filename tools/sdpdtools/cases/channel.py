"""Couette and Poiseuille flow between no-slip walls (2D and 3D): L2 error of the
steady velocity profile against the analytic one, limit 1 %; and the Couette wall
stress against the viscosity of the viscous form on the sheared lattice.

Profiles are checked with viscous form A and beta_max = 10. Printed for
information: form B (its profiles, see below) and beta_max = 1.5 (the default
cap of Morris et al.: a slip of ~0.2 dx per wall).

Wall stress. At T = 0 the fluid particles keep their starting lattice (hexagonal
in 2D, bcc in 3D), sheared affinely by the flow. Form A's viscosity is within 0.1 %
of eta on any lattice; form B's follows from the lattice's fourth moments and changes with
the strain, periodically (sdpdtools.lattice_viscosity: hex, h = 1.5 dx, 0.999 at
rest, 0.964 at strain 0.58, 0.983 on average; form A 0.999-0.9994). The Couette
wall force over eta (2 vw/H) Lx is checked against it over one period of the
shear, after the start-up (strain 0.1): within 0.05 % (A) and 0.1 % (B)
(measured 0.008 % and 0.03 %; the deficit itself is 1.7 %). Form B with the
pair's isotropy weight (isotropic yes, 2D) against form A's lattice viscosity:
mean 0.1 %, at every strain 0.2 %. This is one of the two reasons why free
solids in sheared T = 0 fluid with form B turn a few per cent slowly (torque2d's
free_disk.txt, jeffery2d); the slip of beta_max 1.5 is the other.
"""
import os
import numpy as np

from ..lammps import TOP, run
from ..report import results_dir, save_png
from ..chunks import last_block
from .. import lattice_viscosity

NAME = "channel"
SUMMARY = ("Couette and Poiseuille flow between no-slip walls, 2D/3D: L2 profile error < 1 %; "
           "Couette wall stress vs the lattice viscosity of forms A and B")
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.channel")
H, VMAX = 1.0, 0.1
GAMMADOT = 2 * VMAX / H          # Couette
LATTICE = {2: ("hex", 1.5), 3: ("bcc", 1.33)}   # in.channel's fluid lattice, h/dx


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


def wall_stress(work, v, case, dim, n, form, isotropic=False):
    """Couette over one period of the shear: the wall force over its value for
    viscosity eta, against the form's viscosity on the lattice at the same strain
    (form B with the isotropy weight: form A's, the isotropic part)"""
    lattice, hdx = LATTICE[dim]
    period = lattice_viscosity.PERIOD[lattice]
    label = form + (" isotropic" if isotropic else "")
    wd = os.path.join(work, f"wall{dim}d_n{n}_{form}{'_iso' if isotropic else ''}")
    run(SCRIPT, wd, dict(flow="couette", dim=dim, n=n, tend=period / GAMMADOT, beta_max=10, viscous=form,
                         isotropic="yes" if isotropic else "no"))
    rows = np.loadtxt(os.path.join(wd, "wall.dat"))
    # window ends at steps rows[:, 0], the last at the end of the run (strain = period)
    strain = period * (rows[:, 0] - 0.5 * (rows[1, 0] - rows[0, 0])) / rows[-1, 0]
    keep = strain > 0.1
    measured = rows[keep, 2]
    column = 1 if form == "B" and not isotropic else 0
    expected = np.array([lattice_viscosity.viscosities(lattice, hdx, s)[column] for s in strain[keep]])
    limit = 0.1 if form == "B" else 0.05
    v.check(case, float(measured.mean()), float(expected.mean()), limit,
            what=f"couette {dim}D {n} rows form {label}: wall stress / (eta gammadot), mean over strain "
                 f"0.1-{period:.3g} ({lattice} lattice, h {hdx:g} dx)", fmt=".5f")
    deviation = np.max(np.abs(measured - expected))
    if isotropic:
        v.check(case, 100 * deviation, 0.0, 0.2, error_pct=100 * deviation, fmt=".3f",
                what=f"couette {dim}D form {label}: largest deviation from form A's lattice viscosity "
                     "over the period (%)")
    else:
        print(f"{case} couette {dim}D form {label}: largest deviation from the lattice prediction over "
              f"the period {100 * deviation:.2f} % (information)", flush=True)
    return strain[keep], measured, expected


def quick(work, v):
    for flow in ("couette", "poiseuille"):
        one(work, v, NAME + "-quick", flow, 2, 20, 1.5)
    for form in ("A", "B"):
        wall_stress(work, v, NAME + "-quick", 2, 20, form)
    wall_stress(work, v, NAME + "-quick", 2, 20, "B", isotropic=True)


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

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for dim, n, form, iso, mark in ((2, 40, "A", False, "o"), (2, 40, "B", False, "s"),
                                    (2, 40, "B", True, "x"), (3, 16, "B", False, "^")):
        strain, measured, expected = wall_stress(work, v, NAME, dim, n, form, isotropic=iso)
        ax.plot(strain, measured, mark, ms=3, mfc="none",
                label=f"{dim}D form {form}{' isotropic' if iso else ''}, LAMMPS")
        ax.plot(strain, expected, "k-", lw=0.8)
    ax.plot([], [], "k-", lw=0.8, label="lattice sums (sdpdtools.lattice_viscosity)")
    ax.set_xlabel("strain")
    ax.set_ylabel("Couette wall stress / (eta gammadot)")
    ax.set_title("viscosity on the sheared lattice at T = 0 (2D hex, 3D bcc)")
    ax.legend(fontsize=7)
    save_png(fig, os.path.join(results_dir(NAME), "wall_stress.png"))
