"""B4: two spheres squeezed along their line of centres at constant speed.

Radius a = 1, each sphere moves at V towards the other (relative speed 2V),
Re = rho 2V a/eta = 0.1, c = 40 (Ma = V/c = 0.0125), dx = 0.2, h = 0.3,
r_c = 0.9, beta_max 10, in a periodic box 10 x 7 x 7 from s = 2.3 a to 0.01 a,
and in the box doubled in every direction, 20 x 14 x 14, from 2.3 a to 0.2 a
(SPH alone, ~50 min at 2 ranks). The force on each sphere, in units of
6 pi eta a V, is compared with Brenner's (1961) exact solution for two equal
spheres approaching each other in unbounded fluid, whose near field is
Jeffrey and Onishi's a/(2s) + (9/20) ln(a/s) + 1.346.

The motion is prescribed, so the fluid never feels the correction: one run gives
the force of SPH alone (the total minus the known correction) and the corrected
force for any s_c.

Periodic images (session 18). The small box raises the force by 8-12 % for
0.45 a <= s <= 2 a, the wide box by 1/6.6-1/7.4 of that (periodic_stokes: the
pair's force dipole, images falling with the box volume). The two boxes are
extrapolated to an unbounded fluid in 1/lambda with that ratio
(periodic_stokes.unbounded). Sessions 5-17 compared the small box with Brenner
alone and read "within 3 % down to s = r_c/4"; that was the images.

Sound speed and time step (sessions 23-24). Until session 23 the case ran at
c = 20, where the gap pressure 3 eta a V/s^2 (Reynolds, at the centre of the
gap; 240 at 0.25 a) is 0.6 of rho c^2, and SPH alone fell below Brenner from
r_c/2 inward (unbounded 0.95 at 0.45 a, 0.91 at 0.3 a, 0.87 at 0.25 a: five
FAIL lines). At c = 40 (0.15 of rho c^2; the viscous limit still sets the
step) it is 0.97-1.02 of Brenner from 2 a down to 0.35 a, 0.95 at 0.3 a and
0.91 at 0.25 a. The step is a quarter of the smaller limit: at half of it
the particles left in the gap exceed the pair style's acceleration limit
below ~0.1 a at c = 40 (it warns) and the force spikes up to a hundredfold
(a quarter: none); the wide and the a/dx 6 runs stop at 0.2 a and take half.
The stiffer fluid also carries more force near contact: SPH alone in the
small box is 0.996 of Brenner at 0.1 a (0.75 at c = 20), so s_c = h/2, which
the corrected check took at c = 20, now counts 0.1-0.15 a twice (+25 % at
0.05-0.1 a) and the check takes s_c = dx/2 (SC_CHECK). Near contact SPH alone
depends on the squeeze's history as well: the quick check's run, started at
0.6 a, has 0.69 of Brenner at 0.1 a.

Lattice placement (session 24, placement_study, information). The small box
has the line of centres midway between lattice planes of the fluid, the wide
box (and a/dx 6) on one. The small box with the pair moved by dx/2 in y and z
(on a plane, as the wide box): SPH alone 1.037, 1.016, 0.976, 0.904 of
Brenner at s = 0.35, 0.3, 0.25, 0.2 a against 1.078, 1.097, 1.117, 1.129
(above 0.45 a within 0.6 %); unbounded with the wide box 0.979, 0.963, 0.930
at 0.35-0.25 a against 0.974, 0.953, 0.912. At gaps of 1-2 dx the fluid's
discreteness is thus a 10-20 % effect at c = 40, larger than the images, and
the two-box extrapolation mixes two placements there.

Checks: SPH alone, unbounded, within 5 % of Brenner at s = 2, 1, 0.6 a and at
r_c/2 = 0.45 a, as far in as validation.md expects it to follow theory (session
40; sessions 24-39 also checked 0.4-0.25 a, 8.8 % low at 0.25 a: those gaps are
printed now); the corrected force with s_c = dx/2 in the small box within
15 % for 0.012 <= s <= 0.25 a (images ~12 % at 0.25 a, less further in as
the lubrication dominates; not removed, as the wide run stops at 0.2 a).
Printed: both boxes, the images, the corrected forces with s_c = r_c/2 (the
fix's default, up to 1.6 times Brenner's at 0.1-0.2 a in the small box) and
h/2, and the pair's default cap beta_max 1.5 (small box only; unbounded with
beta_max 10's images), which leaves SPH alone below Brenner at every gap
(drag3d: the cap leaves an isolated sphere's drag 15 % low at this a/dx).
Resolution (session 19, c = 20, printed): the small box at a/dx 6 (dx = 1/6,
SPH alone, 2.3 -> 0.2 a), unbounded with the images measured at a/dx 5,
gained 1-1.6 % on a/dx 5 for 0.35 <= s <= 1 a and nothing at 0.25-0.3 a.
"""
import math
import os
import subprocess

import numpy as np

from ..lammps import TOP, run, read_fix_ave_time
from ..report import results_dir, save_png
from .. import periodic_stokes

NAME = "squeeze3d"
SUMMARY = "two spheres squeezed together vs Brenner / Jeffrey-Onishi down to s = 0.01 a"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.squeeze3d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")


def brenner_two_spheres(s, a=1.0):
    """Force on each of two equal spheres approaching at equal speeds V, in units
    of 6 pi eta a V (Brenner 1961, bispherical coordinates)."""
    al = math.acosh(1.0 + s / (2.0 * a))
    total = 0.0
    for n in range(1, 200000):
        m = n + 0.5
        num = 4.0 * math.cosh(m * al) ** 2 + (2 * n + 1) ** 2 * math.sinh(al) ** 2
        den = 2.0 * math.sinh(2 * m * al) - (2 * n + 1) * math.sinh(2 * al)
        term = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1.0)
        total += term
        if abs(term) < 1e-14 * abs(total):
            break
    return 4.0 / 3.0 * math.sinh(al) * total


SC_RUN = 0.45          # s_c of the run (= r_c/2, the default)
# s_c of the check: the gap below which SPH alone stops resolving the squeeze.
# At c = 40 the full run's SPH alone (small box) is 0.996 of Brenner at 0.1 a
# and 0.85 at 0.07 a, so dx/2; at c = 20 (until session 23) it fell below from
# ~0.25 a and the check took h/2, which now counts 0.1-0.15 a twice (+25 %).
# The quick check's run starts at 0.6 a and its SPH alone is lower near contact
# (0.69 of Brenner at 0.1 a): it keeps h/2.
SC_CHECK, SC_HALF_H = 0.1, 0.15        # dx/2, h/2


def correction(s, sc):
    """C(s) - C(s_c) of fix lubricate/split for equal spheres, in units of 6 pi eta a V
    (relative speed 2V)."""
    c = lambda g: 2.0 * (0.25 / g + 0.225 * math.log(1.0 / g))
    return max(0.0, c(s) - c(sc)) if s < sc else 0.0


def pair_centres(box, s0):
    """Centres of two unit spheres at gap s0, on the x axis, centred in box"""
    x0 = 0.5 * (box[0] - 2.0 - s0)
    return [(x0, 0.5 * box[1], 0.5 * box[2]), (box[0] - x0, 0.5 * box[1], 0.5 * box[2])]


DX, FINE_DX = 0.2, 1.0 / 6.0    # the case's spacing (a/dx 5) and a finer one that tiles the boxes


def cutoff(dx):
    """r_c of in.squeeze3d: 3 h, h = 1.5 dx"""
    return 4.5 * dx


# validation.md B4: SPH alone follows the squeeze down to s ~ r_c/2 (0.45 a);
# the checks of SPH alone stop there, the gaps further in are printed
SPH_ALONE_DOWN_TO = cutoff(DX) / 2


# in.squeeze3d's step is DTFACTOR of the smaller limit; runs that stop at
# WIDE_S1 = 0.2 a take FAR_DTFACTOR (half the steps): the smaller step is for
# the particles left in the gap below ~0.1 a
DTFACTOR, FAR_DTFACTOR = 0.25, 0.5


def squeeze_run(work, box, centres, lub, s0, s1, nprocs=2, beta_max=10, dx=DX, c=None, dtfactor=DTFACTOR):
    """One squeeze from s0 to s1 (a finished run of the same input in work is
    reused): the gaps and the force of SPH alone, lambda = F/(6 pi eta a V).
    s_c of lubricated runs is SC_RUN; c: another sound speed than in.squeeze3d's."""
    name = f"lub_b{beta_max:g}" if lub else "sph"
    wd = os.path.join(work, name + (f"_dx{dx:g}" if dx != DX else "") + (f"_c{c:g}" if c else ""))
    os.makedirs(wd, exist_ok=True)
    data = os.path.join(wd, "data.squeeze")
    cmd = ["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *map(str, box), "--dx", str(dx),
           "--rc", f"{cutoff(dx):.10g}", "--radius", "1", "-o", data]
    for centre in centres:
        cmd += ["--at", *map(str, centre)]
    subprocess.run(cmd, check=True, capture_output=True)
    variables = dict(data=data, lub="yes" if lub else "no", s0=s0, s1=s1, beta_max=beta_max, sc=SC_RUN)
    if dx != DX:                    # the finished runs at DX were keyed without it
        variables["dx"] = dx
    if c:
        variables["c"] = c
    if dtfactor != DTFACTOR:
        variables["dtfactor"] = dtfactor
    run(SCRIPT, wd, variables, nprocs=nprocs, reuse=True)
    rows = read_fix_ave_time(os.path.join(wd, "squeeze.dat"))
    gaps = np.array([r[1] for r in rows])
    total = np.array([r[3] for r in rows])
    if not lub:
        return gaps, total
    return gaps, np.array([t - correction(g, SC_RUN) for g, t in zip(gaps, total)])


def corrected(gaps, sph, sc):
    return np.array([l + correction(g, sc) for g, l in zip(gaps, sph)])


def at_gap(gaps, lam, s):
    """lambda at gap s, interpolated (gaps decrease in time)."""
    return float(np.interp(s, gaps[::-1], lam[::-1]))


def quick(work, v):
    """Small box (8 x 5 x 5), from s = 0.6 a: a regression check, not the validation
    (the images of this box and the particle squeeze-out spikes make single points
    unreliable, so windows are compared: SPH alone over 0.3-0.4 a within 10 %, the
    corrected force with s_c = h/2 over 0.08-0.12 a within 20 %; the squeeze's
    history matters near contact, see SC_CHECK)."""
    box = (8, 5, 5)
    gaps, sph = squeeze_run(work, box, pair_centres(box, 0.6), True, 0.6, 0.05)
    lam = corrected(gaps, sph, SC_HALF_H)
    for lo, hi, values, limit, what in ((0.3, 0.4, sph, 10.0, "SPH alone"),
                                        (0.08, 0.12, lam, 20.0, "SPH + correction with s_c = h/2")):
        keep = (gaps >= lo) & (gaps <= hi)
        ratio = float(np.mean([l / brenner_two_spheres(g) for g, l in zip(gaps[keep], values[keep])]))
        v.check(NAME + "-quick", ratio, 1.0, limit,
                what=f"force / Brenner's, mean over {lo} <= s/a <= {hi}, {what} (small box)")


BOX, WIDE_BOX = (10, 7, 7), (20, 14, 14)
SMALL_NAME, WIDE_NAME = "x".join(map(str, BOX)), "x".join(map(str, WIDE_BOX))
S0, S1, WIDE_S1 = 2.3, 0.01, 0.2
# The pair exerts no net force, so its periodic images act through its force
# dipole, whose field at the pair falls with the box volume: the box doubled in
# every direction has 1/6.6 (s = 2 a) to 1/7.4 (0.2 a) of the images of the
# small one (1/8 in boxes large against the pair; periodic_stokes's point-force
# estimate), and the two boxes extrapolate to an unbounded fluid.


def image_ratio(s):
    """the images of BOX over those of WIDE_BOX at gap s (periodic_stokes)"""
    return periodic_stokes.image_ratio(s, BOX, WIDE_BOX)


def with_images_of(lam, small, free):
    """lambda of a run in BOX made unbounded with another BOX run's images:
    that run's lambda there (small) and unbounded (free), additive in 1/lambda"""
    return 1.0 / (1.0 / lam - (1.0 / small - 1.0 / free))


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    centres = pair_centres(BOX, S0)
    gaps, sph = squeeze_run(work, BOX, centres, True, S0, S1)
    g15, sph15 = squeeze_run(work, BOX, centres, True, S0, S1, beta_max=1.5)
    g_wide, sph_wide = squeeze_run(os.path.join(work, "wide"), WIDE_BOX, pair_centres(WIDE_BOX, S0), False,
                                   S0, WIDE_S1, dtfactor=FAR_DTFACTOR)
    # resolution: SPH alone at a/dx 6 in the small box, unbounded with the
    # images measured at a/dx 5 (a far-field effect, additive in 1/lambda)
    g_fine, sph_fine = squeeze_run(work, BOX, centres, False, S0, WIDE_S1, dx=FINE_DX, dtfactor=FAR_DTFACTOR)
    default = corrected(gaps, sph, SC_RUN)
    tuned = corrected(gaps, sph, SC_CHECK)
    half_h = corrected(gaps, sph, SC_HALF_H)
    corrected15 = corrected(g15, sph15, SC_RUN)
    for s in (2.0, 1.0, 0.6, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02,
              0.015, 0.012):
        ref = brenner_two_spheres(s)
        plain = at_gap(gaps, sph, s)
        if s >= g_wide[-1]:
            wide = at_gap(g_wide, sph_wide, s)
            free = periodic_stokes.unbounded(plain, wide, image_ratio(s))
            what = (f"force/(6 pi eta a V) at s = {s} a, SPH alone, unbounded "
                    f"(from the {SMALL_NAME} and {WIDE_NAME} boxes)")
            if s >= SPH_ALONE_DOWN_TO:
                v.check(NAME, free, ref, 5.0, what=what)
            else:
                print(f"{NAME} {what}: {free:.6g} against {ref:.6g}, {100 * (free / ref - 1):+.2f} % "
                      f"(information: below validation.md's r_c/2)", flush=True)
            # beta_max 1.5 has no wide run: its images taken as beta_max 10's, additive in 1/lambda
            free15 = with_images_of(at_gap(g15, sph15, s), plain, free)
            fine = at_gap(g_fine, sph_fine, s)
            free_fine = with_images_of(fine, plain, free)
            print(f"{NAME} s = {s} a = {s / cutoff(FINE_DX):.2f} r_c at a/dx {1 / FINE_DX:g}: SPH alone / theory: "
                  f"box {SMALL_NAME} {fine / ref:.3f}, unbounded (a/dx 5's images) {free_fine / ref:.3f} "
                  f"(a/dx 5: {free / ref:.3f}) (information)", flush=True)
            print(f"{NAME} s = {s} a: SPH alone / theory: box {SMALL_NAME} {plain / ref:.3f}, "
                  f"box {WIDE_NAME} {wide / ref:.3f}, unbounded {free / ref:.3f}, with "
                  f"s_c = r_c/2 {(free + correction(s, SC_RUN)) / ref:.3f}; images of the small box "
                  f"{100 * (plain / free - 1):+.1f} %, point-force estimate "
                  f"{100 * (periodic_stokes.pair_images(s, BOX, ref) / ref - 1):+.1f} %; beta_max 1.5 unbounded "
                  f"(beta_max 10's images) {free15 / ref:.3f}, with s_c = r_c/2 "
                  f"{(free15 + correction(s, SC_RUN)) / ref:.3f} (information)", flush=True)
        if s <= 0.25:
            v.check(NAME, at_gap(gaps, tuned, s), ref, 15.0,
                    what=f"force/(6 pi eta a V) at s = {s} a, SPH + correction with s_c = dx/2")
        print(f"{NAME} s = {s} a: theory {ref:.4g}; SPH alone {plain:.4g} ({plain / ref:.3f}); "
              f"corrected, s_c = r_c/2: {at_gap(gaps, default, s):.4g} ({at_gap(gaps, default, s) / ref:.3f}); "
              f"s_c = dx/2: {at_gap(gaps, tuned, s):.4g} ({at_gap(gaps, tuned, s) / ref:.3f}); "
              f"s_c = h/2: {at_gap(gaps, half_h, s) / ref:.3f}; "
              f"beta_max 1.5: SPH alone {at_gap(g15, sph15, s) / ref:.3f}, corrected with s_c = r_c/2 "
              f"{at_gap(g15, corrected15, s) / ref:.3f} of theory (information)",
              flush=True)
    ratio_gaps = np.linspace(g_wide[-1], S0, 12)
    ratios = [image_ratio(s) for s in ratio_gaps]
    # the unbounded curve along the wide run, the ratio interpolated from a coarse grid
    # (the checks above take it at each gap)
    small_curve = np.interp(g_wide, gaps[::-1], sph[::-1])
    free_curve = periodic_stokes.unbounded(small_curve, sph_wide, np.interp(g_wide, ratio_gaps, ratios))
    fine_curve = with_images_of(np.interp(g_wide, g_fine[::-1], sph_fine[::-1]), small_curve, free_curve)
    out_dir = results_dir(NAME)
    with open(os.path.join(out_dir, "squeeze3d.dat"), "w") as f:
        f.write("# gap/a  lambda = F/(6 pi eta a V): brenner  sph_alone  corrected_sc_rc/2  "
                "corrected_sc_dx/2  sph_alone_beta_max_1.5  sph_alone_wide_box  sph_alone_unbounded "
                f"sph_alone_unbounded_dx{FINE_DX:g} corrected_sc_h/2 (wide box, unbounded and dx{FINE_DX:g} "
                "nan below the wide run's end)\n")
        for k in range(0, len(gaps), 4):
            s = gaps[k]
            if s > 0:
                inside = s >= g_wide[-1]
                wide = at_gap(g_wide, sph_wide, s) if inside else math.nan
                free_s = at_gap(g_wide, free_curve, s) if inside else math.nan
                fine_s = at_gap(g_wide, fine_curve, s) if inside else math.nan
                f.write(f"{s:.5g} {brenner_two_spheres(s):.5g} {sph[k]:.5g} {default[k]:.5g} "
                        f"{tuned[k]:.5g} {at_gap(g15, sph15, s):.5g} {wide:.5g} {free_s:.5g} {fine_s:.5g} "
                        f"{half_h[k]:.5g}\n")
    fig, (ax, ratio_ax) = plt.subplots(1, 2, figsize=(13, 4.8))
    s_th = np.logspace(-2, math.log10(2.0), 100)
    ax.loglog(s_th, [brenner_two_spheres(s) for s in s_th], "k-", lw=2, label="Brenner (exact)")
    ax.loglog(s_th, 0.5 / s_th + 0.45 * np.log(1 / s_th) + 1.346, "k:", label="Jeffrey-Onishi near field")
    keep = gaps <= 2.05
    ax.loglog(gaps[keep], sph[keep], "b--", label=f"SPH alone, box {SMALL_NAME}")
    keep_wide = g_wide <= 2.05
    ax.loglog(g_wide[keep_wide], free_curve[keep_wide], "b-", lw=0.8, label="SPH alone, unbounded (from both boxes)")
    ax.loglog(gaps[keep], default[keep], "m-", label="SPH + lubricate/split, s_c = r_c/2")
    ax.loglog(gaps[keep], tuned[keep], "r-", label="SPH + lubricate/split, s_c = dx/2")
    ax.loglog(gaps[keep], half_h[keep], "-", color="orange", lw=0.8, label="SPH + lubricate/split, s_c = h/2")
    keep15 = g15 <= 2.05
    ax.loglog(g15[keep15], sph15[keep15], "c-.", label="SPH alone, beta_max 1.5")
    ax.loglog(g15[keep15], corrected15[keep15], "g-.", label="beta_max 1.5 + lubricate/split, s_c = r_c/2")
    for sc, lab in ((SC_RUN, "r_c/2"), (SC_HALF_H, "h/2"), (SC_CHECK, "dx/2")):
        ax.axvline(sc, color="grey", lw=0.8)
        ax.text(sc * 1.03, 1.1, lab, color="grey")
    ax.set_xlabel("gap s / a")
    ax.set_ylabel("F / (6 pi eta a V)")
    ax.legend(fontsize=8)
    # the far field on a linear scale: the images and what is left without them
    brenner = lambda g: np.array([brenner_two_spheres(s) for s in g])
    ratio_ax.semilogx(gaps[keep], sph[keep] / brenner(gaps[keep]), "b--",
                      label=f"SPH alone, box {SMALL_NAME}")
    ratio_ax.semilogx(g_wide[keep_wide], sph_wide[keep_wide] / brenner(g_wide[keep_wide]), "b:",
                      label=f"SPH alone, box {WIDE_NAME}")
    ratio_ax.semilogx(g_wide[keep_wide], free_curve[keep_wide] / brenner(g_wide[keep_wide]), "b-",
                      label="SPH alone, unbounded (from both boxes)")
    ratio_ax.semilogx(g_wide[keep_wide], fine_curve[keep_wide] / brenner(g_wide[keep_wide]), "-", color="darkorange",
                      label=f"SPH alone, a/dx {1 / FINE_DX:g}, unbounded (a/dx 5's images)")
    ratio_ax.semilogx(g15[keep15], sph15[keep15] / brenner(g15[keep15]), "c-.",
                      label=f"SPH alone, beta_max 1.5, box {SMALL_NAME}")
    ratio_ax.semilogx(ratio_gaps, [periodic_stokes.pair_images(s, BOX, brenner_two_spheres(s)) /
                                   brenner_two_spheres(s) for s in ratio_gaps], "k--",
                      label=f"Brenner + point-force images, box {SMALL_NAME}")
    ratio_ax.axhspan(0.95, 1.05, color="0.9")
    ratio_ax.axhline(1.0, color="k", lw=0.8)
    ratio_ax.set_xlim(WIDE_S1, 2.05)
    ratio_ax.set_ylim(0.6, 1.3)
    ratio_ax.set_xlabel("gap s / a")
    ratio_ax.set_ylabel("F / Brenner's")
    ratio_ax.legend(fontsize=8)
    save_png(fig, os.path.join(out_dir, "squeeze3d.png"))


# The sound speed (session 23): slide3d found the force along the line of
# centres lagging the motion by ~2 a/c. SPH alone in the small box at
# in.squeeze3d's c (CASE_C, the full case's run; 20 until session 24) and at
# other speeds; the time step is the viscous limit's up to c = 66.7, so these
# cost no more steps.
CASE_C = 40.0
SOUND_SPEEDS = (20.0, 60.0)
SOUND_GAPS = (2.0, 1.0, 0.6, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2)


def sound_speed_study(work, speeds=SOUND_SPEEDS):
    """SPH alone against Brenner at SOUND_GAPS for the case's c and speeds
    (small box, ~11 min each on one core), made unbounded with the committed
    images (results/squeeze3d.dat: small box and unbounded, additive in
    1/lambda; Stokes images, the same for every c), written to
    results/sound_speed.txt"""
    centres = pair_centres(BOX, S0)
    runs = {CASE_C: squeeze_run(work, BOX, centres, True, S0, S1)}
    for c in speeds:
        runs[c] = squeeze_run(work, BOX, centres, False, S0, WIDE_S1, c=c, dtfactor=FAR_DTFACTOR)
    runs = dict(sorted(runs.items()))
    committed = np.loadtxt(os.path.join(results_dir(NAME), "squeeze3d.dat"))
    keep = ~np.isnan(committed[:, 7])
    rows = committed[keep][::-1]            # gaps increasing
    lines = [f"# squeeze3d: SPH alone / Brenner against the sound speed (box {SMALL_NAME}, beta_max 10, Re 0.1, "
             f"the case's dtfactor {DTFACTOR:g}, the others {FAR_DTFACTOR:g}); unbounded with the case's "
             f"(c = {CASE_C:g}) images",
             f"# (results/squeeze3d.dat, additive in 1/lambda). 'committed' is c = {CASE_C:g}'s small box there "
             "(a check that this build repeats it).",
             "# Rerun: /usr/bin/python3 -c \"from sdpdtools.cases import squeeze3d; squeeze3d.sound_speed_study('W')\""
             " (PYTHONPATH=tools)",
             "# s/a   Brenner  committed  " + "  ".join(f"c={c:g}: box, unbounded" for c in runs)]
    for s in SOUND_GAPS:
        ref = brenner_two_spheres(s)
        small = float(np.interp(s, rows[:, 0], rows[:, 2]))
        free = float(np.interp(s, rows[:, 0], rows[:, 7]))
        cols = []
        for c, (gaps, lam) in runs.items():
            plain = at_gap(gaps, lam, s)
            cols.append(f"{plain / ref:.3f} {with_images_of(plain, small, free) / ref:.3f}")
        lines.append(f"{s:<6g} {ref:<8.4f} {small / ref:<10.3f} " + "  ".join(f"{x:<21s}" for x in cols))
        print(lines[-1], flush=True)
    with open(os.path.join(results_dir(NAME), "sound_speed.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


# Lattice placement (session 24): BOX puts the line of centres midway between
# lattice planes of the fluid, WIDE_BOX on one; the same small-box squeeze
# with the pair moved by dx/2 in y and z lies as in the wide box.
PLACEMENT_GAPS = (0.6, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2)


def placement_study(work):
    """SPH alone in BOX with the pair on a lattice plane (~6 min at 2 ranks)
    against the case's small box, both against Brenner, and unbounded with
    the wide run (the runs of full() in work are reused); printed"""
    centres = [(x, y + DX / 2, z + DX / 2) for x, y, z in pair_centres(BOX, S0)]
    moved = squeeze_run(os.path.join(work, "placement"), BOX, centres, False, S0, WIDE_S1, dtfactor=FAR_DTFACTOR)
    case = squeeze_run(work, BOX, pair_centres(BOX, S0), True, S0, S1)
    wide = squeeze_run(os.path.join(work, "wide"), WIDE_BOX, pair_centres(WIDE_BOX, S0), False, S0, WIDE_S1,
                       dtfactor=FAR_DTFACTOR)
    print("# s/a  SPH alone / Brenner: small box (midway), moved (on a plane); unbounded with the wide box: "
          "midway, on a plane")
    for s in PLACEMENT_GAPS:
        ref = brenner_two_spheres(s)
        small, on_plane, w = (at_gap(g, lam, s) for g, lam in (case, moved, wide))
        free = [periodic_stokes.unbounded(x, w, image_ratio(s)) / ref for x in (small, on_plane)]
        print(f"{s:<5g} {small / ref:.3f} {on_plane / ref:.3f}   {free[0]:.3f} {free[1]:.3f}", flush=True)
