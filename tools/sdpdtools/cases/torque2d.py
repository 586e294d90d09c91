"""B3: torque on a disk held at angular velocity Omega in a shear flow between
walls (box 20 x 20, dx 0.2, eta 8.46, c 15, gammadot 0.10575): the slope
dT/dOmega, 3 % with viscous form B, against the Stokes solution in the same
channel (walls 10 a from the centre, period 20 a along x; boundary integrals,
sdpdtools.stokes_channel): -107.20 and T(0) = -5.642, i.e. 0.8 % and 0.4 % above
the unbounded -4 pi eta a^2 and -2 pi eta a^2 gammadot (printed too); the quick
10 x 10 box: -110.07 (+3.5 %). Session 8 against these: slope -104.29 (-2.7 %),
T(0) -5.500 (-2.5 %), both PASS but closer to the limit than against the
unbounded values (-1.9 %, -2.2 %); quick -106.1 (-3.6 %, limit 5 %).

The pair's default no-slip extrapolation (extrapolate rigid: the fluid velocity
relative to the solid's rigid motion is extrapolated) is checked; the published
form (extrapolate surface: relative to the velocity of the surface point), form
A and form B with the pair's isotropy weight (isotropic yes) are printed for
comparison. Session 7 (same resolution, dx = a/5): rigid
-104.3 against -106.3 (-1.9 %); surface -91.4 (-14 %, the same with the walls at
rest, converging only as ~dx: -11.5 % and -4.2 % at dx = 0.2 and 0.1 in a
10 x 10 box). The torque at Omega = 0 does not depend on the extrapolation.
Longer (tend 20, strain 2.1, by hand with slope(work, "B", 20.0, 0.2, 20.0)):
the slope stays at -105.3 ... -105.7 over the four quarters (-1.0 % at the end),
but T(0) drifts from -5.56 to -5.20 (-7.6 %) as the disturbance reaches the
walls and the shear disorders the fluid lattice; a free disk in the same box
turns at 0.489 gammadot (see jeffery2d). The checks use tend 4. Session 8: the
drift is neither the walls (confined Stokes: a free disk turns at 0.4977 gammadot
in this box) nor inertia; it follows the fluid's lattice, see
results/free_disk.txt. Session 9: the lattice acts through form B's viscosity,
which on the sheared T = 0 fluid lattice is anisotropic and strain-periodic
(1-3 % below eta for shear along the lattice at h = 1.5 dx; the Couette wall
stress of this channel without the disk follows it to 0.1 %, see
doc/pair_sdpd_quintic.rst); the slope and T(0) deficits are of that size. A
held disk at the confined free rate (10 x 10) feels a torque that follows the
Couette wall stress's dips with period 1 in strain. With the pair's isotropy
weight (isotropic yes, printed by the full case) slope and T(0) are -2.02 % and
-1.82 %: most of the held disk's 2-3 % is not the lattice but resolution, and
it cancels in their ratio, the free rate (a free disk with isotropic yes and
beta_max 10 turns at the confined Stokes rate to 0.05 %, results/free_disk.txt).
"""
import math
import os
import subprocess

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png
from .. import stokes_channel

NAME = "torque2d"
SUMMARY = "torque on a disk at angular velocity Omega in shear: slope within 3 % with form B"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.torque2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
ETA, GDOT = 8.46, 0.10575
SLOPE = -4 * math.pi * ETA            # rho = a = 1; T = -4 pi eta (gdot/2 + Omega) unbounded
OMEGAS = (0.0, 0.05)


def confined(L):
    """Stokes slope dT/dOmega and T(0) for the disk at the centre of the L x L channel."""
    t = [stokes_channel.disk_torque(L, L, 1.0, w, eta=ETA, gammadot=GDOT) for w in OMEGAS]
    return (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0]), t[0]


def torque(work, form, omega, L, dx, tend, extrapolate="rigid", isotropic="no"):
    wd = os.path.join(work, f"{form}_{extrapolate}{'_iso' if isotropic == 'yes' else ''}_L{L:g}_W{omega:g}")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.torque")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", repr(L), repr(L), "--dx",
                    repr(dx), "--rc", repr(4.5 * dx), "--radius", "1", "--count", "1", "--lattice",
                    "--walls", "-o", data], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, Omega=omega, L=L, dx=dx, viscous=form, tend=tend,
                         extrapolate=extrapolate, isotropic=isotropic))
    return read_fix_ave_time(os.path.join(wd, "torque.dat"))[-1][1]


def slope(work, form, L, dx, tend, extrapolate="rigid"):
    t = [torque(work, form, w, L, dx, tend, extrapolate) for w in OMEGAS]
    return (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0]), t[0]


def quick(work, v):
    s, _ = slope(work, "B", 10.0, 0.2, 1.5)
    v.check(NAME + "-quick", s, confined(10.0)[0], 5.0, what="form B dT/dOmega (box 10, short run; confined Stokes)")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    variants = (("B", "rigid", "no"), ("B", "surface", "no"), ("A", "rigid", "no"), ("B", "rigid", "yes"))
    torques = {key: [torque(work, key[0], w, 20.0, 0.2, 4.0, key[1], key[2]) for w in OMEGAS]
               for key in variants}
    ref_slope, ref_t0 = confined(20.0)
    print(f"{NAME} Stokes in the 20 x 20 channel: dT/dOmega {ref_slope:.5g}, T(0) {ref_t0:.5g}; unbounded "
          f"{SLOPE:.5g}, {0.5 * SLOPE * GDOT:.5g}", flush=True)
    for (form, extrapolate, iso), t in torques.items():
        s = (t[1] - t[0]) / (OMEGAS[1] - OMEGAS[0])
        if (form, extrapolate, iso) == variants[0]:
            v.check(NAME, s, ref_slope, 3.0, what="form B dT/dOmega (extrapolate rigid; confined Stokes)")
            v.check(NAME, t[0], ref_t0, 3.0, what="form B torque at Omega = 0 (confined Stokes)")
            print(f"{NAME} against unbounded Stokes: dT/dOmega {100 * (s / SLOPE - 1):+.2f} %, "
                  f"T(0) {100 * (t[0] / (0.5 * SLOPE * GDOT) - 1):+.2f} % (information)", flush=True)
        else:
            what = f"form {form} extrapolate {extrapolate}{' isotropic yes' if iso == 'yes' else ''}"
            print(f"{NAME} {what} dT/dOmega: {s:.4g}, T(0) {t[0]:.4g}; reference {ref_slope:.4g}, "
                  f"{ref_t0:.4g}: errors {100 * (s / ref_slope - 1):+.2f} %, {100 * (t[0] / ref_t0 - 1):+.2f} % "
                  "(information)", flush=True)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    grid = [-0.01 + 0.001 * k for k in range(71)]
    ax.plot(grid, [SLOPE * (0.5 * GDOT + w) for w in grid], "k:",
            label="Stokes unbounded, -4 pi eta a^2 (gdot/2 + Omega)")
    ax.plot(grid, [ref_t0 + ref_slope * w for w in grid], "k-", label="Stokes in the 20 x 20 channel")
    for (form, extrapolate, iso), t in torques.items():
        ax.plot(OMEGAS, t, "o--", label=f"SDPD form {form}, extrapolate {extrapolate}"
                f"{', isotropic' if iso == 'yes' else ''}")
    ax.set_xlabel("Omega")
    ax.set_ylabel("torque T")
    ax.legend()
    save_png(fig, os.path.join(results_dir(NAME), "torque2d.png"))
