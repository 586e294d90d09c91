"""M1: relative trajectories of two freely suspended disks (radius a = 1) in
Couette flow, closed and open, against the two-cylinder Stokes trajectories.

The reference is computed here, independently of the SPH model, by multipole
collocation for two force- and torque-free disks in unbounded simple shear
(tools/sdpdtools/stokes2d.py; the theory Darabaner, Raasch & Mason (1967)
compared their experiments with). It has closed orbits: disks started one
above the other at (0, 2.1 a) circle each other; at (0, 2.3 a) they separate
for good. Integrated from the simulation's own starting offsets, in strain
units.

Simulation (reduced from validation.md's 40 x 40 box for this machine):
20 x 20 box, walls at y = 0, 20 moving at -+1.0575 (the same shear rate
0.10575), eta = 8.46, c = 50 (Re = 0.0125), dx = 0.2, lubricate/split on
with the M2 repulsion (negligible at these gaps). dx = 0.1 is not run (16x the
cost). The walls (10 a from the centre) and the periodic images (20 a) are
not in the reference.

Measured (session 4, results/; FAIL): qualitatively right - the closed orbit
closes, the open trajectory passes by nearly fore-aft symmetrically - but the
simulated paths hug the other disk: the closed orbit crosses y_rel = 0 at
x_rel = 2.51 a (dx = 0.2) and 2.58 a (dx = 0.1) instead of 2.89 a, 8 % / 6 %
later; the open one comes to a gap of 0.19 a instead of 0.27 a; paths up to
0.36 a (dx 0.2) and 0.30 a (dx 0.1) from Stokes'. Not the walls: the closed
orbit in boxes of 10, 20 and 40 (4x shear rate, 4 strains) differs by <= 0.05 a
at 20 vs 40. Lubrication decides it: without fix lubricate/split the orbit is
wider than Stokes' (x_rel 2.72 instead of 2.36 a after 3 strains, s_c = h/2
alike), with the default s_c = r_c/2 it is narrower (2.15 a); beta_max 10
makes it narrower still (2.08 a). The open trajectory's start (gap 4 a) already
drifts from Stokes': a 20-wide box is small for 2D's 1/r disturbances (the spec
asks for 40 x 40).

Session 7, with the pair's extrapolate rigid (now the default; it fixes the
torque on a spinning disk): at dx = 0.2 the closed orbit crosses y_rel = 0 at
x_rel = 2.83 a (-2.1 %, PASS; was 2.51) and keeps within 0.156 a of Stokes'
path (was 0.356), but reaches the crossing at strain 8.43 instead of 7.18
(+17.5 %; was +7.9 %): closer in shape, slower along the orbit (free disks
also turn 2-3 % slowly in sheared fluid, see
examples/validation/torque2d/results/free_disk.txt; session 9 traced that to
form B's anisotropic viscosity on the sheared T = 0 fluid lattice and to
resolution, both smaller at h = 2 dx and finer dx; not rerun here). The open trajectory
ends at y_rel = 1.03 a (+20 %, was +9.7 %), 0.262 a from Stokes'. dx = 0.1 (12 x
12 box): x_rel 2.55 a (-11.7 %), strain 7.46 (+3.9 %), path 0.322 a: the
finer run does not confirm the dx = 0.2 improvement - the 12-wide box (vs 20)
may matter more than thought. ~65 min for the three runs on one core.

Session 10 (results/held_disks.txt, results/variants.txt): two artifacts of
the start and of the pressure level, not of the hydrodynamics, were in all the
runs above. (1) With pb 0 the fluid's mean pressure is about -8, and it acts
unbalanced on disks closer than ~dx (no fluid particle in the gap): two disks
held at a gap of 0.1 a repel each other with a force of ~5 (5 eta gammadot a).
(2) The data file's lattice pulls disks 0.1 a apart together with up to ~120
during the first few time units. The full runs now relax the fluid around the
held disks for 8 time units at rest and use pb auto (SETUP): the closed orbit
then follows Stokes' to within 0.09 a in |r| up to strain 5.5 (pb 0 without
relax: up to 0.19 a), but does not close: near x_rel = 2.9 a, y_rel stays at
0.15-0.25 a and the disks drift apart (largest distance from the path 0.98 a).
pb 8 (mean pressure ~0) without relax: the early attraction brings the disks to
a gap of 0.08 and they stay close (largest |r| 2.19 a). So the crossing near
x_rel 2.83 a of session 7 came from the two artifacts partly cancelling. The
open trajectory with SETUP: path 0.23 a, final y_rel +15.7 % (was 0.26 a,
+20 %); it still passes the other disk closer than Stokes'. Why the closed orbit
opens is not known: candidates are the walls at 10 a (in a 10 x 10 box the orbit
opens even with pb 0), the periodic images at 20 a, Re = 0.0125, or the SPH
interaction at gaps ~r_c where the orbit turns (a 16 x 16 box with SETUP:
see the end of results/variants.txt). closed_dx0.1 is session 7's run
(pb 0, no relax), not rerun.

Session 11: the 40 x 40 box of validation.md (walls at 20 a, SETUP, 10
strains, results/closed_box40.dat, ~50 min on one core): the orbit now comes
down to y_rel = 0.009 a at x_rel 3.08 a by strain 10 (box 20: stalls at 0.17 a
and opens; box 16: 0.3 a), so the confinement decides whether it closes. It
still turns too wide (x_rel 3.10 a against 2.889 a, path 0.214 a from
Stokes') and too slowly. Not a static force: disks held at rest at the gaps of
the turn (0.5-1.2 a) feel < 0.07 (pb auto; results/held_disks.txt). Left: the
SPH squeeze deficit at gaps ~r_c (examples/validation/squeeze2d: SPH alone is
5-7 % low at s ~ r_c at dx 0.2 and less at dx 0.1), i.e. dx 0.1 in the 40-box
(~4 h here), and a box larger still.

Session 12: the reference is now Stokes flow in each run's own channel (walls
at y = 0 and the box side, x-period the box side: confined_reference, with
stokes_channel's boundary integrals, as torque2d and jeffery2d), the unbounded
trajectory beside it. Even the 40-box bends the Stokes orbit: from (0, 2.1 a) it
turns at x_rel 2.983 a (unbounded 2.889) and crosses y_rel = 0 at strain 7.77
(7.18); the two Stokes paths are 0.094 a apart, so the confinement left out of
the old reference was as large as the limit. In the 20-box the Stokes orbit
crawls across y_rel = 0 only at strain 12.6 (x_rel 3.53 a), in the 16-box and
the 12-box it is open: SDPD's "opening" orbits of sessions 10-11 were mostly
the walls (results/variants.txt, end). A bug went with it: the input fixed
s_c = 0.45, which is r_c at dx = 0.1 (session 7's closed_dx0.1, withdrawn); it
now takes s_c = r_c/2 at every dx (sc_rc).
Measured (results/summary.txt): 40-box, closed, 14 strains: crosses at x_rel
3.07 a (+2.9 %, PASS) but at strain 10.3 instead of 7.8 (FAIL), path 0.121 a;
12-box, dx 0.2 -> 0.1 (8 strains, 4x the shear rate, ~7 / 27 min on one core):
final y_rel 0.319 -> 0.426 a against Stokes' 0.444 (-28 % -> -4.1 %, PASS at
dx 0.1), path 0.139 / 0.141 a; 20-box: open trajectory path 0.1005 a, final
y_rel +7 %; closed start stays open at 0.15-0.2 a where Stokes crawls across.

Session 27 (boundary_pressure_study, results/boundary_pressure.txt): the five
runs with the pair's energy-conserving boundary_pressure hamiltonian (same
SETUP) against the committed neumann ones. Better only in the 12-box at dx 0.2
(path 0.074 a, final y_rel +1.1 %, against 0.139 a and -28 %); worse elsewhere:
12-box at dx 0.1 0.535 a and +16 % (neumann 0.141 a, -4.1 %), 40-box path
0.226 a, crossing at x_rel +7.5 % and strain +34 % (neumann 0.121 a, +2.9 %,
+32.5 %), 20-box closed 1.15 a (0.36 a), open 0.156 a (0.100 a). The case
stays with neumann; the slow turn (strain +33 %) is not the boundary pressure.

Checks (against the confined reference): the closed orbit crosses the line of
the walls' motion (y_rel = 0) at the reference's x_rel, and the strain of the
crossing; the open trajectory leaves with the reference's final offset y_rel
(5 %); for both the largest distance of the simulated path from the reference
path (0.1 a). The distance from the unbounded path is printed.
"""
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_rows
from ..report import Verdicts, results_dir, save_png
from .. import stokes2d, stokes_channel

NAME = "two_disks"
SUMMARY = "M1: two disks in shear, closed and open relative trajectories vs 2D Stokes flow in the same channel"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.two_disks")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GAMMADOT = 0.10575

# name: (offset of disk 2 from disk 1 at the start, strains to run)
TRAJECTORIES = {"closed": ((0.0, 2.1), 14.0), "open": ((-6.0, 0.9), 15.0)}
# the closed-orbit start at dx = 0.1 and 0.2 in a 12 x 12 box at 4x the shear
# rate (Re = 0.05) to afford dx = 0.1 (27 min for 8 strains); the confined Stokes
# trajectory from there is open (y_rel 0.44-0.49 a from strain 6 on)
BOX12 = dict(offset=(0.0, 2.1), nstrain=8.0, box=12.0, gammadot=4 * GAMMADOT, tag="_box12")
# the full runs (session 10): the fluid first relaxes for 8 time units around
# the held disks at rest, and the pair keeps the fluid's mean pressure at zero
SETUP = dict(relax=8.0, pb="auto")


def simulate(work, name, offset, nstrain, box=20.0, dx=0.2, gammadot=GAMMADOT, nprocs=1,
             hdx=1.5, tag="", **pair_vars):
    """pair_vars: further -var settings of in.two_disks (isotropic, beta_max, sc_rc, lub, relax, pb)"""
    wd = os.path.join(work, f"{name}_dx{dx:g}{tag}")
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.two")
    c = 0.5 * box
    x1, y1 = c - 0.5 * offset[0], c - 0.5 * offset[1]
    x2, y2 = c + 0.5 * offset[0], c + 0.5 * offset[1]
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(box), str(box),
                    "--dx", str(dx), "--rc", str(3 * hdx * dx), "--radius", "1", "--walls",
                    "--at", str(x1), str(y1), "--at", str(x2), str(y2), "-o", data],
                   check=True, capture_output=True)
    run(SCRIPT, wd, dict(data=data, L=box, dx=dx, gammadot=gammadot, nstrain=nstrain, hdx=hdx, **pair_vars),
        nprocs=nprocs, reuse=True)
    return read_centres(os.path.join(wd, "centres.dat"))


def read_centres(path):
    """strain and the relative position c2 - c1 (complex) from centres.dat"""
    rows = np.array(read_rows(path))
    return rows[:, 0], (rows[:, 3] - rows[:, 1]) + 1j * (rows[:, 4] - rows[:, 2])


def reference(r0, strains):
    """Stokes relative trajectory from r0 at the given strains (gammadot = 1)."""
    return stokes2d.trajectory(r0, strains)


def confined_reference(r0, strains, box, step=0.2, cache=None):
    """Stokes relative trajectory from r0 in the run's own channel (walls at y = 0
    and box, x-period box; stokes_channel's boundary integrals), RK4 steps of
    step in strain (0.2 is within 1e-4 a of 0.05 for the closed orbit, checked
    on the unbounded one), interpolated linearly onto strains. About 4 s of
    solves per step in the 40-box; cache: a file that keeps the grid solution
    for the same r0, box and grid (reports again in seconds)."""
    grid = strains[0] + step * np.arange(int(np.ceil((strains[-1] - strains[0]) / step)) + 1)
    key = f"# r0 {r0.real:.9g} {r0.imag:.9g} box {box:g} grid {grid[0]:.9g} {step:g} {len(grid)}"
    if cache and os.path.exists(cache) and open(cache).readline().strip() == key:
        rows = np.loadtxt(cache)
        r = rows[:, 1] + 1j * rows[:, 2]
    else:
        r = stokes2d.integrate(lambda z: stokes_channel.pair_relative_velocity(z, box, box), r0, grid, step)
        if cache:
            np.savetxt(cache, np.column_stack([grid, r.real, r.imag]), header=key[2:])
    return np.interp(strains, grid, r.real) + 1j * np.interp(strains, grid, r.imag)


def path_distance(sim, ref):
    """Largest distance of the simulated points from the reference polyline."""
    worst = 0.0
    a, b = ref[:-1], ref[1:]
    d = b - a
    for p in sim:
        t = np.clip(((p - a) * np.conj(d)).real / np.maximum(abs(d) ** 2, 1e-300), 0.0, 1.0)
        worst = max(worst, float(np.min(abs(p - (a + t * d)))))
    return worst


def crossing(strain, r):
    """First strain and x_rel where y_rel changes sign (linear interpolation)."""
    y = r.imag
    for k in range(1, len(y)):
        if y[k - 1] > 0 >= y[k]:
            w = y[k - 1] / (y[k - 1] - y[k])
            return strain[k - 1] + w * (strain[k] - strain[k - 1]), r[k - 1].real + w * (r[k] - r[k - 1]).real
    return None, None


def compare(v, case, name, strain, r_sim, r_ref, r_free=None):
    """Checks against r_ref (the Stokes trajectory in the run's channel); r_free
    (unbounded shear) is printed beside it"""
    v.check_abs(case, path_distance(r_sim, r_ref), 0.1,
                what=f"{name} trajectory: largest distance from the confined Stokes path (units of a)")
    if r_free is not None:
        print(f"{case} {name}: largest distance from the unbounded Stokes path {path_distance(r_sim, r_free):.3g} a, "
              f"between the two Stokes paths {path_distance(r_ref, r_free):.3g} a (information)", flush=True)
    s_sim, x_sim = crossing(strain, r_sim)
    s_ref, x_ref = crossing(strain, r_ref)
    if s_ref is not None and s_sim is not None:
        v.check(case, x_sim, x_ref, 5.0, what=f"{name} trajectory: x_rel/a where it crosses y_rel = 0")
        v.check(case, s_sim, s_ref, 5.0, what=f"{name} trajectory: strain of that crossing")
    elif s_ref is not None or s_sim is not None:
        where = "the reference only (the simulated one stays open)" if s_ref is not None else "the simulation only"
        v.check_abs(case, 1.0, 0.0, what=f"{name} trajectory: crosses y_rel = 0 in {where}")
    else:
        v.check(case, r_sim[-1].imag, r_ref[-1].imag, 5.0,
                what=f"{name} trajectory{' (open)' if name.startswith('closed') else ''}: y_rel/a at x_rel/a = "
                     f"{r_ref[-1].real:.3g} (reference), "
                     f"{r_sim[-1].real:.3g} (simulation)")


def quick(work, v):
    """The closed orbit for 2 strains in a 10 x 10 box at 4x the shear rate
    (Re = 0.05): a regression check of the approach, 10 % on the path."""
    strain, r_sim = simulate(work, "closed", TRAJECTORIES["closed"][0], 2.0, box=10.0,
                             gammadot=4 * GAMMADOT)
    r_ref = reference(r_sim[0], strain)
    v.check(NAME + "-quick", abs(r_sim[-1] - r_sim[0]), abs(r_ref[-1] - r_ref[0]), 10.0,
            what="closed orbit, displacement of disk 2 relative to disk 1 after 2 strains (small box)")


def read_committed(name):
    """strain and c2 - c1 of the simulation columns of results/NAME.dat"""
    rows = np.array(read_rows(os.path.join(results_dir(NAME), f"{name}.dat")))
    return rows[:, 0], rows[:, 1] + 1j * rows[:, 2]


def full_cases():
    """The runs of the full case: (name, simulate's settings, label)"""
    cases = [(name, dict(offset=o, nstrain=n, box=20.0, **SETUP), "dx = 0.2, box 20")
             for name, (o, n) in TRAJECTORIES.items()]
    cases += [(f"closed_dx{dx:g}_box12", dict(BOX12, dx=dx, **SETUP), f"dx = {dx:g}, box 12") for dx in (0.2, 0.1)]
    offset, nstrain = TRAJECTORIES["closed"]
    cases.append(("closed_box40", dict(offset=offset, nstrain=nstrain, box=40.0, tag="_box40", **SETUP),
                  "dx = 0.2, box 40"))
    return cases


def full(work, v, runs=None, committed=False):
    """runs: optional {name: centres.dat} of finished runs with these parameters
    (name = closed, open, closed_dx0.2_box12, closed_dx0.1_box12, closed_box40)
    instead of running them;
    committed: take every trajectory not in runs from results/NAME.dat (to
    report again without the runs)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = runs or {}
    out_dir = results_dir(NAME)
    fig, (ax, zoom) = plt.subplots(2, 1, figsize=(7.5, 9.0))
    os.makedirs(work, exist_ok=True)    # the confined references' cache
    for name, kw, label in full_cases():
        if name in runs:
            strain, r_sim = read_centres(runs[name])
        elif committed:
            strain, r_sim = read_committed(name)
        else:
            strain, r_sim = simulate(work, name.split("_")[0], **kw)
        r_free = reference(r_sim[0], strain)
        r_ref = confined_reference(r_sim[0], strain, kw["box"],
                                   cache=os.path.join(work, f"confined_{name}.dat"))
        compare(v, NAME, name, strain, r_sim, r_ref, r_free)
        with open(os.path.join(out_dir, f"{name}.dat"), "w") as f:
            f.write(f"# {label}: strain  x_rel y_rel (simulation)  x_rel y_rel (Stokes, unbounded)  "
                    "x_rel y_rel (Stokes in the same channel), units of a\n")
            for s, p, q, c in zip(strain, r_sim, r_free, r_ref):
                f.write(f"{s:.5g} {p.real:.6g} {p.imag:.6g} {q.real:.6g} {q.imag:.6g} {c.real:.6g} {c.imag:.6g}\n")
        for axis in (ax, zoom):
            line, = axis.plot(r_sim.real, r_sim.imag, "o", ms=1.5, label=f"{name.split('_')[0]}: SDPD, {label}")
            axis.plot(r_ref.real, r_ref.imag, "-", lw=1.2, color=line.get_color())
            axis.plot(r_free.real, r_free.imag, "k:", lw=1.0)
    ax.plot([], [], "k-", label="Stokes in the same channel (boundary integrals)")
    ax.plot([], [], "k:", label="two-cylinder Stokes flow, unbounded (collocation)")
    t = np.linspace(0, 2 * np.pi, 200)
    for axis in (ax, zoom):
        axis.fill(2 * np.cos(t), 2 * np.sin(t), color="0.85", label="excluded: |r| < 2a" if axis is ax else None)
        axis.set_aspect("equal")
        axis.set_xlabel("x_rel / a (flow direction)")
        axis.set_ylabel("y_rel / a")
    ax.legend(fontsize=7, loc="lower left")
    zoom.set_xlim(1.5, 4.5)
    zoom.set_ylim(-1.0, 1.2)
    zoom.set_title("the turn (lines: Stokes in each run's channel, colour of the run)", fontsize=8)
    save_png(fig, os.path.join(out_dir, "two_disks.png"))


def boundary_pressure_study(work, finished=None):
    """results/boundary_pressure.txt: the full case's runs (SETUP: relax 8, pb
    auto) with boundary_pressure hamiltonian against the committed ones
    (neumann, results/NAME.dat), both against Stokes flow in the same channel:
    the path distance and crossing of full()'s checks. ~3 h on one core (the
    40-box ~80 min); finished: {name: centres.dat} of hamiltonian runs already
    made, else they are run in work (and reused there). The lines are
    full()'s check lines (compare), so both report alike."""
    finished = finished or {}
    lines = ["# two_disks (M1): the full case's runs (SETUP: relax 8, pb auto, s_c = r_c/2) with the pair's "
             "boundary_pressure; neumann = the committed runs (results/*.dat),",
             "# hamiltonian = the same settings with boundary_pressure hamiltonian; full()'s checks of each "
             "against Stokes flow in the same channel (information: the case's checks are neumann's)",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             "two_disks.boundary_pressure_study('W')\" (PYTHONPATH=tools)"]
    os.makedirs(work, exist_ok=True)
    v = Verdicts()
    for name, kw, label in full_cases():
        for bpressure in ("neumann", "hamiltonian"):
            if bpressure == "neumann":
                strain, r_sim = read_committed(name)
            elif name in finished:
                strain, r_sim = read_centres(finished[name])
            else:
                strain, r_sim = simulate(work, name.split("_")[0], **dict(kw, tag=kw.get("tag", "") + "_hamiltonian",
                                                                          bpressure=bpressure))
            r_ref = confined_reference(r_sim[0], strain, kw["box"], cache=os.path.join(work, f"confined_{name}.dat"))
            compare(v, f"{NAME} {bpressure}", name, strain, r_sim, r_ref)
    with open(os.path.join(results_dir(NAME), "boundary_pressure.txt"), "w") as f:
        f.write("\n".join(lines + v.lines) + "\n")
