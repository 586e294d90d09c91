#!/bin/bash
# Polydisperse solids (per-body radius from d_radius): (1) disks of radii 1 and 1.5
# held approaching at -+V: fix lubricate/split adds exactly the 2D correction with
# the reduced radius R = a1 a2/(a1 + a2) to the force on each; (2) free, kicked:
# the momentum of fluid + disks with their own full-solid masses is conserved.
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$top/tools/build_suspension" --dim 2 --box 10 8 --dx 0.1 --rc 0.45 --at 3 4 --at 5.6 4 \
  --radii 1.0 1.5 -o data.poly > /dev/null
# held: approaching at -+V along the line of centres; free: kicked, with a sideways part
disks() { log=$1; shift; "$lmp" -in "$inputs/in.unequal-disks" -var data data.poly -var nsteps 200 \
  -var vx1 0.05 -var vx2 -0.05 "$@" -log "$log" -screen none; }
disks log.fixed.no -var held yes -var withlub no
disks log.fixed.yes -var held yes
disks log.free.yes -var held no -var vy2 0.02
/usr/bin/python3 - "$top/tools" <<'PY'
import math
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from sdpdtools.lammps import thermo_blocks
no, yes, free = (thermo_blocks(open(f"log.{run}").read())[-1] for run in ("fixed.no", "fixed.yes", "free.yes"))
# the lubrication impulse of the last step is taken at its start: gap + 2 V dt
gap, V, eta, a1, a2, sc = yes["v_gap"][-1] + 2 * 0.05 * 0.0005, 0.05, 1.0, 1.0, 1.5, 0.225
R = a1 * a2 / (a1 + a2)
C = lambda s: 0.5 * eta * (3 * math.pi * math.sqrt(2) / 4 * (4 * R / s) ** 1.5 +
                           231 * math.pi * math.sqrt(2) / 80 * (4 * R / s) ** 0.5)
expect = -(C(gap) - C(sc)) * 2 * V           # on disk 1, approaching at relative speed 2V
extra = yes["v_F1x"][-1] - no["v_F1x"][-1]
err = abs(extra - expect) / abs(expect)
drift = (max(np.max(np.abs(free[c] - free[c][0])) for c in ("v_px", "v_py"))
         / math.hypot(free["v_px"][0], free["v_py"][0]))
ok = err < 1e-6 and drift < 1e-12
print(f"polydisperse: lubrication force on disk 1 {extra:.8g} vs reduced-radius formula {expect:.8g} "
      f"(gap {gap:.4g}, rel. error {err:.2g}); momentum drift {drift:.2g} ({'PASS' if ok else 'FAIL'})")
PY
