/* ----------------------------------------------------------------------
   USER-SDPD package for LAMMPS
   fix rigid/noslip-boundary in Lees-Edwards shear (fix deform with tilt and
   remap v): the periodic images of the box move at the rate of its box
   vectors, so a velocity depends on the image it is seen in. LAMMPS keeps an
   atom's velocity in the image the atom sits in (Domain::remap and the ghost
   communication shift it); fix rigid keeps each body's velocity in the image
   of its centre. This file converts between the two: a body crossing a
   periodic boundary takes the velocity of its new image, and the atoms of a
   body that sit in another image than its centre carry that image's velocity.
------------------------------------------------------------------------- */

#include "fix_rigid_noslip_boundary.h"

#include "atom.h"
#include "domain.h"
#include "math_extra.h"

#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;

namespace {
void decode_image(imageint image, int n[3])
{
  n[0] = (int) (image & IMGMASK) - IMGMAX;
  n[1] = (int) ((image >> IMGBITS) & IMGMASK) - IMGMAX;
  n[2] = (int) (image >> IMG2BITS) - IMGMAX;
}
}    // namespace

void FixRigidNoslipBoundary::image_velocity(const int n[3], double dv[3]) const
{
  dv[0] = dv[1] = dv[2] = 0.0;
  if (!domain->deform_vremap) return;
  const double *rate = domain->h_rate;    // xprd, yprd, zprd, yz, xz, xy per unit time
  SDPD::PeriodicBox::lattice_vector(rate, rate + 3, n, dv);
}

// the atom sits xcmimage boxes off its body's centre image (fix rigid's
// unmap(x, xcmimage) is the atom next to the centre)
void FixRigidNoslipBoundary::atom_image_velocity(int i, double dv[3]) const
{
  int n[3];
  decode_image(xcmimage[i], n);
  for (int d = 0; d < 3; d++) n[d] = -n[d];
  image_velocity(n, dv);
}

bool FixRigidNoslipBoundary::shear_images() const
{
  return domain->deform_vremap != 0;
}

// v += sign * (velocity of the image the atom sits in relative to its body's
// centre): sign +1 takes fix rigid's velocities (in the centre's image) to
// LAMMPS's, -1 back
void FixRigidNoslipBoundary::shift_atom_velocities(double sign)
{
  if (!shear_images()) return;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (body[i] < 0) continue;
    double dv[3];
    atom_image_velocity(i, dv);
    for (int d = 0; d < 3; d++) v[i][d] += sign * dv[d];
  }
}

// fix rigid's init() sums each body's momentum and angular momentum from
// the atom velocities as LAMMPS holds them, each in the image the atom sits
// in, and before fix deform's init() has set the box rates. In setup, with
// the rates set and the atoms' images final, the bodies with atoms outside
// their centre's image take their velocity P/M and angular velocity I^-1 L
// (the layer's, as fix rigid's) from the atom velocities in the centre's image.
void FixRigidNoslipBoundary::correct_body_velocities()
{
  if (!shear_images()) return;
  enum { MASS, P, L = 4, INERTIA = 7, OUTSIDE = 13, NSUM = 14 };    // INERTIA: xx yy zz xy yz xz
  std::vector<double> local(NSUM * nbody, 0.0), sum(NSUM * nbody, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int ib = body[i];
    if (ib < 0) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    double unwrap[3], r[3], dv[3], p[3], rp[3];
    domain->unmap(atom->x[i], xcmimage[i], unwrap);
    MathExtra::sub3(unwrap, xcm[ib], r);
    atom_image_velocity(i, dv);
    MathExtra::sub3(atom->v[i], dv, p);
    MathExtra::scale3(m, p);
    MathExtra::cross3(r, p, rp);
    double *b = &local[NSUM * ib];
    const double r2 = MathExtra::lensq3(r);
    b[MASS] += m;
    b[OUTSIDE] += MathExtra::lensq3(dv) > 0.0 ? 1.0 : 0.0;
    for (int d = 0; d < 3; d++) {
      b[P + d] += p[d];
      b[L + d] += rp[d];
      b[INERTIA + d] += m * (r2 - r[d] * r[d]);
    }
    b[INERTIA + 3] -= m * r[0] * r[1];
    b[INERTIA + 4] -= m * r[1] * r[2];
    b[INERTIA + 5] -= m * r[0] * r[2];
  }
  MPI_Allreduce(local.data(), sum.data(), NSUM * nbody, MPI_DOUBLE, MPI_SUM, world);
  for (int ib = 0; ib < nbody; ib++) {
    const double *b = &sum[NSUM * ib];
    if (is_wall[ib] || b[OUTSIDE] == 0.0 || b[MASS] <= 0.0) continue;
    const double *t = b + INERTIA;
    const double tensor[3][3] = {{t[0], t[3], t[5]}, {t[3], t[1], t[4]}, {t[5], t[4], t[2]}};
    double w[3] = {0.0, 0.0, 0.0};
    if (domain->dimension == 2) {
      w[2] = t[2] > 0.0 ? b[L + 2] / t[2] : 0.0;
    } else if (MathExtra::mldivide3(tensor, b + L, w)) {
      continue;    // a singular layer: keep fix rigid's values
    }
    for (int d = 0; d < 3; d++) {
      vcm[ib][d] = b[P + d] / b[MASS];
      omega[ib][d] = w[d];
    }
    MathExtra::omega_to_angmom(omega[ib], ex_space[ib], ey_space[ib], ez_space[ib], inertia[ib],
                               angmom[ib]);
  }
}

// a body whose centre fix rigid remaps into the box changes image, and with
// it velocity, as Domain::remap changes an atom's
void FixRigidNoslipBoundary::pre_neighbor()
{
  std::vector<imageint> before(imagebody, imagebody + nbody);
  FixRigid::pre_neighbor();
  if (!shear_images()) return;
  for (int ib = 0; ib < nbody; ib++) {
    if (imagebody[ib] == before[ib]) continue;
    int now[3], was[3], moved[3];
    decode_image(imagebody[ib], now);
    decode_image(before[ib], was);
    for (int d = 0; d < 3; d++) moved[d] = now[d] - was[d];    // the centre moved by -moved boxes
    double dv[3];
    image_velocity(moved, dv);
    for (int d = 0; d < 3; d++) vcm[ib][d] -= dv[d];
  }
}

void FixRigidNoslipBoundary::final_integrate()
{
  // fix rigid's set_v() sets the atom velocities in the centre's image; its
  // constraint virial is replaced by tally_virial()
  const int ev = evflag;
  evflag = 0;
  shift_atom_velocities(-1.0);
  FixRigid::final_integrate();
  shift_atom_velocities(1.0);
  evflag = ev;
  if (evflag) tally_virial();
}
