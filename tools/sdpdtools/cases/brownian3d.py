"""T2: a free Brownian sphere (radius a = 1) in a periodic box of thermal SDPD fluid.

Reduced from validation.md's L = 5 to make it affordable here (a 3D step costs
~5 us per particle, and the cost of a run of fixed length in units of the box's
slowest-mode time tau = L^2/(4 pi^2 nu) grows as L^5 at fixed dx): L = 3.5
(C = 4 pi/(3 L^3) = 0.0977, where Zick & Homsy's exact drag and the series of
validation.md agree to 0.06 %), a/dx = 4.3 (bcc fluid of 12 cells per side; the
boundary shell, r_c = 0.92 thick, fills most of the sphere), kB T = 1, c = 15
v_th as T1, nu = 20, where the viscous and the acoustic time step limits meet.
Re = V_th a/nu = 0.02, Ma = V_th/c = 0.004, Sc = nu/D ~ 10^5.

The sphere's centre, velocity and three boundary particles (tracers on arms
along x, y and z) are written every 10 steps; the angular velocity is the least
squares solution of v_k - V = omega x r_k over the three arms, and its time
integral is the rotation vector whose MSD gives D_r.

Checks, each with a standard error from block averages pooled over the runs
(every run cut into BLOCKS contiguous pieces):
- <V_x^2> (mean over the three axes) against Maxwell-Boltzmann with the full
  sphere mass M = 4 pi/3 and zero total momentum, kB T (1/M - 1/M_total), 3 %;
- <omega_x^2> against kB T / I, I = 2/5 M a^2, 3 %;
- D (slope of the time-origin averaged MSD over 4 ... 12 tau, as T1) against
  kB T/(6 pi eta a lambda), lambda Zick & Homsy's periodic-array drag factor
  (drag3d.reference), 3 %, with its standard error, which must be below 3 %;
- D against the Einstein relation with the drag K_dx this model has at the same
  dx (a T = 0 drag run, drag3d's), 3 standard errors: the thermal scheme alone;
- printed: D_r beside the unbounded kB T/(8 pi eta a^3).
In a periodic box with zero total momentum the Einstein relation is
D = kB T V/(g M_total) for the fixed-sphere drag run driven by a body force g on
the fluid, V the mean velocity over the whole cell; that is kB T/(eta K) with K
as drag3d and Zick & Homsy define it (F = g M_total).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, data_atoms, run, read_rows
from .brownian import BLOCKS, FIT, SCRIPT, finished_run

NAME = "brownian3d"
SUMMARY = "T2: Brownian sphere: Maxwell-Boltzmann with the full mass and inertia, D vs Zick & Homsy's drag"
BUILDER = os.path.join(TOP, "tools", "build_suspension")
L, NU, KT = 3.5, 20.0, 1.0
CELLS = 12                               # bcc cells per side
DX = L / (CELLS * 2.0 ** (1.0 / 3.0))
SPHERE = 4.0 * math.pi / 3.0
C = SPHERE / L ** 3
TAU = L * L / (4 * math.pi ** 2 * NU)
# full runs: independent seeds of TEND time units each, one per core
SEEDS = (2468, 1357)
TEND = 84.0


def tracers(atoms, centre):
    """IDs of three outermost boundary particles, on arms closest to +x, +y, +z"""
    ids = np.array([int(w[0]) for w in atoms if w[2] == "2"])
    r = np.array([[float(x) for x in w[3:6]] for w in atoms if w[2] == "2"]) - centre
    norm = np.linalg.norm(r, axis=1)
    outer = norm > norm.max() - 0.5 * DX
    return [int(ids[outer][np.argmax(r[outer, k] / norm[outer])]) for k in range(3)]


def simulate(work, tend, seed, nprocs=1):
    """Run (or reuse the finished run in work with the same tend) and read it."""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.sphere")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "3", "--box", repr(L), repr(L), repr(L),
                    "--dx", repr(DX), "--rc", repr(4.0 * DX), "--radius", "1",
                    "--at", repr(L / 2), repr(L / 2), repr(L / 2), "--fluid", "bcc", "-o", data],
                   check=True, capture_output=True)
    atoms = data_atoms(data)
    t1, t2, t3 = tracers(atoms, np.full(3, L / 2))
    nfluid = sum(w[2] == "1" for w in atoms)
    if not finished_run(work, tend):
        run(SCRIPT, work, dict(data=data, dim=3, L=L, dx=DX, nu=NU, T=KT, tracer=t1, tracer2=t2, tracer3=t3,
                             tend=tend, seed=seed), nprocs=nprocs)
    return trajectory(os.path.join(work, "trajectory.dat"), nfluid * DX ** 3 + SPHERE)


def trajectory(path, total_mass):
    """Columns of trajectory.dat as arrays: t, centre x (n, 3), velocity v (n, 3),
    angular velocity omega (n, 3), rotation vector phi (n, 3, the time integral of
    omega) and total_mass."""
    rows = np.array(read_rows(path))
    t, x, v = rows[:, 0], rows[:, 1:4], rows[:, 4:7]
    A = np.zeros((len(t), 3, 3))
    b = np.zeros((len(t), 3))
    for k in range(3):
        cols = rows[:, 7 + 6 * k:13 + 6 * k]
        arm = cols[:, 0:3] - x
        arm -= L * np.round(arm / L)          # the tracer's position is wrapped
        rel = cols[:, 3:6] - v
        # least squares for rel = omega x arm: (|r|^2 I - r r^T) omega = r x rel
        A += np.einsum("n,ij->nij", np.sum(arm * arm, axis=1), np.eye(3)) - np.einsum("ni,nj->nij", arm, arm)
        b += np.cross(arm, rel)
    omega = np.linalg.solve(A, b[:, :, None])[:, :, 0]
    dt = np.diff(t)[:, None]
    phi = np.concatenate((np.zeros((1, 3)), np.cumsum(0.5 * (omega[1:] + omega[:-1]) * dt, axis=0)))
    return dict(t=t, x=x, v=v, omega=omega, phi=phi, total_mass=total_mass)
