"""T1: a free Brownian disk (radius a = 1) in a periodic box of thermal SDPD fluid.

Parameters as validation.md T1: L = 5, nu = 15, kB T = 1, dx = 0.2, 0.125, 0.1,
except c = 30 v_th instead of 15 (v_th the thermal speed of a fluid particle,
sqrt(kB T / (rho0 dx^2))) and the pair's boundary_pressure hamiltonian
(FULL_CFAC, FULL_BPRESSURE; session 26): at 15 v_th the thermal fluid is 5 %
thinner than its input viscosity, and with the Neumann boundary pressure the
disk is too hot by an amount that grows with c (3 % at 30 v_th).
The body's centre, velocity and (through one of its boundary particles) rotation
angle and angular velocity are written every 10 steps.

Checks, each with a standard error from block averages (every run cut into
BLOCKS contiguous pieces, each many times longer than the fit window; at
dx = 0.1 the blocks of three seeds pooled):
- the velocity PDF is Maxwell-Boltzmann with the disk's own full mass M = pi:
  <V_x^2> = kB T (1/M - 1/M_total) (the total momentum of the box is zero, which
  takes 1/M_total = C/M off the free value), 3 % at every dx; the kurtosis
  <V^4>/<V^2>^2 is printed (Gaussian: 3);
- translational diffusion D (slope of the time-origin averaged MSD over
  t = 4 ... 12 tau, tau = L^2/(4 pi^2 nu) the decay time of the slowest shear
  mode of the box, by which the velocity correlation has died out) against the
  Einstein relation (einstein_diffusion, ~kB T / (eta K_dx)) with the drag
  K_dx this model has at the same dx (a T = 0 drag run per spacing; at
  dx = 0.2 also at kB T = 1), within 3
  standard errors; kB T / (eta K(C)) with Sangani & Acrivos's K(C) (the
  exact-Stokes value, C = pi/25) is printed;
- convergence with resolution: D at successive dx equal within 2 combined
  standard errors;
- the angular velocity variance <omega^2> against kB T / I with the disk's full
  moment of inertia, 3 % (with the pair's extrapolate surface it was 10 % hot at
  dx = 0.2, see the pair style's doc page);
- printed, not checked: the rotational diffusion D_r beside the unbounded 2D
  value kB T / (4 pi eta a^2).
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, cell_mass, data_atoms, run, read_rows
from ..report import results_dir, save_png
from ..shear import block_means, mean_and_error

NAME = "brownian"
SUMMARY = "T1: Brownian disk: Maxwell-Boltzmann with the full mass, D vs the Einstein relation, dx convergence"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.brownian")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
L, NU, KT = 5.0, 15.0, 1.0
BLOCKS = 10
FIT = (4.0, 12.0)       # MSD fit window in units of tau = L^2/(4 pi^2 nu)
# full runs: (dx, physical time, seeds); the cost per time unit grows as dx^-4.
# At dx 0.1 one run (35 min on one core at 15 v_th) left <V_x^2> a 1.2 % block
# error against its 3 % check, so there are three, pooled; dx 0.2 is two seeds
# of 600 (until session 25 one of 1200), one per core.
RUNS = ((0.2, 600.0, (2468, 1357)), (0.125, 120.0, (2468,)), (0.1, 60.0, (2468, 1357, 9753)))
BETA_MAX = 1.5          # the pair style's default


def array_drag(C):
    """F/(eta V) of a square array of disks, Sangani & Acrivos's dilute series."""
    return 4 * math.pi / (-0.5 * math.log(C) - 0.738 + C - 0.887 * C ** 2 + 2.039 * C ** 3)


CFAC = 15.0             # c / v_th of validation.md's T1 (in.brownian's cfac)
BPRESSURE = "neumann"   # the pair's boundary_pressure (in.brownian's bpressure)
DTFACTOR = 0.5          # the step, a fraction of the smaller limit (in.brownian's dtfactor)
# The full case's sound speed and boundary pressure (session 26). At 15 v_th
# the thermal fluid is 5 % thinner than its input viscosity, and D is 7.45 %
# above the Einstein value with the T = 0 drag (dx 0.2, Neumann); at 30 v_th D
# agrees (+1.5 %), but with the Neumann pressure, whose work on the disk grows
# with c, the disk is 3.0 % hot. The hamiltonian boundary pressure conserves
# energy and leaves the disk at equipartition (boundary_pressure_study).
FULL_CFAC, FULL_BPRESSURE = 30.0, "hamiltonian"


def sound_speed(dx, dim=2, cfac=CFAC):
    """cfac v_th, v_th = sqrt(kB T/m) of a fluid particle of mass rho dx^dim"""
    return cfac * math.sqrt(KT / dx ** dim)


def einstein_diffusion(momentum, force, total_mass):
    """Einstein's D of a free solid in a periodic cell with zero total momentum,
    from a run with the solid held fixed and the fluid driven by a body force g
    per unit mass (total force F = g M_total): D = kB T P_fluid/(F M_total),
    P_fluid the fluid's steady momentum. The force conjugate to the solid's
    position relative to the centre of mass is f on the solid and -f m/M_total
    on every mass m; seen from the solid that is the held run with g =
    -f/M_total, and the solid moves at -P_fluid/M_total. This is kB T/(eta K),
    K as drag2d and drag3d define it (F over V = P_fluid/(rho0 L^dim)), only
    when M_total = rho0 L^dim; the builder's clearance around a solid makes
    M_total smaller."""
    return KT * momentum / (force * total_mass)


def einstein_drag(D, cell_volume, total_mass, eta):
    """The held solid's drag K = F/(eta V), as drag2d and drag3d define it
    (V = P_fluid/(rho0 cell_volume)), from its einstein_diffusion D: the
    inverse, kB T cell_volume/(eta D M_total)"""
    return KT * cell_volume / (eta * D * total_mass)


def thermal_drag_diffusion(work, g, total_mass, cell_volume, settle):
    """einstein_diffusion of the finished thermal drag run in work (a fixed
    solid, flow driven by a body force g on the fluid), from the block means of
    V = P_fluid/(rho0 cell_volume) in drag.dat, the first settle blocks dropped:
    (mean, standard error)"""
    V = np.array(read_rows(os.path.join(work, "drag.dat")))[settle:, 1]
    return mean_and_error(einstein_diffusion(V * cell_volume, g * total_mass, total_mass))


def einstein(work, dx, thermal=False, cfac=CFAC, bpressure=BPRESSURE):
    """einstein_diffusion (~kB T/(eta K_dx)): D that the Einstein relation
    gives with the drag K_dx this model has at this dx (a fixed disk in the
    same periodic box, flow driven by a body force g on the fluid, as B1), so
    that D itself tests the
    thermal scheme and K_dx / K(C) the discretisation. T = 0 by default (mean
    velocity 0.01); thermal: at kB T = 1 (mean velocity 0.36, Re 0.05), 100 time
    units in 40 blocks, K from the exact mean drag g (M_fluid + M_disk) and the
    block-mean velocity; returns (D, standard error) then. A finished run in
    work is reused."""
    from . import drag2d
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.drag")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(L), str(L), "--dx", str(dx),
                    "--rc", str(4.5 * dx), "--radius", "1", "--count", "1", "--lattice", "-o", data],
                   check=True, capture_output=True)
    total_mass = cell_mass(data, dx, 2, math.pi)
    g = 6.0 if thermal else 0.18
    extra = dict(T=KT, tend=100.0, nblk=40) if thermal else dict(tend=1.5)
    run(drag2d.SCRIPT, work, dict(data=data, L=L, dx=dx, g=g, eta=NU, c=sound_speed(dx, cfac=cfac), beta_max=BETA_MAX,
                                  bpressure=bpressure, **extra), reuse=True)
    if thermal:                             # the first 10 time units settle the flow
        return thermal_drag_diffusion(work, g, total_mass, L * L, settle=4)
    V, F_disk = read_rows(os.path.join(work, "drag.dat"))[-1][1:3]
    return einstein_diffusion(V * L * L, F_disk + g * math.pi, total_mass)


def simulate(work, dx, tend, nprocs=1, seed=2468, extrapolate="rigid", cfac=CFAC, bpressure=BPRESSURE,
             dtfactor=DTFACTOR):
    """Run (or reuse the finished run in work with the same settings) and read it."""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.disk")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "2", "--box", str(L), str(L), "--dx", str(dx),
                    "--rc", str(4.5 * dx), "--radius", "1", "--at", str(L / 2), str(L / 2), "-o", data],
                   check=True, capture_output=True)
    atoms = data_atoms(data)
    tracer = next(int(w[0]) for w in atoms if w[2] == "2")
    variables = dict(data=data, dim=2, L=L, dx=dx, nu=NU, T=KT, tracer=tracer, tend=tend, seed=seed,
                     extrapolate=extrapolate, cfac=cfac, bpressure=bpressure, dtfactor=dtfactor)
    run(SCRIPT, work, variables, nprocs=nprocs, reuse=True)
    return trajectory(os.path.join(work, "trajectory.dat"), cell_mass(data, dx, 2, math.pi))


def trajectory(path, total_mass):
    """Columns of trajectory.dat as arrays: t, centre (n, 2), velocity (n, 2),
    unwrapped rotation angle and angular velocity (from the tracer particle)."""
    rows = np.array(read_rows(path))
    t, centre, vel = rows[:, 0], rows[:, 1:3], rows[:, 3:5]
    arm = rows[:, 5:7] - centre
    arm -= L * np.round(arm / L)              # the tracer's position is wrapped
    theta = np.unwrap(np.arctan2(arm[:, 1], arm[:, 0]))
    rel = rows[:, 7:9] - vel
    omega = (arm[:, 0] * rel[:, 1] - arm[:, 1] * rel[:, 0]) / np.sum(arm * arm, axis=1)
    return dict(t=t, x=centre, v=vel, theta=theta[:, None], omega=omega, total_mass=total_mass)


def msd(x, maxlag):
    """Time-origin averaged mean square displacement of the rows of x (n, d) for
    lags 0 .. maxlag-1 (the FFT form of sum_t |x(t+m) - x(t)|^2 / (n-m))."""
    n = len(x)
    out = np.zeros(maxlag)
    m = np.arange(maxlag)
    for col in x.T:
        f = np.fft.rfft(col, 2 * n)
        acf = np.fft.irfft(f * np.conj(f))[:maxlag] / (n - m)
        sq = np.concatenate(([0.0], np.cumsum(col * col)))
        # sum_{t < n-m} x(t)^2 + x(t+m)^2
        s1 = (sq[n - m] - sq[0] + sq[n] - sq[m]) / (n - m)
        out += s1 - 2 * acf
    return out


def block_slopes(t, x, dim, lo, hi):
    """D of each of BLOCKS contiguous blocks (the MSD slope over lags lo..hi
    / (2 dim)), the lags and the MSD of the whole run."""
    dt = t[1] - t[0]
    maxlag = int(math.ceil(hi / dt)) + 1
    lags = np.arange(maxlag) * dt
    keep = (lags >= lo) & (lags <= hi)
    size = len(t) // BLOCKS
    if size < 2 * maxlag:
        raise ValueError(f"{NAME}: run too short: a block of {size * dt:g} time units for lags up to {hi:g}")
    ds = []
    for b in range(BLOCKS):
        m = msd(x[b * size:(b + 1) * size], maxlag)
        ds.append(np.polyfit(lags[keep], m[keep], 1)[0] / (2 * dim))
    return np.array(ds), lags, msd(x, maxlag)


def pool(blocks, per_run_D=()):
    """{name: (mean, standard error)} of the pooled block values of several runs
    ({name: list}). With a "D", its error is the larger of its blocks' and the
    one from the scatter of the runs' own D (per_run_D), which can exceed what
    the blocks say; D_se_blocks and D_se_runs are then added."""
    res = {k: mean_and_error(b) for k, b in blocks.items()}
    if "D" in blocks:
        D, se_blocks = res["D"]
        se_runs = mean_and_error(per_run_D)[1] if len(per_run_D) > 1 else 0.0
        res.update(D=(D, max(se_blocks, se_runs)), D_se_blocks=se_blocks, D_se_runs=se_runs)
    return res


def analyse(trs):
    """The block values of the runs trs (trajectories of the same dx) pooled:
    D, D_r, <V_x^2>, <omega^2> and their standard errors, the kurtosis of V,
    the runs' mean MSDs and all velocities. With several runs D's standard error
    is the larger of the blocks' and the one from the scatter of the runs' own
    D, as in brownian3d."""
    tau = L * L / (4 * math.pi ** 2 * NU)
    lo, hi = FIT[0] * tau, FIT[1] * tau
    blocks = dict(D=[], Dr=[], v2=[], w2=[])
    per_run, msds, msds_r = [], [], []
    for tr in trs:
        ds, lags, m = block_slopes(tr["t"], tr["x"], 2, lo, hi)
        drs, _, mr = block_slopes(tr["t"], tr["theta"], 1, lo, hi)
        per_run.append(float(ds.mean()))
        msds.append(m)
        msds_r.append(mr)
        blocks["D"] += list(ds)
        blocks["Dr"] += list(drs)
        blocks["v2"] += list(block_means(0.5 * np.sum(tr["v"] ** 2, axis=1), BLOCKS))
        blocks["w2"] += list(block_means(tr["omega"] ** 2, BLOCKS))
    pooled, res = pool(blocks, per_run), {}
    for key in blocks:
        res[key], res[key + "_se"] = pooled[key]
    v = np.concatenate([tr["v"] for tr in trs])
    res.update(kurt=np.mean(v ** 4) / np.mean(v ** 2) ** 2, lags=lags, msd=np.mean(msds, axis=0),
               msd_r=np.mean(msds_r, axis=0), v=v, D_runs=per_run, total_mass=trs[0]["total_mass"])
    return res


def references(total_mass):
    C = math.pi / (L * L)
    M = math.pi
    return dict(D=KT / (NU * array_drag(C)), v2=KT * (1 / M - 1 / total_mass), w2=KT / (0.5 * M),
                Dr_free=KT / (4 * math.pi * NU))


def check_run(v, label, res, ref):
    v.check(f"{NAME} {label}", res["v2"], ref["v2"], 3.0, fmt=".5g",
            what=f"<V_x^2> (+- {100 * res['v2_se'] / res['v2']:.2g}%), Maxwell-Boltzmann with the full disk mass")
    v.check(f"{NAME} {label}", res["w2"], ref["w2"], 3.0, fmt=".5g",
            what=f"<omega^2> (+- {100 * res['w2_se'] / res['w2']:.2g}%), equipartition with the full disk inertia")
    print(f"{NAME} {label}: kurtosis of V {res['kurt']:.3f} (Gaussian 3)", flush=True)
    drag_ratio = einstein_drag(ref["D_einstein"], L * L, res["total_mass"], NU) / array_drag(math.pi / (L * L))
    print(f"{NAME} {label}: D {res['D']:.5g} +- {res['D_se']:.2g}; Einstein D with K_dx {ref['D_einstein']:.5g} "
          f"(K_dx/K(C) = {drag_ratio:.4f}); kB T/(eta K(C)) {ref['D']:.5g}; D_r {res['Dr']:.5g} +- "
          f"{res['Dr_se']:.2g}, unbounded kB T/(4 pi eta a^2) {ref['Dr_free']:.5g} (information)", flush=True)


QUICK_SEEDS = (2468, 11, 22, 33)


def quick(work, v):
    """dx 0.2 for 20 time units at the full case's c and boundary pressure
    (80 000 steps, ~45 s each), four seeds: the
    disk's velocity variance against equipartition with its full mass, 5 %; its
    angular velocity variance, 6 % (the published extrapolate surface left it
    10 % hot). The seeds' scatter (about 4 % for one run; the block error of one
    run, with 2D's long velocity correlations, says 2-3 %) is the error; one
    seed alone made round-off changes in the pair fail the old single-run check."""
    runs = [analyse([simulate(os.path.join(work, f"seed{seed}"), 0.2, 20.0, seed=seed, cfac=FULL_CFAC,
                              bpressure=FULL_BPRESSURE)]) for seed in QUICK_SEEDS]
    ref = references(runs[0]["total_mass"])
    for key, limit, what in (("v2", 5.0, "<V_x^2>, Maxwell-Boltzmann with the full disk mass"),
                             ("w2", 6.0, "<omega^2>, equipartition with the full disk inertia")):
        values = [r[key] for r in runs]
        mean, se = mean_and_error(values)
        v.check(NAME + "-quick", mean, ref[key], limit, fmt=".5g",
                what=f"{what} (mean of {len(values)} seeds +- {100 * se / mean:.2g}%)")


def run_dir(work, dx, seed):
    """The folder of one full run"""
    return os.path.join(work, f"dx{dx:g}_seed{seed}")


def full(work, v, runs=RUNS):
    """The runs of each dx (1 rank each, about 2.5 h in all here; the seeds of a
    dx pooled), and a T = 0 drag run per dx for the Einstein relation. PASS/FAIL: the velocity variance at
    every dx (3 %); D at the first (longest) run against kB T/(eta K_dx) within 3
    standard errors; D at successive dx equal within 2 combined standard errors
    (convergence with resolution, as far as the statistics tell)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out_dir = results_dir(NAME)
    results = []
    for dx, tend, seeds in runs:
        res = analyse([simulate(run_dir(work, dx, seed), dx, tend, seed=seed, cfac=FULL_CFAC,
                                bpressure=FULL_BPRESSURE) for seed in seeds])
        ref = references(res["total_mass"])
        ref["D_einstein"] = einstein(os.path.join(run_dir(work, dx, seeds[0]), "drag"), dx, cfac=FULL_CFAC,
                                     bpressure=FULL_BPRESSURE)
        length = f"{tend:g} time units" if len(seeds) == 1 else f"{len(seeds)} runs of {tend:g} time units"
        check_run(v, f"dx={dx:g} ({length})", res, ref)
        results.append((dx, tend * len(seeds), res, ref))
    dx, _, res, ref = results[0]
    D_T, D_T_se = einstein(os.path.join(run_dir(work, dx, runs[0][2][0]), "drag-thermal"), dx, thermal=True,
                           cfac=FULL_CFAC, bpressure=FULL_BPRESSURE)
    se = math.hypot(res["D_se"] / res["D"], D_T_se / D_T)
    v.check(f"{NAME} dx={dx:g}", res["D"], D_T, 300 * se, fmt=".5g",
            what=f"D vs the Einstein relation with the drag at kB T = 1, kB T P_fluid/(g M_total^2) "
                 f"(+- {100 * D_T_se / D_T:.2g}%), limit 3 combined standard errors")
    for dx, tend, res, ref in results:
        se = res["D_se"] / res["D"]
        v.check(f"{NAME} dx={dx:g}", res["D"], ref["D_einstein"], 300 * se, fmt=".5g",
                what=f"D (+- {100 * se:.2g}%) vs the Einstein relation with the T = 0 drag K_dx, "
                     "kB T P_fluid/(g M_total^2), limit 3 standard errors")
    for (dx1, _, r1, _), (dx2, _, r2, _) in zip(results, results[1:]):
        v.check_abs(f"{NAME} convergence", r2["D"] - r1["D"], 2 * math.hypot(r1["D_se"], r2["D_se"]),
                    what=f"D(dx={dx2:g}) - D(dx={dx1:g}), limit 2 combined standard errors")
    with open(os.path.join(out_dir, "brownian.dat"), "w") as f:
        f.write("# dx  time  D  D_se  D_einstein(K_dx)  D_ref(K(C))  <Vx^2>  se  ref  <omega^2>  se  kT/I  "
                "D_r  D_r_se  D_r_free  kurtosis\n")
        for dx, tend, res, ref in results:
            f.write(f"{dx:g} {tend:g} {res['D']:.6g} {res['D_se']:.3g} {ref['D_einstein']:.6g} {ref['D']:.6g} "
                    f"{res['v2']:.6g} {res['v2_se']:.3g} {ref['v2']:.6g} {res['w2']:.6g} {res['w2_se']:.3g} "
                    f"{ref['w2']:.6g} {res['Dr']:.6g} {res['Dr_se']:.3g} {ref['Dr_free']:.6g} {res['kurt']:.4f}\n")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for dx, tend, res, ref in results:
        axes[0].plot(res["lags"], res["msd"] / 4, label=f"dx = {dx:g}")
        axes[1].plot(res["lags"], res["msd_r"] / 2, label=f"dx = {dx:g}")
    tau = L * L / (4 * math.pi ** 2 * NU)
    lags = results[-1][2]["lags"]
    axes[0].plot(lags, results[0][3]["D_einstein"] * lags, "k:", label=f"D_Einstein t with K_dx, dx = {runs[0][0]:g}")
    axes[0].plot(lags, results[0][3]["D"] * lags, "k--", label="kB T t / (eta K(C))")
    axes[1].plot(lags, results[0][3]["Dr_free"] * lags, "k:", label="kB T t / (4 pi eta a^2), unbounded")
    for ax in axes[:2]:
        ax.axvspan(FIT[0] * tau, FIT[1] * tau, color="0.9")
        ax.set_xlabel("t")
        ax.legend(fontsize=8)
    axes[0].set_ylabel("MSD / 4")
    axes[1].set_ylabel("angle MSD / 2")
    plot_velocity_pdf(axes[2], [(f"dx = {dx:g}", res["v"].ravel() / math.sqrt(ref["v2"]))
                                for dx, tend, res, ref in results], "V_x / sqrt(kB T (1/M - 1/M_total))")
    save_png(fig, os.path.join(out_dir, "brownian.png"))


def plot_velocity_pdf(ax, series, xlabel):
    """Histograms of (label, velocities in units of their Maxwell-Boltzmann
    width) on a log scale, with the unit Gaussian"""
    for label, u in series:
        hist, edges = np.histogram(u, bins=60, range=(-4.5, 4.5), density=True)
        ax.semilogy(0.5 * (edges[1:] + edges[:-1]), hist, ".", label=label)
    g = np.linspace(-4.5, 4.5, 200)
    ax.semilogy(g, np.exp(-g * g / 2) / math.sqrt(2 * math.pi), "k-", label="Maxwell-Boltzmann, mass M")
    ax.set_ylim(1e-5, 1)
    ax.set_xlabel(xlabel)
    ax.legend(fontsize=8)


# The sound speed (session 24): the thermal 2D fluid at c = 15 v_th is 5 %
# thinner than its input viscosity (results/viscosity.txt), about its input at
# 30 v_th; D at dx 0.2 is 7.45 % above the Einstein value with the T = 0 drag
# at 15 v_th (the FAIL line of summary.txt). The same check at 30 v_th, where
# the time step is the sound limit's (1.5 times the steps).
STUDY_CFAC, STUDY_SEEDS, STUDY_TIME = 30.0, (2468, 1357), 600.0
STUDY_DX = 0.2


def study_runs(work, cfac, seeds, tend, bpressure=BPRESSURE, dtfactor=DTFACTOR):
    """The disk at dx STUDY_DX and c = cfac v_th, one run per seed (reused when
    finished), analysed together."""
    tag = (f"dx{STUDY_DX:g}_c{cfac:g}" + ("" if bpressure == BPRESSURE else f"_{bpressure}")
           + ("" if dtfactor == DTFACTOR else f"_dt{dtfactor:g}"))
    return analyse([simulate(os.path.join(work, f"{tag}_seed{seed}"), STUDY_DX, tend, seed=seed, cfac=cfac,
                             bpressure=bpressure, dtfactor=dtfactor) for seed in seeds])


def sound_speed_study(work, cfac=STUDY_CFAC, seeds=STUDY_SEEDS, tend=STUDY_TIME):
    """dx 0.2 at c = cfac v_th and at validation.md's CFAC, the Neumann
    boundary pressure: D (the seeds pooled, ~15 and ~23 min each on one core at
    15 and 30 v_th) against kB T/(eta K_dx) with the T = 0 drag at the same c,
    written to results/sound_speed.txt (sound_speed_cC.txt for another cfac C
    than 30). Until session 26 the 15 v_th row was the full case's run."""
    dx = STUDY_DX
    rows = []
    for c in (CFAC, cfac):
        res = study_runs(work, c, seeds, tend)
        D_einstein = einstein(os.path.join(work, f"dx{dx:g}_c{c:g}_drag"), dx, cfac=c)
        rows.append((c, f"{len(seeds)} x {tend:g}", res["D"], res["D_se"], D_einstein, res["v2"], res["v2_se"]))
    ref = references(res["total_mass"])
    lines = [f"# brownian (T1): D of the disk at dx {dx:g} against the sound speed c = cfac v_th (v_th = "
             f"sqrt(kB T/m) = {math.sqrt(KT / dx ** 2):g}), L {L:g}, nu {NU:g}, kB T {KT:g}, dt 0.5 of the smaller "
             "limit;",
             "# D_E = kB T/(eta K_dx), K_dx the drag of the disk held fixed at T = 0 with the same c; D's error "
             "is its standard error (blocks, or the seeds' scatter if larger).",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import brownian; brownian.sound_speed_study('W'"
             + ("" if cfac == STUDY_CFAC else f", cfac={cfac:g}") + ")\" (PYTHONPATH=tools)",
             "# cfac  time            D          +- %   D_E        D/D_E - 1        <V_x^2>/MB - 1"]
    for c, time, D, D_se, D_E, v2, v2_se in rows:
        lines.append(f"{c:<5g} {time:<15s} {D:<10.5g} {100 * D_se / D:<5.2f} {D_E:<10.5g} "
                     f"{100 * (D / D_E - 1):+6.2f} % ({(D / D_E - 1) / (D_se / D):+.1f} s.e.)  "
                     f"{100 * (v2 / ref['v2'] - 1):+.2f} +- {100 * v2_se / ref['v2']:.2f} %")
        print(lines[-1], flush=True)
    name = "sound_speed.txt" if cfac == STUDY_CFAC else f"sound_speed_c{cfac:g}.txt"
    with open(os.path.join(results_dir(NAME), name), "w") as f:
        f.write("\n".join(lines) + "\n")


def kinetic_study(work, cfac, seeds=STUDY_SEEDS, tend=STUDY_TIME, bpressure=BPRESSURE, dtfactor=DTFACTOR):
    """The disk's <V_x^2> and <omega^2> against equipartition, and D, at dx 0.2
    and c = cfac v_th (the seeds pooled; at 60 v_th ~35 min each on one core),
    without the T = 0 drag of sound_speed_study (at 60 v_th its 1.5 time units
    do not settle); printed. The runs are sound_speed_study's (Neumann, the
    step 0.5 of the limit)."""
    dx = STUDY_DX
    res = study_runs(work, cfac, seeds, tend, bpressure, dtfactor)
    ref = references(res["total_mass"])
    print(f"brownian dx {dx:g}, c = {cfac:g} v_th, {bpressure}, dt {dtfactor:g} of the limit, "
          f"seeds {', '.join(map(str, seeds))} ({tend:g} each): "
          f"<V_x^2>/MB - 1 = {100 * (res['v2'] / ref['v2'] - 1):+.2f} +- {100 * res['v2_se'] / ref['v2']:.2f} %, "
          f"<omega^2>/equipartition - 1 = {100 * (res['w2'] / ref['w2'] - 1):+.2f} +- "
          f"{100 * res['w2_se'] / ref['w2']:.2f} %, D = {res['D']:.5g} +- {100 * res['D_se'] / res['D']:.2f} %",
          flush=True)
    return res


# The boundary pressure (session 26): the disk's excess kinetic energy with
# the Neumann pressure at 60 v_th against the time step, and with the
# hamiltonian one; one seed of 150 time units each
PRESSURE_RUNS = (("neumann", 0.25), ("neumann", 0.5), ("neumann", 1.0), ("hamiltonian", 0.5))
PRESSURE_CFAC, PRESSURE_TIME = 60.0, 150.0


def boundary_pressure_study(work, seeds=STUDY_SEEDS, tend=STUDY_TIME):
    """results/boundary_pressure.txt: <V_x^2> and <omega^2> of the disk at dx
    0.2 against equipartition for PRESSURE_RUNS at 60 v_th (seed 2468, ~1 h on
    one core in all), and the full case's settings at dx 0.2, FULL_CFAC and
    FULL_BPRESSURE, with the seeds of sound_speed_study (~25 min each), also D
    against the Einstein value with the T = 0 drag of the same settings."""
    dx = STUDY_DX
    lines = [f"# brownian (T1): the disk at dx {dx:g} (L {L:g}, nu {NU:g}, kB T {KT:g}) with the pair's "
             "boundary_pressure; dt a fraction of the smaller limit;",
             "# errors are standard errors (blocks, or the seeds' scatter if larger); D_E = kB T/(eta K_dx), "
             "K_dx the T = 0 drag with the same settings.",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import brownian; "
             "brownian.boundary_pressure_study('W')\" (PYTHONPATH=tools)",
             "# boundary_pressure  cfac  dt    runs       <V_x^2>/MB - 1    <omega^2>/(kB T/I) - 1  D/D_E - 1"]

    def row(bpressure, cfac, dtfactor, seeds, time, D_E=None):
        res = study_runs(work, cfac, seeds, time, bpressure, dtfactor)
        ref = references(res["total_mass"])
        einstein_part = ("-" if D_E is None else f"{100 * (res['D'] / D_E - 1):+.2f} % "
                         f"({(res['D'] / D_E - 1) / (res['D_se'] / res['D']):+.1f} s.e.)")
        lines.append(f"{bpressure:<18s} {cfac:<5g} {dtfactor:<5g} {len(seeds)} x {time:<6g} "
                     f"{100 * (res['v2'] / ref['v2'] - 1):+6.2f} +- {100 * res['v2_se'] / ref['v2']:.2f} %   "
                     f"{100 * (res['w2'] / ref['w2'] - 1):+6.2f} +- {100 * res['w2_se'] / ref['w2']:.2f} %        "
                     + einstein_part)
        print(lines[-1], flush=True)

    for bpressure, dtfactor in PRESSURE_RUNS:
        row(bpressure, PRESSURE_CFAC, dtfactor, seeds[:1], PRESSURE_TIME)
    D_E = einstein(os.path.join(work, f"dx{dx:g}_c{FULL_CFAC:g}_{FULL_BPRESSURE}_drag"), dx, cfac=FULL_CFAC,
                   bpressure=FULL_BPRESSURE)
    row(FULL_BPRESSURE, FULL_CFAC, DTFACTOR, seeds, tend, D_E)
    with open(os.path.join(results_dir(NAME), "boundary_pressure.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
