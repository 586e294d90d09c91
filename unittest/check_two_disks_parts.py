"""two_disks.simulate_in_parts: in.two_disks stopped by its wall-time limit and
continued from its restart files, part after part (in the relaxation with the
disks held and in the shear), ends where the same run in one piece does (the
same output strains, relative positions to 1e-5 a: the restarted parts differ
from it by round-off grown in the fluid, 4e-7 a here), and says when it is
done; read_centres keeps the later of the rows a killed part's successor
writes again.
Arguments: tools folder, lmp binary, scratch folder.
Prints "two_disks_parts: OK" when all hold."""
import os
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish, scratch_folder  # noqa: E402
from sdpdtools.cases import two_disks  # noqa: E402

os.environ["SDPD_LMP"] = sys.argv[2]
work = scratch_folder(sys.argv[3])
# the closed start in a 10-box at 4x the case's rate after a relaxation of
# 1.5 time units: ~10 s on one core
settings = dict(box=10.0, gammadot=4 * two_disks.GAMMADOT, relax=1.5, pb="auto")
offset = two_disks.TRAJECTORIES["closed"][0]
strain, whole = two_disks.simulate(os.path.join(work, "whole"), "closed", offset, 1.0, **settings)

parts, done = 0, False
while not done and parts < 30:
    # a second of shear per part
    done, s_parts, r_parts = two_disks.simulate_in_parts(os.path.join(work, "parts"), "closed", offset, 1.0, 1,
                                                         **settings)
    parts += 1
expect(done, f"the parts reach the run's end ({parts} parts)")
folder = two_disks.run_folder(os.path.join(work, "parts"), "closed", two_disks.DX, "")
logs = [open(os.path.join(folder, f"log.part{k + 1}.lammps")).read() for k in range(parts)]
stopped = sum("two_disks: relaxation at step" in log for log in logs)
relaxed_in = sum("f_held" in log for log in logs)     # the relaxation's thermo header
expect(stopped >= 1 and relaxed_in == stopped + 1,
       f"the relaxation ran in {relaxed_in} parts, {stopped} of them stopped by the limit")
expect(parts >= 2, f"the run was split ({parts} parts; a faster machine needs a longer run here)")
expect(np.array_equal(s_parts, strain), f"the same output strains ({len(s_parts)} rows, {len(strain)} in one piece)")
if len(s_parts) == len(strain):
    gap = float(np.max(abs(r_parts - whole)))
    expect(gap < 1e-5, f"relative positions differ by {gap:.2g} a (1e-5)")
again = two_disks.simulate_in_parts(os.path.join(work, "parts"), "closed", offset, 1.0, 1, **settings)
expect(again[0] and len(again[1]) == len(strain), "a finished run is reported done without running again")

# a part killed after strain 0.15, continued from its restart at 0.1
path = os.path.join(work, "resumed.dat")
with open(path, "w") as f:
    f.write("# strain x1 y1 x2 y2\n")
    for s, y in ((0.0, 1.0), (0.05, 1.0), (0.1, 1.0), (0.15, 1.0), (0.1, 2.0), (0.15, 2.0), (0.2, 2.0)):
        f.write(f"{s} 0 0 0 {y}\n")
s, r = two_disks.read_centres(path)
expect(list(s) == [0.0, 0.05, 0.1, 0.15, 0.2] and list(r.imag) == [1.0, 1.0, 2.0, 2.0, 2.0],
       f"rows written again: the later kept ({list(s)}, {list(r.imag)})")
finish("two_disks_parts")
