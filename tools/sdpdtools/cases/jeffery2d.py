"""General shapes, 2D: a freely suspended ellipse in shear against Jeffery's orbit.

A force- and torque-free ellipse (semi-axes A >= B) in simple shear u = gammadot y
rotates as (Jeffery 1922, the 2D case)
    dtheta/dt = -gammadot (A^2 sin^2 theta + B^2 cos^2 theta) / (A^2 + B^2),
slowest when aligned with the flow, fastest across it, and turns by pi in
    T/2 = pi (A^2 + B^2) / (gammadot A B).
Written as dtheta/dt = -p sin^2 theta - q cos^2 theta, Jeffery's p + q = gammadot
and p/q = A^2/B^2: both are fitted to the simulated rotation.

Simulation: the ellipse A = 2, B = 1.5 (smallest radius of curvature B^2/A = 1.125
above r_c = 0.9) given as a general shape (tools/build_suspension --ellipse:
per-particle nearest surface points and normals; full-ellipse mass and inertia by
fix rigid's infile), centred in Couette flow between walls 24 apart (6 A from the
centre), gammadot = 0.10575, eta = 8.46, c = 50, dx = 0.2, Re = gammadot A^2/nu
= 0.05; 7 strain units (a little more than T/2). A disk (A = B = 1.75) in the same
box measures what the walls and the resolution do to a rotation rate (unbounded:
exactly gammadot/2); its factor is printed, not applied.

Measured (results/): session 4, with the pair's extrapolate surface: p/q = 1.824
(+2.6 %), (p + q)/gammadot = 1.021 (+2.1 %), half turn after 6.43 strain units
(-1.75 %), the disk at 0.526 gammadot (+5.3 %): all PASS, but with both bodies
turning too fast. Session 7, with extrapolate rigid (the default now, which
fixes the torque on a spinning disk, B3): p/q = 1.814 (+2.0 %), (p + q)/gammadot
= 0.939 (-6.1 %, FAIL), half turn 6.98 (+6.6 %, FAIL), the disk at 0.488
gammadot (-2.4 %): both bodies now turn too slowly. Not understood yet: the
held disk of torque2d (exact disk shape, dx = a/5, walls 10 a away) predicts a
free rotation rate of -T(0)/slope = 0.499 gammadot. Checked by hand (the
disk run of in.jeffery2d): the same disk given by its exact shape turns at
0.4880 (so not the general-shape description), with beta_max 10 at 0.4895 (not
the cap), and a free disk of radius 1 in torque2d's 20 x 20 box at 0.4894 (so
not the confinement, 6 A vs 10 a). Its rate over successive 0.25-strain windows
is 0.500, 0.498, 0.490, 0.484, 0.490, 0.495, 0.489, 0.479: right while the fluid
is still on its initial lattice (torque2d's runs end at strain 0.42), then ~2 %
slow with +-1 % scatter once the shear has disordered the fluid - the same kind
of lattice dependence as drag3d showed in 3D. Not resolved.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, data_atoms, run, read_rows
from ..report import results_dir, save_png

NAME = "jeffery2d"
SUMMARY = "ellipse (general shape) in shear vs Jeffery's orbit: rate ratio 5 %, half period 3 %"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.jeffery2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GAMMADOT = 0.10575
A, B = 2.0, 1.5


def simulate(work, name, a, b, nstrain, L=24.0, dx=0.2, gammadot=GAMMADOT):
    wd = os.path.join(work, name)
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.ell")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(L), str(L), "--dx", str(dx),
                    "--rc", str(4.5 * dx), "--walls", "--at", str(L / 2), str(L / 2),
                    "--ellipse", str(a), str(b), "0", "-o", data], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, tip=tip_atom(data), L=L, dx=dx, gammadot=gammadot, nstrain=nstrain))
    return read_orientation(os.path.join(wd, "orientation.dat"))


def tip_atom(data):
    """ID of the first boundary particle of the solid (molecule 3): below the tip
    of the major axis (tools/build_suspension --ellipse)."""
    for words in data_atoms(data):
        if words[1] == "3":
            return int(words[0])
    raise RuntimeError(f"{data}: no atom of molecule 3")


def read_orientation(path):
    """strain and the unwrapped angle of the centre-to-tip vector"""
    rows = np.array(read_rows(path))
    theta = np.unwrap(np.arctan2(rows[:, 4] - rows[:, 2], rows[:, 3] - rows[:, 1]))
    return rows[:, 0], theta


def fit_rates(strain, theta, skip=0.3):
    """p, q of dtheta/dstrain = -p sin^2 - q cos^2 (least squares on central
    differences, the first skip strain units of start-up left out)."""
    w = np.gradient(theta, strain)
    keep = strain > skip
    M = np.column_stack([np.sin(theta[keep]) ** 2, np.cos(theta[keep]) ** 2])
    (p, q), *_ = np.linalg.lstsq(M, -w[keep], rcond=None)
    return p, q


def half_turn(strain, theta):
    """strain at which theta has decreased by pi from its start"""
    target = theta[0] - math.pi
    k = np.argmax(theta <= target)
    if theta[k] > target:
        return None
    w = (theta[k - 1] - target) / (theta[k - 1] - theta[k])
    return strain[k - 1] + w * (strain[k] - strain[k - 1])


def jeffery_theta(strain, theta0, a, b):
    """Jeffery's angle at the given strains (gammadot = 1), unwrapped"""
    k = 1.0 / (a * a + b * b)
    c0 = math.atan(a * math.tan(theta0) / b)
    # tan theta = -(b/a) tan(k a b t - c0), made continuous on a fine grid
    fine = np.linspace(0.0, max(float(np.max(strain)), 1e-9), 20001)
    phi = k * a * b * fine - c0
    th = np.unwrap(-np.arctan2(b * np.sin(phi), a * np.cos(phi)))
    th += theta0 - th[0]
    return np.interp(strain, fine, th)


def quick(work, v):
    """0.6 strain units of the ellipse aligned with the flow in a 12-wide box: the
    slow rotation rate q = B^2/(A^2+B^2) of Jeffery's orbit, 10 %."""
    strain, theta = simulate(work, "ellipse-quick", A, B, 0.6, L=12.0)
    keep = strain > 0.2
    rate = -np.polyfit(strain[keep], theta[keep], 1)[0]
    v.check(NAME + "-quick", rate, B * B / (A * A + B * B), 10.0,
            what="rotation rate / gammadot of the ellipse aligned with the flow (small box)")


def full(work, v, runs=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if runs:
        s_e, th_e = read_orientation(runs["ellipse"])
        s_d, th_d = read_orientation(runs["disk"])
    else:
        s_e, th_e = simulate(work, "ellipse", A, B, 7.0)
        s_d, th_d = simulate(work, "disk", 1.75, 1.75, 2.0)
    keep = s_d > 0.3
    disk_rate = -np.polyfit(s_d[keep], th_d[keep], 1)[0]
    print(f"{NAME}: disk (A = B = 1.75) in the same box rotates at {disk_rate:.4f} gammadot "
          f"(unbounded Stokes flow: 0.5): walls and resolution change rates by "
          f"{100 * (disk_rate / 0.5 - 1):+.2f} % (information, not applied)", flush=True)
    p, q = fit_rates(s_e, th_e)
    v.check(NAME, p / q, (A / B) ** 2, 5.0, what="p/q (fastest / slowest rotation rate), Jeffery A^2/B^2")
    v.check(NAME, p + q, 1.0, 3.0, what="(p + q)/gammadot, Jeffery 1")
    t_half = half_turn(s_e, th_e)
    ref_half = math.pi * (A * A + B * B) / (A * B)
    if t_half is None:
        v.check_abs(NAME, 1.0, 0.0, what="the ellipse did not turn by pi")
    else:
        v.check(NAME, t_half, ref_half, 3.0, what="strain to turn by pi, Jeffery pi (A^2+B^2)/(A B)")
    out_dir = results_dir(NAME)
    ref = jeffery_theta(s_e, th_e[0], A, B)
    with open(os.path.join(out_dir, "jeffery2d.dat"), "w") as f:
        f.write(f"# ellipse A = {A}, B = {B}: strain  theta (simulation)  theta (Jeffery)  [rad]\n")
        for s, t, r in zip(s_e, th_e, ref):
            f.write(f"{s:.5g} {t:.6g} {r:.6g}\n")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.plot(s_e, -th_e / math.pi, "o", ms=2, label="SDPD, ellipse 2 x 1.5 (general shape)")
    ax1.plot(s_e, -ref / math.pi, "k-", label="Jeffery (1922)")
    ax1.plot(s_d, -th_d / math.pi, "s", ms=2, label="SDPD, disk R = 1.75")
    ax1.plot(s_d, 0.5 * s_d / math.pi, "k:", label="gammadot/2")
    ax1.set_xlabel("strain")
    ax1.set_ylabel("-theta / pi")
    ax1.legend(fontsize=8)
    w = -np.gradient(th_e, s_e)
    th = np.mod(th_e, math.pi)
    ax2.plot(th / math.pi, w, ".", ms=2, label="SDPD")
    tt = np.linspace(0, math.pi, 200)
    ax2.plot(tt / math.pi, (A * A * np.sin(tt) ** 2 + B * B * np.cos(tt) ** 2) / (A * A + B * B), "k-",
             label="Jeffery")
    ax2.set_xlabel("theta / pi (mod 1)")
    ax2.set_ylabel("-dtheta/dstrain")
    ax2.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "jeffery2d.png"))
