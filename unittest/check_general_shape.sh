#!/bin/bash
# shape general: the per-particle surface data rotate with their body (a spinning
# disk, 1000 steps: the vectors still point from the centre with the right
# lengths, to 1e-8), on 1 and 2 ranks.
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work/np1" "$work/np2" && cd "$work"
"$top/tools/build_suspension" --dim 2 --box 6 6 --dx 0.1 --rc 0.45 --at 3 3 --surface -o data.gen > /dev/null
(cd np1 && "$lmp" -in "$inputs/in.general-rotation" -var data ../data.gen -log log -screen none)
(cd np2 && mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in "$inputs/in.general-rotation" \
   -var data ../data.gen -log log -screen none)
/usr/bin/python3 - "$work" <<'PY'
import sys, numpy as np
w = sys.argv[1]
worst = 0.0
for run in ("np1", "np2"):
    lines = open(f"{w}/{run}/final.dump").read().splitlines()
    d = np.array([[float(x) for x in l.split()] for l in lines[9:]])
    c = np.loadtxt(f"{w}/{run}/centre.dat")
    rel = d[:, 1:3] - c
    r = np.linalg.norm(rel, axis=1)
    n = rel / r[:, None]
    worst = max(worst, np.max(np.abs(d[:, 5:7] - n)), np.max(np.abs(d[:, 3:5] - (1.0 - r)[:, None] * n)))
# how far the disk turned: the boundary particles against their data-file positions
lines = open(f"{w}/data.gen").read().splitlines()
k = lines.index("Atoms # bond") + 2
start = {}
for l in lines[k:]:
    p = l.split()
    if len(p) < 9:
        break
    if p[2] == "2":
        start[int(p[0])] = (float(p[3]), float(p[4]))
ids = d[:, 0].astype(int)
a0 = np.array([np.arctan2(start[i][1] - 3.0, start[i][0] - 3.0) for i in ids])
a1 = np.arctan2(rel[:, 1], rel[:, 0])
turn = float(np.median((a1 - a0 + np.pi) % (2 * np.pi) - np.pi))
ok = worst < 1e-8 and turn > 0.1
print(f"general shape: turned {turn:.3g} rad; surface data vs the rotated disk, worst {worst:.3g} "
      f"({'PASS' if ok else 'FAIL'})")
PY
