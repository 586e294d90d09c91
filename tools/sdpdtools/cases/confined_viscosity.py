"""M2 (CPC 2014): viscosity of a confined 2D suspension in Couette flow.

Box 16 x 16 between no-slip walls moving at -+vw (gammadot = 0.10575), disks of
radius 1 (8 ... 56 of them: phi = 9.8 ... 68.7 %), dx = 0.2, eta = 8.46, c = 50,
repulsion F0 = 0.894645, 1/tau = 0.01, fix lubricate/split with tol 1e-3,
pair beta_max 1.5 (see examples/shear_thickening/in.shear). Disks start at
random (minimum gap 0.05) where random placement succeeds (phi <~ 0.5), else
from shifted rows 0.1 from the walls shaken into disorder by 2000 hard-disk
Monte Carlo sweeps (tools/build_suspension --lattice hex --mc-sweeps); the
rows themselves shear in layers and give far too low a viscosity (2.9 instead
of 4.9 at phi = 0.491). Full runs: 4 strain units (7.1 at 68.7 %, 1e5 steps),
the first 1.5 discarded, i.e. an averaging window of 2.5 strain units (5.6 at
68.7 %). Relative viscosity = wall shear stress / (eta * effective shear rate),
the shear rate fitted to the fluid velocity profile (fix ave/chunk, 32 layers)
over the central 3/4 of the channel.

Statistical errors: each phi is run with splitting from 8 independent starts
(place()). One run's error is the standard error of the mean of the wall
stress over 5 blocks of its window; it understates a point's error, since runs
from different starts scatter by several times that (measured 4-12 times at
phi = 0.295). A point's eta_r is the mean of its starts, its error the larger
of the standard error from their scatter and from their block errors.
Printed as well: eta_r with the shear rate fitted over the whole channel; at
9.8 % the starts scatter about half as much with it (where the few disks sit
changes the central part of the profile more than its mean slope).

Checks: splitting and explicit sub-stepping (of the lubrication, 4096 per fluid
step) from the same (first) start agree within two combined block errors at
every phi up to 58.9 % (the pair differs by the integrator alone, so its
difference is compared with the runs' own errors); 68.7 % runs stably with
splitting for at least 1e5 steps from every start. (Reduced from validation.md
for this machine: 4 strain units per run, 8 starts per point.) Finished runs
in the work folder are reused. Krieger-Dougherty (1 - phi/phimax)^(-2 phimax)
with phimax = pi/4 is printed and plotted for comparison (a bulk law: the
16-radius channel layers the disks, so agreement is not expected at the
highest phi).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run
from ..report import results_dir, save_png
from ..shear import mean_and_error, read_chunks, read_stress, shear_rate, viscosity

NAME = "confined_viscosity"
SUMMARY = "M2: confined suspension viscosity, splitting vs explicit, stable at 68.7 %"
SCRIPT = os.path.join(TOP, "examples", "shear_thickening", "in.shear")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
ETA, GAMMADOT, LY = 8.46, 0.10575, 16.0
MC_SWEEPS = 2000
STARTS = 8          # independent starts per phi


def krieger_dougherty(phi, phimax=math.pi / 4):
    return (1.0 - phi / phimax) ** (-2.0 * phimax)


def place(wd, count, lx, start, ly=LY):
    """Write start configuration number `start` (0, 1, ...) of `count` disks in
    the lx x ly channel and return its data file: random placement (minimum gap 0.05) with the first of
    the seeds 10 start + 1 ... 10 start + 5 that succeeds (phi <~ 0.5), else the
    shifted rows shaken by MC_SWEEPS hard-disk Monte Carlo sweeps (gap 0.1, seed
    10 start + 1). The file name says which, so a reused run had the same start."""
    base = ["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(lx), str(ly), "--dx", "0.2",
            "--rc", "0.9", "--radius", "1", "--count", str(count), "--walls"]
    for seed in range(10 * start + 1, 10 * start + 6):
        data = os.path.join(wd, f"data.random_seed{seed}")
        if subprocess.run(base + ["--gap", "0.05", "--seed", str(seed), "-o", data],
                          capture_output=True).returncode == 0:
            return data
    seed = 10 * start + 1
    data = os.path.join(wd, f"data.rows_mc{MC_SWEEPS}_seed{seed}")
    subprocess.run(base + ["--lattice", "hex", "--gap", "0.1", "--mc-sweeps", str(MC_SWEEPS),
                           "--seed", str(seed), "-o", data], check=True, capture_output=True)
    return data


def viscosity_run(work, count, mode, nstrain, skip, nsub=64, tol=1e-3, nprocs=1, lx=16.0, start=0, pb=None,
                  bpressure="neumann", beta_max=None):
    """One run (reused when finished); pb, bpressure and beta_max: the pair's
    background pressure, boundary pressure and no-slip cap (None: the input's
    0 and 1.5)"""
    tag = (f"n{count}_{mode}" + (f"{nsub}" if mode == "explicit" else "") + (f"_start{start}" if start else "")
           + (f"_pb{pb}" if pb is not None else "") + (f"_bpressure{bpressure}" if bpressure != "neumann" else "")
           + (f"_beta{beta_max:g}" if beta_max is not None else ""))
    wd = os.path.join(work, tag)
    os.makedirs(wd, exist_ok=True)
    data = place(wd, count, lx, start)
    extra = ({} if pb is None else dict(pb=pb)) | ({} if beta_max is None else dict(beta_max=beta_max))
    log = run(SCRIPT, wd, dict(data=data, mode=mode, nsub=nsub, tol=tol, nstrain=nstrain, skip=skip,
                               Lx=lx, bpressure=bpressure, **extra),
              nprocs=nprocs, reuse=True)
    rows = read_stress(os.path.join(wd, "stress.dat"))
    if not np.all(np.isfinite(rows[:, 2])):
        raise RuntimeError(f"{wd}: the wall stress is not finite (the run blew up)")
    prof = read_chunks(os.path.join(wd, "profile.dat"))
    visc = viscosity(rows, prof, ETA, LY, skip)
    loop = [l for l in log.splitlines() if l.startswith("Loop time")]
    return dict(phi=count * math.pi / (lx * LY), count=count, mode=mode, nsub=nsub, start=start,
                data=os.path.basename(data), eta_r=visc["eta_r"], se=visc["eta_r_se"],
                slope=visc["shear_rate"],
                eta_r_channel=visc["sigma"] / (ETA * shear_rate(prof[:, 0], prof[:, 2], LY, fraction=1.0)[0]),
                sweeps=float(rows[rows[:, 1] >= skip, 3].mean()),
                min_gap=float(rows[:, 4].min()), steps=int(rows[-1, 0]),
                wall=float(loop[-1].split()[3]) if loop else float("nan"), y=prof[:, 0], vx=prof[:, 2])


def point(runs):
    """eta_r of one phi from runs of independent starts: the mean and its standard
    error, the larger of the one from the scatter of the runs' values and the one
    from their block errors (one run's blocks understate it: the start matters
    more); both are returned as well."""
    mean, se_scatter = mean_and_error([r["eta_r"] for r in runs])
    se_blocks = math.sqrt(sum(r["se"] ** 2 for r in runs)) / len(runs)
    channel, se_channel = mean_and_error([r["eta_r_channel"] for r in runs])
    return dict(phi=runs[0]["phi"], eta_r=mean, se=max(se_scatter, se_blocks),
                se_scatter=se_scatter, se_blocks=se_blocks, starts=len(runs),
                eta_r_channel=channel, se_channel=se_channel)


def report(v, case, r):
    print(f"{case} phi = {r['phi']:.3f} {r['mode']}{r['nsub'] if r['mode'] == 'explicit' else ''}: "
          f"eta_r = {r['eta_r']:.4g} +- {r['se']:.2g}, shear rate {r['slope']:.4g} "
          f"(imposed {GAMMADOT}), mean sweeps {r['sweeps']:.3g}, min gap {r['min_gap']:.3g}, "
          f"Krieger-Dougherty {krieger_dougherty(r['phi']):.4g}, {r['steps']} steps in "
          f"{r['wall']:.0f} s (information)", flush=True)


def agree(v, case, a, b):
    diff = abs(a["eta_r"] - b["eta_r"])
    allowed = 2.0 * math.hypot(a["se"], b["se"])
    v.check_abs(case, diff, allowed, what=f"phi = {a['phi']:.3f} |eta_r splitting - eta_r explicit "
                f"{b['nsub']}| (limit: two combined standard errors)")


def quick(work, v):
    # half the box (8 x 16, 12 disks, phi = 0.29), a quarter strain after a quarter:
    # the workflow runs and both integrators agree
    a = viscosity_run(work, 12, "implicit", 0.5, 0.25, lx=8.0)
    b = viscosity_run(work, 12, "explicit", 0.5, 0.25, nsub=32, lx=8.0)
    report(v, NAME + "-quick", a)
    report(v, NAME + "-quick", b)
    agree(v, NAME + "-quick", a, b)


def report_point(v, case, pt):
    print(f"{case} phi = {pt['phi']:.3f} splitting, {pt['starts']} starts: eta_r = {pt['eta_r']:.4g} "
          f"+- {pt['se']:.2g} (standard error from the starts' scatter {pt['se_scatter']:.2g}, "
          f"from their blocks {pt['se_blocks']:.2g}), Krieger-Dougherty "
          f"{krieger_dougherty(pt['phi']):.4g}; with the shear rate fitted over the whole channel "
          f"{pt['eta_r_channel']:.4g} +- {pt['se_channel']:.2g} (scatter) (information)", flush=True)


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    counts = [8, 24, 40, 48, 56]
    nstrain, skip = 4.0, 1.5
    implicit, points = {}, {}
    for n in counts:
        # 68.7 %: long enough for 1e5 steps
        strain = 7.1 if n == 56 else nstrain
        implicit[n] = [viscosity_run(work, n, "implicit", strain, skip, nprocs=2, start=k)
                       for k in range(STARTS)]
        for r in implicit[n]:
            report(v, NAME, r)
        points[n] = point(implicit[n])
        report_point(v, NAME, points[n])
    shortest = min(implicit[56], key=lambda r: r["steps"])
    v.check_abs(NAME, max(0.0, 1e5 - shortest["steps"]), 0.0,
                what=f"phi = 0.687 with splitting, {STARTS} starts: steps short of 1e5 "
                f"(the shortest ran {shortest['steps']} stably)")
    explicit = {}
    # in-step sub-stepping of the lubrication alone (the fluid step is unchanged), with
    # counts well above c dt/(2 mu) at the smallest gaps these runs reach; each from
    # the first start of its splitting runs, so the pair differs by the integrator alone
    for n, nsub in ((8, 4096), (24, 4096), (40, 4096), (48, 4096)):
        explicit[n] = viscosity_run(work, n, "explicit", nstrain, skip, nsub=nsub, nprocs=2)
        report(v, NAME, explicit[n])
        agree(v, NAME, implicit[n][0], explicit[n])

    every = [r for n in counts for r in implicit[n]]
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "viscosity.dat"), "w") as f:
        f.write("# runs: phi count mode nsub start eta_r se shear_rate mean_sweeps min_gap steps wall_s KD data\n")
        for r in every + list(explicit.values()):
            f.write(f"{r['phi']:.4f} {r['count']} {r['mode']} {r['nsub']} {r['start']} {r['eta_r']:.5g} "
                    f"{r['se']:.3g} {r['slope']:.5g} {r['sweeps']:.4g} {r['min_gap']:.4g} {r['steps']} "
                    f"{r['wall']:.0f} {krieger_dougherty(r['phi']):.5g} {r['data']}\n")
    with open(os.path.join(out_dir, "viscosity_points.dat"), "w") as f:
        f.write(f"# splitting, mean of {STARTS} starts per phi: phi eta_r se se_scatter se_blocks KD"
                "  eta_r_channel se_channel (shear rate over the whole channel, scatter error)\n")
        for pt in points.values():
            f.write(f"{pt['phi']:.4f} {pt['eta_r']:.5g} {pt['se']:.3g} {pt['se_scatter']:.3g} "
                    f"{pt['se_blocks']:.3g} {krieger_dougherty(pt['phi']):.5g} {pt['eta_r_channel']:.5g} "
                    f"{pt['se_channel']:.3g}\n")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ph = np.linspace(0, 0.72, 100)
    ax.semilogy(ph, krieger_dougherty(ph), "k-", label="Krieger-Dougherty, phimax = pi/4")
    ax.plot([r["phi"] for r in every], [r["eta_r"] for r in every], ".", color="0.6",
            label="splitting, single starts")
    ax.errorbar([p["phi"] for p in points.values()], [p["eta_r"] for p in points.values()],
                yerr=[2 * p["se"] for p in points.values()], fmt="o", capsize=3,
                label=f"splitting, mean of {STARTS} starts")
    ax.errorbar([r["phi"] for r in explicit.values()], [r["eta_r"] for r in explicit.values()],
                yerr=[2 * r["se"] for r in explicit.values()], fmt="x", capsize=3,
                label="explicit sub-steps (first start)")
    ax.set_xlabel("phi")
    ax.set_ylabel("relative viscosity (error bars: 2 s.e.)")
    ax.legend(fontsize=8)
    for n in counts:
        r = implicit[n][0]
        bx.plot(r["vx"], r["y"], "-", label=f"phi = {r['phi']:.3f}")
    bx.plot([-0.5 * GAMMADOT * LY, 0.5 * GAMMADOT * LY], [0, LY], "k:", label="imposed")
    bx.set_xlabel("fluid vx (first start)")
    bx.set_ylabel("y")
    bx.legend(fontsize=7)
    save_png(fig, os.path.join(out_dir, "confined_viscosity.png"))


# The pair's pressure settings at 68.7 % (session 26): one start, one strain
# after half a strain, splitting; (pb, boundary_pressure), pb None = the case's 0
PRESSURE_SETTINGS = ((None, "neumann"), ("auto", "neumann"), (None, "hamiltonian"), ("auto", "hamiltonian"))


def pressure_study(work, count=56, nstrain=1.0, skip=0.5):
    """results/pressure_study.txt: eta_r at phi = count pi/256 for each of
    PRESSURE_SETTINGS (~4 min each on one core); the standard errors are one
    run's block errors, so they understate the start's influence"""
    lines = [f"# confined_viscosity (M2): eta_r at phi = {count * math.pi / (16.0 * LY):.3f} ({count} disks), one "
             f"start, strain {skip:g} ... {nstrain:g}, splitting, against the pair's pb and boundary_pressure",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import confined_viscosity; "
             "confined_viscosity.pressure_study('W')\" (PYTHONPATH=tools)",
             "# pb    boundary_pressure  eta_r    +- (blocks)  smallest gap"]
    for pb, bpressure in PRESSURE_SETTINGS:
        r = viscosity_run(work, count, "implicit", nstrain, skip, pb=pb, bpressure=bpressure)
        lines.append(f"{pb or '0':<5s} {bpressure:<18s} {r['eta_r']:<8.4g} {r['se']:<12.2g} {r['min_gap']:.3g}")
        print(lines[-1], flush=True)
    with open(os.path.join(results_dir(NAME), "pressure_study.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


# The pair's no-slip cap (session 43): validation case bulk_einstein gives one
# disk's Einstein coefficient 1.899 with the default beta_max 1.5 and 2.053
# with 3 (Einstein: 2), and examples/bulk_shear a bulk viscosity 12 % lower
# with 1.5 at phi 0.29. How much does the cap move M2, and does 3 stay stable?
# Session 43 (results/beta_max_study.txt, .png; ~75 min of two cores): with 3,
# eta_r is 1.067 +- 0.018, 1.184 +- 0.029, 1.252 +- 0.029 and 1.165 +- 0.034
# times that with 1.5 from the same starts at phi 0.295, 0.491, 0.589, 0.687
# (2.58, 6.16, 10.9, 15.8 against 2.42, 5.21, 8.76, 13.6); every run stable,
# 68.7 % for 1e5 steps from all three starts. The 1.5 runs reproduce the
# committed ones of the same starts to the printed digits.
BETA_STUDY_COUNTS = (24, 40, 48, 56)


def beta_max_study(work, caps=(None, 3.0), starts=3, nprocs=1, report_only=False):
    """results/beta_max_study.txt and .png: eta_r at phi = 0.295 ... 0.687 with
    the case's cap (None: 1.5) and with beta_max 3, from the same `starts`
    starts (4 strain units, 7.1 at 68.7 % for 1e5 steps, the case's window),
    and their paired ratio (mean and standard error over the starts). Each cap
    can run in its own process (caps=(None,) and caps=(3.0,), ~25 min on one
    core each); report_only=True then writes the results from the finished
    runs. A run that blows up is reported as such."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = {}
    for cap in caps:
        for n in BETA_STUDY_COUNTS:
            for k in range(starts):
                try:
                    runs[cap, n, k] = viscosity_run(work, n, "implicit", 7.1 if n == 56 else 4.0, 1.5, start=k,
                                                    nprocs=nprocs, beta_max=cap)
                except (RuntimeError, subprocess.CalledProcessError, SystemExit) as err:
                    runs[cap, n, k] = dict(failed=str(err).splitlines()[-1][:200] if str(err) else "failed")
                print(f"beta_max {cap or 1.5}: {n} disks, start {k}: "
                      f"{runs[cap, n, k].get('eta_r', runs[cap, n, k].get('failed'))}", flush=True)
    if not report_only and len(caps) < 2:
        return runs
    base, test = caps
    lines = ["# confined_viscosity (M2): eta_r with the pair's no-slip cap beta_max 1.5 (the case's) and "
             f"{test:g}, {starts} starts each (the case's starts 0 ... {starts - 1}), splitting, window "
             "strain 1.5-4 (1.5-7.1 at 68.7 %, 1e5 steps)",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import confined_viscosity as m; "
             "m.beta_max_study('W', caps=(None,)); m.beta_max_study('W', caps=(3.0,)); "
             "m.beta_max_study('W', report_only=True)\" (PYTHONPATH=tools; the first two can run side by side)",
             f"# phi    eta_r(1.5)  +-      eta_r({test:g})  +-      ratio {test:g}/1.5  +-     KD      "
             f"smallest gap (1.5, {test:g})  steps ({test:g}, fewest)"]
    table = []
    for n in BETA_STUDY_COUNTS:
        a = [runs[base, n, k] for k in range(starts)]
        b = [runs[test, n, k] for k in range(starts)]
        phi = n * math.pi / (16.0 * LY)
        if any("failed" in r for r in a + b):
            lines.append(f"{phi:.4f} runs failed: " + "; ".join(f"start {k}: {r['failed']}"
                                                                 for k, r in enumerate(a + b) if "failed" in r))
            continue
        ma, sa = mean_and_error([r["eta_r"] for r in a])
        mb, sb = mean_and_error([r["eta_r"] for r in b])
        mr, sr = mean_and_error([rb["eta_r"] / ra["eta_r"] for ra, rb in zip(a, b)])
        table.append((phi, ma, sa, mb, sb, mr, sr))
        lines.append(f"{phi:.4f} {ma:<11.4g} {sa:<7.2g} {mb:<11.4g} {sb:<7.2g} {mr:<16.4g} {sr:<6.2g} "
                     f"{krieger_dougherty(phi):<7.4g} {min(r['min_gap'] for r in a):.3g}, "
                     f"{min(r['min_gap'] for r in b):.3g}  {min(r['steps'] for r in b)}")
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "beta_max_study.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    if table:
        t = np.array(table)
        fig, ax = plt.subplots(figsize=(5.5, 4.2))
        ph = np.linspace(0, 0.72, 100)
        ax.semilogy(ph, krieger_dougherty(ph), "k-", label="Krieger-Dougherty, phimax = pi/4")
        ax.errorbar(t[:, 0] - 0.004, t[:, 1], yerr=2 * t[:, 2], fmt="o", capsize=3, label="beta_max 1.5")
        ax.errorbar(t[:, 0] + 0.004, t[:, 3], yerr=2 * t[:, 4], fmt="s", capsize=3, label=f"beta_max {test:g}")
        ax.set_xlabel("phi")
        ax.set_ylabel(f"relative viscosity, mean of {starts} starts (2 s.e.)")
        ax.legend(fontsize=8)
        save_png(fig, os.path.join(out_dir, "beta_max_study.png"))
    return runs
