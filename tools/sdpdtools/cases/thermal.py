"""Thermal equilibrium (T > 0) in 2D and 3D: equipartition <v^2> = D kB T/(rho0 V),
Maxwell-Boltzmann velocity distribution (kurtosis 3 and histogram), mean density rho0."""
import os
import numpy as np

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png

NAME = "thermal"
SUMMARY = "thermal equilibrium 2D/3D: <v^2> (2 %), velocity kurtosis (2 %), mean density (0.5 %)"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.thermal")
SETUPS = {2: dict(n=30, dx=0.1, T=1e-4), 3: dict(n=12, dx=0.1, T=1e-5)}


def read_histogram(path):
    """Last block of a fix ave/histo file: (bin centres, counts). A block starts with
    a 6-field line (step nbins total missing min max), then one 4-field line per bin."""
    blocks = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if line.startswith("#") or not parts:
                continue
            if len(parts) == 6:
                blocks.append([])
            elif len(parts) == 4 and blocks:
                blocks[-1].append([float(p) for p in parts])
    if not blocks or not blocks[-1]:
        raise ValueError(f"{path}: no histogram block")
    arr = np.array(blocks[-1])
    return arr[:, 1], arr[:, 2]


def block_error(path):
    """Standard error of <v^2> from the block averages (blocks of 1000 steps)."""
    b = read_fix_ave_time(path)[:, 1]
    return b.std(ddof=1) / np.sqrt(len(b)) / b.mean() * 100


def one(dim, work, v, case, nrun, neq, limit_v2, limit_kurt, limit_rho, viscous="B", isotropic=False):
    s = SETUPS[dim]
    wd = os.path.join(work, f"{dim}d{viscous}{'_iso' if isotropic else ''}")
    run(SCRIPT, wd, dict(dim=dim, nrun=nrun, neq=neq, viscous=viscous, isotropic="yes" if isotropic else "no",
                         **s))
    form = viscous + (" isotropic" if isotropic else "")
    avg = read_fix_ave_time(os.path.join(wd, "averages.dat"))[-1]
    v2, vx2, vx4, rho = avg[1], avg[2], avg[3], avg[4]
    mass = s["dx"] ** dim
    v2_ref = dim * s["T"] / mass
    err_se = block_error(os.path.join(wd, "blocks.dat"))
    v.check(case, v2, v2_ref, limit_v2, what=f"{dim}D form {form} <v^2> (block s.e. {err_se:.2g}%)")
    v.check(case, vx4 / vx2 ** 2, 3.0, limit_kurt, what=f"{dim}D form {form} velocity kurtosis")
    v.check(case, rho, 1.0, limit_rho, what=f"{dim}D form {form} mean density")
    return wd, v2_ref / dim


def quick(work, v):
    for dim in (2, 3):
        one(dim, work, v, NAME + "-quick", nrun=2000, neq=1000, limit_v2=4.0, limit_kurt=4.0,
            limit_rho=0.5)
    # form B with the isotropy weight (2D): the same noise weight keeps equipartition
    one(2, work, v, NAME + "-quick", nrun=2000, neq=1000, limit_v2=4.0, limit_kurt=4.0,
        limit_rho=0.5, isotropic=True)


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    k = 0
    for dim in (2, 3):
        for form in ("B", "A"):
            wd, vx2_ref = one(dim, work, v, NAME, nrun=40000, neq=5000, limit_v2=2.0,
                              limit_kurt=2.0, limit_rho=0.5, viscous=form)
            centres, counts = read_histogram(os.path.join(wd, "histogram.dat"))
            width = centres[1] - centres[0]
            pdf = counts / (counts.sum() * width)
            x = np.linspace(centres[0], centres[-1], 400)
            ax = axes[k]
            ax.semilogy(centres, pdf, "o", ms=3, label="SDPD")
            ax.semilogy(x, np.exp(-x ** 2 / (2 * vx2_ref)) / np.sqrt(2 * np.pi * vx2_ref), "k-",
                        label="Maxwell-Boltzmann")
            ax.set_title(f"{dim}D, viscous form {form}")
            ax.set_xlabel("v_x")
            ax.legend(fontsize=8)
            k += 1
    axes[0].set_ylabel("PDF")
    save_png(fig, os.path.join(results_dir(NAME), "velocity_pdf.png"))
