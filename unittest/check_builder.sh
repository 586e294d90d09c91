#!/bin/bash
# tools/build_suspension: a 2D suspension between walls runs with the printed
# snippet; impossible requests are refused with a clear message.
set -eu
top=$1 lmp=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
b="$top/tools/build_suspension"
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --walls --gap 0.2 --seed 3 \
  -o data.susp | sed 's/ETA/1.0/; s/SEED/7/; s/ C / 2.0 /' > in.susp
# the same seed gives the same file, byte for byte wherever it is written (its
# header names the output without its folder: run reuse keys digest data files)
mkdir -p again
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --walls --gap 0.2 --seed 3 \
  -o "$work/again/data.susp" > /dev/null
cmp -s data.susp again/data.susp || { echo "FAIL: not reproducible"; exit 1; }
# run_snippet NAME STEPS: the printed snippet in.NAME, at rest, for STEPS steps
run_snippet() {
  printf 'velocity       all set 0 0 0\ntimestep       0.0005\nrun            %s\n' "$2" >> "in.$1"
  "$lmp" -in "in.$1" -log "log.$1" -screen none || { grep ERROR "log.$1"; echo "FAIL: $1 run"; exit 1; }
}
run_snippet susp 50
grep -q "3 rigid bodies\|5 rigid bodies" log.susp || { echo "FAIL: bodies"; exit 1; }
expect_error() {
  local msg=$1; shift
  if out=$("$b" "$@" -o bad.data 2>&1); then echo "FAIL: accepted $*"; exit 1; fi
  echo "$out" | grep -q "$msg" || { echo "FAIL: '$out' lacks '$msg'"; exit 1; }
}
expect_error "above the random-placement packing limit" --box 8 8 --dx 0.1 --rc 0.45 --fraction 0.6
expect_error "gap must be >= 0" --box 8 8 --dx 0.1 --rc 0.45 --count 2 --gap -0.1
expect_error "must be smaller than the radius" --box 8 8 --dx 0.1 --rc 1.2 --count 2
expect_error "not a multiple of dx" --box 8.05 8 --dx 0.1 --rc 0.45 --count 2
expect_error "closer than the gap" --box 8 8 --dx 0.1 --rc 0.45 --at 2 4 --at 3.5 4
expect_error "above the lattice packing limit" --box 8 8 --dx 0.1 --rc 0.45 --count 19 --lattice hex
# shifted rows: the densest request that fits keeps every gap >= the one asked for
"$b" --dim 2 --box 16 16 --dx 0.2 --rc 0.9 --radius 1 --count 56 --lattice hex --walls --gap 0.1 \
  -o data.hex > /dev/null || { echo "FAIL: hex lattice at phi = 0.687"; exit 1; }
"$b" --dim 2 --box 22.2 22.2 --dx 0.3 --rc 0.9 --radius 1 --count 100 --lattice hex \
  -o data.hexp > /dev/null || { echo "FAIL: periodic hex lattice"; exit 1; }
# a disordered start at phi = 0.589: hard-disk Monte Carlo from the rows keeps every
# gap >= 0.1 and the disks inside the channel, and moves them off the rows
"$b" --dim 2 --box 16 16 --dx 0.2 --rc 0.9 --radius 1 --count 48 --lattice hex --walls --gap 0.1 \
  -o data.rows > /dev/null
"$b" --dim 2 --box 16 16 --dx 0.2 --rc 0.9 --radius 1 --count 48 --lattice hex --walls --gap 0.1 \
  --mc-sweeps 300 --seed 5 -o data.mc > /dev/null || { echo "FAIL: --mc-sweeps"; exit 1; }
/usr/bin/python3 - data.rows data.mc <<'PY' || exit 1
import sys
import numpy as np
def centres(path):
    rows = [l.split() for l in open(path)]
    start = next(k for k, w in enumerate(rows) if w and w[0] == "Atoms") + 2
    atoms = np.array([[float(w[1]), float(w[3]), float(w[4])] for w in rows[start:] if len(w) >= 6
                      and w[2] == "2"])
    out = []
    for m in sorted(set(atoms[:, 0])):
        if m <= 2:
            continue                     # the walls
        p = atoms[atoms[:, 0] == m, 1:]
        ref = p[0]
        d = p - ref
        d[:, 0] -= 16.0 * np.round(d[:, 0] / 16.0)
        out.append((ref + d.mean(axis=0)) % [16.0, 1e9])
    return np.array(out)
rows, mc = centres(sys.argv[1]), centres(sys.argv[2])
gaps = []
for i in range(len(mc)):
    d = mc - mc[i]
    d[:, 0] -= 16.0 * np.round(d[:, 0] / 16.0)
    r = np.hypot(d[:, 0], d[:, 1])
    r[i] = np.inf
    gaps.append(r.min() - 2.0)
wall = min(mc[:, 1].min() - 1.0, 16.0 - 1.0 - mc[:, 1].max())
# centres that still sit on a row of the lattice (within 0.05 in y)
ys = np.unique(np.round(rows[:, 1], 6))
on_rows = np.mean([np.abs(ys - y).min() < 0.05 for y in mc[:, 1]])
print(f"min gap {min(gaps):.4f}, min wall gap {wall:.4f}, fraction still on a row {on_rows:.2f}")
ok = len(mc) == 48 and min(gaps) >= 0.1 - 1e-6 and wall >= 0.1 - 1e-6 and on_rows < 0.5
sys.exit(0 if ok else 1)
PY
[ $? -eq 0 ] || { echo "FAIL: disordered start"; exit 1; }
expect_error "needs --lattice" --box 16 16 --dx 0.2 --rc 0.9 --count 10 --mc-sweeps 10
# ellipses: every boundary particle's nearest surface point lies on the ellipse,
# along its unit outward normal, at the layer depth; the inertia file holds the
# full ellipse (M = rho0 pi A B, I_zz = M (A^2 + B^2)/4), and fix rigid reads it
"$b" --dim 2 --box 12 12 --dx 0.2 --rc 0.9 --walls --at 6 6 --ellipse 2 1.5 30 -o data.ell \
  | sed 's/ETA/1.0/; s/SEED/7/; s/ C / 2.0 /' > in.ell
/usr/bin/python3 - <<'PY' || { echo "FAIL: ellipse surface data"; exit 1; }
import math
lines = open("data.ell").read().split("\n")
atoms = lines[lines.index("Atoms # bond") + 2:lines.index("Surface")]
surf = lines[lines.index("Surface") + 2:]
pos = {int(l.split()[0]): l.split() for l in atoms if l.strip()}
worst, depths = 0.0, set()
th = math.radians(30)
for l in surf:
    if not l.strip():
        continue
    k, sx, sy, sz, nx, ny, nz = (float(v) for v in l.split())
    a = pos[int(k)]
    if a[1] != "3":
        continue
    x, y = float(a[3]) + sx - 6, float(a[4]) + sy - 6
    u, w = x * math.cos(th) + y * math.sin(th), -x * math.sin(th) + y * math.cos(th)
    # on the ellipse, normal = gradient direction, s - r along the normal
    worst = max(worst, abs((u / 2) ** 2 + (w / 1.5) ** 2 - 1), abs(math.hypot(nx, ny) - 1),
                abs(sx * ny - sy * nx))
    gu, gw = u / 4, w / 2.25
    g = (gu * math.cos(th) - gw * math.sin(th), gu * math.sin(th) + gw * math.cos(th))
    worst = max(worst, abs(g[0] * ny - g[1] * nx) / math.hypot(*g))
    depths.add(round(math.hypot(sx, sy), 6))
assert worst < 1e-6, worst
assert sorted(depths) == [0.1, 0.3, 0.5, 0.7, 0.9], depths
row = [l for l in open("data.ell.inertia") if not l.startswith("#")][1].split()
M = math.pi * 2 * 1.5
assert abs(float(row[1]) - M) < 1e-9 and abs(float(row[7]) - M * 6.25 / 4) < 1e-9, row
PY
grep -q "infile data.ell.inertia" in.ell || { echo "FAIL: snippet without infile"; exit 1; }
run_snippet ell 20
grep -q "Reading rigid body data for 1 bodies" log.ell || { echo "FAIL: infile not read"; exit 1; }
expect_error "smallest radius of curvature" --box 12 12 --dx 0.2 --rc 0.9 --at 6 6 --ellipse 2 1 0
expect_error "2D solids given with --at" --box 12 12 --dx 0.2 --rc 0.9 --count 1 --ellipse 2 1.5 0
# a bcc fluid (3D): nearest neighbours at sqrt(3)/2 of the cell side, dx^3 per
# particle, and the box must hold whole cells
"$b" --dim 3 --box 3.4 3.4 3.4 --dx 0.16866136 --rc 0.7 --radius 1 --count 1 --lattice \
  --fluid bcc -o data.bcc > /dev/null || { echo "FAIL: bcc fluid"; exit 1; }
/usr/bin/python3 - data.bcc <<'PY' || { echo "FAIL: bcc lattice"; exit 1; }
import sys
import numpy as np
rows = [l.split() for l in open(sys.argv[1])]
start = next(k for k, w in enumerate(rows) if w and w[0] == "Atoms") + 2
f = np.array([[float(v) for v in w[3:6]] for w in rows[start:] if len(w) == 9 and w[2] == "1"])
cell, L = 0.16866136 * 2 ** (1 / 3), 3.4
d = f[:200, None, :] - f[None, :, :]
d -= L * np.round(d / L)
r = np.sqrt((d ** 2).sum(-1))
r[r == 0] = np.inf
assert np.allclose(r.min(axis=1), np.sqrt(3) / 2 * cell, atol=1e-8), r.min(axis=1)[:5]
# 2 sites per cell, 16^3 cells, minus those inside the sphere (+ dx/4)
assert abs(len(f) / (2 * 16 ** 3) - (1 - 4 / 3 * np.pi * (1 + 0.25 * 0.16866136) ** 3 / L ** 3)) < 0.01
PY
expect_error "does not divide the box" --dim 3 --box 3.4 3.4 3.4 --dx 0.2 --rc 0.8 --count 1 --fluid bcc
expect_error "for 3D boxes without walls" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --count 1 --fluid bcc
expect_error "clearance must be >= 0" --dim 3 --box 3.4 3.4 3.4 --dx 0.2 --rc 0.8 --count 1 --clearance -0.1
# --clearance 0: the fluid fills the cell up to the surface, so fluid and full sphere hold rho0 L^3 (the
# default quarter spacing leaves a shell of sites out: 2.2 % of the mass in T2's cell)
for c in 0 0.25; do
  "$b" --dim 3 --box 3 3 3 --dx 0.19842513149602495 --rc 0.7937 --count 1 --lattice --fluid bcc \
    --clearance $c -o data.clear$c > /dev/null
done
/usr/bin/python3 - data.clear0 data.clear0.25 <<'PY' || { echo "FAIL: clearance"; exit 1; }
import sys
import numpy as np
L, dx = 3.0, 0.19842513149602495
for path, clearance, deficit in ((sys.argv[1], 0.0, 0.0), (sys.argv[2], 0.25, 0.0214)):
    rows = [l.split() for l in open(path)]
    start = next(k for k, w in enumerate(rows) if w and w[0] == "Atoms") + 2
    f = np.array([[float(v) for v in w[3:6]] for w in rows[start:] if len(w) == 9 and w[2] == "1"])
    r = np.linalg.norm(f - L / 2, axis=1)
    assert r.min() >= 1 + clearance * dx - 1e-9, (path, r.min())
    # the shell between a and a + clearance dx holds lattice sites of mass rho0 dx^3 each
    mass = len(f) * dx ** 3 + 4 / 3 * np.pi
    print(f"clearance {clearance}: 1 - M_total/(rho0 L^3) = {1 - mass / L ** 3:.4f}")
    assert abs(1 - mass / L ** 3 - deficit) < 0.004, (path, mass)
PY
echo "build_suspension: OK"
