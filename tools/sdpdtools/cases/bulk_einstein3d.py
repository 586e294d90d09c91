"""Bulk shear (Lees-Edwards): the Einstein viscosity of dilute spheres, 3D.

The 3D companion of bulk_einstein: one free sphere (radius a = 1) in a
periodic cubic box of side L sheared by Lees-Edwards boundaries (fix deform xy
erate, remap v, flip yes; in.lees_edwards3d), simple cubic fluid lattice, dx =
0.2 (a/dx = 5), r_c = 0.8, eta = 1, c = 10, gammadot = 0.1 (Re = 0.1), T = 0.
The viscosity is the virial one, eta = -Pxy/gammadot (pair forces and the
solid's internal stress), averaged from t = 1 (a^2/nu) to the end of one period
of the fluid lattice's strain (10 time units) and divided by that of the same
box without the sphere over the same window. The intrinsic viscosity [eta] =
(eta_s/eta_f - 1)/phi, phi = 4 pi a^3/(3 L^3), at L = 4.8, 6, 7.6 (phi =
0.038, 0.019, 0.0095). In 3D the periodic images correct the viscosity of a
dilute array at O(phi^(5/3)) (Zuzovsky, Adler and Brenner, Phys. Fluids 26,
1714, 1983; Nunan and Keller, J. Fluid Mech. 142, 269, 1984), so [eta] is
fitted by a line in phi^(2/3); its value at phi -> 0 is Einstein's 5/2.

Checks (no-slip cap beta_max 3, as bulk_einstein): [eta] at phi -> 0 within
5 % of 5/2 (the fit's form is an assumption; the line in phi is printed
beside it); the free sphere's mean spin within 3 % of -gammadot/2 at every
phi (validation.md's usual 3 %; bulk_einstein's disks meet 1 %). Printed: the
same with the pair's default cap beta_max 1.5. The fluid's own virial
viscosity is below its input in 3D (form B on the simple cubic lattice at h =
1.33 dx; there is no isotropy weight in 3D) and [eta] takes the ratio to it
over the same window; it is checked within 0.5 % of the lattice sums of
sdpdtools.lattice_viscosity at the runs' strains (0.982 averaged over a period).
Session 43: with beta_max 3 [eta] is 2.429, 2.437, 2.450 at phi 0.038, 0.019,
0.0095 and 2.461 at phi -> 0 (-1.6 %; the line in phi gives 2.454); with 1.5
2.177, 2.184, 2.194 and 2.204 (-11.8 %); the spin 1.1-1.8 % slow; the fluid
0.98267 against the lattice sums' 0.98260.
Quick form (in the test suite): L = 4.8 only, half a strain unit (t = 1 ... 5),
[eta] within 10 % of 5/2. Cost: ~1 h on one core (full), ~3 min (quick).
"""
import os
import subprocess

import numpy as np

from .. import lattice_viscosity
from ..lammps import TOP, run, thermo_blocks
from ..report import results_dir, save_png
from .bulk_einstein import fit, write_intrinsic

NAME = "bulk_einstein3d"
SUMMARY = "bulk (Lees-Edwards) shear, 3D: Einstein coefficient 5/2 of dilute spheres, free sphere spin"
SCRIPT = os.path.join(TOP, "examples", "validation", NAME, "in.lees_edwards3d")
BUILDER = os.path.join(TOP, "tools", "build_suspension")
GDOT, DT, RC, DX = 0.1, 0.002, 0.8, 0.2
NRUN = int(round(1.0 / GDOT / DT))    # one strain unit
SIDES = (4.8, 6.0, 7.6)
EINSTEIN = 2.5


def data(work, side, sphere):
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, f"data.{'sphere' if sphere else 'fluid'}{side:g}")
    if not os.path.exists(path):
        cmd = ["/usr/bin/python3", BUILDER, "--dim", "3", "--box", *[repr(side)] * 3, "--dx", repr(DX),
               "--rc", repr(RC), "--radius", "1", "-o", path]
        cmd += ["--at", *[repr(side / 2)] * 3] if sphere else ["--count", "0"]
        subprocess.run(cmd, check=True, capture_output=True)
    return path


def shear(work, side, sphere, beta_max=None, nrun=NRUN):
    """Thermo of one run: the fluid alone (sphere False) or one sphere at the centre."""
    name = (f"{'sphere' if sphere else 'fluid'}_L{side:g}" + (f"_beta{beta_max:g}" if sphere else "")
            + (f"_n{nrun}" if nrun != NRUN else ""))
    variables = dict(data=data(work, side, sphere), gdot=GDOT, dt=DT, nrun=nrun, rc=RC)
    if sphere:
        variables["pairextra"] = f"beta_max {beta_max:g}"
    else:
        variables["solids"] = "no"
    return thermo_blocks(run(SCRIPT, os.path.join(work, name), variables, reuse=True))[-1]


def intrinsic(work, side, beta_max, nrun=NRUN):
    """[eta], the sphere's mean spin / gammadot and the fluid's mean viscosity at side L."""
    fluid, sphere = shear(work, side, False, nrun=nrun), shear(work, side, True, beta_max, nrun)
    late = sphere["Step"] * DT >= 1.0
    phi = 4.0 * np.pi / (3.0 * side**3)
    eta_f = float(np.mean(fluid["v_eta"][late]))
    strains = fluid["Step"][1:] * DT * GDOT
    lattice = np.mean([lattice_viscosity.form_b_viscosity("sc", RC / 3.0 / DX, e)[0] for e in strains])
    return dict(phi=phi, eta=(float(np.mean(sphere["v_eta"][late])) / eta_f - 1.0) / phi,
                spin=float(np.mean(sphere["v_w"][late])), eta_f=float(np.mean(fluid["v_eta"][1:])),
                eta_lattice=float(lattice))


def quick(work, v):
    r = intrinsic(work, SIDES[0], 3.0, nrun=NRUN // 2)
    v.check(NAME + "-quick", r["eta"], EINSTEIN, 10.0, what=f"[eta] of one sphere at phi {r['phi']:.4f} (beta_max 3)")
    v.check(NAME + "-quick", r["spin"], -0.5, 3.0, what="mean spin of the free sphere / gammadot")
    v.check(NAME + "-quick", r["eta_f"], r["eta_lattice"], 0.5,
            what="virial viscosity of the fluid alone against the lattice sums at its strains")


def full(work, v):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    results = {b: [intrinsic(work, s, b) for s in SIDES] for b in (3.0, 1.5)}
    fits = {b: fit(rows, 2.0 / 3.0) for b, rows in results.items()}
    for beta_max, rows in results.items():
        line = ", ".join(f"phi {r['phi']:.4f}: [eta] {r['eta']:.4f}, spin {r['spin']:.4f}" for r in rows)
        print(f"{NAME} beta_max {beta_max:g}: {line}; [eta] at phi -> 0: {fits[beta_max][0]:.4f} "
              f"(line in phi^(2/3), slope {fits[beta_max][1]:.3g}; line in phi: {fit(rows, 1.0)[0]:.4f}) "
              "(information)", flush=True)
    v.check(NAME, fits[3.0][0], EINSTEIN, 5.0,
            what="[eta] at phi -> 0 (line in phi^(2/3) through phi 0.0095-0.038, beta_max 3)")
    for r in results[3.0]:
        v.check(NAME, r["spin"], -0.5, 3.0, what=f"mean spin / gammadot of the free sphere at phi {r['phi']:.4f}")
    for side, r in zip(SIDES, results[3.0]):
        v.check(NAME, r["eta_f"], r["eta_lattice"], 0.5, what=f"virial viscosity of the fluid alone over one "
                f"strain period, L {side:g}, against the lattice sums (input 1)")
    print(f"{NAME} with the default cap beta_max 1.5 (information): [eta] at phi -> 0 {fits[1.5][0]:.4f} "
          f"({100 * (fits[1.5][0] / EINSTEIN - 1):+.1f} %)", flush=True)

    out = results_dir(NAME)
    write_intrinsic(os.path.join(out, "intrinsic.dat"), SIDES, results)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    grid = np.linspace(0.0, 0.045, 60)
    ax.axhline(EINSTEIN, color="k", ls=":", label="Einstein, [eta] = 5/2 (spheres)")
    for beta_max, marker in ((3.0, "o"), (1.5, "s")):
        rows = results[beta_max]
        ax.plot([r["phi"] for r in rows], [r["eta"] for r in rows], marker, label=f"SDPD, beta_max {beta_max:g}")
        at_zero, slope = fits[beta_max]
        ax.plot(grid, at_zero + slope * grid ** (2.0 / 3.0), "--", color=ax.lines[-1].get_color())
    ax.set_xlabel("phi (one sphere per Lees-Edwards cell)")
    ax.set_ylabel("[eta] = (eta_s / eta_f - 1) / phi")
    ax.legend()
    save_png(fig, os.path.join(out, "bulk_einstein3d.png"))
