"""Benchmarks of fix lubricate/split.

scaling: cost of the lubrication/repulsion stage against the number of solids
    (10^2 ... 10^4 disks on shifted rows at phi = 0.65, every disk with ~6
    lubricated neighbours, random body velocities, no fluid: only the stage's
    own wall time, output 8 of the fix, is used).
dense: the M2 suspension at phi = 0.589 (48 disks, 16 x 16, walls, Couette):
    share of the step spent in the stage (also with tangential yes); splitting at the fluid time step
    against fully explicit integration (lubricate/split explicit 1) at time step
    dt/N, N the smallest stable count found by doubling, for the same physical
    time; and in-step explicit sub-stepping of the lubrication alone.
"""
import math
import os
import re
import subprocess

from .lammps import TOP, run, thermo_blocks

BUILDER = os.path.join(TOP, "tools", "build_suspension")
CONFINED = os.path.join(TOP, "examples", "shear_thickening", "in.shear")

SCALING = """units lj
dimension 2
atom_style bond
atom_modify map array
boundary p p p
comm_modify vel yes
neighbor 0.1 bin
neigh_modify delay 0 every 1 check yes
read_data {data}
group fluid type 1
group boundary type 2
delete_atoms group fluid
velocity boundary create 0.02 4711 loop geom
pair_style sdpd/quintic 0.0 1.0 4711 beta_max 10
pair_coeff * * 1.0 10.0 0.9
fix solids boundary rigid/noslip-boundary molecule shape disk radius 1.0
fix lub boundary lubricate/split solids repulsion 0.01 auto
fix 2d all enforce2d
timestep 0.001
thermo_style custom step f_lub[1] f_lub[4] f_lub[8] f_lub[9]
thermo 0
run 10
run {steps}
"""


def loop_seconds(log):
    return float(re.findall(r"Loop time of ([0-9.eE+-]+) on", log)[-1])


def last_thermo(log, column):
    return float(thermo_blocks(log)[-1][column][-1])


def per_strain(result):
    """Wall time per strain unit of a dense_run result (the runs' step counts are
    rounded up to multiples of 200, so equal strains are not exactly equal)."""
    return result[0] / last_thermo(result[2], "v_strain")


def scaling(work, count, steps=50):
    wd = os.path.join(work, "lub-scaling", str(count))
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.bench")
    side = math.sqrt(count * math.pi / 0.65)
    side = 0.3 * math.ceil(side / 0.3)
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", f"{side:.6f}", f"{side:.6f}",
                    "--dx", "0.3", "--rc", "0.9", "--radius", "1", "--count", str(count),
                    "--lattice", "hex", "-o", data], check=True, capture_output=True)
    script = os.path.join(wd, "in.bench")
    with open(script, "w") as f:
        f.write(SCALING.format(data=data, steps=steps))
    log = run(script, wd)
    stage = last_thermo(log, "f_lub[8]")
    return dict(count=count, steps=steps, stage=stage, pairs=last_thermo(log, "f_lub[4]"),
                sweeps=last_thermo(log, "f_lub[1]"), passes=last_thermo(log, "f_lub[9]"),
                us_body_step=stage / (steps * count) * 1e6)


def dense_data(work):
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.phi589")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", "16", "16", "--dx", "0.2",
                    "--rc", "0.9", "--radius", "1", "--count", "48", "--lattice", "hex", "--walls",
                    "--gap", "0.1", "-o", data], check=True, capture_output=True)
    return data


def dense_run(work, data, tag, strain, **variables):
    """One run of the M2 input; returns (loop seconds, stage seconds, log, mean wall
    stress, final minimum gap) or None if it failed."""
    from .shear import read_stress
    wd = os.path.join(work, tag)
    try:
        log = run(CONFINED, wd, dict(data=data, nstrain=strain, skip=0.0, **variables))
    except RuntimeError:
        return None
    rows = read_stress(os.path.join(wd, "stress.dat"))
    return loop_seconds(log), last_thermo(log, "f_lub[8]"), log, float(rows[:, 2].mean()), float(rows[-1, 4])


def agrees(r, ref):
    """A run that completed is only stable if it gives the converged result: the
    mean wall stress within 5 % and the final minimum gap within 20 % of the
    reference run's (an unstable explicit run can survive by throwing the
    nearest pairs apart)."""
    return (r is not None and math.isfinite(r[3]) and abs(r[3] - ref[3]) <= 0.05 * abs(ref[3])
            and abs(r[4] - ref[4]) <= 0.2 * ref[4])


def smallest_stable(work, data, strain, tag, make_vars, limit, ref):
    """Double N from 1 until the run completes and agrees with ref."""
    n = 1
    while n <= limit:
        r = dense_run(work, data, f"{tag}{n}", strain, **make_vars(n))
        if agrees(r, ref):
            return n, r
        n *= 2
    return None, None


def dense(work, out, name, strain=0.05):
    data0 = dense_data(work)
    pre = os.path.join(work, "data.presheared")
    if not os.path.exists(pre) and dense_run(work, data0, "preshear", 1.0, save=pre, dosave=1) is None:
        raise RuntimeError("the pre-shear run with splitting failed")
    compare(work, out, name, pre, strain, "", init="keep")


def contact(work, out, name, strain=0.02):
    """The same suspension in a disordered hard-disk state with gaps down to
    0.002 a (Monte Carlo from the rows, tools/build_suspension --mc-sweeps): the
    near-contact gaps of a strongly sheared dense suspension, which pre-shearing
    here does not reach in affordable time (the gaps close as s^-1/2 grows
    linearly with strain)."""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.contact")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", "16", "16", "--dx", "0.2",
                    "--rc", "0.9", "--radius", "1", "--count", "48", "--lattice", "hex", "--walls",
                    "--gap", "0.002", "--mc-sweeps", "2000", "--seed", "11", "-o", data],
                   check=True, capture_output=True)
    compare(work, out, name, data, strain, "contact-", init="ramp")


def compare(work, out, name, data, strain, prefix, init):
    """Splitting at the fluid time step against fully explicit integration at
    dt/N and in-step explicit sub-stepping, from the state in data."""
    split = dense_run(work, data, prefix + "split", strain, init=init)
    if split is None:
        raise RuntimeError("the splitting run failed")
    report_split(out, name, split, strain, "", " (explicit runs count as stable when they agree: stress 5 %, gap 20 %)")
    # the same with the 2D sliding and pumping correction: three modes per
    # lubricated pair and the disks' spin in the sweeps
    tangential = dense_run(work, data, prefix + "split-tangential", strain, init=init, tangential="yes")
    if tangential is None:
        out(f"BENCH {name} splitting with tangential yes: the run failed")
    else:
        report_split(out, name, tangential, strain, " with tangential yes")
    n, r = smallest_stable(work, data, strain, prefix + "explicit-dt",
                           lambda n: dict(mode="explicit", nsub=1, dtdiv=n, init=init), 512, split)
    if n is None:
        out(f"RATIO {name} fully explicit (dt/N) unstable up to N = 512: speed-up of splitting > 512 "
            f"(estimated from the step cost)")
    else:
        out(f"BENCH {name} fully explicit smallest stable N (time step dt/N): {n} count")
        out(f"RATIO {name} speed-up of splitting over fully explicit at dt/{n} (wall time per strain unit): "
            f"{per_strain(r) / per_strain(split):.2f}")
    n, r = smallest_stable(work, data, strain, prefix + "explicit-sub",
                           lambda n: dict(mode="explicit", nsub=n, init=init), 65536, split)
    if n is not None:
        out(f"BENCH {name} in-step explicit sub-stepping smallest stable count: {n} count")
        out(f"RATIO {name} speed-up of splitting over in-step sub-stepping at {n} (wall time per strain "
            f"unit): {per_strain(r) / per_strain(split):.2f}")


def report_split(out, name, result, strain, variant, stress_note=""):
    """The lines of one splitting run of compare() (variant: "" or " with ...")"""
    loop, stage, log, sigma, gap = result
    steps = int(re.findall(r"for (\d+) steps", log)[-1])
    out(f"BENCH {name} splitting{variant} np1 wall time for {strain} strain: {loop:.2f} s ({steps} steps)")
    out(f"BENCH {name} splitting{variant} mean sweeps per step: {last_thermo(log, 'f_lub[1]'):.3g} count")
    out(f"BENCH {name} splitting{variant} mean Gauss-Seidel passes per sweep: {last_thermo(log, 'f_lub[9]'):.3g} "
        "count")
    out(f"BENCH {name} splitting{variant} mean wall stress {sigma:.4g}, minimum gap at the end {gap:.3g} a"
        + stress_note)
    out(f"RATIO {name} lubrication stage share of the step{variant}: {100 * stage / loop:.1f} %")


def sweep_run(work, count, box, tol, strain=1.0, skip=0.5):
    """Mean sweep count per step of fix lubricate/split in the M2 setup (walls,
    M2's first start: random disks, or shaken rows where random placement fails)
    after skip strain units; also the wall time."""
    from .cases.confined_viscosity import place
    from .shear import read_stress
    tag = f"n{count}_L{box:g}_tol{tol:g}"
    wd = os.path.join(work, tag)
    os.makedirs(wd, exist_ok=True)
    data = place(wd, count, box, 0, ly=box)
    log = run(CONFINED, wd, dict(data=data, Lx=box, Ly=box, tol=tol, nstrain=strain, skip=skip))
    rows = read_stress(os.path.join(wd, "stress.dat"))
    keep = rows[:, 1] >= skip
    return dict(phi=count * math.pi / box ** 2, count=count, box=box, tol=tol,
                sweeps=float(rows[keep, 3].mean()), loop=loop_seconds(log),
                stage=last_thermo(log, "f_lub[8]"), passes=last_thermo(log, "f_lub[9]"))


def sweeps(work, out, name, counts=(24, 40, 48, 56), tols=(1e-3, 1e-2)):
    """M3: mean sweeps per step against concentration and tolerance (16 x 16), and
    at phi = 0.589 in the 32 x 32 box (the count must not grow with size)."""
    for count in counts:
        for tol in tols:
            r = sweep_run(work, count, 16.0, tol)
            out(f"BENCH {name} phi {r['phi']:.3f} eps {tol:g} (16x16) mean sweeps per step: "
                f"{r['sweeps']:.3g} count")
            out(f"BENCH {name} phi {r['phi']:.3f} eps {tol:g} (16x16) mean passes per sweep: "
                f"{r['passes']:.3g} count")
            out(f"RATIO {name} phi {r['phi']:.3f} eps {tol:g} (16x16) lubrication stage share: "
                f"{100 * r['stage'] / r['loop']:.2f} %")
    r = sweep_run(work, 192, 32.0, 1e-3)
    out(f"BENCH {name} phi {r['phi']:.3f} eps 0.001 (32x32, 192 disks) mean sweeps per step: "
        f"{r['sweeps']:.3g} count")
