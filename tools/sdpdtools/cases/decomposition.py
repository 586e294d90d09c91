"""The same run on 1, 2 and 4 MPI ranks: T = 0 positions equal to 1e-10 after
1000 steps; T > 0 equal up to round-off growth after 50 steps."""
import os
import numpy as np

from ..lammps import TOP, run, read_dump_sorted

NAME = "decomposition"
SUMMARY = "1/2/4 ranks: T = 0 positions agree to 1e-10 after 1000 steps, T > 0 after 50 steps"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.decomposition")


def initial_state(work):
    """One data file for all runs: create_atoms numbers atoms by processor grid."""
    wd = os.path.join(work, "initial")
    run(SCRIPT, wd, dict(make_data="yes"))
    return os.path.join(wd, "initial.data")


def max_difference(work, T, nrun, form, ranks=(1, 2, 4)):
    data = initial_state(work)
    ref = None
    worst = 0.0
    for np_ in ranks:
        wd = os.path.join(work, f"T{T}_{form}_np{np_}")
        run(SCRIPT, wd, dict(T=T, nrun=nrun, viscous=form, data=data), nprocs=np_)
        ids, xyz = read_dump_sorted(os.path.join(wd, "final.dump"))
        if ref is None:
            ref = xyz
        else:
            worst = max(worst, float(np.max(np.abs(xyz - ref))))
    return worst


def check(work, v, case, nrun0):
    for form in ("B", "A"):
        v.check_abs(case, max_difference(work, 0.0, nrun0, form), 1e-10,
                    what=f"T=0 form {form} max position difference 1/2/4 ranks after {nrun0} steps")
        # thermal: random numbers are keyed on tags, so only the summation order differs
        v.check_abs(case, max_difference(work, 1e-4, 50, form), 1e-12,
                    what=f"T>0 form {form} max position difference 1/2/4 ranks after 50 steps")


def quick(work, v):
    check(work, v, NAME + "-quick", 200)


def full(work, v):
    check(work, v, NAME, 1000)
