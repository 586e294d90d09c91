#!/usr/bin/python3
"""compute hydrocluster on hand-made 2D configurations with known clusters, on 1
and 4 MPI ranks: a chain across a periodic boundary, a ring across two periodic
boundaries, a pair and an isolated disk; a wall-to-wall chain in a channel and the
same chain with one gap opened. Usage: check_hydrocluster.py TOP LMP INPUTS WORK"""
import os
import subprocess
import sys

import numpy as np

TOP, LMP, INPUTS, WORK = sys.argv[1:5]
sys.path.insert(0, os.path.join(TOP, "tools"))
from sdpdtools.lammps import mpirun_prefix, thermo_blocks  # noqa: E402
BUILDER = os.path.join(TOP, "tools", "build_suspension")
failed = 0


def build(name, box, centres, walls=False):
    path = os.path.join(WORK, f"data.{name}")
    cmd = ["/usr/bin/python3", BUILDER, "--dim", "2", "--box", *map(str, box), "--dx", "0.2",
           "--rc", "0.9", "--radius", "1", "-o", path] + (["--walls"] if walls else [])
    for c in centres:
        cmd += ["--at", *map(str, c)]
    subprocess.run(cmd, check=True, capture_output=True)
    return path


def run(name, data, nprocs, extra):
    wd = os.path.join(WORK, f"{name}-np{nprocs}")
    os.makedirs(wd, exist_ok=True)
    cmd = mpirun_prefix(nprocs) + [LMP, "-in", os.path.join(INPUTS, "in.hydrocluster"), "-log", "log", "-screen", "none",
            "-var", "data", data] + extra
    subprocess.run(cmd, cwd=wd, check=True)
    thermo = thermo_blocks(open(os.path.join(wd, "log")).read())[-1]
    vec = [float(thermo[f"c_hc[{i}]"][0]) for i in range(1, 7)]
    pn = {}
    for line in open(os.path.join(wd, "pn.dat")):
        p = line.split()
        if len(p) == 3 and not line.startswith("#"):
            pn[int(float(p[1]))] = float(p[2])
    d = open(os.path.join(wd, "clusters.dump")).read().splitlines()
    rows = np.array([[float(x) for x in l.split()] for l in d[9:]])
    mol_to_cluster = {}
    for _, mol, cid in rows:
        mol_to_cluster.setdefault(int(mol), set()).add(int(cid))
    return vec, pn, mol_to_cluster


def expect(name, got, want, what):
    global failed
    ok = all(abs(g - w) < 1e-9 for g, w in zip(got, want)) and len(got) == len(want)
    failed += not ok
    print(f"hydrocluster {name} {what}: got {got}, expected {want} {'PASS' if ok else 'FAIL'}")


def case(name, data, extra, vector, pn, clusters):
    for nprocs in (1, 4):
        vec, p, mols = run(name, data, nprocs, extra)
        expect(f"{name} np{nprocs}", vec, vector, "vector")
        expect(f"{name} np{nprocs}", [p.get(n, 0.0) for n in sorted(pn)], [pn[n] for n in sorted(pn)], "p(N)")
        got = [sorted(mols[m]) for m in sorted(clusters)]
        expect(f"{name} np{nprocs}", [c[0] for c in got] + [len(c) for c in got],
               [clusters[m] for m in sorted(clusters)] + [1] * len(clusters), "cluster ID per molecule")


os.makedirs(WORK, exist_ok=True)
# periodic 12 x 12: chain 1-2-3 across x = 12 (gaps 0.02), ring 4-5-6-7 around the
# corner (x, y) = (0, 0) across both boundaries (gaps 0.03), pair 8-9 (gap 0.04),
# isolated 10; disk 11 at gap 0.06 from disk 10 (above the threshold 0.05)
chain = [(11.5, 6.0), (1.52, 6.0), (3.54, 6.0)]
ring = [(11.0, 11.0), (1.03, 11.0), (1.03, 1.03), (11.0, 1.03)]
pair = [(6.5, 2.0), (8.54, 2.0)]
lone = [(6.5, 9.0), (8.56, 9.0)]
data = build("periodic", (12, 12), chain + ring + pair + lone)
n = 11
sizes = [3, 4, 2, 1, 1]
vector = [3, 4, n / len(sizes), sum(s * s for s in sizes) / n, 0, 9 / n]
case("periodic", data, [], vector, {1: 2 / n, 2: 2 / n, 3: 3 / n, 4: 4 / n, 5: 0.0},
     {1: 1, 2: 1, 3: 1, 4: 4, 5: 4, 6: 4, 7: 4, 8: 8, 9: 8, 10: 10, 11: 11})

# no walls: a column of five disks joined to its own image through the y boundary
# (gaps 0.04, box height 10.2) wraps around the box and spans it; in a box 0.2 higher
# the gap through the boundary is 0.24 and the same column does not
column = [(3.0, 1.0 + 2.04 * k) for k in range(5)]
data = build("wrapping", (6, 10.2), column)
case("wrapping", data, [], [1, 5, 5, 5, 1, 1], {5: 1.0}, {1: 1, 3: 1, 5: 1})
data = build("not-wrapping", (6, 10.4), column)
case("not-wrapping", data, [], [1, 5, 5, 5, 0, 1], {5: 1.0}, {1: 1, 3: 1, 5: 1})

# channel 6 x 8.2 with walls at y = 0 and 8.2: four disks in a column, all gaps 0.04
column = [(3.0, 1.04), (3.0, 3.08), (3.0, 5.12), (3.0, 7.16)]
walls = ["-var", "bnd", "f", "-var", "walls", "wall 1 plane 0 1 0 0.0 wall 2 plane 0 -1 0 -8.2"]
data = build("channel", (6, 8.2), column, walls=True)
case("channel", data, walls, [1, 4, 4, 4, 1, 1], {1: 0.0, 4: 1.0}, {3: 3, 4: 3, 5: 3, 6: 3})
# the top disk 0.02 lower: still touching its neighbour (gap 0.02), no longer the top
# wall (gap 0.06): one cluster of 4 that does not span
column[3] = (3.0, 7.14)
data = build("open", (6, 8.2), column, walls=True)
case("open", data, walls, [1, 4, 4, 4, 0, 1], {4: 1.0}, {3: 3, 6: 3})
# wallgap 0.1: the same column touches the top wall again (0.06 < 0.1 a), the pairs'
# threshold stays 0.05 (gap 0.02 in, 0.06 would be out); wallgap 0.03 loses the bottom
# wall too (gap 0.04)
case("open-wallgap", data, walls + ["-var", "hcargs", "wallgap 0.1"], [1, 4, 4, 4, 1, 1], {4: 1.0},
     {3: 3, 6: 3})
data = build("channel", (6, 8.2), [(3.0, 1.04), (3.0, 3.08), (3.0, 5.12), (3.0, 7.16)], walls=True)
case("channel-wallgap", data, walls + ["-var", "hcargs", "wallgap 0.03"], [1, 4, 4, 4, 0, 1], {4: 1.0},
     {3: 3, 6: 3})

# structure factor (keyword sq): the FFT (cloud-in-cell, interlaced, window divided out) against
# the direct sum over the solid centres, within 1 % for the wave vectors with |n| <= M/16
def direct_sq(points, k):
    phase = points @ k
    return (np.cos(phase).sum() ** 2 + np.sin(phase).sum() ** 2) / len(points)


# In a tilted box (xy 3, the centres as they are) the wave vectors are its reciprocal lattice's
M = 64
pts = np.array(chain + ring + pair + lone)
for nprocs, tilt in ((1, 0.0), (4, 0.0), (1, 3.0)):
    wd = os.path.join(WORK, f"sq-np{nprocs}-tilt{tilt}")
    os.makedirs(wd, exist_ok=True)
    subprocess.run(mpirun_prefix(nprocs) + [LMP, "-in", os.path.join(INPUTS, "in.hydrocluster"), "-log", "log", "-screen",
                          "none", "-var", "data", os.path.join(WORK, "data.periodic"), "-var", "hcargs",
                          f"sq {M}", "-var", "tilt", str(tilt)], cwd=wd, check=True)
    rows = []
    for line in open(os.path.join(wd, "pn.dat")):
        p = line.split()
        if len(p) == 5 and not line.startswith("#"):
            rows.append([float(v) for v in p[1:]])
    rows = np.array(rows)
    worst, count = 0.0, 0
    for kx, ky, kz, sk in rows:
        nx, ny = round(kx * 12 / (2 * np.pi)), round((kx * tilt + ky * 12) / (2 * np.pi))    # k.a, k.b
        if abs(nx) <= M // 16 and abs(ny) <= M // 16:
            ref = direct_sq(pts, np.array([kx, ky]))
            worst = max(worst, abs(sk - ref) / max(ref, 1.0))
            count += 1
    ok = count == (2 * (M // 16) + 1) * (M // 16 + 1) and worst < 0.01 and len(rows) == M * (M // 2 + 1)
    failed += not ok
    print(f"hydrocluster sq np{nprocs} xy {tilt}: {len(rows)} wave vectors, worst relative difference from the "
          f"direct sum {worst:.3g} over {count} with |n| <= {M // 16} {'PASS' if ok else 'FAIL'}")
# bad keyword values: a clear error naming the style and the value
for args, message in (("wallgap 0", "ERROR: Compute hydrocluster: wallgap must be > 0, got 0"),
                      ("gap -1", "ERROR: Compute hydrocluster: gap must be > 0, got -1")):
    out = subprocess.run([LMP, "-in", os.path.join(INPUTS, "in.hydrocluster"), "-log", "none", "-var", "data",
                          os.path.join(WORK, "data.periodic"), "-var", "hcargs", args],
                         capture_output=True, text=True)
    ok = out.returncode != 0 and message in out.stdout + out.stderr
    failed += not ok
    print(f"hydrocluster error for '{args}': {'PASS' if ok else 'FAIL'}")
print(f"check_hydrocluster: {'FAIL' if failed else 'OK'}")
sys.exit(1 if failed else 0)
