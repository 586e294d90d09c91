"""Taylor-Green vortex (2D, T = 0, hexagonal lattice): decay rate nu (kx^2 + ky^2)."""
import os

from . import decay
from ..lammps import TOP
from ..report import results_dir

NAME = "tgv2d"
SUMMARY = "Taylor-Green vortex decay in 2D against nu (kx^2+ky^2) (limit 2 % at the finest n)"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.tgv2d")


def quick(work, v):
    decay.verdicts(NAME + "-quick", decay.series(NAME, SCRIPT, [20, 30], work, dict(tend=0.1)), v,
                   limit_pct=3.0)


def full(work, v):
    for form in ("B", "A"):
        res = decay.series(NAME, SCRIPT, [20, 40, 80], os.path.join(work, form), dict(viscous=form))
        decay.verdicts(f"{NAME} form {form}", res, v, limit_pct=2.0)
        decay.plot(os.path.join(results_dir(NAME), f"tgv2d_{form}.png"), res,
                   f"Taylor-Green vortex, 2D hexagonal lattice, viscous form {form}")
