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
= 0.05; 7 strain units (a little more than T/2); the full case at dx = 0.15,
h = 2 dx (below). A disk (A = B = 1.75) in the same
box measures what the walls and the resolution do to a rotation rate (unbounded:
exactly gammadot/2); its factor is printed, not applied.

Reference: the rotation of the ellipse in this channel (walls 6 A from the centre,
period 24 along x) from Stokes flow by boundary integrals (sdpdtools.stokes_channel,
24 angles): p/q 1.8095, p + q 0.9905, half turn 6.624 strain units; Jeffery's
unbounded values (1.778, 1, 6.545) are printed for information. The walls slow
the ellipse by 1-2 % (most when aligned with the flow) and the disk to 0.4951.

Measured (results/): session 4, with the pair's extrapolate surface: p/q = 1.824,
(p + q)/gammadot = 1.021, half turn after 6.43 strain units, the disk at 0.526
gammadot: all turning too fast (the spurious friction of extrapolate surface on
rotating solids, see torque2d). Session 8, with extrapolate rigid (the default),
against the confined reference: p/q 1.8139 (+0.24 %, PASS), (p + q)/gammadot
0.9393 (-5.2 %, FAIL), half turn 6.977 (+5.3 %, FAIL); the disk at 0.4880
(-1.4 % against its confined 0.4951). The shape of the orbit is right, its speed
5 % slow. Session 9 found the two causes (examples/validation/torque2d/results/
free_disk.txt): form B's viscosity on the sheared T = 0 fluid lattice, which is
anisotropic by about 2 % at h = 1.5 dx (0.7 % at 2 dx; doc/pair_sdpd_quintic.rst,
sdpdtools.lattice_viscosity), and resolution. In the 12 x 12 box (Stokes p + q
0.9624) p + q is -7.2 % at dx 0.2, h 1.5 dx; -5.3 % at dx 0.15, h 1.5 dx; -3.6 %
at dx 0.15, h 2 dx. The full case therefore runs at dx 0.15, h = 2 dx (r_c 0.9
as before; about 60 min on one core); the quick one stays at dx 0.2, h 1.5 dx.
Session 9 at dx 0.15, h 2 dx: p/q 1.8068 (-0.15 %, PASS), (p + q)/gammadot
0.9688 (-2.19 %, PASS), half turn 6.772 (+2.23 %, PASS); the disk 0.4923
(-0.57 %). The pair's isotropy weight does less for the ellipse than for a disk
(results/box12.txt).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, data_atoms, run, read_rows
from ..report import results_dir, save_png
from .. import stokes_channel

NAME = "jeffery2d"
SUMMARY = "ellipse (general shape) in shear vs Stokes in the same channel: rate ratio 5 %, p + q and half period 3 %"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.jeffery2d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GAMMADOT = 0.10575
A, B = 2.0, 1.5
# the full case's resolution: h = 2 dx rather than 1.5 dx (form B's viscosity on
# the sheared fluid lattice, see the docstring), r_c = 0.9 as at dx = 0.2
DX_FULL, HDX_FULL = 0.15, 2.0


def simulate(work, name, a, b, nstrain, L=24.0, dx=0.2, gammadot=GAMMADOT, hdx=1.5):
    wd = os.path.join(work, name)
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.ell")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(L), str(L), "--dx", str(dx),
                    "--rc", str(3.0 * hdx * dx), "--walls", "--at", str(L / 2), str(L / 2),
                    "--ellipse", str(a), str(b), "0", "-o", data], check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, tip=tip_atom(data), L=L, dx=dx, gammadot=gammadot, nstrain=nstrain,
                         hdx=hdx))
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


def confined_orbit(L=24.0, nangles=24):
    """Stokes flow in the simulated channel (walls L apart, period L along x,
    sdpdtools.stokes_channel): the ellipse's rotation rate at nangles angles over
    [0, pi), returned as a callable rate(theta) (gammadot = 1; a short Fourier
    series in 2 theta, the rate being pi-periodic), with its p, q (fitted as in
    fit_rates) and the strain to turn by pi."""
    th = math.pi * np.arange(nangles) / nangles
    w = np.array([stokes_channel.ellipse_rotation(L, L, A, B, t) for t in th])
    c = np.fft.rfft(w) / nangles

    def rate(theta):
        theta = np.asarray(theta, dtype=float)
        out = np.full(theta.shape, c[0].real)
        for n in range(1, nangles // 2):
            out += 2.0 * (c[n] * np.exp(2j * n * theta)).real
        return out

    M = np.column_stack([np.sin(th) ** 2, np.cos(th) ** 2])
    (p, q), *_ = np.linalg.lstsq(M, -w, rcond=None)
    fine = np.linspace(0.0, math.pi, 4001)
    half = np.trapezoid(1.0 / np.abs(rate(fine)), fine) if hasattr(np, "trapezoid") else \
        np.trapz(1.0 / np.abs(rate(fine)), fine)
    return rate, p, q, half


def confined_theta(strain, theta0, rate, dstrain=0.005):
    """The confined Stokes orbit theta(strain) from theta0 (RK4)."""
    grid = np.arange(0.0, float(np.max(strain)) + dstrain, dstrain)
    th = np.empty_like(grid)
    th[0] = theta0
    f = lambda t: float(rate(np.array(t)))  # noqa: E731
    for k in range(len(grid) - 1):
        t = th[k]
        k1 = f(t)
        k2 = f(t + 0.5 * dstrain * k1)
        k3 = f(t + 0.5 * dstrain * k2)
        k4 = f(t + dstrain * k3)
        th[k + 1] = t + dstrain * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
    return np.interp(strain, grid, th)


def quick(work, v):
    """0.6 strain units of the ellipse aligned with the flow in a 12-wide box: the
    slow rotation rate (Jeffery's q = B^2/(A^2+B^2) = 0.36 unbounded; Stokes in
    this channel, stokes_channel), 5 %."""
    strain, theta = simulate(work, "ellipse-quick", A, B, 0.6, L=12.0)
    keep = strain > 0.2
    rate = -np.polyfit(strain[keep], theta[keep], 1)[0]
    v.check(NAME + "-quick", rate, -stokes_channel.ellipse_rotation(12.0, 12.0, A, B, 0.0), 5.0,
            what="rotation rate / gammadot of the ellipse aligned with the flow (small box, confined Stokes)")


def full(work, v, runs=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if runs:
        s_e, th_e = read_orientation(runs["ellipse"])
        s_d, th_d = read_orientation(runs["disk"])
    else:
        s_e, th_e = simulate(work, "ellipse", A, B, 7.0, dx=DX_FULL, hdx=HDX_FULL)
        s_d, th_d = simulate(work, "disk", 1.75, 1.75, 2.0, dx=DX_FULL, hdx=HDX_FULL)
    keep = s_d > 0.3
    disk_rate = -np.polyfit(s_d[keep], th_d[keep], 1)[0]
    disk_ref = -stokes_channel.disk_rotation(24.0, 24.0, 1.75)
    print(f"{NAME}: disk (A = B = 1.75) in the same box rotates at {disk_rate:.4f} gammadot "
          f"(Stokes in this channel {disk_ref:.4f}, unbounded 0.5): {100 * (disk_rate / disk_ref - 1):+.2f} % "
          "(information, not applied)", flush=True)
    rate, p_c, q_c, half_c = confined_orbit()
    ref_half = math.pi * (A * A + B * B) / (A * B)
    print(f"{NAME}: Stokes in the 24 x 24 channel: p/q {p_c / q_c:.4f}, p + q {p_c + q_c:.4f}, half turn "
          f"{half_c:.4f}; unbounded (Jeffery) {(A / B) ** 2:.4f}, 1, {ref_half:.4f}", flush=True)
    p, q = fit_rates(s_e, th_e)
    v.check(NAME, p / q, p_c / q_c, 5.0, what="p/q (fastest / slowest rotation rate), confined Stokes")
    v.check(NAME, p + q, p_c + q_c, 3.0, what="(p + q)/gammadot, confined Stokes")
    print(f"{NAME} against Jeffery (unbounded): p/q {100 * (p / q / (A / B) ** 2 - 1):+.2f} %, p + q "
          f"{100 * (p + q - 1):+.2f} % (information)", flush=True)
    t_half = half_turn(s_e, th_e)
    if t_half is None:
        v.check_abs(NAME, 1.0, 0.0, what="the ellipse did not turn by pi")
    else:
        v.check(NAME, t_half, half_c, 3.0, what="strain to turn by pi, confined Stokes")
        print(f"{NAME} half turn against Jeffery's {ref_half:.4f}: {100 * (t_half / ref_half - 1):+.2f} % "
              "(information)", flush=True)
    out_dir = results_dir(NAME)
    ref = jeffery_theta(s_e, th_e[0], A, B)
    ref_c = confined_theta(s_e, th_e[0], rate)
    with open(os.path.join(out_dir, "jeffery2d.dat"), "w") as f:
        f.write(f"# ellipse A = {A}, B = {B}: strain  theta (simulation)  theta (Jeffery)  "
                "theta (Stokes, same channel)  [rad]\n")
        for s, t, r, rc in zip(s_e, th_e, ref, ref_c):
            f.write(f"{s:.5g} {t:.6g} {r:.6g} {rc:.6g}\n")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.plot(s_e, -th_e / math.pi, "o", ms=2, label="SDPD, ellipse 2 x 1.5 (general shape)")
    ax1.plot(s_e, -ref / math.pi, "k:", label="Jeffery (1922), unbounded")
    ax1.plot(s_e, -ref_c / math.pi, "k-", label="Stokes, same channel")
    ax1.plot(s_d, -th_d / math.pi, "s", ms=2, label="SDPD, disk R = 1.75")
    ax1.plot(s_d, 0.5 * s_d / math.pi, "k:", label="gammadot/2")
    ax1.set_xlabel("strain")
    ax1.set_ylabel("-theta / pi")
    ax1.legend(fontsize=8)
    w = -np.gradient(th_e, s_e)
    th = np.mod(th_e, math.pi)
    ax2.plot(th / math.pi, w, ".", ms=2, label="SDPD")
    tt = np.linspace(0, math.pi, 200)
    ax2.plot(tt / math.pi, (A * A * np.sin(tt) ** 2 + B * B * np.cos(tt) ** 2) / (A * A + B * B), "k:",
             label="Jeffery")
    ax2.plot(tt / math.pi, -rate(tt), "k-", label="Stokes, same channel")
    ax2.set_xlabel("theta / pi (mod 1)")
    ax2.set_ylabel("-dtheta/dstrain")
    ax2.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "jeffery2d.png"))
