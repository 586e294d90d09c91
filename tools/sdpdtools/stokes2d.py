"""Two force- and torque-free disks in unbounded simple shear u = (gammadot y, 0),
Stokes flow: the reference for the relative trajectories of validation case M1
(two_disks), computed independently of the SPH model by multipole collocation;
and (squeeze_force) two disks pushed towards each other, the reference of
squeeze2d.

Every 2D Stokes flow is u + i v = phi(z) - z conj(phi'(z)) + conj(psi(z)) with
phi, psi analytic (Goursat). The disturbance of disk m is written with
zeta = (z - c_m)/a as phi_m = sum_{n>=1} A_n zeta^-n, psi_m = sum_{n>=2} B_n zeta^-n:
no logarithms (no net force), no B_1 (its imaginary part is the rotlet, i.e.
the torque; its real part a source). The coefficients and the rigid motion
U_m + i Omega_m (z - c_m) of both disks follow from the no-slip condition at
collocation points on both surfaces (least squares). A lone disk then rotates at
-gammadot/2 and is carried with the flow, the checks in check_stokes2d.
"""
import numpy as np


def _columns(z, c, a, nterms):
    """Velocity of unit coefficients of one disk's multipoles at points z:
    one complex column per real unknown (Re A_n, Im A_n, Re B_n, Im B_n)."""
    zeta = (z - c) / a
    cz = np.conj(zeta)
    cols = []
    for n in range(1, nterms + 1):
        # phi = A zeta^-n; -z conj(phi') with phi'(z) = -n A zeta^-(n+1) / a,
        # z = c + a zeta: the c part is absorbed by psi, keep the scaled form
        t_phi = zeta ** (-n)
        t_conj = n * zeta * cz ** (-n - 1)
        cols.append(t_phi + t_conj)              # Re A_n
        cols.append(1j * t_phi - 1j * t_conj)    # Im A_n
    for n in range(2, nterms + 1):
        t_psi = cz ** (-n)
        cols.append(t_psi)                       # Re B_n
        cols.append(-1j * t_psi)                 # Im B_n
    return cols


def solve(centres, radii, gammadot=1.0, nterms=40, npoints=None, residual=False):
    """Rigid velocities of free disks in shear: returns (U, Omega), U complex
    (ux + i uy) per disk, Omega per disk (counter-clockwise positive); with
    residual=True also the largest no-slip error on 2000 surface points per disk
    (between the collocation points), relative to gammadot * radius."""
    centres = np.asarray(centres, dtype=complex)
    radii = np.asarray(radii, dtype=float)
    nd = len(centres)
    npoints = npoints or 4 * nterms + 8
    theta = 2 * np.pi * (np.arange(npoints) + 0.5) / npoints
    per_disk = 4 * nterms - 2
    nunk = nd * (per_disk + 3)
    rows, rhs = [], []
    for k in range(nd):
        z = centres[k] + radii[k] * np.exp(1j * theta)
        block = np.zeros((npoints, nunk), dtype=complex)
        for m in range(nd):
            cols = _columns(z, centres[m], radii[m], nterms)
            block[:, m * per_disk:(m + 1) * per_disk] = np.array(cols).T
        rigid = nd * per_disk + 3 * k
        block[:, rigid] = -1.0                               # -Ux
        block[:, rigid + 1] = -1j                            # -i Uy
        block[:, rigid + 2] = -1j * (z - centres[k])         # -i Omega (z - c)
        rows.append(block)
        rhs.append(-gammadot * z.imag + 0j)
    M = np.vstack(rows)
    b = np.concatenate(rhs)
    Mr = np.vstack([M.real, M.imag])
    br = np.concatenate([b.real, b.imag])
    sol, *_ = np.linalg.lstsq(Mr, br, rcond=None)
    rig = sol[nd * per_disk:].reshape(nd, 3)
    U, Omega = rig[:, 0] + 1j * rig[:, 1], rig[:, 2]
    if not residual:
        return U, Omega
    worst = 0.0
    for k in range(nd):
        z = centres[k] + radii[k] * np.exp(2j * np.pi * np.arange(2000) / 2000)
        u = gammadot * z.imag + 0j
        for m in range(nd):
            u += np.array(_columns(z, centres[m], radii[m], nterms)).T @ sol[m * per_disk:(m + 1) * per_disk]
        rigid = U[k] + 1j * Omega[k] * (z - centres[k])
        worst = max(worst, float(np.max(abs(u - rigid))) / (abs(gammadot) * radii[k]))
    return U, Omega, worst


def relative_velocity(r, radii=(1.0, 1.0), gammadot=1.0, nterms=None):
    """d(c2 - c1)/dt for disks at -r/2 and +r/2 (r complex)."""
    gap = abs(r) - radii[0] - radii[1]
    if gap <= 0:
        raise ValueError(f"stokes2d: overlapping disks (gap {gap:g})")
    # the collocation needs more terms as the gap closes (~ (a/gap)^1/2 scaling)
    nterms = nterms or int(min(120, max(24, 12 * (min(radii) / gap) ** 0.5)))
    U, _ = solve([-r / 2, r / 2], radii, gammadot, nterms)
    return U[1] - U[0]


def trajectory(r0, times, radii=(1.0, 1.0), gammadot=1.0, max_step=0.05):
    """Relative position c2 - c1 from r0 (complex) at the given increasing times
    (classical RK4, steps of at most max_step between them)."""
    return integrate(lambda z: relative_velocity(z, radii, gammadot), r0, times, max_step)


def integrate(velocity, r0, times, max_step):
    """Solution of dr/dt = velocity(r) from r0 (complex) at the given increasing
    times: classical RK4 with steps of at most max_step between them."""
    r = complex(r0)
    out = [r]
    for t0, t1 in zip(times[:-1], times[1:]):
        n = max(1, int(np.ceil((t1 - t0) / max_step)))
        h = (t1 - t0) / n
        for _ in range(n):
            k1 = velocity(r)
            k2 = velocity(r + 0.5 * h * k1)
            k3 = velocity(r + 0.5 * h * k2)
            k4 = velocity(r + h * k3)
            r += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
        out.append(r)
    return np.array(out)


def _stokeslet(z, c, a):
    """Velocity of the unit log coefficient A of disk c at points z: phi = A log zeta,
    psi = conj(A) log zeta (the only single-valued pair), i.e. a 2D Stokeslet of
    force F = -8 pi eta A on the fluid; columns for Re A and Im A."""
    zeta = (z - c) / a
    ratio = zeta / np.conj(zeta)
    return [2 * np.log(abs(zeta)) - ratio, 2j * np.log(abs(zeta)) + 1j * ratio]


def _rotlet(z, c, a):
    """Velocity of a unit imaginary B_1 of disk c at points z: psi = i zeta^-1, a
    2D rotlet; on the disk it is the rigid rotation Omega = -1/a, and the fluid
    turns the disk with the torque 4 pi eta a per unit coefficient."""
    return -1j / np.conj((z - c) / a)


def opposed_pair(gap, direction, rotation="free", radius=1.0, nterms=None, npoints=None, residual=True):
    """Two equal disks at -d/2 and +d/2 on the x axis moving at unit speed in
    opposite directions, disk 1 along direction (complex: 1 the squeeze, 1j
    sliding past each other), disk 2 against it, in unbounded fluid at rest;
    rotation "free" (torque-free) or "held" (not rotating). The disks carry
    equal and opposite Stokeslets (log terms), so the flow decays at infinity;
    symmetry gives A_2 = -A_1. Returns the force on disk 1 against its motion,
    the torque on it (counter-clockwise; 0 when free) and its rotation rate
    (0 when held), in units of eta V, eta V a and V/a, and the largest no-slip
    error between the collocation points relative to V (None unless residual)."""
    if gap <= 0:
        raise ValueError(f"stokes2d: overlapping disks (gap {gap:g})")
    if rotation not in ("free", "held"):
        raise ValueError(f"stokes2d: rotation must be free or held, got {rotation!r}")
    nterms = nterms or int(min(400, max(30, 20 * (radius / gap) ** 0.5)))
    npoints = npoints or 4 * nterms + 8
    d = 2 * radius + gap
    centres = np.array([-d / 2, d / 2], dtype=complex)
    speeds = np.array([1.0, -1.0]) * direction
    per_disk = 4 * nterms - 2
    nunk = 2 * per_disk + 2 + 2          # multipoles, Re/Im A_1 (A_2 = -A_1), Omega_k or rotlet_k

    def block(k, theta):
        """Fluid minus rigid velocity of every unknown at angles theta on disk k."""
        z = centres[k] + radius * np.exp(1j * theta)
        out = np.zeros((len(theta), nunk), dtype=complex)
        for m in range(2):
            out[:, m * per_disk:(m + 1) * per_disk] = np.array(_columns(z, centres[m], radius, nterms)).T
            sign = 1.0 if m == 0 else -1.0
            for col, values in enumerate(_stokeslet(z, centres[m], radius)):
                out[:, 2 * per_disk + col] += sign * values
            if rotation == "held":
                out[:, 2 * per_disk + 2 + m] = _rotlet(z, centres[m], radius)
        if rotation == "free":
            out[:, 2 * per_disk + 2 + k] = -1j * (z - centres[k])    # -i Omega_k (z - c_k)
        return out

    theta = 2 * np.pi * (np.arange(npoints) + 0.5) / npoints
    M = np.vstack([block(k, theta) for k in range(2)])
    b = np.concatenate([np.full(npoints, speeds[k], dtype=complex) for k in range(2)])
    sol, *_ = np.linalg.lstsq(np.vstack([M.real, M.imag]), np.concatenate([b.real, b.imag]), rcond=None)
    # disk 1 exerts -8 pi eta A_1 on the fluid, so the fluid pushes it with
    # 8 pi eta A_1; against its motion: -8 pi (A_1 conj(direction)).real
    a1 = sol[2 * per_disk] + 1j * sol[2 * per_disk + 1]
    force = -8 * np.pi * (a1 * np.conj(direction)).real
    held = rotation == "held"
    torque = 4 * np.pi * radius * sol[2 * per_disk + 2] if held else 0.0
    omega = 0.0 if held else sol[2 * per_disk + 2]
    if not residual:
        return force, torque, omega, None
    fine = 2 * np.pi * np.arange(2000) / 2000
    worst = max(float(np.max(abs(block(k, fine) @ sol - speeds[k]))) for k in range(2))
    return force, torque, omega, worst


def squeeze_force(gap, radius=1.0, nterms=None, npoints=None, residual=False):
    """Two equal disks approaching each other along x at unit speed each (relative
    speed 2) in unbounded fluid at rest, free to rotate: the force on each
    (along the line of centres, against the motion), in units of eta V
    (opposed_pair). With residual=True also the largest no-slip error between
    the collocation points, relative to V."""
    force, _, _, worst = opposed_pair(gap, 1.0, "free", radius, nterms, npoints, residual)
    return (force, worst) if residual else force


def slide_force(gap, radius=1.0, nterms=None, npoints=None):
    """Two equal disks on the x axis sliding past each other along y at unit
    speed each (relative speed 2), not rotating: (force against the motion,
    torque on disk 1, no-slip error) of opposed_pair, units eta V and eta V a."""
    force, torque, _, worst = opposed_pair(gap, 1j, "held", radius, nterms, npoints)
    return force, torque, worst
