"""Checks of wall3d's reference for its periodic channel (tools/sdpdtools/slit_stokes.py):
- the Ewald sum of the square lattice's Madelung constant does not depend on
  the splitting parameter and equals the tabulated constant;
- with the upper wall far away the point force's regular part is Lorentz's
  -9/(8 h) normal to the wall and -9/(16 h) along it;
- at the midplane of a slit of half-width l it is Faxen's -1.004/l along the walls;
- the periodic slit tends to the isolated one as the period grows: fast
  (exponentially: doubling L from 12 takes off more than 98 %) normal to the walls, as L^-2 along them (a force along a slit
  has an algebraic, Hele-Shaw far field);
- halving the wavevector cutoff changes nothing at the 1e-9 level;
- lambda_box adds the images with the right sign: a narrower box raises the
  normal friction.
Prints "slit_stokes: OK" when all hold."""
import sys

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish  # noqa: E402
from sdpdtools import slit_stokes as S  # noqa: E402

m1, m3 = S.madelung_square(1.0), S.madelung_square(3.0)
expect(abs(m1 - m3) < 1e-12 and abs(m1 - S.MADELUNG_SQUARE) < 1e-12,
       f"Madelung constant by Ewald {m1:.13f} (alpha 1), {m3:.13f} (alpha 3), used {S.MADELUNG_SQUARE}")

for h in (1.5, 3.0):
    for direction in ("perp", "par"):
        c = S.c_slit(h, 1e4, direction)
        expect(abs(c / S.c_wall(h, direction) - 1.0) < 2e-6,
               f"one wall, h = {h}, {direction}: c h = {c * h:.7f} (Lorentz {S.c_wall(h, direction) * h:.7f})")

c_mid = S.c_slit(5.0, 10.0, "par") * 5.0
expect(abs(c_mid + 1.004) < 5e-4, f"slit midplane along the walls: c l = {c_mid:.5f} (Faxen -1.004)")

H, h = 10.0, 2.5
iso_perp, iso_par = S.c_slit(h, H, "perp"), S.c_slit(h, H, "par")
d_perp = [abs(S.c_periodic_slit(h, H, L, "perp") - iso_perp) for L in (12.0, 24.0)]
d_par = [abs(S.c_periodic_slit(h, H, L, "par") - iso_par) for L in (30.0, 60.0)]
expect(d_perp[1] < 0.02 * d_perp[0] and d_perp[0] < 0.01,
       f"normal: periodic - isolated {d_perp[0]:.2g} (L 12), {d_perp[1]:.2g} (L 24)")
expect(3.0 < d_par[0] / d_par[1] < 5.0,
       f"along: periodic - isolated {d_par[0]:.3g} (L 30), {d_par[1]:.3g} (L 60), ratio {d_par[0] / d_par[1]:.2f} (4)")

ref = S.c_periodic_slit(h, H, 8.0, "par")
half = S.c_periodic_slit(h, H, 8.0, "par", kmax_h=20.0)
expect(abs(half - ref) < 1e-9, f"cutoff k h = 20 vs 40: {half:.12f} vs {ref:.12f}")

lam = [S.lambda_box(1.8, 1.5, H, L, "perp") for L in (6.0, 8.0, 12.0)]
expect(lam[0] > lam[1] > lam[2] > 1.8, f"lambda_perp of a one-wall 1.8 in boxes 6, 8, 12: {lam}")
finish("slit_stokes")
