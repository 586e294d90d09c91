"""Transverse shear wave (3D, T = 0, bcc lattice): decay rate nu k^2."""
import os

from . import decay
from ..lammps import TOP
from ..report import results_dir

NAME = "shearwave3d"
SUMMARY = "transverse shear-wave decay in 3D against nu k^2 (limit 2 % at the finest n)"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.shearwave3d")


def quick(work, v):
    decay.verdicts(NAME + "-quick", decay.series(NAME, SCRIPT, [6, 9], work, dict(tend=0.1)), v,
                   limit_pct=3.0)


def full(work, v):
    for form in ("B", "A"):
        res = decay.series(NAME, SCRIPT, [9, 13, 18], os.path.join(work, form), dict(viscous=form))
        decay.verdicts(f"{NAME} form {form}", res, v, limit_pct=2.0)
        decay.plot(os.path.join(results_dir(NAME), f"shearwave3d_{form}.png"), res,
                   f"Shear wave, 3D bcc lattice, viscous form {form}")
