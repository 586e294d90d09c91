#!/bin/bash
# fix lubricate/split tangential yes (2D): (1) disks of radii 1 and 1.5 held
# sliding past each other at +-V without spin: against the squeeze alone, the
# fix adds the sliding and pumping corrections of TangentialResistance to the
# force along the motion and the torques of both disks (doc page, derivation),
# shifted at the default sc_tangential 0.8 s_c; at a gap between s_c and a
# larger sc_tangential it adds them alone (no squeeze, no fix without them),
# and their virial, r_x F_y over the area, to the pressure's xy (the held
# disks' fluid is the same in both runs; session 41's binary had none);
# (2) free disks kicked across their line of centres: the momentum of fluid +
# disks is conserved with the spin taking part in the implicit sweeps, and 2
# ranks give the run of 1 rank; with one sweep the step's kick spread over the
# sweeps is the kick given first, so both give the same run (the spin solved in
# the sweeps is given back whole, not added to a spin that had the kick already).
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$top/tools/build_suspension" --dim 2 --box 10 8 --dx 0.1 --rc 0.45 --at 3 4 --at 5.6 4 \
  --radii 1.0 1.5 -o data.poly > /dev/null
"$top/tools/build_suspension" --dim 2 --box 10 8 --dx 0.1 --rc 0.45 --at 3 4 --at 5.77 4 \
  --radii 1.0 1.5 -o data.wide > /dev/null
# slide: held, sliding past each other at +-V along y; free: kicked across the line of centres too
launch=""    # or an MPI launcher
data=data.poly
disks() { log=$1; shift; $launch "$lmp" -in "$inputs/in.unequal-disks" -var data $data -var vy1 0.05 \
  -var vy2 -0.05 "$@" -log "$log" -screen none; }
disks log.slide.squeeze -var held yes
disks log.slide.tangential -var held yes -var lub "tangential yes"
data=data.wide disks log.wide.none -var held yes -var withlub no
data=data.wide disks log.wide.tangential -var held yes -var lub "tangential yes sc_tangential 0.3"
disks log.free.tangential -var held no -var lub "tangential yes" -var vx1 0.01
launch="mpirun --allow-run-as-root --oversubscribe -np 2" disks log.free.np2 -var held no -var lub "tangential yes" \
  -var vx1 0.01
for kick in spread first; do
  disks log.one.$kick -var held no -var lub "tangential yes sweeps 1 1 tol 0 kick $kick" -var vx1 0.01
done
/usr/bin/python3 - "$top/tools" <<'PY'
import math
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from sdpdtools.lammps import thermo_blocks
squeeze, tangential, wide_none, wide, free, free2, spread, first = (
    thermo_blocks(open(f"log.{run}").read())[-1]
    for run in ("slide.squeeze", "slide.tangential", "wide.none", "wide.tangential", "free.tangential",
                "free.np2", "one.spread", "one.first"))
V, eta, a1, a2 = 0.05, 1.0, 1.0, 1.5
R = a1 * a2 / (a1 + a2)
delta = (a1 - a2) / (a1 + a2)
def expected(gap, sct):
    cs = math.pi * eta * (math.sqrt(2 * R / gap) - math.sqrt(2 * R / sct))    # sliding; pumping is 4 cs
    # disk 1 at -x of disk 2, moving +y: sliding speed U = 2V, pumping P = delta V
    return {"v_F1y": -(2 * cs + 4 * cs * delta ** 2 / 2) * V,
            "v_T1": -2 * a1 * cs * V * (1 + delta), "v_T2": -2 * a2 * cs * V * (1 - delta)}
# the impulse of the last step is taken at the positions of the step before
cases = [(tangential, squeeze, 0.8 * 0.225), (wide, wide_none, 0.3)]    # s_c = r_c/2 = 0.225
errs = {}
for run, base, sct in cases:
    for k, e in expected(run["v_gap"][-2], sct).items():
        errs[(sct, k)] = (run[k][-1] - base[k][-1], e, abs(run[k][-1] - base[k][-1] - e) / abs(e))
# the held disks' fluid is the same in both runs, so the virial differs by the
# modes' r_x F_y: the lever's x from disk 2 to disk 1 (-(a1 + a2 + gap) at
# the start, when they are level; it stays so as they slide along y) times the
# extra force on disk 1, over the box's area 10 x 8
virial = {}
for run, base, sct in cases:
    got = (run["c_p[4]"][-1] - base["c_p[4]"][-1]) * 80.0
    e = -(a1 + a2 + run["v_gap"][0]) * (run["v_F1y"][-1] - base["v_F1y"][-1])
    virial[sct] = (got, e, abs(got - e) / abs(e))
drift = (max(np.max(np.abs(free[c] - free[c][0])) for c in ("v_px", "v_py"))
         / math.hypot(free["v_px"][0], free["v_py"][0]))
def differ(one, other):
    return max(np.max(np.abs(one[c] - other[c])) / np.max(np.abs(one[c])) for c in ("v_gap", "v_T1", "v_T2"))
ranks, kicks = differ(free, free2), differ(spread, first)
worst = max(err for _, _, err in errs.values())
worst_virial = max(err for _, _, err in virial.values())
ok = worst < 1e-4 and worst_virial < 1e-8 and drift < 1e-12 and ranks < 1e-10 and kicks < 1e-12
print("tangential: extra force/torques " + ", ".join(
    f"{k[2:]} {got:.8g} vs {e:.8g} (sc_tangential {sct:.3g})" for (sct, k), (got, e, _) in errs.items())
    + f" (worst rel. error {worst:.2g}); their virial xy " + ", ".join(
    f"{got:.8g} vs r_x F_y {e:.8g}" for got, e, _ in virial.values()) + f" (worst {worst_virial:.2g}); "
    f"free disks: momentum drift {drift:.2g}, "
    f"2 ranks against 1 {ranks:.2g}; one sweep, kick spread against first {kicks:.2g} ({'PASS' if ok else 'FAIL'})")
PY
