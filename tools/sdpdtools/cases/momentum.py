"""Total linear momentum conserved to 1e-12 (relative to sum m|v|) over 1e4 steps."""
import os
import numpy as np

from ..lammps import TOP, run, thermo_blocks

NAME = "momentum"
SUMMARY = "linear momentum drift < 1e-12 relative over 1e4 steps, T = 0 and T > 0, forms A and B"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.momentum")
LIMIT = 1e-12


def drift(work, T, form, nrun):
    wd = os.path.join(work, f"T{T}_{form}")
    log = run(SCRIPT, wd, dict(T=T, nrun=nrun, viscous=form))
    th = thermo_blocks(log)[-1]
    p = np.hypot(th["v_px"] - th["v_px"][0], th["v_py"] - th["v_py"][0])
    return float(np.max(p / th["v_scale"][0]))


def check(work, v, nrun, case):
    for T in (0.0, 1e-4):
        for form in ("B", "A"):
            v.check_abs(case, drift(work, T, form, nrun), LIMIT,
                        what=f"T={T:g} form {form} relative momentum drift over {nrun} steps")


def quick(work, v):
    check(work, v, 1000, NAME + "-quick")


def full(work, v):
    check(work, v, 10000, NAME)
