#!/bin/bash
# tools/build_suspension: a 2D suspension between walls runs with the printed
# snippet; impossible requests are refused with a clear message.
set -eu
top=$1 lmp=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
b="$top/tools/build_suspension"
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --walls --gap 0.2 --seed 3 \
  -o data.susp | sed 's/ETA/1.0/; s/SEED/7/; s/ C / 2.0 /' > in.susp
# the same seed gives the same file
"$b" --dim 2 --box 8 8 --dx 0.1 --rc 0.45 --radius 1 --count 3 --walls --gap 0.2 --seed 3 \
  -o data.again > /dev/null
cmp -s <(tail -n +2 data.susp) <(tail -n +2 data.again) || { echo "FAIL: not reproducible"; exit 1; }
cat >> in.susp <<'IN'
velocity       all set 0 0 0
timestep       0.0005
run            50
IN
"$lmp" -in in.susp -log log.susp -screen none || { grep ERROR log.susp; echo "FAIL: run"; exit 1; }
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
echo "build_suspension: OK"
