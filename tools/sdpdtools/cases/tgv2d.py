"""Taylor-Green vortex (2D, T = 0): decay rate 2 nu k^2 of the mode amplitude."""
import os
import numpy as np

from . import decay

NAME = "tgv2d"
SUMMARY = "Taylor-Green vortex decay in 2D against 2 nu k^2 (limit 2 % at the finest n)"
ETA, RHO0, L = 0.1, 1.0, 1.0
RATE = 2.0 * ETA / RHO0 * (2 * np.pi / L) ** 2
SCRIPT = os.path.join(decay.TOP, "examples", "validation", NAME, "in.tgv2d")


def quick(work, v):
    res = decay.series(NAME, SCRIPT, [20, 30], work, RATE, dict(tend=0.1))
    decay.verdicts(NAME + "-quick", res, RATE, v, limit_pct=5.0)


def full(work, v):
    res = decay.series(NAME, SCRIPT, [20, 40, 80], work, RATE)
    decay.verdicts(NAME, res, RATE, v, limit_pct=2.0)
    decay.plot(os.path.join(decay.results_dir(NAME), "tgv2d.png"), NAME, res, RATE,
               "Taylor-Green vortex, 2D, viscous form B")
