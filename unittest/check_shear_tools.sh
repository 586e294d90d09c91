#!/bin/bash
# tools/shear_report and tools/shear_sweep on a tiny shear run (8 x 16 channel,
# 12 disks, 0.12 strain): they run, write their PNGs and tables, and fail with a
# clear message on malformed input.
set -eu
top=$1 lmp=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export SDPD_LMP=$lmp
"$top/tools/shear_sweep" --lx 8 --ly 16 --phi 0.295 --f0 1.0 0.1 --nstrain 0.12 --skip 0.04 --np 1 \
  --dumpevery 500 --out sweep > sweep.out 2>&1 || { cat sweep.out; echo "FAIL: shear_sweep"; exit 1; }
grep -q "^F0 0.1: gamma\* " sweep.out || { echo "FAIL: sweep output"; exit 1; }
test -s sweep/sweep.png && test "$(grep -vc '^#' sweep/sweep.dat)" = 2 || { echo "FAIL: sweep files"; exit 1; }
"$top/tools/shear_report" sweep/F0_1 --skip 0.04 --out report > report.out
grep -q "relative viscosity" report.out || { echo "FAIL: report"; exit 1; }
for png in profile stress pN clusters; do test -s "report/$png.png" || { echo "FAIL: $png.png"; exit 1; }; done
mkdir -p bad && echo "not numbers" > bad/stress.dat
if out=$("$top/tools/shear_report" bad 2>&1); then echo "FAIL: accepted bad input"; exit 1; fi
echo "$out" | grep -q "shear_report: error: bad/stress.dat:1: not numbers" || { echo "FAIL: '$out'"; exit 1; }
if out=$("$top/tools/shear_report" missing 2>&1); then echo "FAIL: accepted a missing folder"; exit 1; fi
echo "$out" | grep -q "no such file" || { echo "FAIL: '$out'"; exit 1; }
echo "shear tools: OK"
