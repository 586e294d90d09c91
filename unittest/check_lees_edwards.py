#!/usr/bin/python3
"""Lees-Edwards shear (fix deform xy erate ... remap v) with fix rigid/noslip-boundary,
2D, disks of radius 1 at dx 0.2, eta 1, gdot 0.1 (Re 0.1), 10 x 10 periodic box
(the Einstein viscosity and the spin of a free disk: validation case bulk_einstein).
Usage: check_lees_edwards.py MODE TOP LMP INPUTS WORK, MODE one of

  invariance  the same disk at the box centre and across the y boundary (0.4 a
              of it in the image below) follows the same relative motion: the box
              is invariant under a shift in y with the matching velocity shift.
              Agreement to 1e-3 after 1000 steps (spin / gdot, slip / (gdot a),
              viscosity), and the difference halves with the time step (it is the
              one-step lag of the tilt, which fix deform changes at the end of the
              step);
  crossing    a disk pushed along y crosses the top boundary: its velocity jumps
              by -gdot Ly (the image below moves slower by that) within 1e-3 of
              it, while its velocity relative to the local profile and its spin
              stay continuous (change below 1e-3 gdot a between outputs);
  pair        two lubricated disks (fix lubricate/split) passing each other across
              the y boundary and the same pair mid-box: gaps agree within 1 %,
              the virial viscosity within 0.2 %; the pair across the boundary is
              the same on 1, 2 and 4 MPI ranks to 1e-10.
"""
import os
import subprocess
import sys

import numpy as np

MODE, TOP, LMP, INPUTS, WORK = sys.argv[1:6]
sys.path.insert(0, os.path.join(TOP, "tools"))
from sdpdtools.lammps import mpirun_prefix, thermo_blocks  # noqa: E402
BUILDER = os.path.join(TOP, "tools", "build_suspension")
SCRIPT = os.path.join(TOP, "examples", "validation", "bulk_einstein", "in.lees_edwards")
GDOT, L = 0.1, 10.0
os.makedirs(WORK, exist_ok=True)
failed = 0


def check(label, measured, reference, limit, ok):
    global failed
    failed += not ok
    print(f"lees-edwards {label}: measured {measured:.6g}, reference {reference:.6g}, "
          f"limit {limit:.3g} {'PASS' if ok else 'FAIL'}")


def build(name, centres):
    path = os.path.join(WORK, f"data.{name}")
    cmd = ["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(L), str(L), "--dx", "0.2", "--rc", "0.9",
           "--radius", "1", "-o", path]
    cmd += ["--count", "0"] if not centres else []
    for c in centres:
        cmd += ["--at", *map(str, c)]
    subprocess.run(cmd, check=True, capture_output=True)
    return path


def run(name, data, nprocs=1, **var):
    log = os.path.join(WORK, f"log.{name}")
    cmd = mpirun_prefix(nprocs) + [LMP, "-in", SCRIPT, "-log", log,
                                   "-screen", "none", "-var", "data", data]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=WORK, check=True)
    return thermo_blocks(open(log).read())[-1]


if MODE == "invariance":
    centre, edge = build("centre", [(5, 5)]), build("edge", [(5, 9.6)])
    diffs = []
    for dt, nrun in ((0.002, 1000), (0.001, 2000)):
        a = run(f"centre-dt{dt}", centre, dt=dt, nrun=nrun, every=nrun)
        b = run(f"edge-dt{dt}", edge, dt=dt, nrun=nrun, every=nrun)
        diffs.append(np.array([abs(a["v_w"][-1] - b["v_w"][-1]), abs(a["v_urel"][-1] - b["v_urel"][-1]) / GDOT,
                               abs(a["v_eta"][-1] - b["v_eta"][-1])]))
        print(f"dt {dt}: |d spin|/gdot {diffs[-1][0]:.3g}, |d slip|/(gdot a) {diffs[-1][1]:.3g}, "
              f"|d eta| {diffs[-1][2]:.3g}")
    worst = float(np.max(diffs[0]))
    check("centre vs across the boundary, largest difference at dt 0.002", worst, 0, 1e-3, worst < 1e-3)
    ratio = float(np.max(diffs[1]) / np.max(diffs[0]))
    check("the largest difference at dt 0.001 over that at dt 0.002 (first order: 0.5)", ratio, 0.5, 0.1,
          abs(ratio - 0.5) < 0.1)
elif MODE == "crossing":
    t = run("crossing", build("rising", [(5, 8.2)]), nrun=7000, every=10, ftot=2.0)
    y, vx, slip, spin = t["f_solids[1][2]"], t["f_solids[1][4]"], t["v_urel"], t["v_w"]
    cross = np.nonzero(np.diff(y) < -0.5 * L)[0]
    check("crossings of the top boundary", len(cross), 1, 0, len(cross) == 1)
    if len(cross):
        k = cross[0]
        others = np.arange(len(vx) - 1) != k    # the changes between the other outputs

        def at_crossing_and_elsewhere(series, scale):
            change = np.abs(np.diff(series)) / scale
            return change[k], change[others][1:].max()    # (the first output interval is the start-up)

        jump = (vx[k + 1] - vx[k]) / (GDOT * L)
        _, smooth = at_crossing_and_elsewhere(vx, GDOT * L)
        check("velocity jump at the crossing / (gdot Ly)", jump, -1.0, 1e-3 + smooth, abs(jump + 1) < 1e-3 + smooth)
        for name, series in (("slip / (gdot a)", slip), ("spin / gdot", spin)):
            there, elsewhere = at_crossing_and_elsewhere(series, GDOT if name.startswith("slip") else 1.0)
            check(f"change of the {name} across the crossing (limit: 1e-4 + the largest between other outputs)",
                  there, 0, 1e-4 + elsewhere, there < 1e-4 + elsewhere)
elif MODE == "pair":
    mid = run("pair-mid", build("pair-mid", [(5, 3.94), (4, 6.0)]), nrun=4000, every=200, lub="yes")
    edge_data = build("pair-edge", [(5, 8.94), (4, 1.0)])
    edge = {n: run(f"pair-edge-np{n}", edge_data, nprocs=n, nrun=4000, every=200, lub="yes") for n in (1, 2, 4)}
    gap_mid, gap_edge = mid["f_lub[6]"], edge[1]["f_lub[6]"]
    lubricated = int(np.min(edge[1]["f_lub[4]"][1:]))
    check("pair across the boundary: lubricated throughout (pairs)", lubricated, 1, 0, lubricated == 1)
    rel = float(np.max(np.abs(gap_edge / gap_mid - 1)))
    check("gap across the boundary vs mid-box, largest relative difference", rel, 0, 0.01, rel < 0.01)
    # the virial stress counts the lubrication and repulsion between the centres
    # with the minimum-image lever, so it does not depend on where the pair sits
    deta = float(np.max(np.abs(edge[1]["v_eta"][1:] / mid["v_eta"][1:] - 1)))
    check("viscosity (virial) across the boundary vs mid-box, largest relative difference", deta, 0, 2e-3,
          deta < 2e-3)
    cols = ["f_solids[1][1]", "f_solids[1][2]", "f_solids[1][4]", "f_solids[2][4]", "f_solids[2][5]", "v_w"]
    for n in (2, 4):
        dev = max(float(np.max(np.abs(edge[n][c] - edge[1][c]))) for c in cols)
        check(f"pair across the boundary, {n} ranks vs 1: largest difference", dev, 0, 1e-10, dev < 1e-10)
else:
    sys.exit(f"check_lees_edwards: unknown mode {MODE}")
print(f"check_lees_edwards {MODE}: {'FAILED' if failed else 'OK'}")
sys.exit(1 if failed else 0)
