"""MPI invariance with solids: four disks kicked in a periodic 2D fluid (T = 0)
cross rank and periodic boundaries; 1, 2 and 4 ranks give the same body and
fluid trajectories to 1e-10 after 1000 steps."""
import os
import subprocess

from ..lammps import TOP, rank_invariance

NAME = "bodies_mpi"
SUMMARY = "4 disks in a periodic fluid on 1/2/4 ranks: same trajectories to 1e-10 after 1000 steps"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.bodies_mpi")
BUILDER = os.path.join(TOP, "tools", "build_suspension")


def check(work, v, case, nrun):
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.bodies")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", "8", "8", "--dx", "0.1",
                    "--rc", "0.45", "--radius", "1", "--count", "4", "--gap", "0.5", "--seed", "11",
                    "-o", data], check=True, capture_output=True)
    _, _, worst = rank_invariance(SCRIPT, work, dict(data=data, nrun=nrun))
    v.check_abs(case, worst, 1e-10,
                what=f"max position difference 1/2/4 ranks after {nrun} steps (fluid and 4 disks)")


def quick(work, v):
    check(work, v, NAME + "-quick", 200)


def full(work, v):
    check(work, v, NAME, 1000)
