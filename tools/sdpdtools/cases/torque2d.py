"""B3: torque on a disk held at angular velocity Omega in a shear flow between
walls (box 20 x 20, dx 0.2, eta 8.46, c 15, gammadot 0.10575): the slope
dT/dOmega against -4 pi rho nu a^2, 3 % with viscous form B.

The pair's default no-slip extrapolation (extrapolate rigid: the fluid velocity
relative to the solid's rigid motion is extrapolated) is checked; the published
form (extrapolate surface: relative to the velocity of the surface point) and
form A are printed for comparison. Session 7 (same resolution, dx = a/5): rigid
-104.3 against -106.3 (-1.9 %); surface -91.4 (-14 %, the same with the walls at
rest, converging only as ~dx: -11.5 % and -4.2 % at dx = 0.2 and 0.1 in a
10 x 10 box). The torque at Omega = 0 does not depend on the extrapolation.
Longer (tend 20, strain 2.1, by hand with slope(work, "B", 20.0, 0.2, 20.0)):
the slope stays at -105.3 ... -105.7 over the four quarters (-1.0 % at the end),
but T(0) drifts from -5.56 to -5.20 (-7.6 %) as the disturbance reaches the
walls and the shear disorders the fluid lattice; a free disk in the same box
turns at 0.489 gammadot (see jeffery2d). The checks use tend 4.
"""
import math
import os
import subprocess

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png

NAME = "torque2d"
SUMMARY = "torque on a disk at angular velocity Omega in shear: slope within 3 % with form B"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.torque2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
ETA, GDOT = 8.46, 0.10575
SLOPE = -4 * math.pi * ETA            # rho = a = 1; T = -4 pi eta (gdot/2 + Omega) here
OMEGAS = (0.0, 0.05)


def torque(work, form, omega, L, dx, tend, extrapolate="rigid"):
    wd = os.path.join(work, f"{form}_{extrapolate}_L{L:g}_W{omega:g}")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.torque")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", repr(L), repr(L), "--dx",
                    repr(dx), "--rc", repr(4.5 * dx), "--radius", "1", "--count", "1", "--lattice",
                    "--walls", "-o", data], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, Omega=omega, L=L, dx=dx, viscous=form, tend=tend,
                         extrapolate=extrapolate))
    return read_fix_ave_time(os.path.join(wd, "torque.dat"))[-1][1]


def slope(work, form, L, dx, tend, extrapolate="rigid"):
    t = [torque(work, form, w, L, dx, tend, extrapolate) for w in OMEGAS]
    return (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0]), t[0]


def quick(work, v):
    s, _ = slope(work, "B", 10.0, 0.2, 1.5)
    v.check(NAME + "-quick", s, SLOPE, 5.0, what="form B dT/dOmega (box 10, short run)")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    variants = (("B", "rigid"), ("B", "surface"), ("A", "rigid"))
    torques = {key: [torque(work, key[0], w, 20.0, 0.2, 4.0, key[1]) for w in OMEGAS] for key in variants}
    for (form, extrapolate), t in torques.items():
        s = (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0])
        if (form, extrapolate) == variants[0]:
            v.check(NAME, s, SLOPE, 3.0, what="form B dT/dOmega (extrapolate rigid)")
            v.check(NAME, t[0], -0.5 * 4 * math.pi * ETA * GDOT, 3.0, what="form B torque at Omega = 0")
        else:
            print(f"{NAME} form {form} extrapolate {extrapolate} dT/dOmega: {s:.4g}, reference "
                  f"{SLOPE:.4g}, error {100 * abs(s - SLOPE) / abs(SLOPE):.2g}% (information: not "
                  "expected to pass)", flush=True)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    grid = [-0.01 + 0.001 * k for k in range(71)]
    ax.plot(grid, [SLOPE * (0.5 * GDOT + w) for w in grid], "k-", label="Stokes, 4 pi eta a^2 (gdot/2 - Omega)")
    for (form, extrapolate), t in torques.items():
        ax.plot(OMEGAS, t, "o--", label=f"SDPD form {form}, extrapolate {extrapolate}")
    ax.set_xlabel("Omega")
    ax.set_ylabel("torque T")
    ax.legend()
    save_png(fig, os.path.join(results_dir(NAME), "torque2d.png"))
