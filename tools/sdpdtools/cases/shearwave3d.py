"""Transverse shear wave (3D, T = 0): decay rate nu k^2."""
import os
import numpy as np

from . import decay

NAME = "shearwave3d"
SUMMARY = "transverse shear-wave decay in 3D against nu k^2 (limit 2 % at the finest n)"
ETA, RHO0, L = 0.1, 1.0, 1.0
RATE = ETA / RHO0 * (2 * np.pi / L) ** 2
SCRIPT = os.path.join(decay.TOP, "examples", "validation", NAME, "in.shearwave3d")


def quick(work, v):
    res = decay.series(NAME, SCRIPT, [10], work, RATE, dict(tend=0.1))
    decay.verdicts(NAME + "-quick", res, RATE, v, limit_pct=5.0)


def full(work, v):
    res = decay.series(NAME, SCRIPT, [12, 18, 27], work, RATE)
    decay.verdicts(NAME, res, RATE, v, limit_pct=2.0)
    decay.plot(os.path.join(decay.results_dir(NAME), "shearwave3d.png"), NAME, res, RATE,
               "Shear wave, 3D, viscous form B")
