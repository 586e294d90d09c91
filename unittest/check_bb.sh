#!/bin/bash
# pair sdpd/quintic bb yes (the BB model): boundary particles of different solids
# interact (those of one solid still do not). Two disks approaching (gap 0.1),
# with lubricate/split: momentum of fluid + disks conserved to 1e-12 with bb, and
# the approach changes (measured: with bb the disks end up closer).
set -eu
lmp=$1 inputs=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for bb in no yes; do
  "$lmp" -in "$inputs/in.disks-base" -var INPUTS "$inputs" -var vapproach 0.5 -var nrun 200 \
    -var pairextra "bb $bb" -log log.$bb -screen none
done
/usr/bin/python3 - <<'PY'
import numpy as np
def table(path):
    lines = open(path).read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.split()[:1] == ["Step"])
    rows = []
    for l in lines[k + 1:]:
        p = l.split()
        if not p or not p[0].isdigit():
            break
        rows.append([float(x) for x in p])
    return np.array(rows)
no, yes = table("log.no"), table("log.yes")
drift = np.max(np.abs(yes[:, 2] - yes[0, 2])) / abs(yes[0, 2])
change = abs(yes[-1, 1] - no[-1, 1])
ok = drift < 1e-12 and change > 1e-6
print(f"bb: momentum drift {drift:.3g}, final gap {yes[-1, 1]:.6g} with bb vs {no[-1, 1]:.6g} without "
      f"({'PASS' if ok else 'FAIL'})")
PY
