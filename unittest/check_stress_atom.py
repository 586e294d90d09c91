#!/usr/bin/python3
"""compute stress/atom of a suspension sums to the global virial, lubrication included.

Couette flow between walls with three disks of radius 1 near contact (a pair at
gap 0.05 a, one disk 0.05 a above the bottom wall; unittest/inputs/in.stress-atom),
fix lubricate/split with repulsion. The fixes' per-atom virial (each solid's
internal stress on its atoms, and half of each lubrication and repulsion pair
force's virial to each of its two solids, spread over their atoms) must add up to
the global virial pressure: -sum_i s_i / V against compute pressure NULL virial,
xx, yy and xy, within 1e-10 of the largest component, on 1 and 2 MPI ranks, with
pairs lubricated and repelling. Until session 43 the stage's part was global
only and the two differed by up to 0.09 (10 %) in xx.
Usage: check_stress_atom.py TOP LMP INPUTS WORK
"""
import os
import subprocess
import sys

import numpy as np

TOP, LMP, INPUTS, WORK = sys.argv[1:5]
sys.path.insert(0, os.path.join(TOP, "tools"))
from sdpdtools.lammps import mpirun_prefix, thermo_blocks  # noqa: E402
os.makedirs(WORK, exist_ok=True)
data = os.path.join(WORK, "data.stress-atom")
subprocess.run(["/usr/bin/python3", os.path.join(TOP, "tools", "build_suspension"), "--dim", "2", "--box", "8", "8",
                "--dx", "0.2", "--rc", "0.9", "--radius", "1", "--walls", "--at", "2.5", "4", "--at", "4.55", "4",
                "--at", "6.5", "1.05", "-o", data], check=True, capture_output=True)
failed = 0
for nprocs in (1, 2):
    log = os.path.join(WORK, f"log.np{nprocs}")
    subprocess.run(mpirun_prefix(nprocs) + [LMP, "-in", os.path.join(INPUTS, "in.stress-atom"), "-var", "data", data,
                                            "-log", log, "-screen", "none"], cwd=WORK, check=True)
    t = thermo_blocks(open(log).read())[-1]
    scale = max(float(np.max(np.abs(t[c]))) for c in ("c_p[1]", "c_p[2]", "c_p[4]"))
    dev = max(float(np.max(np.abs(t[g] - t[s]))) for g, s in (("c_p[1]", "v_sxx"), ("c_p[2]", "v_syy"),
                                                                ("c_p[4]", "v_sxy")))
    lubricated, repelling = int(np.max(t["f_lub[4]"])), int(np.max(t["f_lub[5]"]))
    ok = dev <= 1e-10 * scale and lubricated >= 2 and repelling >= 1
    failed += not ok
    print(f"stress-atom np{nprocs}: largest |P_virial - (-sum s_i/V)| {dev:.3g} (limit 1e-10 x {scale:.3g}), "
          f"lubricated pairs {lubricated} (>= 2), repelling {repelling} (>= 1) {'PASS' if ok else 'FAIL'}")
print(f"check_stress_atom: {'FAILED' if failed else 'OK'}")
sys.exit(1 if failed else 0)
