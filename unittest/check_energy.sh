#!/bin/bash
# Energy conservation of the inviscid SDPD fluid (in.energy, 1 time unit):
# - fluid alone: the pair's pe (sum of m u(rho)) plus the kinetic energy is
#   conserved to O(dt^2): below 5e-5 at dt 1e-3, 3-5 times less at dt/2;
# - with a free disk and boundary_pressure hamiltonian: below 2e-4 (the
#   same on 2 ranks to 1e-9), and with walls (planes) beside it below 3e-4;
# - two free disks at a gap of 0.1 (in.energy-two-disks, velocities of
#   T = 0.01, 1 time unit; the gap stays positive): below 1e-3 with the
#   hamiltonian pressure (the solids' mutual pressure terms); the same with
#   the boundary particles' cutoff 1e-8 longer, which takes the pair's scalar
#   density path, follows the vectorised one's energies to 1e-6;
# - with the Neumann boundary pressure (the default) it is not: the control,
#   above 1e-2 everywhere (the boundary term is not an energy's gradient).
set -eu
top=$1 lmp=$2 inputs=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$top/tools/build_suspension" --dim 2 --box 5 5 --dx 0.2 --rc 0.9 --radius 1 --at 2.5 2.5 -o data.disk > /dev/null
"$top/tools/build_suspension" --dim 2 --box 5 5 --dx 0.2 --rc 0.9 --walls --radius 1 --at 2.5 2.5 \
    -o data.walls > /dev/null
"$top/tools/build_suspension" --dim 2 --box 6 5 --dx 0.2 --rc 0.9 --radius 1 --at 1.95 2.5 --at 4.05 2.5 \
    -o data.two > /dev/null
run() {    # name, then -var pairs
  local name=$1; shift
  "$lmp" -in "$inputs/in.energy" -log "log.$name" -screen none "$@" > /dev/null
}
run fluid1 -var solid 0 -var dt 0.001
run fluid2 -var solid 0 -var dt 0.0005
run ham1 -var bp hamiltonian -var dt 0.001
run neu1 -var bp neumann -var dt 0.001
run neu2 -var bp neumann -var dt 0.0005
run hamw -var bp hamiltonian -var data data.walls -var walls 1
run neuw -var bp neumann -var data data.walls -var walls 1
"$lmp" -in "$inputs/in.energy-two-disks" -log log.ham2 -screen none -var bp hamiltonian > /dev/null
"$lmp" -in "$inputs/in.energy-two-disks" -log log.ham2s -screen none -var bp hamiltonian -var rcb 0.90000001 \
    > /dev/null
"$lmp" -in "$inputs/in.energy-two-disks" -log log.neu2d -screen none -var bp neumann > /dev/null
mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in "$inputs/in.energy" -log log.ham1_np2 -screen none \
    -var bp hamiltonian -var dt 0.001 > /dev/null
/usr/bin/python3 - <<'PY'
def column(name, k):
    text = open("log." + name).read().split("Step")[-1].split("Loop time")[0]
    return [float(line.split()[k]) for line in text.splitlines()[1:] if line.strip()]
def energies(name):
    return column(name, 4)
def deviation(name):
    e = energies(name)
    return max(abs(x - e[0]) for x in e) / e[0]
d = {name: deviation(name) for name in ("fluid1", "fluid2", "ham1", "neu1", "neu2", "hamw", "neuw", "ham2",
                                        "ham2s", "neu2d")}
gap = min(column("ham2", 5))
e1, e2 = energies("ham1"), energies("ham1_np2")
ranks = max(abs(a - b) for a, b in zip(e1, e2)) / e1[0]
e3, e4 = energies("ham2"), energies("ham2s")
scalar = max(abs(a - b) for a, b in zip(e3, e4)) / e3[0]
order = d["fluid1"] / d["fluid2"]
checks = [("fluid alone, dt 1e-3", d["fluid1"] < 5e-5), ("fluid alone, second order", 3.0 <= order <= 5.0),
          ("disk, hamiltonian", d["ham1"] < 2e-4), ("disk, hamiltonian, 2 ranks", ranks < 1e-9),
          ("disk and walls, hamiltonian", d["hamw"] < 3e-4),
          ("two disks at a gap of 0.1, hamiltonian", d["ham2"] < 1e-3 and 0.0 < gap < 0.1),
          ("two disks, scalar density path", d["ham2s"] < 1e-3 and len(e4) == len(e3) and scalar < 1e-6),
          ("neumann (not conserved)", min(d["neu1"], d["neu2"], d["neuw"], d["neu2d"]) > 1e-2)]
print(f"energy: largest relative deviation of the total energy over 1 time unit: fluid {d['fluid1']:.3g} "
      f"(dt/2: {d['fluid2']:.3g}, ratio {order:.2f}), disk hamiltonian {d['ham1']:.3g} (2 ranks - 1: {ranks:.2g}), "
      f"disk and walls hamiltonian {d['hamw']:.3g}, two disks hamiltonian {d['ham2']:.3g} (smallest gap {gap:.3g}; "
      f"scalar path {d['ham2s']:.3g}, its difference {scalar:.2g}); "
      f"neumann: disk {d['neu1']:.3g} (dt/2: {d['neu2']:.3g}), with walls {d['neuw']:.3g}, two disks {d['neu2d']:.3g}")
for what, ok in checks:
    print(f"energy: {what}: {'PASS' if ok else 'FAIL'}")
if all(ok for _, ok in checks):
    print("energy: all checks PASS")
PY
