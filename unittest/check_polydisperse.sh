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
for run in "fixed no" "fixed yes" "free yes"; do
  set -- $run
  "$lmp" -in "$inputs/in.polydisperse" -var data data.poly -var mode $1 -var lub $2 \
    -log log.$1.$2 -screen none
done
/usr/bin/python3 - <<'PY'
import math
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
no, yes, free = table("log.fixed.no"), table("log.fixed.yes"), table("log.free.yes")
# the lubrication impulse of the last step is taken at its start: gap + 2 V dt
gap, V, eta, a1, a2, sc = yes[-1, 1] + 2 * 0.05 * 0.0005, 0.05, 1.0, 1.0, 1.5, 0.225
R = a1 * a2 / (a1 + a2)
C = lambda s: 0.5 * eta * (3 * math.pi * math.sqrt(2) / 4 * (4 * R / s) ** 1.5 +
                           231 * math.pi * math.sqrt(2) / 80 * (4 * R / s) ** 0.5)
expect = -(C(gap) - C(sc)) * 2 * V           # on disk 1, approaching at relative speed 2V
extra = yes[-1, 2] - no[-1, 2]
err = abs(extra - expect) / abs(expect)
drift = max(np.max(np.abs(free[:, c] - free[0, c])) for c in (3, 4)) / math.hypot(free[0, 3], free[0, 4])
ok = err < 1e-6 and drift < 1e-12
print(f"polydisperse: lubrication force on disk 1 {extra:.8g} vs reduced-radius formula {expect:.8g} "
      f"(gap {gap:.4g}, rel. error {err:.2g}); momentum drift {drift:.2g} ({'PASS' if ok else 'FAIL'})")
PY
