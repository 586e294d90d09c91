"""T2: a free Brownian sphere (radius a = 1) in a periodic box of thermal SDPD fluid.

Reduced from validation.md's L = 5 to make it affordable here (a 3D step costs
~5 us per particle, and the cost of a run of fixed length in units of the box's
slowest-mode time tau = L^2/(4 pi^2 nu) grows as (L/dx)^5): L = 3
(C = 4 pi/(3 L^3) = 0.155, where the series of validation.md is within 0.2 % of
Zick & Homsy's exact drag), a/dx = 5.04 (bcc fluid of 12 cells per side; the
boundary shell, r_c = 0.79 thick, fills most of the sphere), kB T = 1, nu =
20, beta_max 3 (see BETA_MAX), pb 0 (the pair's default) and, since session
33, c = 45 v_th (FULL_CFAC; validation.md's T1 has 15 v_th) at the sound limit
of the time step and, since session 34, boundary_pressure hamiltonian
(FULL_BPRESSURE; with neumann the free sphere was 5.2-5.4 % hot at 45 v_th,
as T1's disk is at high c). Cost: ~40 time units (3500 tau) per hour per core, a seed
~1.4 h. Re = V_th a/nu = 0.025, Ma = V_th/c = 0.001, Sc = nu/D ~ 3 10^4.
Why 45 v_th: at 15 v_th (sessions 17-32) the drag of the sphere held fixed
was 11 % below Zick & Homsy's at T = 0 and at kB T = 1 alike, and D came out
that much above their value. A background pressure raises the T = 0 drag but
hardly the thermal one (pb 0.2 rho c^2: 0.977 and 0.911 of theirs);
resolution brings the T = 0 drag to it (pb 0: 0.963 at a/dx 6.3, 0.980 at 8)
but not the thermal one (0.905 at a/dx 6.3). About half the thermal deficit
at 15 v_th is the fluid's own viscosity: 0.94 of the input in Kolmogorov flow
at kB T = 1 (in.kolmogorov; results/drag_settings.txt), measured by
fluid_viscosity as a step of the case. The four seeds at 15 v_th
(results/summary.txt, notes): D 3.1 % above the Einstein value with the
thermal drag, 3.6 % above it with the T = 0 drag of the same settings (K_dx
0.896 of Zick & Homsy's, session 21), 8.6 % above Zick & Homsy's with the
measured viscosity, 15.6 % above it with the input one. The seeds scatter more
than their block errors say (three gave chi^2 ~ 9 on 2 degrees of freedom), so
D's standard error is the larger of the blocks' and the scatter's: 2.9 % with
four seeds (4.0 % with three). The four seeds at 45 v_th with hamiltonian
(session 36, the check lines): D's standard error 2.6 %, D 3.25 % above the
Einstein value with the thermal drag (K_T 0.985 of Zick & Homsy's; 1.2 s.e.),
7.1 % above Zick & Homsy's, of which 3.7 points are the model's own Einstein
value (its drag and its cell mass, see the end); the excess over the Einstein
value is +1.8 to +3.7 % for every MSD fit window from 1-4 to 8-24 tau
(fit_window_study, results/fit_window.txt). Until session 36 the Einstein
references were 2.2 % low (they took M_total = rho0 L^3) and the excess read
5.5 %.
The sound speed (session 23, sound_speed_study, results/sound_speed.txt): the
held sphere's drag depends on c as it does on pb. At T = 0 it is 0.896, 0.960,
1.001 and 1.025 of Zick & Homsy's at c = 15, 30, 45 and 60 v_th (the same step
up to 30 v_th, the sound limit above); at kB T = 1 it is 0.892, 0.930 and
1.000 at 15, 30 and 45 v_th. It runs past the exact value, so at a/dx 5 no c
is the converged drag; the runs at 45 v_th meet Zick & Homsy's drag by
choice of c, not by convergence, and the checks against this model's own
drags (K_dx, K_T) are the ones that test the thermal scheme.
The boundary pressure (session 28, sound_speed_study(..., bpressure
'hamiltonian', viscosity=True), results/boundary_pressure.txt): with the
energy-conserving boundary pressure the held sphere's drag at 15 / 30 v_th is
0.934 / 0.968 of Zick & Homsy's at T = 0 and 0.876 / 0.944 at kB T = 1 (neumann
0.896 / 0.960 and 0.892 / 0.930). So it does not lift the thermal drag that D
follows (at 15 v_th it lowers it); T2 stayed with neumann until the free
sphere at 45 v_th came out 5.2-5.4 % hot with it (session 34). What it changes
is how the drag drops with the noise: K_T/K_0 = 0.938 / 0.975, about the
thermal fluid's own viscosity ratio nu_eff/nu = 0.94 / 0.95 (in.kolmogorov),
against neumann's 0.996 / 0.969. With hamiltonian the thermal drag is the
T = 0 drag scaled by the fluid's viscosity, as for a continuum; with neumann the
boundary hides the fluid's drop at 15 v_th.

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
- D against the same with the viscosity the thermal fluid actually has,
  eta_eff, measured without the sphere in Kolmogorov flow (fluid_viscosity),
  3 %: Stokes-Einstein as a rheologist would test it, with the viscosity
  measured rather than the one put in;
- D against the Einstein relation with the drag K_dx of the sphere held fixed
  at T = 0 with the runs' own pair settings, cap and time step
  (held_sphere_einstein), 3 combined standard errors: the thermal scheme alone.
  Until session 20 K_dx came from drag3d's B1 run, a different model here (pb
  0.05 rho c^2, c = 10, the lattice relaxed first): 0.977 of Zick & Homsy's
  drag against 0.897 with the runs' pb 0, so that check failed by the
  background pressure, not by the noise;
- D against the Einstein relation with the drag K_T of the sphere held fixed in
  the thermal fluid with the same settings (held_sphere_einstein at kB T = 1), 3
  combined standard errors: fluctuation-dissipation with no T = 0 reference in
  between;
- printed: D_r beside the unbounded kB T/(8 pi eta a^3).
In a periodic box with zero total momentum the Einstein relation is
D = kB T P_fluid/(g M_total^2) for the fixed-sphere drag run driven by a body
force g per unit mass of fluid, P_fluid the fluid's momentum
(brownian.einstein_diffusion). With K = F/(eta V) as drag3d defines it (F = g
M_total, V = P_fluid/(rho0 L^3)) that is kB T rho0 L^3/(eta K M_total), Zick &
Homsy's kB T/(eta K) only when M_total = rho0 L^3. Here M_total = 26.42
against 27: the builder keeps the fluid a quarter spacing off the surface, and
the fluid is at rho0 everywhere else (summation density 0.997-0.998 from r = a
out, session 37), so the cell lacks a thin layer of fluid at the sphere.
Filling it (build_suspension --clearance 0, M_total 0.2 % short) does not
bring D to Zick & Homsy's: it lowers the held sphere's drag from 0.983 to
0.942 of theirs at T = 0 and from 0.985 to 0.922 at kB T = 1 (likely the fluid
particles nearest the surface, whose extrapolation hits the cap beta_max 3),
so the Einstein value rises from 4.0 % to 6.4 % (T = 0) and from 3.7 % to
8.7 % (kB T = 1) above theirs (session 37; those runs are not
committed). At a/dx 5 the drag and the cell's mass both hang on the
particles at the surface.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, cell_mass, data_atoms, run, read_rows
from ..report import results_dir, save_png
from . import drag3d
from ..shear import block_means, mean_and_error
from .brownian import (BLOCKS, CFAC, FIT, SCRIPT, block_slopes, einstein_drag, plot_velocity_pdf, pool,
                       sound_speed, thermal_drag_diffusion)

NAME = "brownian3d"
SUMMARY = "T2: Brownian sphere: Maxwell-Boltzmann with the full mass and inertia, D vs Zick & Homsy's drag"
BUILDER = os.path.join(TOP, "tools", "build_suspension")
L, NU, KT = 3.0, 20.0, 1.0
CELLS = 12                               # bcc cells per side
# the cap of the no-slip extrapolation and the time step (a fraction of the
# smaller of the viscous and sound limits). The pair's default cap, 1.5, leaves
# the T = 0 drag at a/dx = 5 15 % below Zick & Homsy's (K = 82.8 against 97.65;
# a cap of 3: 94.1, -3.7 %; 10: 95.6-96.9, -1 to -2 %, still creeping up). At
# T > 0 a fluid-boundary pair has up to beta_max times a fluid pair's friction,
# so the step must stay below the viscous limit over beta_max (the pair warns):
# a cap of 10 at half the limit kicked the sphere by 5-20 standard deviations
# about twice per time unit. The full case uses a cap of 3 at 0.36 of the
# smaller limit (0.32 of the viscous one, 1.4x the steps); the quick case and
# results/beta1.5 the default cap at the usual half of the limit.
BETA_MAX, DT_FACTOR = 3.0, 0.36
SOUND_MAX_DT_FACTOR = 1.0
DEFAULT_BETA_MAX, DEFAULT_DT_FACTOR = 1.5, 0.5
DX = L / (CELLS * 2.0 ** (1.0 / 3.0))
H = 1.33 * DX
DT_VISC = 0.125 * H * H / NU


def sound_limit(factor):
    """The acoustic step limit 0.25 h/c at c = factor x 15 v_th"""
    return 0.25 * H / (factor * sound_speed(DX, dim=3))


def step_factor(factor):
    """dtfactor (of the smaller step limit) at c = factor x 15 v_th for the
    step of the runs at 15 v_th, DT_FACTOR of the limit there, or the sound
    limit at factor if that is smaller (as sound_speed_study)"""
    return min(runs_step() / min(DT_VISC, sound_limit(factor)), SOUND_MAX_DT_FACTOR)


def runs_step():
    """The time step of the runs at 15 v_th"""
    return DT_FACTOR * min(DT_VISC, sound_limit(1.0))


# The full case's sound speed (session 33, design question 7 option b): 45 v_th,
# where the held sphere's drag at a/dx 5 is Zick & Homsy's at T = 0 and kB T = 1
# (results/sound_speed.txt: 1.001, 1.000); at 15 v_th it is 0.896 and 0.892, so
# D came out 15.6 % above theirs. That agreement is chosen by c, not converged
# (60 v_th: 1.025). The step is the sound limit at 45 v_th, 0.93 of the 15 v_th
# runs' (0.30 of the viscous limit, below the limit over beta_max, 1/3).
FULL_SOUND_FACTOR = 3.0
FULL_CFAC, FULL_DT_FACTOR = 15.0 * FULL_SOUND_FACTOR, step_factor(FULL_SOUND_FACTOR)
# and its boundary pressure (session 34): with neumann the free sphere is 5.2-5.4 %
# hot at 45 v_th (two seeds of 55 time units; +1.2 % at 15 v_th), the heating
# that grows with c as in T1; with hamiltonian +1.4 +- 1.2 % (12 time units)
FULL_BPRESSURE = "hamiltonian"
VISCOSITY_TAG = f"_c{FULL_CFAC:g}"                    # the fluid alone has no boundary pressure
FULL_TAG = f"{VISCOSITY_TAG}_{FULL_BPRESSURE}"        # the full case's run and drag folders end in it
SPHERE = 4.0 * math.pi / 3.0
C = SPHERE / L ** 3
TAU = L * L / (4 * math.pi ** 2 * NU)
# full runs: independent seeds of TEND time units each, one per core
SEEDS = (2468, 1357, 9753, 8642)
TEND = 55.0


def tracers(atoms, centre):
    """IDs of three outermost boundary particles, on arms closest to +x, +y, +z"""
    ids = np.array([int(w[0]) for w in atoms if w[2] == "2"])
    r = np.array([[float(x) for x in w[3:6]] for w in atoms if w[2] == "2"]) - centre
    norm = np.linalg.norm(r, axis=1)
    outer = norm > norm.max() - 0.5 * DX
    return [int(ids[outer][np.argmax(r[outer, k] / norm[outer])]) for k in range(3)]


def simulate(work, tend, seed, nprocs=1, teq=1.0, beta_max=BETA_MAX, dt_factor=FULL_DT_FACTOR, cfac=FULL_CFAC,
             bpressure=FULL_BPRESSURE):
    """Run (or reuse the finished run in work with the same settings) and read
    it; c = cfac v_th, bpressure the pair's boundary_pressure."""
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "data.sphere")
    subprocess.run(["/usr/bin/python3", BUILDER, "--dim", "3", "--box", repr(L), repr(L), repr(L),
                    "--dx", repr(DX), "--rc", repr(4.0 * DX), "--radius", "1",
                    "--at", repr(L / 2), repr(L / 2), repr(L / 2), "--fluid", "bcc", "-o", data],
                   check=True, capture_output=True)
    atoms = data_atoms(data)
    t1, t2, t3 = tracers(atoms, np.full(3, L / 2))
    run(SCRIPT, work, dict(data=data, dim=3, L=L, dx=DX, nu=NU, T=KT, tracer=t1, tracer2=t2, tracer3=t3,
                           tend=tend, seed=seed, teq=teq, beta_max=beta_max, dtfactor=dt_factor, cfac=cfac,
                           bpressure=bpressure),
        nprocs=nprocs, reuse=True)
    return trajectory(os.path.join(work, "trajectory.dat"), cell_mass(data, DX, 3, SPHERE))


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


def analyse(runs, diffusion=True, fit=FIT):
    """Block values of every run pooled: {name: (mean, standard error)} for
    <V_x^2>, <omega_x^2> and (diffusion) D, D_r (MSD slopes over the window
    fit, in tau); the velocities, lags. With several runs D's standard error
    is the larger of the blocks' and the one from the scatter of the runs' own
    D (three seeds scattered about twice as much as their block errors said);
    both are kept (D_se_blocks, D_se_runs)."""
    lo, hi = fit[0] * TAU, fit[1] * TAU
    blocks = {"v2": [], "w2": []}
    if diffusion:
        blocks.update(D=[], Dr=[])
    lags, msds, per_run = None, [], []
    for tr in runs:
        if diffusion:
            ds, lags, m = block_slopes(tr["t"], tr["x"], 3, lo, hi)
            drs, _, mr = block_slopes(tr["t"], tr["phi"], 3, lo, hi)
            msds.append((m, mr))
            per_run.append(float(np.mean(ds)))
            blocks["D"] += list(ds)
            blocks["Dr"] += list(drs)
        blocks["v2"] += list(block_means(np.mean(tr["v"] ** 2, axis=1), BLOCKS))
        blocks["w2"] += list(block_means(np.mean(tr["omega"] ** 2, axis=1), BLOCKS))
    res = pool(blocks, per_run)
    if diffusion:
        res["D_runs"] = per_run
    v = np.concatenate([tr["v"] for tr in runs])
    res.update(kurt=np.mean(v ** 4) / np.mean(v ** 2) ** 2, v=v, lags=lags, msds=msds, total_mass=runs[0]["total_mass"],
               time=sum(tr["t"][-1] - tr["t"][0] for tr in runs))
    return res


def references(total_mass):
    """Equipartition with the full sphere, Zick & Homsy's D, unbounded D_r"""
    return dict(v2=KT * (1 / SPHERE - 1 / total_mass), w2=KT / (0.4 * SPHERE),
                D=KT / (NU * drag3d.reference(C)), Dr_free=KT / (8 * math.pi * NU))


PER_SIDE = 15      # drag3d's per_side for the bcc lattice of CELLS cells


# the drag of the sphere held fixed: mean fluid speed ~1.5 (Re 0.075, Ma 0.009);
# 1-unit blocks, the first 2 dropped (start-up and equilibration). In the
# thermal fluid the block mean of V scatters by ~2 % (the fluid's thermal mean
# velocity, 0.18, over its drag relaxation time 0.012); at T = 0 by ~1 % (the
# slow rearrangement of the particles under the flow at pb 0)
HELD_V, HELD_SETTLE = 1.5, 2
THERMAL_DRAG_BLOCKS, EINSTEIN_BLOCKS = 14, 8


def held_sphere_einstein(work, T, blocks, c=None, dtfactor=FULL_DT_FACTOR, bpressure=FULL_BPRESSURE):
    """(D, its standard error, K): D = einstein_diffusion of the sphere held
    fixed in the cell with the Brownian runs' pair settings, cap and time step
    (in.drag3d, flow driven by a body force g on the fluid), K its drag as
    drag3d defines it, F/(eta V) with F = g M_total (the mean force balances g
    M_fluid) and V = P_fluid/(rho0 L^3) (brownian.einstein_drag); at
    temperature T: kB T = 1 (K_T, the thermal fluid; ~30 min on one core for
    14 blocks) or 0 (K_dx, the same model without noise; ~13 min for 8),
    blocks time units, reused when
    finished. c, dtfactor and bpressure (the pair's boundary_pressure;
    default: the full runs' FULL_CFAC v_th, time step and FULL_BPRESSURE) are
    for sound_speed_study."""
    L_box, dx, data = drag3d.setup(work, C, PER_SIDE, "bcc")
    assert abs(L_box - L) < 1e-12 and abs(dx - DX) < 1e-9 * DX, "drag3d's cell differs from this case's"
    total_mass = cell_mass(data, DX, 3, SPHERE)
    g = HELD_V * NU * drag3d.reference(C) / total_mass
    run(drag3d.SCRIPT, work, dict(data=data, L=L, dx=DX, g=g, eta=NU, c=c or sound_speed(DX, dim=3, cfac=FULL_CFAC),
                                  T=T, seed=SEEDS[0], beta_max=BETA_MAX, dtfactor=dtfactor, bpressure=bpressure,
                                  tend=float(blocks), nblk=blocks), reuse=True)
    D, se = thermal_drag_diffusion(work, g, total_mass, L ** 3, HELD_SETTLE)
    return D, se, einstein_drag(D, L ** 3, total_mass, NU)


KOLMOGOROV = os.path.join(TOP, "examples", "validation", NAME, "in.kolmogorov")
# the fluid alone in Kolmogorov flow: 1-unit windows, the first dropped (the
# flow settles in 1/(nu k^2) = 0.01); body force amplitude g as in.kolmogorov's
VISC_TEND, VISC_SETTLE, VISC_G, VISC_SEED = 6, 1, 131.6, 4321


def fluid_viscosity(work, sound_factor=FULL_SOUND_FACTOR, dtfactor=None):
    """The shear viscosity nu_eff = g/(U k^2) of the thermal fluid of the runs,
    without the sphere (in.kolmogorov: the same bcc cell, kB T, pair settings and
    time step, driven by g sin(k y)), mean and standard error over 1-unit
    windows (~25 min on one core, reused when finished); sound_factor: c in
    units of 15 v_th, by default the full runs'; dtfactor: of the smaller step
    limit, by default the full runs' step at that c (step_factor)"""
    run(KOLMOGOROV, work, dict(T=KT, nu=NU, g=VISC_G, cell=L / CELLS, seed=VISC_SEED, tend=VISC_TEND, nblk=VISC_TEND,
                               dtfactor=step_factor(sound_factor) if dtfactor is None else dtfactor,
                               cfac=15.0 * sound_factor), reuse=True)
    amp = np.array(read_rows(os.path.join(work, "amp.dat")))[VISC_SETTLE:, 1]
    nus = VISC_G / (amp * (2 * math.pi / L) ** 2)
    return mean_and_error(nus)


def check_equipartition(v, case, res, ref, limits):
    for key, what in (("v2", "<V_x^2>, Maxwell-Boltzmann with the full sphere mass"),
                      ("w2", "<omega_x^2>, equipartition with the full sphere inertia 2/5 M a^2")):
        mean, se = res[key]
        v.check(case, mean, ref[key], limits[key], fmt=".5g", what=f"{what} (+- {100 * se / mean:.2g}%)")


def quick(work, v):
    """One seed, QUICK_TIME time units after 0.3 of equilibration (~2 min):
    equipartition of the sphere's translation and rotation, limits of about 3
    block errors."""
    res = analyse([simulate(os.path.join(work, "quick"), QUICK_TIME, SEEDS[0], teq=0.3, beta_max=DEFAULT_BETA_MAX,
                            dt_factor=DEFAULT_DT_FACTOR, cfac=CFAC, bpressure="neumann")], diffusion=False)
    check_equipartition(v, NAME + "-quick", res, references(res["total_mass"]), QUICK_LIMITS)


QUICK_TIME = 1.5
QUICK_LIMITS = dict(v2=15.0, w2=15.0)   # block errors 3-6 % in 1.5 time units


def run_dir(work, seed):
    return os.path.join(work, f"seed{seed}_beta{BETA_MAX:g}{FULL_TAG}")


def full(work, v, seeds=SEEDS, tend=TEND):
    """One run per seed (~1.4 h each on one core), a T = 0 drag run (~15 min),
    the thermal drag run (~35 min) and the fluid's viscosity (~30 min);
    PASS/FAIL as the module's doc says; results/ gets summary, brownian3d.dat
    and a plot. The seeds run one after the other here; to use one core each,
    run simulate(run_dir(WORK/brownian3d, N), TEND, N) per seed first, then
    tools/validate brownian3d --work WORK reuses them."""
    runs = [simulate(run_dir(work, seed), tend, seed) for seed in seeds]
    report(work, v, runs, seeds, tend)


def report(work, v, runs, seeds, tend):
    """The checks, results/brownian3d.dat and brownian3d.png from the runs'
    trajectories (and the drag and viscosity runs in work)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    res = analyse(runs)
    ref = references(res["total_mass"])
    D_dx, D_dx_se, K_dx = held_sphere_einstein(os.path.join(work, "drag-T0" + FULL_TAG), 0.0, EINSTEIN_BLOCKS)
    D_T, D_T_se, K_T = held_sphere_einstein(os.path.join(work, "drag-thermal" + FULL_TAG), KT, THERMAL_DRAG_BLOCKS)
    nu_eff, nu_se = fluid_viscosity(os.path.join(work, "viscosity" + VISCOSITY_TAG))
    D_eff = ref["D"] * NU / nu_eff
    case = (f"{NAME} ({len(seeds)} runs, {res['time']:g} time units = {res['time'] / TAU:.0f} tau, "
            f"c = {FULL_CFAC:g} v_th, boundary_pressure {FULL_BPRESSURE})")
    check_equipartition(v, case, res, ref, dict(v2=3.0, w2=3.0))
    D, D_se = res["D"]
    v.check(case, D, ref["D"], 3.0, fmt=".5g",
            what=f"D (+- {100 * D_se / D:.2g}%) vs kB T/(6 pi eta a lambda), lambda of Zick & Homsy at C = {C:.4f}")
    se_eff = math.hypot(D_se / D, nu_se / nu_eff)
    v.check(case, D, D_eff, 3.0, fmt=".5g",
            what=f"D vs kB T/(6 pi eta_eff a lambda), eta_eff = {nu_eff:.4g} +- {100 * nu_se / nu_eff:.2g}% the "
                 f"thermal fluid's own viscosity (in.kolmogorov; input {NU:g}), combined s.e. {100 * se_eff:.2g}%")
    v.check_abs(case, D_se / D, 0.03, what="relative standard error of D (validation: below 3 %)")
    for D_ref, D_ref_se, K, what in ((D_dx, D_dx_se, K_dx, "this model's drag at T = 0 with the same settings, "
                                                           "K_dx"),
                                     (D_T, D_T_se, K_T, "the drag in the thermal fluid, K_T")):
        v.check(case, D, D_ref, 300 * math.hypot(D_se, D_ref_se) / D, fmt=".5g",
                what=f"D vs the Einstein relation with {what}, kB T P_fluid/(g M_total^2) (+- "
                     f"{100 * D_ref_se / D_ref:.2g}%), K/K_ZH = {K / drag3d.reference(C):.4f} (a/dx = {1 / DX:.2f}), "
                     "limit 3 combined standard errors")
    print(f"{case}: D per run " + ", ".join(f"{seed}: {d:.5g}" for seed, d in zip(seeds, res["D_runs"])) +
          f"; standard error of D from the blocks {100 * res['D_se_blocks'] / D:.2g}%, from the runs' scatter "
          f"{100 * res['D_se_runs'] / D:.2g}% (the checks use the larger) (information)", flush=True)
    Dr, Dr_se = res["Dr"]
    print(f"{case}: kurtosis of V {res['kurt']:.3f} (Gaussian 3); D_r {Dr:.5g} +- {Dr_se:.2g}, unbounded "
          f"kB T/(8 pi eta a^3) {ref['Dr_free']:.5g} (information)", flush=True)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "brownian3d.dat"), "w") as f:
        f.write(f"# L {L:g} C {C:.5f} dx {DX:.6g} nu {NU:g} kT {KT:g} c/v_th {FULL_CFAC:g} "
                f"boundary_pressure {FULL_BPRESSURE}; "
                f"runs {len(seeds)} x {tend:g} time units, "
                f"tau = {TAU:.5g}\n# quantity  measured  standard_error  reference\n")
        for key, refval in (("D", ref["D"]), ("Dr", ref["Dr_free"]), ("v2", ref["v2"]), ("w2", ref["w2"])):
            f.write(f"{key} {res[key][0]:.6g} {res[key][1]:.3g} {refval:.6g}\n")
        f.write(f"D_ZH_nu_eff {D_eff:.6g} {D_eff * nu_se / nu_eff:.3g} {D_eff:.6g}\nnu_eff {nu_eff:.6g} "
                f"{nu_se:.3g} {NU:g}\n")
        f.write(f"D_einstein_Kdx {D_dx:.6g} {D_dx_se:.3g} {D_dx:.6g}\nD_einstein_KT {D_T:.6g} {D_T_se:.3g} {D_T:.6g}\n"
                f"kurtosis {res['kurt']:.4f} 0 3\n")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    lags = res["lags"]
    for seed, (m, mr) in zip(seeds, res["msds"]):
        axes[0].plot(lags / TAU, m / 6, label=f"seed {seed}")
        axes[1].plot(lags / TAU, mr / 6, label=f"seed {seed}")
    axes[0].plot(lags / TAU, ref["D"] * lags, "k--", label="kB T t/(6 pi eta a lambda), Zick & Homsy")
    axes[0].plot(lags / TAU, D_eff * lags, "r--", label="the same with eta_eff of the thermal fluid")
    axes[0].plot(lags / TAU, D_dx * lags, "k:", label="D_Einstein t with K_dx at T = 0")
    axes[0].plot(lags / TAU, D_T * lags, "k-.", label="D_Einstein t with K_T in the thermal fluid")
    axes[1].plot(lags / TAU, ref["Dr_free"] * lags, "k:", label="kB T t/(8 pi eta a^3), unbounded")
    for ax, ylabel in zip(axes[:2], ("MSD / 6", "rotation-vector MSD / 6")):
        ax.axvspan(FIT[0], FIT[1], color="0.9")
        ax.set_xlabel("t / tau, tau = L^2/(4 pi^2 nu)")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=8)
    plot_velocity_pdf(axes[2], [("V_x, V_y, V_z", res["v"].ravel() / math.sqrt(ref["v2"]))],
                      "V / sqrt(kB T (1/M - 1/M_total))")
    save_png(fig, os.path.join(out_dir, "brownian3d.png"))


# MSD fit windows of fit_window_study, in tau (the checks use FIT)
FIT_WINDOWS = ((1.0, 4.0), (2.0, 6.0), FIT, (6.0, 18.0), (8.0, 24.0))


def fit_window_study(work, seeds=SEEDS):
    """results/fit_window.txt: D of the full runs in work (simulate: reused
    when finished with the full case's settings, as full() leaves them) over
    other MSD fit windows, against the Einstein relation with the thermal drag
    K_T (held_sphere_einstein, reused likewise): does the excess of D depend on
    where the MSD is fitted?"""
    runs = [simulate(run_dir(work, seed), TEND, seed) for seed in seeds]
    D_T, D_T_se, _ = held_sphere_einstein(os.path.join(work, "drag-thermal" + FULL_TAG), KT, THERMAL_DRAG_BLOCKS)
    lines = [f"# {NAME}: D of {len(seeds)} runs (c = {FULL_CFAC:g} v_th, boundary_pressure {FULL_BPRESSURE}) by MSD "
             f"fit window, against the Einstein relation with K_T, kB T P_fluid/(g M_total^2) = {D_T:.5g} +- "
             f"{100 * D_T_se / D_T:.2g}%",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import brownian3d as b; "
             "b.fit_window_study('W/brownian3d')\" (PYTHONPATH=tools, SDPD_LMP as the runs')",
             "# window/tau  D           s.e.(%)  D/D_T - 1 (%)"]
    for fit in FIT_WINDOWS:
        D, se = analyse(runs, fit=fit)["D"]
        lines.append(f"{fit[0]:g}-{fit[1]:<8g} {D:<11.5g} {100 * se / D:<8.2g} {100 * (D / D_T - 1):+.2f}")
    with open(os.path.join(results_dir(NAME), "fit_window.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines), flush=True)


# The sound speed and the drag (session 23): c = 15 v_th (the runs') up to four
# times that, at the runs' time step (0.36 of the sound limit at 15 v_th, so
# 0.72 of it at 30 v_th; the viscous limit over beta_max is unchanged) or the
# sound limit where that is smaller (T = 0 only)
SOUND_FACTORS = (1.0, 2.0, 3.0, 4.0)


def sound_speed_study(work, factors=SOUND_FACTORS, temperatures=(0.0, KT), bpressure="neumann",
                      out="sound_speed.txt", viscosity=False):
    """K/K_ZH of the held sphere at T = 0 and kB T = 1 for c = factor x 15 v_th
    (held_sphere_einstein; ~45 min per factor on one core at the runs' step),
    written to results/OUT; kB T = 1 only for factors up to 3 (a factor 3 or 4
    takes 13-19 min at T = 0, 3 at kB T = 1 35 min). With bpressure
    hamiltonian and out boundary_pressure.txt: the other boundary pressure.
    viscosity: also the thermal fluid's own viscosity at each factor up to 2
    (fluid_viscosity, ~25 min each), and K_T/K_0 beside nu_eff/nu."""
    c0 = sound_speed(DX, dim=3)
    K_ZH = drag3d.reference(C)
    lines = ["# brownian3d: the drag K = F/(eta V) of the sphere held fixed in the cell of the Brownian runs "
             f"(held_sphere_einstein: pb 0, beta_max 3, nu 20, a/dx 5.04, boundary_pressure {bpressure}),",
             f"# at the runs' time step {runs_step():.4g} or the sound limit 0.25 h/c if smaller; "
             f"K_ZH = {K_ZH:.2f} (Zick & Homsy).",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import brownian3d; brownian3d.sound_speed_study('W'"
             + ("" if out == "sound_speed.txt" else f", {tuple(factors)}, bpressure='{bpressure}', out='{out}'")
             + (", viscosity=True" if viscosity else "") + ")\" (PYTHONPATH=tools)",
             "# c/v_th  c       dt        kB T  K       +-     K/K_ZH"]
    drags = {}
    for factor in factors:
        c = factor * c0
        limit = min(DT_VISC, sound_limit(factor))
        dtfactor = step_factor(factor)
        for T in temperatures:
            if T > 0 and factor > 3:
                continue
            blocks = THERMAL_DRAG_BLOCKS if T > 0 else EINSTEIN_BLOCKS
            wd = os.path.join(work, f"c{factor:g}_T{T:g}" + ("" if bpressure == "neumann" else f"_{bpressure}"))
            D, se, K = held_sphere_einstein(wd, T, blocks, c=c, dtfactor=dtfactor, bpressure=bpressure)
            drags[(factor, T)] = (K, K * se / D)
            lines.append(f"{15 * factor:<7g} {c:<7.1f} {dtfactor * limit:<9.4g} {T:<5g} {K:<7.2f} {K * se / D:<6.2f} "
                         f"{K / K_ZH:.3f}")
            print(lines[-1], flush=True)
    if viscosity:
        lines.append("# the fluid alone at kB T = 1 (fluid_viscosity, in.kolmogorov, the runs' step): its viscosity "
                     "against the drag's drop from T = 0")
        lines.append("# c/v_th  nu_eff  +-     nu_eff/nu  K_T/K_0  +-")
        for factor in factors:
            if factor > 2 or (factor, 0.0) not in drags or (factor, KT) not in drags:
                continue
            # DT_FACTOR of the limit at c: half the runs' step at 30 v_th (as committed)
            nu_eff, nu_se = fluid_viscosity(os.path.join(work, f"viscosity_c{factor:g}"), factor, DT_FACTOR)
            (K0, se0), (KT_, seT) = drags[(factor, 0.0)], drags[(factor, KT)]
            ratio = KT_ / K0
            lines.append(f"{15 * factor:<10g}{nu_eff:<8.2f}{nu_se:<7.2f}{nu_eff / NU:<11.3f}{ratio:<9.3f}"
                         f"{ratio * math.hypot(se0 / K0, seT / KT_):.3f}")
            print(lines[-1], flush=True)
    with open(os.path.join(results_dir(NAME), out), "w") as f:
        f.write("\n".join(lines) + "\n")
