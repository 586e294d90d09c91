"""Fluid benchmark: the same periodic fluid (same particles, cutoff, time step)
run with sdpd/quintic and with LAMMPS's own SPH/SDPD styles, alternating."""
import os
import re

from .lammps import run

# per-style pieces of the input: atom style, pair/fix lines; {T} {eta} {c} {rc} {m} {dim}
STYLES = {
    "sdpd/quintic-B-T": dict(atom="atomic", thermal=True, lines="""
pair_style sdpd/quintic {T} {eta} 4711
pair_coeff 1 1 1.0 {c} {rc}
fix nve all nve"""),
    "sdpd/quintic-A-T": dict(atom="atomic", thermal=True, lines="""
pair_style sdpd/quintic {T} {eta} 4711 viscous A
pair_coeff 1 1 1.0 {c} {rc}
fix nve all nve"""),
    "sdpd/quintic-B-0": dict(atom="atomic", thermal=False, lines="""
pair_style sdpd/quintic 0.0 {eta} 4711
pair_coeff 1 1 1.0 {c} {rc}
fix nve all nve"""),
    "sdpd/taitwater/isothermal": dict(atom="sph", thermal=True, lines="""
set group all sph/rho 1.0
pair_style sdpd/taitwater/isothermal {T} {eta} 4711
pair_coeff 1 1 1.0 {c} {rc}
fix sph all sph"""),
    "sph/taitwater/morris": dict(atom="sph", thermal=False, lines="""
set group all sph/rho 1.0
pair_style sph/taitwater/morris
pair_coeff 1 1 1.0 {c} {eta} {rc}
fix sph all sph"""),
    "rheo-quintic-rhosum": dict(atom="rheo", thermal=False, lines="""
set group all rheo/rho 1.0
set group all rheo/status 0
pair_style rheo {rc}
pair_coeff * *
fix rheo all rheo {rc} quintic 0 rho/sum density 1.0 speed/sound {c}
fix visc all rheo/viscosity * constant {eta}
fix pres all rheo/pressure * tait/water"""),
}

TEMPLATE = """# benchmark fluid: {style}
units lj
dimension {dim}
atom_style {atom}
atom_modify map array
boundary p p p
comm_modify vel yes
lattice {lattice} {latt_density}
region box block 0 {n} 0 {n} {zlo} {zhi}
create_box 1 box
create_atoms 1 box
mass 1 {m}
velocity all create {Tv} 1234 mom yes loop geom
# a small disorder: on a perfect lattice the cutoff tests are perfectly predictable
displace_atoms all random {jitter} {jitter} {jitterz} 4321 units box
neighbor {skin} bin
neigh_modify delay 0 every 1 check yes
{lines}
{enforce2d}
timestep {dt}
thermo 0
run 10
run {nsteps}
"""


def make_input(path, style, dim, n, nsteps):
    dx = 1.0
    h = (1.5 if dim == 2 else 1.33) * dx
    rc = 3 * h
    eta, c = 1.0, 10.0
    m = dx ** dim
    T = 1e-3
    spec = STYLES[style]
    text = TEMPLATE.format(
        style=style, dim=dim, atom=spec["atom"], lattice="sq" if dim == 2 else "sc",
        latt_density=1.0, n=n, zlo=-0.5 if dim == 2 else 0, zhi=0.5 if dim == 2 else n, m=m,
        Tv=T, skin=0.3 * dx, lines=spec["lines"].format(T=T if spec["thermal"] else 0, eta=eta, c=c,
                                                         rc=rc),
        enforce2d="fix 2d all enforce2d" if dim == 2 else "", dt=0.002, nsteps=nsteps,
        jitter=0.2 * dx, jitterz=0.0 if dim == 2 else 0.2 * dx)
    with open(path, "w") as f:
        f.write(text)
    return rc


def parse(logtext):
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                      logtext)[-1]
    neigh = re.findall(r"Total # of neighbors = (\d+)", logtext)[-1]
    pair = re.findall(r"^Pair\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", logtext, re.M)
    seconds, procs, steps, atoms = float(loop[0]), int(loop[1]), int(loop[2]), int(loop[3])
    return dict(seconds=seconds, procs=procs, steps=steps, atoms=atoms, neighbors=int(neigh),
                pair_avg=float(pair[-1]) if pair else float("nan"))


def measure(work, style, dim, n, nsteps, nprocs):
    wd = os.path.join(work, f"{style.replace('/', '_')}_{dim}d_np{nprocs}")
    os.makedirs(wd, exist_ok=True)
    script = os.path.join(wd, "in.bench")
    make_input(script, style, dim, n, nsteps)
    r = parse(run(script, wd, nprocs=nprocs))
    r["ns_atom_step"] = r["seconds"] / (r["atoms"] * r["steps"]) * 1e9
    r["ns_pair"] = r["seconds"] / (r["neighbors"] * r["steps"]) * 1e9
    return r
