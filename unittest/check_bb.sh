#!/bin/bash
# pair sdpd/quintic bb yes (the BB model): boundary particles of different solids
# interact (those of one solid still do not). Two disks approaching (gap 0.1),
# with lubricate/split: momentum of fluid + disks conserved to 1e-12 with bb, and
# the approach changes (measured: with bb the disks end up closer).
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for bb in no yes; do
  "$lmp" -in "$inputs/in.disks-base" -var INPUTS "$inputs" -var vapproach 0.5 -var nrun 200 \
    -var pairextra "bb $bb" -log log.$bb -screen none
done
/usr/bin/python3 - "$top/tools" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from sdpdtools.lammps import thermo_blocks
no, yes = (thermo_blocks(open(f"log.{bb}").read())[-1] for bb in ("no", "yes"))
drift = np.max(np.abs(yes["v_px"] - yes["v_px"][0])) / abs(yes["v_px"][0])
gap_yes, gap_no = yes["v_gap"][-1], no["v_gap"][-1]
ok = drift < 1e-12 and abs(gap_yes - gap_no) > 1e-6
print(f"bb: momentum drift {drift:.3g}, final gap {gap_yes:.6g} with bb vs {gap_no:.6g} without "
      f"({'PASS' if ok else 'FAIL'})")
PY
