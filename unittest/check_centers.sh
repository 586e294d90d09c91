#!/bin/bash
# Centre atoms change nothing in the dynamics (bodies move as without them to
# 1e-10), sit on the body centres (1e-9), and compute msd on them gives the
# bodies' mean square displacement; tools/analyze_msd and tools/analyze_rdf read
# the compute msd / rdf outputs (and refuse malformed files).
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work/with" "$work/without" && cd "$work"
b="$top/tools/build_suspension"
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --gap 0.3 --seed 5 --centers -o data.with > /dev/null
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --gap 0.3 --seed 5 -o data.without > /dev/null
(cd with && "$lmp" -in "$inputs/in.centers" -var data ../data.with -var centers yes -log log -screen none)
(cd without && "$lmp" -in "$inputs/in.centers" -var data ../data.without -log log -screen none)
# the MSD and RDF tools on these outputs, and on malformed input
"$top/tools/analyze_msd" with/msd_t.dat --dt 0.0005 --png msd.png | grep -q "^D = " || { echo "centers: analyze_msd FAIL"; exit 1; }
"$top/tools/analyze_rdf" with/rdf.dat --png rdf.png | grep -q "first peak" || { echo "centers: analyze_rdf FAIL"; exit 1; }
test -s msd.png && test -s rdf.png || { echo "centers: tool plots FAIL"; exit 1; }
echo "1 2 x" > bad.dat
"$top/tools/analyze_msd" bad.dat --dt 1 2>&1 | grep -q "analyze_msd: error: bad.dat:1: not numbers" || { echo "centers: analyze_msd bad input FAIL"; exit 1; }
"$top/tools/analyze_rdf" bad.dat 2>&1 | grep -q "analyze_rdf: error" || { echo "centers: analyze_rdf bad input FAIL"; exit 1; }
/usr/bin/python3 - "$work" <<'PY'
import sys, numpy as np
w = sys.argv[1]
a = np.loadtxt(f"{w}/with/bodies.dat"); b = np.loadtxt(f"{w}/without/bodies.dat")
lines = open(f"{w}/with/centers.dump").read().splitlines()
c = np.array([[float(x) for x in l.split()] for l in lines[9:]])
c = c[np.argsort(c[:, 1])][:, 2:4].ravel()          # by molecule: x, y per body
L = 8.0
d_dyn = np.max(np.abs(a - b))
d_pos = np.max(np.abs((c - a + L / 2) % L - L / 2))
a0 = np.loadtxt(f"{w}/with/bodies0.dat")
msd_bodies = np.mean(np.sum(((a - a0).reshape(3, 2)) ** 2, axis=1))
msd = float(open(f"{w}/with/msd.dat").read())
d_msd = abs(msd - msd_bodies) / msd_bodies
# the data file has 10 decimals: the layer's mass centre is the geometric centre to ~1e-11
ok = d_dyn < 1e-10 and d_pos < 1e-9 and d_msd < 1e-8
print(f"centers: dynamics difference {d_dyn:.3g}, centre atom - body centre {d_pos:.3g}, "
      f"compute msd vs body displacements {d_msd:.3g} ({'PASS' if ok else 'FAIL'})")
PY
