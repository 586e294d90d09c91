"""Point-force corrections for a sphere in a laterally periodic slit (3D Stokes),
the reference of wall3d for its actual box.

Brenner's and Faxen's friction factors are for one wall and an unbounded
fluid. wall3d's sphere sits in a channel 0 < y < H, periodic with period L
along x and z, so it also feels the upper wall and its own periodic images.
Those are far from the sphere (several radii), so they are added at the level
of the first reflection, treating the sphere as a point force F at height h:

    1/lambda = [1/lambda_wall(s) + a (c_box(h) - c_wall(h))] / (1 - beta),

with c = 6 pi eta u_reg / F the regular part of the point force's own flow at
its position (the flow minus the free-space Stokeslet), for the periodic slit
(c_box) and for the single wall (c_wall = -9/(8 h) normal to it, -9/(16 h)
along it: Lorentz's values, which the numerics reproduce). beta is the
flux the sphere's own volume carries along the channel when the fluid's mean
velocity is held at zero (in.wall3d's fix momentum), spread as a Poiseuille
profile; it is zero normal to the walls.

c_box is a lattice sum over the lateral wavevectors k = 2 pi (i, j)/L. For each
k the flow of a point force between no-slip walls is solved exactly: the
normal velocity obeys (D^2 - k^2)^2 v = source, the part transverse to k obeys
(D^2 - k^2) w = source, D = d/dy, and the walls add homogeneous solutions that
cancel velocity and slope at y = 0 and H. What the lattice sum misses of the
free-space 1/k tail is the square lattice's Madelung constant of 1/r with a
neutralising background, -3.900265 (Ewald, computed and checked here). Along
the wall the k = 0 mode is the Couette/Poiseuille flow of a force sheet.

The regular part of a point force decays as exp(-2 k h), so sums to k = 40/h
are converged. Checks (unittest/check_slit_stokes.py): the single-wall limits,
Faxen's 1.004 a/l at the midplane of a slit along it, and the approach to the
isolated slit as L grows.
"""
import math

import numpy as np

MADELUNG_SQUARE = -3.9002649200019555   # sum' 1/|R| - background, unit square lattice
KMAX_H = 40.0                           # sums and integrals to k = KMAX_H / h


def madelung_square(alpha=2.0, n=8):
    """Madelung constant of 1/r on the unit square lattice with a neutralising
    background, by Ewald summation (independent of alpha)."""
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    R = np.hypot(i, j).ravel()
    R = R[R > 0]
    erfc = np.vectorize(math.erfc)
    k = 2.0 * math.pi * R
    return float(np.sum(erfc(alpha * R) / R) + np.sum(2.0 * math.pi / k * erfc(k / (2.0 * alpha)))
                 - 2.0 * alpha / math.sqrt(math.pi) - 2.0 * math.sqrt(math.pi) / alpha)


def _wall_matrix(k, H):
    """Velocity and slope at y = 0 and y = H of the homogeneous basis
    exp(-k y), k y exp(-k y), exp(-k (H - y)), k (H - y) exp(-k (H - y)),
    for an array of k (rows: value at 0, slope at 0, value at H, slope at H)."""
    e = np.exp(-k * H)
    kH = k * H
    one, zero = np.ones_like(k), np.zeros_like(k)
    M = np.array([[one, zero, e, kH * e],
                  [-k, k, k * e, k * e * (kH - 1.0)],
                  [e, kH * e, one, zero],
                  [-k * e, k * e * (1.0 - kH), k, -k]])
    return np.moveaxis(M, (0, 1), (1, 2))


def _regular_parts(k, h, H):
    """Regular part at the source (per F/eta) of the flow of a unit point force at
    height h between walls y = 0 and H, per lateral wavevector magnitude k:
    (normal force, normal velocity), (force along k, velocity along k) and
    (force transverse to k, velocity transverse)."""
    k = np.asarray(k, dtype=float)
    g = H - h
    eh, eg = np.exp(-k * h), np.exp(-k * g)
    M = _wall_matrix(k, H)
    # normal force: free v = (1 + k r) exp(-k r)/(4 k), r = |y - h|
    rhs = -np.stack([(1 + k * h) * eh / (4 * k), k * h * eh / 4, (1 + k * g) * eg / (4 * k), -k * g * eg / 4], -1)
    a = np.linalg.solve(M, rhs[..., None])[..., 0]
    normal = a[:, 0] * eh + a[:, 1] * k * h * eh + a[:, 2] * eg + a[:, 3] * k * g * eg
    # force along k: v = -i (F/eta) V with free V = (y - h) exp(-k r)/4, and the
    # velocity along k is (F/eta) dV/dy / k
    rhs = -np.stack([-h * eh / 4, (1 - k * h) * eh / 4, g * eg / 4, (1 - k * g) * eg / 4], -1)
    a = np.linalg.solve(M, rhs[..., None])[..., 0]
    along = -a[:, 0] * eh + a[:, 1] * (1 - k * h) * eh + a[:, 2] * eg + a[:, 3] * (k * g - 1) * eg
    # force transverse to k: free w = exp(-k r)/(2 k), walls add b1 exp(-k y) + b2 exp(-k (H - y))
    e = np.exp(-k * H)
    r1, r2 = -eh / (2 * k), -eg / (2 * k)
    det = 1.0 - e * e
    b1, b2 = (r1 - e * r2) / det, (r2 - e * r1) / det
    transverse = b1 * eh + b2 * eg
    return normal, along, transverse


def _c_from_modes(normal, along, transverse, direction):
    # along the wall the square lattice (and the isotropic integral) averages
    # cos^2 and sin^2 of the wavevector's angle to 1/2
    return normal if direction == "perp" else 0.5 * (along + transverse)


def c_slit(h, H, direction, n=20000):
    """6 pi eta u_reg/F of a point force at height h in the slit 0 < y < H,
    unbounded laterally ('perp': normal to the walls, 'par': along them)."""
    kmax = KMAX_H / min(h, H - h)
    k = (np.arange(n) + 0.5) * (kmax / n)     # midpoint rule; the integrand is smooth at 0
    modes = _regular_parts(k, h, H)
    integrand = k * _c_from_modes(*modes, direction)
    return 6.0 * math.pi * float(np.sum(integrand) * (kmax / n)) / (2.0 * math.pi)


def c_periodic_slit(h, H, L, direction, kmax_h=KMAX_H):
    """6 pi eta u_reg/F at the point force itself, in the slit 0 < y < H with
    period L along both lateral axes (the force and all its images move the
    same way). Along the wall the fluid's net flux is zero (the k = 0 mode is
    the force sheet's Couette flow minus a Poiseuille flow of the same flux).
    The lattice sum stops at k = kmax_h / min(h, H - h)."""
    kmax = kmax_h / min(h, H - h)
    n = int(kmax * L / (2.0 * math.pi)) + 1
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    k = 2.0 * math.pi * np.hypot(i, j).ravel() / L
    k = k[(k > 0) & (k <= kmax)]
    total = np.sum(_c_from_modes(*_regular_parts(k, h, H), direction)) / L ** 2
    free_tail = 0.25 if direction == "perp" else 0.375   # free-space 1/k coefficient per F/eta
    total += free_tail * MADELUNG_SQUARE / (2.0 * math.pi * L)
    if direction == "par":
        g = H - h
        total += (h * g / H - 3.0 * h * h * g * g / H ** 3) / L ** 2
    return 6.0 * math.pi * total


def c_wall(h, direction):
    """Lorentz's single-wall value of 6 pi eta u_reg/F"""
    return -9.0 / 8.0 / h if direction == "perp" else -9.0 / 16.0 / h


def lambda_box(lambda_wall, s, H, L, direction, a=1.0):
    """The friction factor of a sphere at gap s from the lower wall of the
    periodic slit, from its single-wall value lambda_wall (Brenner, Faxen) and
    the point-force corrections of the upper wall and the images (module doc)."""
    h = a + s
    mobility = 1.0 / lambda_wall + a * (c_periodic_slit(h, H, L, direction) - c_wall(h, direction))
    beta = 0.0
    if direction == "par":
        beta = 6.0 * h * (H - h) * (4.0 * math.pi / 3.0 * a ** 3) / (H ** 3 * L ** 2)
    return (1.0 - beta) / mobility
