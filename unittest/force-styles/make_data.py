#!/usr/bin/python3
"""Write the small fluid data files the harness YAML tests read
(data.sdpd-2d, data.sdpd-3d): a jittered lattice of two particle types with
random velocities. Deterministic (fixed seed); rerun only to change the setup."""
import numpy as np


def write(path, dim, n, dx, seed):
    rng = np.random.default_rng(seed)
    grid = np.meshgrid(*[np.arange(n)] * dim, indexing="ij")
    pos = np.stack([g.ravel() for g in grid], axis=1) * dx + 0.5 * dx
    pos += rng.uniform(-0.12 * dx, 0.12 * dx, pos.shape)
    vel = rng.normal(0.0, 0.1, pos.shape)
    if dim == 2:
        pos = np.column_stack([pos, np.zeros(len(pos))])
        vel = np.column_stack([vel, np.zeros(len(vel))])
    types = 1 + (np.arange(len(pos)) % 3 == 0)
    L = n * dx
    vol = dx ** dim
    with open(path, "w") as f:
        f.write(f"# USER-SDPD harness fluid, {dim}D, made by make_data.py\n\n")
        f.write(f"{len(pos)} atoms\n2 atom types\n\n")
        f.write(f"0 {L} xlo xhi\n0 {L} ylo yhi\n")
        f.write(f"{-0.5 if dim == 2 else 0} {0.5 if dim == 2 else L} zlo zhi\n\n")
        f.write(f"Masses\n\n1 {1.0 * vol}\n2 {1.2 * vol}\n\nAtoms # atomic\n\n")
        for i, (t, p) in enumerate(zip(types, pos)):
            f.write(f"{i + 1} {t} {p[0]:.10f} {p[1]:.10f} {p[2]:.10f} 0 0 0\n")
        f.write("\nVelocities\n\n")
        for i, v in enumerate(vel):
            f.write(f"{i + 1} {v[0]:.10f} {v[1]:.10f} {v[2]:.10f}\n")


if __name__ == "__main__":
    write("data.sdpd-2d", 2, 9, 0.25, 2024)
    write("data.sdpd-3d", 3, 6, 0.25, 2025)
