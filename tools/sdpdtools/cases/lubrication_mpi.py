"""fix lubricate/split with many near contacts (8 disks, phi = 0.39, gaps from
0.05 a, kicked in a periodic 2D fluid, T = 0; adaptive implicit sweeps with
tol 1e-4 and repulsion): total momentum of fluid + disks conserved to
round-off (1e-12 relative); 1, 2 and 4 ranks give the same trajectories to
1e-10; explicit sub-stepping (64 per step, stable here) gives the same disk
trajectories as the implicit sweeps to within the sweep tolerance."""
import os
import subprocess

import numpy as np

from ..lammps import TOP, data_atoms, rank_invariance, read_dump_sorted, run, thermo_blocks

NAME = "lubrication_mpi"
SUMMARY = "lubricate/split: momentum to round-off, 1/2/4 ranks identical, implicit = explicit"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.lubrication_mpi")
BUILDER = os.path.join(TOP, "tools", "build_suspension")


def check(work, v, case, nrun):
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.dense")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", "8", "8", "--dx", "0.1",
                    "--rc", "0.45", "--radius", "1", "--count", "8", "--gap", "0.05", "--seed", "3",
                    "-o", data], check=True, capture_output=True)
    logs, ref, worst = rank_invariance(SCRIPT, work, dict(data=data, nrun=nrun))
    drift, sweeps = 0.0, 0.0
    for log in logs:
        t = thermo_blocks(log)[-1]
        for p in ("v_px", "v_py"):
            drift = max(drift, float(np.max(np.abs(t[p] - t[p][0]))) / abs(t[p][0]))
        sweeps = t["f_lub[1]"][-1]
    v.check_abs(case, drift, 1e-12, what=f"relative momentum drift over {nrun} steps "
                f"(mean sweep count {sweeps:.3g})")
    v.check_abs(case, worst, 1e-10,
                what=f"max position difference 1/2/4 ranks after {nrun} steps (fluid and 8 disks)")
    wd = os.path.join(work, "explicit")
    run(SCRIPT, wd, dict(data=data, nrun=nrun, mode="explicit"), nprocs=2)
    _, xyz = read_dump_sorted(os.path.join(wd, "final.dump"))
    # displacement scale: the disks moved by about 0.4 * nrun * dt
    start = read_start(data)
    moved = float(np.max(np.abs(ref - start)))
    v.check_abs(case, float(np.max(np.abs(xyz - ref))) / moved, 1e-3,
                what="implicit (tol 1e-4) vs explicit (64 sub-steps): max position difference / max displacement")


def read_start(data):
    """Unwrapped initial positions of the data file, sorted by atom ID."""
    lines = open(data).read().splitlines()
    box = {}
    for l in lines:
        for ax in "xyz":
            if l.endswith(f"{ax}lo {ax}hi"):
                lo, hi = map(float, l.split()[:2])
                box[ax] = hi - lo
    rows = []
    for p in data_atoms(data):
        img = [int(p[6]), int(p[7]), int(p[8])]
        rows.append([int(p[0])] + [float(p[3 + d]) + img[d] * box["xyz"[d]] for d in range(3)])
    rows.sort()
    return np.array([r[1:] for r in rows])


def quick(work, v):
    check(work, v, NAME + "-quick", 200)


def full(work, v):
    check(work, v, NAME, 1000)
