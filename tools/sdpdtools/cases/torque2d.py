"""B3: torque on a disk held at angular velocity Omega in a shear flow between
walls (box 20 x 20, dx 0.2, eta 8.46, c 15, gammadot 0.10575): the slope
dT/dOmega against -4 pi rho nu a^2, 3 % with viscous form B; form A misses it by
about 50 % (printed for comparison).

STATUS: not yet passing, so not listed in tools/validate. Measured at the
published resolution dx = 0.2 (r_c = 0.9, five rings fill the disk): slope
-91.4 against -106.3 (-14 %); the same -14 % with the walls at rest and no shear;
the torque at Omega = 0 is within 2.2 %. A rotating disk in a periodic box
(12 x 12, eta = 1, dx = 0.1) gives T/Omega within 2.4 % with form B and 52 % low
with form A. In a 10 x 10 box the slope error is -11.5 % at dx = 0.2 and -4.2 %
at dx = 0.1 (T(0) within 1 %): it converges with resolution, but the 3 % of
validation.md at dx = 0.2 is not reached.
Run from tools/: /usr/bin/python3 -c "from sdpdtools.cases import torque2d; print(torque2d.slope('w', 'B', 20.0, 0.2, 4.0))"
"""
import math
import os
import subprocess

from ..lammps import TOP, run, read_fix_ave_time

NAME = "torque2d"
SUMMARY = "torque on a disk at angular velocity Omega in shear: slope within 3 % with form B"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.torque2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
ETA, GDOT = 8.46, 0.10575
SLOPE = -4 * math.pi * ETA            # rho = a = 1; T = -4 pi eta (gdot/2 + Omega) here
OMEGAS = (0.0, 0.05)


def torque(work, form, omega, L, dx, tend):
    wd = os.path.join(work, f"{form}_W{omega:g}")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.torque")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", repr(L), repr(L), "--dx",
                    repr(dx), "--rc", repr(4.5 * dx), "--radius", "1", "--count", "1", "--lattice",
                    "--walls", "-o", data], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, Omega=omega, L=L, dx=dx, viscous=form, tend=tend))
    return read_fix_ave_time(os.path.join(wd, "torque.dat"))[-1][1]


def slope(work, form, L, dx, tend):
    t = [torque(work, form, w, L, dx, tend) for w in OMEGAS]
    return (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0]), t[0]


def quick(work, v):
    s, _ = slope(work, "B", 10.0, 0.2, 1.5)
    v.check(NAME + "-quick", s, SLOPE, 5.0, what="form B dT/dOmega (box 10, short run)")


def full(work, v):
    s, t0 = slope(work, "B", 20.0, 0.2, 4.0)
    v.check(NAME, s, SLOPE, 3.0, what="form B dT/dOmega")
    v.check(NAME, t0, -0.5 * 4 * math.pi * ETA * GDOT, 3.0, what="form B torque at Omega = 0")
    sa, _ = slope(work, "A", 20.0, 0.2, 4.0)
    print(f"{NAME} form A dT/dOmega: {sa:.4g}, reference {SLOPE:.4g}, error "
          f"{100 * abs(sa - SLOPE) / abs(SLOPE):.2g}% (information: form A is not expected to pass)",
          flush=True)
    out = os.path.join(TOP, "examples", "validation", NAME, "results")
    os.makedirs(out, exist_ok=True)
