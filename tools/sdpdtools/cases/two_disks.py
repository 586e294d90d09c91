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
with the M2 repulsion (negligible at these gaps). dx = 0.1 runs in a 12 x 12
box (BOX12). The walls (10 a from the centre) and the periodic images (20 a) are
not in the reference.

Current reading (session 12's runs, results/summary.txt; the sessions before
and the studies behind them are in examples/validation/two_disks/results/history.md):
the full runs relax the fluid around the held disks for 8 time units and keep
the mean pressure at zero (SETUP), with s_c = r_c/2 at every dx. The reference
is Stokes flow in each run's own channel (walls and x-period as simulated).
- 40 x 40 box (validation.md's), closed start: crosses y_rel = 0 at x_rel 3.07 a
  (+2.9 %) but at strain 10.3 instead of 7.8 (+32.5 %), path 0.121 a from
  Stokes'. Two effects act on a start close to the separatrix
  (orbit_sensitivity: 0.5 % more in y0 adds 9 % to the Stokes crossing
  strain). The fluid's inertia at the case's Re = 0.0125 opens the orbit
  (reynolds_study, results/reynolds.txt and .png, sessions 29-30; the turn
  moves out monotonically with Re): at half the shear rate the start crosses
  at strain 7.96, x_rel 3.01 a (+2.5 %, +1.0 %), path 0.083 a, within all
  three limits; at 4x (Re 0.05) it stays open. The
  resolution acts at every Re: at dx 0.2 the disks pass each other too
  slowly (x_rel at strain 4 is 0.14-0.16 a behind Stokes' in the 20- and
  40-box from Re 0.003 to 0.025; in the 12-box at Re 0.05 0.19 a behind at
  dx 0.2, 0.06 a ahead at dx 0.1). That makes the orbit small and early at
  Re -> 0, so half the rate passes by the two cancelling: at a quarter of
  the rate (sessions 30-32, run in parts) the start crosses at strain 7.41,
  x_rel 2.88 a (-4.5 %, -3.3 %), path 0.1006 a to there and 0.348 a to
  strain 11 (the orbit comes back inside Stokes'); the crossing moves
  monotonically with Re, (7.41, 2.88), (7.96, 3.01), (10.29, 3.07) at 0.25,
  0.5, 1x, Stokes' (7.77, 2.98).
- 20 x 20 box (results/reynolds_box20.txt and .png, session 30): its Stokes
  orbit crawls across y_rel = 0 at strain 12.6 and x_rel 3.53 a, within
  0.08 a of it from strain 10 on. The runs at a quarter, half and the full
  case's rate follow one path to (3.0, 0.3 a), up to 0.1 a below Stokes',
  then wiggle by ~0.05 a as the disks pass the fluid lattice, and part: at a
  quarter (Re 0.003125) the orbit turns down at x_rel 3.2 a, crossing at
  strain 10.86 (-14 %, x_rel -9.4 %, path 0.398 a); at half and the full rate
  it stays open (path 0.122 / 0.357 a). The orbit's margin is below the
  wiggles, so this start does not discriminate at dx 0.2. The open trajectory
  keeps within 0.1005 a and ends 7 % high (0.99 a against 0.92). That is not
  inertia (results/reynolds_open_box20.txt and .png, session 31): at half the
  rate it ends 9 % high (path 0.191 a), at 2x and 4x 27 and 32 % (inertia adds
  above Re 0.0125). All four pass over the other disk on Stokes' path and
  leave it above: the paths part at x_rel 2.5-3 a (gap 0.8-1.2 a, about
  r_c), and y_rel then wiggles by ~0.05 a. Without fix lubricate/split
  (lubrication_off_study, results/open_nolub.txt) it ends 4.9 % high, coming
  to 0.107 a (with it 0.195 a, Stokes in the channel 0.209 a): the
  correction carries a third of the excess.
- A start deeper in the closed band, (0, 2.05 a) (deep_start_study,
  results/deep_start.txt and .png, session 32): its Stokes orbit stays at
  gaps 0.043-0.22 a. The runs keep to Stokes' path (0.028 / 0.023 a in the
  20- / 40-box) and cross at its x_rel (+0.1 / +0.7 %), but at strain 7.52 /
  6.66 instead of 5.02 / 4.80 (+50 / +39 %): near alignment the pair turns at
  0.27 / 0.51 times Stokes' rate. Not inertia: at half the rate (20-box) it
  crosses at strain 7.70 (+53 %). At these gaps SPH alone at dx 0.2 carries
  only 0.64-0.87 of the 2D sliding force and 0.44-0.70 of the torque
  (slide2d), and fix lubricate/split corrects only the squeeze. Most of that
  is the no-slip cap: with beta_max 10 the run turns on time (+1.9 %; with
  s_c = r_c/4 +2.6 %) but stays too close (gap 0.11 a at alignment against
  0.22 a; x_rel -5.0 / -4.4 %, path 0.114 / 0.105 a). At dx 0.1 (20-box,
  session 36) it crosses at strain 5.32 (+6.0 %) and x_rel -1.9 %, path
  0.043 a: the late turn of dx 0.2 converges with resolution.
- fix lubricate/split tangential yes (sessions 38-39, tangential_study and a
  deep_start_study run; results/tangential.txt): the 2D sliding correction
  that slide2d called for. Shifted at s_c (session 38) it coupled the pair
  5-9 % too strongly below r_c/4 (slide2d); with its default since session
  39, sc_tangential 0.8 s_c (slide2d within 4 %), at dx 0.2: the deep start
  passes all three checks (strain 5.03 against 5.02), so does the 40-box
  closed start (path 0.098 a, x_rel +0.8 %, strain +3.1 %; shifted at s_c it
  ran 0.54 a inside Stokes' orbit), the 12-box path is within 0.09 a (final
  y_rel -10.5 %); the 20-box closed start stays open (path 0.126 a; squeeze
  only 0.357 a) and the open start ends 9.8 % high (squeeze only +7.0 %,
  shifted at s_c +4.4 %: not monotonic in the coupling). At dx 0.1 (12-box)
  y_rel is +3.8 % but the path 0.285 a (squeeze only 0.141 a). The case's
  checks stay squeeze only, the published scheme (method.md 3).
- 40 x 40 box, open start (session 44, open_box40; ~70 min on one core): it
  follows Stokes' path over the other disk and leaves it below (final y_rel
  0.852 a against 0.902 a, -5.5 %; the 20-box run ends 7 % high), path
  0.111 a; with tangential yes -6.3 %, path 0.111 a. So in validation.md's box
  tangential yes passes the closed start and leaves the open one failing.
- 12 x 12 box at 4x the shear rate (Re 0.05), dx 0.2 -> 0.1: final y_rel -28 %
  -> -4.1 % of Stokes', path 0.139 / 0.141 a.
- Long runs go in parts (simulate_in_parts: in.two_disks' walltime and resume),
  so a run of more than a session's hours accumulates across sessions.
- With boundary_pressure hamiltonian (session 27, results/boundary_pressure.txt)
  only the 12-box at dx 0.2 is better; the case stays with neumann.

Checks (against the confined reference): the closed orbit crosses the line of
the walls' motion (y_rel = 0) at the reference's x_rel, and the strain of the
crossing; the open trajectory leaves with the reference's final offset y_rel
(5 %); for both the largest distance of the simulated path from the reference
path (0.1 a). The distance from the unbounded path is printed.
"""
import glob
import os
import re
import subprocess

import numpy as np

from ..lammps import TOP, run, read_rows
from ..report import Verdicts, results_dir, save_png, write_table
from .. import stokes2d, stokes_channel

NAME = "two_disks"
SUMMARY = "M1: two disks in shear, closed and open relative trajectories vs 2D Stokes flow in the same channel"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.two_disks")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GAMMADOT = 0.10575
DX = 0.2                 # the case's resolution, unless a run says otherwise

# name: (offset of disk 2 from disk 1 at the start, strains to run)
TRAJECTORIES = {"closed": ((0.0, 2.1), 14.0), "open": ((-6.0, 0.9), 15.0)}
# the closed-orbit start at dx = 0.1 and 0.2 in a 12 x 12 box at 4x the shear
# rate (Re = 0.05) to afford dx = 0.1 (27 min for 8 strains); the confined Stokes
# trajectory from there is open (y_rel 0.44-0.49 a from strain 6 on)
BOX12 = dict(offset=(0.0, 2.1), nstrain=8.0, box=12.0, gammadot=4 * GAMMADOT, tag="_box12")
# the full runs (session 10): the fluid first relaxes for 8 time units around
# the held disks at rest, and the pair keeps the fluid's mean pressure at zero
SETUP = dict(relax=8.0, pb="auto")


def run_folder(work, name, dx, tag):
    """where simulate() and simulate_in_parts() run a case"""
    return os.path.join(work, f"{name}_dx{dx:g}{tag}")


def prepare(work, name, offset, box, dx, hdx, tag):
    """The run folder and its data file: the two disks about the box centre"""
    wd = run_folder(work, name, dx, tag)
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.two")
    c = 0.5 * box
    x1, y1 = c - 0.5 * offset[0], c - 0.5 * offset[1]
    x2, y2 = c + 0.5 * offset[0], c + 0.5 * offset[1]
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(box), str(box),
                    "--dx", str(dx), "--rc", str(3 * hdx * dx), "--radius", "1", "--walls",
                    "--at", str(x1), str(y1), "--at", str(x2), str(y2), "-o", data],
                   check=True, capture_output=True)
    return wd, data


def simulate(work, name, offset, nstrain, box=20.0, dx=DX, gammadot=GAMMADOT, nprocs=1,
             hdx=1.5, tag="", **pair_vars):
    """pair_vars: further -var settings of in.two_disks (isotropic, beta_max, sc_rc, lub, relax, pb)"""
    wd, data = prepare(work, name, offset, box, dx, hdx, tag)
    run(SCRIPT, wd, dict(data=data, L=box, dx=dx, gammadot=gammadot, nstrain=nstrain, hdx=hdx, **pair_vars),
        nprocs=nprocs, reuse=True)
    return read_centres(os.path.join(wd, "centres.dat"))


RESTARTS = ("two.restart.a", "two.restart.b", "two.restart.last")
RELAX_RESTARTS = ("two.relax.a", "two.relax.b", "two.relax.last")     # written in the relaxation
# in.two_disks' line after the sheared run: the run reached its end when both steps agree
REACHED_END = re.compile(r"two_disks: step (\d+) of \1\b")


def simulate_in_parts(work, name, offset, nstrain, walltime, box=20.0, dx=DX, gammadot=GAMMADOT, nprocs=1,
                      hdx=1.5, tag="", **pair_vars):
    """simulate() for runs longer than a session: one part of at most walltime
    seconds (relaxation and shear alike), continued by the next call from the
    newest restart file in the run folder (the one written at the stop, or the
    last of every 1/8 of the relaxation or 1/4 strain if the part was killed).
    Returns (done, strain, c2 - c1 so far; empty while still relaxing). The
    parts must use the same lmp binary and settings (the restart files are the
    binary's own)."""
    wd = run_folder(work, name, dx, tag)
    parts = sorted(glob.glob(os.path.join(wd, "log.part*.lammps")), key=lambda p: int(p.split("part")[-1][:-7]))
    if parts:
        with open(parts[-1]) as f:
            if REACHED_END.search(f.read()):
                return (True,) + read_centres(os.path.join(wd, "centres.dat"))
    restarts = [f for f in RESTARTS + RELAX_RESTARTS if os.path.exists(os.path.join(wd, f))]
    variables = dict(L=box, dx=dx, gammadot=gammadot, nstrain=nstrain, hdx=hdx, walltime=walltime, **pair_vars)
    if restarts:
        newest = max(restarts, key=lambda f: os.path.getmtime(os.path.join(wd, f)))
        variables.update(data=os.path.join(wd, "data.two"), resume="yes", restart=newest)
        if newest in RELAX_RESTARTS:
            variables["phase"] = "relax"
    else:
        wd, variables["data"] = prepare(work, name, offset, box, dx, hdx, tag)
    log = run(SCRIPT, wd, variables, nprocs=nprocs, log=f"log.part{len(parts) + 1}.lammps")
    centres = os.path.join(wd, "centres.dat")
    if not os.path.exists(centres):      # the part ended in the relaxation
        return False, np.array([]), np.array([], complex)
    return (REACHED_END.search(log) is not None,) + read_centres(centres)


def read_centres(path):
    """strain and the relative position c2 - c1 (complex) from centres.dat; of
    rows written again by a continued run (simulate_in_parts) the later ones"""
    rows = np.array(read_rows(path))
    keep = np.ones(len(rows), bool)
    for k in range(1, len(rows)):      # a row at or before an earlier one's strain starts a part again
        if rows[k, 0] <= rows[k - 1, 0]:
            keep[:k] &= rows[:k, 0] < rows[k, 0] - 1e-9
    rows = rows[keep]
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
    """strain and the paths (complex c2 - c1) of results/NAME.dat in its
    column order: the simulation first, Stokes in the run's channel last"""
    rows = np.array(read_rows(os.path.join(results_dir(NAME), f"{name}.dat")))
    return rows[:, 0], [rows[:, k] + 1j * rows[:, k + 1] for k in range(1, rows.shape[1], 2)]


def write_trajectory(name, header, strain, *paths):
    """results/NAME.dat: one header line, then per strain x_rel y_rel of each
    path (complex c2 - c1; the simulation's first, as read_committed reads it)"""
    rows = [[s] + [x for p in paths for x in (p[k].real, p[k].imag)] for k, s in enumerate(strain)]
    write_table(os.path.join(results_dir(NAME), f"{name}.dat"), header, rows, first=".5g")


def smallest_gap(r):
    """The smallest surface gap along a relative path r = c2 - c1 (units of a)"""
    return float(np.min(abs(r))) - 2.0


def draw_excluded(axis, label="excluded: |r| < 2a"):
    """Shade the disk |r| < 2a that the relative position cannot enter"""
    t = np.linspace(0, 2 * np.pi, 200)
    axis.fill(2 * np.cos(t), 2 * np.sin(t), color="0.85", label=label)


def write_report(filename, lines):
    """results/FILENAME of a study: its lines, also printed"""
    with open(os.path.join(results_dir(NAME), filename), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines), flush=True)


def trajectory_of(key, finished, committed_name, run_it, box, cache):
    """strain, c2 - c1 and Stokes' c2 - c1 in the run's channel of one of a
    study's runs: from finished[key] (its centres.dat) if there, else from
    results/committed_name.dat if a name is given, else run_it(). The
    reference is computed (confined_reference; cache is its file, "{end}" in
    it the run's last strain) for the first and the last; a committed one
    comes with its own, as the six digits there would start it from another
    point (reporting again then rewrites nothing)."""
    if key not in finished and committed_name:
        strain, paths = read_committed(committed_name)
        return strain, paths[0], paths[-1]
    strain, r_sim = read_centres(finished[key]) if key in finished else run_it()
    return strain, r_sim, confined_reference(r_sim[0], strain, box, cache=cache.format(end=f"{strain[-1]:.0f}"))


def full_cases(fine_open=True):
    """The runs of the full case: (name, simulate's settings, label); fine_open:
    with the open start at dx 0.1 in the 20-box (~5 h on one core, run in parts
    by simulate_in_parts; session 33)"""
    cases = [(name, dict(offset=o, nstrain=n, box=20.0, **SETUP), "dx = 0.2, box 20")
             for name, (o, n) in TRAJECTORIES.items()]
    if fine_open:
        offset, nstrain = TRAJECTORIES["open"]
        cases.append(("open_dx0.1_box20", dict(offset=offset, nstrain=nstrain, box=20.0, dx=0.1, tag="_box20",
                                               **SETUP), "dx = 0.1, box 20"))
    cases += [(f"closed_dx{dx:g}_box12", dict(BOX12, dx=dx, **SETUP), f"dx = {dx:g}, box 12") for dx in (0.2, 0.1)]
    for name, (offset, nstrain) in TRAJECTORIES.items():     # validation.md's box
        cases.append((f"{name}_box40", dict(offset=offset, nstrain=nstrain, box=40.0, tag="_box40", **SETUP),
                      "dx = 0.2, box 40"))
    return cases


def full(work, v, runs=None, committed=False):
    """runs: optional {name: centres.dat} of finished runs with these parameters
    (name = closed, open, open_dx0.1_box20, closed_dx0.2_box12,
    closed_dx0.1_box12, closed_box40, open_box40)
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
        strain, r_sim, r_ref = trajectory_of(name, runs, committed and name,
                                             lambda: simulate(work, name.split("_")[0], **kw), kw["box"],
                                             os.path.join(work, f"confined_{name}.dat"))
        from_file = committed and name not in runs
        r_free = read_committed(name)[1][1] if from_file else reference(r_sim[0], strain)
        compare(v, NAME, name, strain, r_sim, r_ref, r_free)
        write_trajectory(name, f"{label}: strain  x_rel y_rel (simulation)  x_rel y_rel (Stokes, unbounded)  "
                         "x_rel y_rel (Stokes in the same channel), units of a", strain, r_sim, r_free, r_ref)
        for axis in (ax, zoom):
            line, = axis.plot(r_sim.real, r_sim.imag, "o", ms=1.5, label=f"{name.split('_')[0]}: SDPD, {label}")
            axis.plot(r_ref.real, r_ref.imag, "-", lw=1.2, color=line.get_color())
            axis.plot(r_free.real, r_free.imag, "k:", lw=1.0)
    ax.plot([], [], "k-", label="Stokes in the same channel (boundary integrals)")
    ax.plot([], [], "k:", label="two-cylinder Stokes flow, unbounded (collocation)")
    for axis in (ax, zoom):
        draw_excluded(axis, label="excluded: |r| < 2a" if axis is ax else None)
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
    for name, kw, label in full_cases(fine_open=False):
        for bpressure in ("neumann", "hamiltonian"):
            hamiltonian = dict(kw, tag=kw.get("tag", "") + "_hamiltonian", bpressure=bpressure)
            strain, r_sim, r_ref = trajectory_of(name, finished if bpressure == "hamiltonian" else {},
                                                 bpressure == "neumann" and name,
                                                 lambda: simulate(work, name.split("_")[0], **hamiltonian),
                                                 kw["box"], os.path.join(work, f"confined_{name}.dat"))
            compare(v, f"{NAME} {bpressure}", name, strain, r_sim, r_ref)
    write_report("boundary_pressure.txt", lines + v.lines)


# a closed start deeper in the closed band (design question 11): from
# (0, 2.05 a) Stokes' orbit crosses y_rel = 0 at strain 4.7-5.0 with a
# smallest gap of 0.043-0.05 a, and its crossing moves 3 % for +0.24 % in y0
# (the case's (0, 2.1 a): 6.8 %); the (box, multiple of the case's shear
# rate, further in.two_disks settings) run at dx 0.2 unless the settings give
# dx (the half rate: is the late turn the fluid's inertia? the no-slip cap
# beta_max 10, which carries the 2D sliding force down to r_c/4 (slide2d),
# with s_c = r_c/2 and r_c/4; dx 0.1: does the turn converge with resolution?
# fix lubricate/split tangential yes, its 2D sliding correction, session 38)
# and the strains
DEEP_START = (0.0, 2.05)
DEEP_RUNS = ((20.0, 1.0, {}), (40.0, 1.0, {}), (20.0, 0.5, {}), (20.0, 1.0, {"beta_max": 10.0}),
             (20.0, 1.0, {"beta_max": 10.0, "sc_rc": 0.25}), (20.0, 1.0, {"dx": 0.1}),
             (20.0, 1.0, {"tangential": 1}))
DEEP_TAGS = {"beta_max": "beta", "sc_rc": "sc", "dx": "dx", "tangential": "tan"}
DEEP_STRAINS = 8.0


def deep_start_study(work, finished=None, committed=False):
    """results/deep_start.txt and .png, deep_start_boxB[_rateFx].dat: the
    closed start DEEP_START at dx 0.2 (unless a run's settings give dx) with
    the full case's settings (SETUP) for DEEP_RUNS (box, multiple of the case's rate, settings), each against
    Stokes flow in its channel with full()'s checks and the smallest gap.
    finished: {results name: centres.dat} of runs already made (name as
    deep_start_box20_rate0.5x); committed: the others from the results .dat;
    else each is run in work (and reused there). On one core ~15 min (20-box),
    ~30 min (20-box, half rate), ~50 min (40-box)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    finished = finished or {}
    os.makedirs(work, exist_ok=True)
    lines = [f"# two_disks (M1): the closed start {DEEP_START} a, dx {DX:g} unless a run says otherwise, SETUP, "
             "the case's rate (and half of it), "
             "against Stokes flow in the same channel",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             "two_disks.deep_start_study('W')\" (PYTHONPATH=tools; committed=True reports the committed "
             "trajectories again)"]
    v = Verdicts()
    gaps = []
    fig, (ax, turn) = plt.subplots(1, 2, figsize=(13.0, 6.0))
    drawn = set()    # the boxes whose Stokes path is drawn (in strain units it is the same at every rate)
    for box, factor, settings in DEEP_RUNS:
        variant = ("" if factor == 1.0 else f"_rate{factor:g}x") + "".join(
            f"_{DEEP_TAGS[k]}{value:g}" for k, value in settings.items())
        name = f"deep_start_box{box:g}{variant}"
        label = f"box {box:g}" + (f", {factor:g}x the rate" if factor != 1.0 else "") + "".join(
            f", {k} {value:g}" for k, value in settings.items())
        strain, r_sim, r_ref = trajectory_of(
            name, finished, committed and name,
            lambda: simulate(work, "closed", DEEP_START, DEEP_STRAINS, box=box, gammadot=factor * GAMMADOT,
                             tag=f"_box{box:g}_deep{variant}", **SETUP, **settings),
            box, os.path.join(work, f"confined_deep_box{box:g}_to{{end}}.dat"))
        compare(v, f"{NAME} deep start", label, strain, r_sim, r_ref)
        gaps.append(f"#   {label}: smallest gap {smallest_gap(r_sim):.3f} a (Stokes in the channel "
                    f"{smallest_gap(r_ref):.3f} a)")
        write_trajectory(name, f"{label}: closed start {DEEP_START}, dx {settings.get('dx', DX):g}, SETUP, "
                         f"{factor:g} x the case's "
                         "rate: strain  "
                         "x_rel y_rel (simulation)  x_rel y_rel (Stokes in the same channel), units of a",
                         strain, r_sim, r_ref)
        line, = ax.plot(r_sim.real, r_sim.imag, "o", ms=1.5, label=f"SDPD, {label}")
        # the same paths against strain: how fast the pair turns along them
        turn.plot(strain, np.degrees(np.angle(r_sim)), "o", ms=1.5, color=line.get_color(), label=f"SDPD, {label}")
        if box not in drawn:
            drawn.add(box)
            ax.plot(r_ref.real, r_ref.imag, "-", lw=1.2, color=line.get_color(), label=f"Stokes, box {box:g} channel")
            turn.plot(strain, np.degrees(np.angle(r_ref)), "-", lw=1.2, color=line.get_color(),
                      label=f"Stokes, box {box:g} channel")
    draw_excluded(ax)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlim(-0.5, 3.0)
    ax.set_ylim(-1.5, 2.3)
    ax.set_xlabel("x_rel / a (flow direction)")
    ax.set_ylabel("y_rel / a")
    ax.set_title(f"M1 closed start {DEEP_START} a, dx {DX:g} unless labelled: "
                 "trajectory against Stokes in each channel", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    turn.axhline(0.0, color="0.6", lw=0.5)
    turn.set_xlabel("strain")
    turn.set_ylabel("angle of c2 - c1 from the flow direction (degrees)")
    turn.set_title("the turn against strain", fontsize=9)
    turn.legend(fontsize=7)
    save_png(fig, os.path.join(results_dir(NAME), "deep_start.png"))
    lines += v.lines + gaps
    write_report("deep_start.txt", lines)


# starting offsets y0/a for orbit_sensitivity: the case's 2.1 and just above
SENSITIVITY_Y0 = (2.1, 2.105, 2.11)


def lubrication_off_study(work, committed=False):
    """results/open_nolub.txt and .dat: how much of the open exit's excess is
    fix lubricate/split's? The committed open run (20-box, dx 0.2, SETUP, the
    case's rate) and the same run without the fix (lub no; ~25 min on one
    core, run in work and reused there, or with committed from
    results/open_nolub.dat), each against Stokes flow in the channel (full()'s
    checks) and with the smallest gap between the disks."""
    offset, nstrain = TRAJECTORIES["open"]
    lines = ["# two_disks (M1): the 20-box open start, dx 0.2, SETUP, the case's rate, with and without "
             "fix lubricate/split, against Stokes flow in the same channel",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             "two_disks.lubrication_off_study('W')\" (PYTHONPATH=tools; committed=True reports the committed "
             "trajectory again)"]
    os.makedirs(work, exist_ok=True)
    v = Verdicts()
    gaps = []
    for name, label in (("open", "with the fix (committed)"), ("open_nolub", "lub no")):
        strain, r_sim, r_ref = trajectory_of(
            name, {}, (name == "open" or committed) and name,
            lambda: simulate(work, "open", offset, nstrain, tag="_box20_nolub", **dict(SETUP, lub="no")),
            20.0, os.path.join(work, "confined_open_box20_to{end}.dat"))
        compare(v, f"{NAME} lubrication off", label, strain, r_sim, r_ref)
        gaps.append(f"#   {label:<25} smallest gap {smallest_gap(r_sim):.3f} a")
        if name == "open_nolub":
            write_trajectory(name, "20-box open start, dx 0.2, SETUP, the case's rate, lub no (no fix "
                             "lubricate/split): strain  x_rel y_rel (simulation)  x_rel y_rel (Stokes in the "
                             "same channel), units of a", strain, r_sim, r_ref)
    gaps.append(f"#   {'Stokes in the channel':<25} smallest gap {smallest_gap(r_ref):.3f} a")
    lines += v.lines + gaps
    write_report("open_nolub.txt", lines)


def tangential_run(work, name, kw):
    """simulate() of one of full()'s runs (full_cases) with fix lubricate/split
    tangential yes, in its own folder"""
    return simulate(work, name.split("_")[0], **dict(kw, tag=kw.get("tag", "_box20") + "_tan1", tangential=1))


def tangential_study(work, finished=None, committed=False, names=None):
    """results/tangential.txt and .png, NAME_tangential.dat: full()'s runs at
    dx 0.2 and the 12-box one at dx 0.1 (full_cases without the ~5 h open
    start at dx 0.1) with fix lubricate/split tangential yes, its 2D sliding
    and pumping correction, beside the committed runs without it, each
    against Stokes flow in its channel with full()'s checks. On one core
    ~10-25 min each in the 20-box, ~7 / 27 min in the 12-box (dx 0.2 / 0.1),
    ~50 min in the 40-box. finished: {name: centres.dat} of runs already made;
    committed: the tangential runs from their results .dat; names: only these
    of the runs."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    finished = finished or {}
    lines = ["# two_disks (M1): full()'s runs but the open start at dx 0.1, with fix lubricate/split's squeeze "
             "correction only (the committed runs) and with tangential yes (its default sc_tangential 0.8 s_c), "
             "against Stokes flow in the same channel",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             "two_disks.tangential_study('W')\" (PYTHONPATH=tools; committed=True reports the committed "
             "trajectories again)"]
    os.makedirs(work, exist_ok=True)
    v = Verdicts()
    gaps = []
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    for name, kw, label in full_cases(fine_open=False):
        if names is not None and name not in names:
            continue
        strain, r_sim, r_ref = trajectory_of(name, finished, committed and f"{name}_tangential",
                                             lambda: tangential_run(work, name, kw), kw["box"],
                                             os.path.join(work, f"confined_{name}.dat"))
        s_committed, committed_paths = read_committed(name)
        squeeze_only = s_committed, committed_paths[0]
        for tag, (s_run, r_run) in (("squeeze only (committed)", squeeze_only), ("tangential yes", (strain, r_sim))):
            compare(v, f"{NAME} tangential", f"{name}, {tag}", s_run, r_run, np.interp(
                s_run, strain, r_ref.real) + 1j * np.interp(s_run, strain, r_ref.imag))
        gaps.append(f"#   {name}: smallest gap {smallest_gap(squeeze_only[1]):.3f} a (squeeze only), "
                    f"{smallest_gap(r_sim):.3f} a (tangential yes), {smallest_gap(r_ref):.3f} a (Stokes in the "
                    "channel)")
        write_trajectory(f"{name}_tangential", f"{label}, SETUP, fix lubricate/split tangential yes: strain  "
                         "x_rel y_rel (simulation)  x_rel y_rel (Stokes in the same channel), units of a",
                         strain, r_sim, r_ref)
        line, = ax.plot(r_sim.real, r_sim.imag, "o", ms=1.5, label=f"{name}: SDPD, tangential yes ({label})")
        ax.plot(r_ref.real, r_ref.imag, "-", lw=1.0, color=line.get_color())
    ax.plot([], [], "k-", label="Stokes in each run's channel")
    draw_excluded(ax)
    ax.set_aspect("equal")
    ax.set_xlabel("x_rel / a (flow direction)")
    ax.set_ylabel("y_rel / a")
    ax.set_title("M1 with fix lubricate/split tangential yes", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    save_png(fig, os.path.join(results_dir(NAME), "tangential.png"))
    lines += v.lines + gaps
    write_report("tangential.txt", lines)


def orbit_sensitivity(work):
    """results/orbit_sensitivity.txt: where the Stokes orbit from (0, y0) crosses
    y_rel = 0 (strain and x_rel), unbounded and in the 40-box channel, for
    y0 = SENSITIVITY_Y0, beside the committed 40-box run's crossing. The case's
    start lies close to the separatrix, so the crossing strain is very sensitive
    to y0; the pairs (x_rel, strain) show whether the simulated orbit is a
    Stokes orbit of another size or one of the same size run slower. ~5 min per
    confined trajectory on one core (cached in work)."""
    os.makedirs(work, exist_ok=True)
    strains = np.linspace(0.0, 14.0, 1401)
    lines = ["# two_disks (M1): the crossing of y_rel = 0 by the Stokes orbit from (0, y0), unbounded and in the "
             "40 x 40 channel (confined_reference)",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             "two_disks.orbit_sensitivity('W')\" (PYTHONPATH=tools)",
             "# y0/a   unbounded: strain  x_rel/a   box 40: strain  x_rel/a"]
    for y0 in SENSITIVITY_Y0:
        r0 = complex(0.0, y0)
        free = crossing(strains, reference(r0, strains))
        confined = crossing(strains, confined_reference(r0, strains, 40.0,
                                                        cache=os.path.join(work, f"confined_y{y0:g}.dat")))
        cells = [f"{value:<9.3f}" if value is not None else "open     " for value in (*free, *confined)]
        lines.append(f"{y0:<8g} {cells[0]}          {cells[1]} {cells[2]}       {cells[3]}")
    strain, (r_sim, *_) = read_committed("closed_box40")
    s_sim, x_sim = crossing(strain, r_sim)
    lines.append(f"# the committed 40-box run (closed_box40.dat, from y0 = {r_sim[0].imag:g}): crosses at strain "
                 f"{s_sim:.3f}, x_rel {x_sim:.3f} a")
    # the lag along the orbit in the committed closed runs against their own
    # confined reference (columns 6-7 of the .dat files), by resolution
    lines.append("# x_rel/a of the committed closed runs, simulation - Stokes in the same channel, at strains 2, 4, 6")
    for name in ("closed_box40", "closed_dx0.2_box12", "closed_dx0.1_box12"):
        rows = np.array(read_rows(os.path.join(results_dir(NAME), f"{name}.dat")))
        at = [np.argmin(abs(rows[:, 0] - S)) for S in (2, 4, 6)]
        lags = rows[at, 1] - rows[at, 5]
        lines.append(f"#   {name:<20} " + "  ".join(f"{lag:+.3f}" for lag in lags))
    write_report("orbit_sensitivity.txt", lines)


# reynolds_study: per (start, box) the multiples of the case's shear rate
# (Re = 0.0125 x the multiple) run at dx 0.2 with SETUP and the relaxation
# time of each (4x: 4, the rest SETUP's 8), the strains run, and the committed
# run that is the case's rate
RATE_RUNS = {("closed", 40.0): ((0.25, 8.0), (0.5, 8.0), (2.0, 8.0), (4.0, 4.0)),
             ("closed", 20.0): ((0.25, 8.0), (0.5, 8.0)),
             ("open", 20.0): ((0.5, 8.0), (2.0, 8.0), (4.0, 4.0)),
             ("open", 40.0): ((0.5, 8.0),)}
RATE_STRAINS = {("closed", 40.0): 11.0, ("closed", 20.0): 14.0, ("open", 20.0): TRAJECTORIES["open"][1],
                ("open", 40.0): TRAJECTORIES["open"][1]}
COMMITTED_RUN = {("closed", 40.0): "closed_box40", ("closed", 20.0): "closed", ("open", 20.0): "open",
                 ("open", 40.0): "open_box40"}
# the plot per start: figure size, (x limits, y limits) of the whole and of
# the zoom, the zoom's title and aspect (the open exit is long and flat), the legend's place
REYNOLDS_PANELS = {"closed": dict(size=(7.5, 9.0), whole=((-0.5, 4.5), (-1.0, 2.3)), zoom=((2.4, 4.0), (-0.5, 0.7)),
                                  zoom_title="the turn", zoom_aspect="equal", legend="lower left"),
                   "open": dict(size=(9.0, 7.5), whole=((-6.5, 8.5), (0.3, 2.5)), zoom=((2.0, 8.5), (0.6, 1.6)),
                                zoom_title="the exit (the check: y_rel at the end)", zoom_aspect="auto",
                                legend="upper left")}


def reynolds_start(start):
    """of reynolds_study's results file names: the start unless the closed one (the first study)"""
    return "" if start == "closed" else f"_{start}"


def reynolds_suffix(start, box):
    """of reynolds_study's report and plot: none for the 40-box closed start (the first study)"""
    return reynolds_start(start) + ("" if (start, box) == ("closed", 40.0) else f"_box{box:g}")


def reynolds_name(start, box, factor):
    """results file of a reynolds_study run's trajectory (without .dat)"""
    return f"reynolds{reynolds_start(start)}_box{box:g}_rate{factor:g}x"


def reynolds_study(work, box=40.0, finished=None, committed=False, start="closed"):
    """results/reynolds.txt (40-box closed start) or reynolds[_open]_boxB.txt:
    does the fluid's inertia change the trajectory? The start (TRAJECTORIES)
    at dx 0.2 with the full case's settings at RATE_RUNS' multiples of its
    shear rate (Re = 0.0125 times the multiple) and the committed run at the
    case's rate, each against Stokes flow in the channel (full()'s checks; in
    strain units the reference is the same for all), x_rel, y_rel every 2
    strains, the trajectories as results/reynolds[_open]_boxB_rateFx.dat and a
    plot (reynolds*.png). finished: {multiple: centres.dat} of runs already
    made; committed: the others from those results files; else each is run in
    work (and reused there). On one core, closed 40-box: ~20 min at 4x, 25 min
    at 2x, 75 min at 0.5x, ~3 h at 0.25x (simulate_in_parts); 20-box: 25 min
    at 0.5x (closed or open), 50 min at 0.25x; open 40-box at 0.5x 77 min on 2
    ranks (session 45: y_rel -7.7 %, path 0.159 a, worse than at the rate)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    finished = finished or {}
    os.makedirs(work, exist_ok=True)
    offset, _ = TRAJECTORIES[start]
    study = (start, box)
    suffix = reynolds_suffix(start, box)
    lines = [f"# two_disks (M1): the {box:g} x {box:g} box {start} start, dx 0.2, pb auto, s_c = r_c/2, at multiples "
             f"of the case's shear rate {GAMMADOT:g} (Re = 0.0125 x the multiple), against Stokes flow in the same "
             "channel",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import two_disks; "
             f"two_disks.reynolds_study('W', box={box:g}{'' if start == 'closed' else f', start={start!r}'})\" "
             "(PYTHONPATH=tools; committed=True reports the committed trajectories again)"]
    v = Verdicts()
    every2 = np.arange(2.0, RATE_STRAINS[study] + 1e-9, 2.0)
    table = [f"# x_rel/a y_rel/a at strains {', '.join(f'{S:g}' for S in every2)} (Stokes in the channel last)"]
    panels = REYNOLDS_PANELS[start]
    fig, (ax, zoom) = plt.subplots(2, 1, figsize=panels["size"])
    runs = sorted(RATE_RUNS[study] + ((1.0, SETUP["relax"]),))
    for factor, relax in runs:
        settings = dict(SETUP, relax=relax, box=box, gammadot=factor * GAMMADOT, tag=f"_box{box:g}_rate{factor:g}x")
        from_file = COMMITTED_RUN[study] if factor == 1.0 else committed and reynolds_name(start, box, factor)
        # the runs share a start: a cache per length of run (its key checks the grid)
        strain, r_sim, r_ref = trajectory_of(factor, {} if factor == 1.0 else finished, from_file,
                                             lambda: simulate(work, start, offset, RATE_STRAINS[study], **settings),
                                             box, os.path.join(work, f"confined_{start}_box{box:g}_to{{end}}.dat"))
        name = f"Re {0.0125 * factor:g} (relax {relax:g}){', committed' if factor == 1.0 else ''}"
        compare(v, f"{NAME} reynolds", name, strain, r_sim, r_ref)
        at = [np.argmin(abs(strain - S)) for S in every2]
        table.append(f"#   {name:<31} " + "  ".join(f"{r_sim[k].real:.3f} {r_sim[k].imag:+.3f}" for k in at))
        if factor != 1.0:
            write_trajectory(reynolds_name(start, box, factor),
                             f"{box:g}-box {start} start, dx 0.2, {factor:g} x the case's shear rate ({name}): strain  "
                             "x_rel y_rel (simulation)  x_rel y_rel (Stokes in the same channel), units of a",
                             strain, r_sim, r_ref)
        for axis in (ax, zoom):
            axis.plot(r_sim.real, r_sim.imag, "-", lw=1.2, label=f"SDPD, {name}")
    for axis in (ax, zoom):
        axis.plot(r_ref.real, r_ref.imag, "k--", lw=1.5, label="Stokes in the same channel")
        draw_excluded(axis)
        axis.axhline(0.0, color="0.6", lw=0.5)
        axis.set_xlabel("x_rel / a (flow direction)")
        axis.set_ylabel("y_rel / a")
    ax.set_aspect("equal")
    zoom.set_aspect(panels["zoom_aspect"])
    table.append(f"#   {'Stokes':<31} " + "  ".join(f"{r_ref[k].real:.3f} {r_ref[k].imag:+.3f}" for k in at))
    ax.set_xlim(*panels["whole"][0])
    ax.set_ylim(*panels["whole"][1])
    ax.set_title(f"M1 {start} start, {box:g} x {box:g} box, dx 0.2: the trajectory against the Reynolds number",
                 fontsize=9)
    ax.legend(fontsize=7, loc=panels["legend"])
    zoom.set_xlim(*panels["zoom"][0])
    zoom.set_ylim(*panels["zoom"][1])
    zoom.set_title(panels["zoom_title"], fontsize=8)
    save_png(fig, os.path.join(results_dir(NAME), f"reynolds{suffix}.png"))
    lines += v.lines + table
    write_report(f"reynolds{suffix}.txt", lines)
