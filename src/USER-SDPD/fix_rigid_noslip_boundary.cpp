/* ----------------------------------------------------------------------
   USER-SDPD package for LAMMPS

   fix rigid/noslip-boundary: rigid solids made of frozen boundary particles
   (Bian et al., Phys. Fluids 24, 012002, 2012). fix rigid moves the bodies;
   this fix gives them the mass and inertia of the full solid and provides,
   for every boundary particle (owned and ghost), the geometry and rigid-body
   velocity that pair sdpd/quintic needs for the no-slip boundary velocity.
------------------------------------------------------------------------- */

#include "fix_rigid_noslip_boundary.h"

#include "sdpd_body_pairs.h"
#include "sdpd_boundary.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "math_extra.h"
#include "memory.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using namespace SDPD;
using namespace FixConst;

namespace {
const char cite_noslip[] =
    "fix rigid/noslip-boundary command: doi:10.1063/1.3676244\n\n"
    "@Article{Bian2012b,\n"
    " author = {X. Bian and S. Litvinov and R. Qian and M. Ellero and N. A. Adams},\n"
    " title = {Multiscale modeling of particle in suspension with smoothed dissipative"
    " particle dynamics},\n"
    " journal = {Phys.\\ Fluids}, year = 2012, volume = 24, pages = {012002}\n}\n\n";
const char *const STYLE = "rigid/noslip-boundary";
}    // namespace

/* ----------------------------------------------------------------------
   our keywords: shape disk|sphere radius R|d_name, density rho,
   wall M plane nx ny nz D, fixed M
   everything else goes to fix rigid; walls and fixed bodies get fix rigid's
   "force M off off off torque M off off off", so they keep their initial
   (prescribed) velocity and angular velocity
------------------------------------------------------------------------- */

static void prescribe_motion(std::vector<std::string> &rigid_args, int body)
{
  const std::string m = std::to_string(body);
  for (const char *s : {"force", "", "off", "off", "off", "torque", "", "off", "off", "off"})
    rigid_args.emplace_back(*s ? s : m.c_str());
}

NoslipBoundaryArgs::NoslipBoundaryArgs(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  int iarg = 0;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (iarg >= 4 && word == "shape") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix rigid/noslip-boundary shape", error);
      const std::string kind = arg[iarg + 1];
      if (kind == "general") {
        // shape general d2_name: per-atom surface data, no radius
        if (!utils::strmatch(arg[iarg + 2], "^d2_"))
          error->all(FLERR, "Fix {}: shape general needs a d2_name property, got {}", STYLE,
                     arg[iarg + 2]);
        shape = 3;
        surface_property = arg[iarg + 2] + 3;
        iarg += 3;
        continue;
      }
      if (kind == "disk") shape = 1;
      else if (kind == "sphere") shape = 2;
      else error->all(FLERR, "Fix {}: shape must be disk, sphere or general, got {}", STYLE, kind);
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix rigid/noslip-boundary shape", error);
      if (strcmp(arg[iarg + 2], "radius") != 0)
        error->all(FLERR, "Fix {}: expected 'radius' after shape {}, got {}", STYLE, kind,
                   arg[iarg + 2]);
      if (utils::strmatch(arg[iarg + 3], "^d_")) radius_property = arg[iarg + 3] + 2;
      else {
        radius = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (radius <= 0.0)
          error->all(FLERR, "Fix {}: radius must be > 0, got {}", STYLE, arg[iarg + 3]);
      }
      iarg += 4;
    } else if (iarg >= 4 && word == "density") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rigid/noslip-boundary density", error);
      density = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (density <= 0.0)
        error->all(FLERR, "Fix {}: density must be > 0, got {}", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else if (iarg >= 4 && word == "wall") {
      if (iarg + 7 > narg) utils::missing_cmd_args(FLERR, "fix rigid/noslip-boundary wall", error);
      Wall w;
      w.body = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (strcmp(arg[iarg + 2], "plane") != 0)
        error->all(FLERR, "Fix {}: wall {} must be followed by plane, got {}", STYLE, arg[iarg + 1],
                   arg[iarg + 2]);
      double len = 0.0;
      for (int d = 0; d < 3; d++) {
        w.normal[d] = utils::numeric(FLERR, arg[iarg + 3 + d], false, lmp);
        len += w.normal[d] * w.normal[d];
      }
      if (len == 0.0) error->all(FLERR, "Fix {}: wall {} has a zero normal", STYLE, w.body);
      for (double &n : w.normal) n /= std::sqrt(len);
      w.offset = utils::numeric(FLERR, arg[iarg + 6], false, lmp) / std::sqrt(len);
      walls.push_back(w);
      prescribe_motion(rigid_args, w.body);
      iarg += 7;
    } else if (iarg >= 4 && word == "fixed") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rigid/noslip-boundary fixed", error);
      const int body = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      fixed_bodies.push_back(body);
      prescribe_motion(rigid_args, body);
      iarg += 2;
    } else {
      rigid_args.emplace_back(word);
      iarg++;
    }
  }
  for (auto &s : rigid_args) rigid_argv.push_back(&s[0]);
}

/* ---------------------------------------------------------------------- */

FixRigidNoslipBoundary::FixRigidNoslipBoundary(LAMMPS *lmp, int narg, char **arg) :
    NoslipBoundaryArgs(lmp, narg, arg),
    FixRigid(lmp, (int) rigid_argv.size(), rigid_argv.data()), nmax_b(0), solid(nullptr),
    bdata(nullptr), checked(false), stage(nullptr), surface_index(-1)
{
  if (lmp->citeme) lmp->citeme->add(cite_noslip);
  if (shape == SHAPE_NONE && (int) walls.size() < nbody)
    error->all(FLERR, "Fix {}: give the shape of the suspended bodies (shape disk|sphere radius R)",
               STYLE);
  if (shape == SHAPE_DISK && domain->dimension != 2)
    error->all(FLERR, "Fix {}: shape disk needs dimension 2", STYLE);
  if (shape == SHAPE_SPHERE && domain->dimension != 3)
    error->all(FLERR, "Fix {}: shape sphere needs dimension 3", STYLE);
  for (const auto &w : walls)
    if (w.body < 1 || w.body > nbody)
      error->all(FLERR, "Fix {}: wall body {} is not between 1 and the number of bodies {}", STYLE,
                 w.body, nbody);
  for (int b : fixed_bodies)
    if (b < 1 || b > nbody)
      error->all(FLERR, "Fix {}: fixed body {} is not between 1 and the number of bodies {}", STYLE,
                 b, nbody);
  if (!radius_property.empty()) {
    int flag, cols;
    if (atom->find_custom(radius_property.c_str(), flag, cols) < 0 || flag != 1 || cols != 0)
      error->all(FLERR, "Fix {}: radius property d_{} is not a per-atom floating-point vector",
                 STYLE, radius_property);
  }
  if (!surface_property.empty()) {
    int flag, cols;
    surface_index = atom->find_custom(surface_property.c_str(), flag, cols);
    if (surface_index < 0 || flag != 1 || (cols != 6 && cols != 7))
      error->all(FLERR, "Fix {}: surface property d2_{} is not a per-atom floating-point array "
                 "with 6 or 7 columns (s - r, the normal, optionally the radius of curvature)",
                 STYLE, surface_property);
    surface_curvature = cols == 7;
  }
  comm_forward = 1 + B_NCOL;
  size_array_cols = 18;    // fix rigid's 15, then the angular velocity
  body_radius.assign(nbody, -1.0);
  is_wall.assign(nbody, 0);
  for (const auto &w : walls) is_wall[w.body - 1] = 1;
  wall_normal_body.assign(3 * nbody, 0.0);
  wall_offset_body.assign(3 * nbody, 0.0);
}

FixRigidNoslipBoundary::~FixRigidNoslipBoundary()
{
  memory->destroy(solid);
  memory->destroy(bdata);
}

int FixRigidNoslipBoundary::setmask()
{
  return FixRigid::setmask() | PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixRigidNoslipBoundary::init()
{
  if (!force->pair || !force->pair_match("^sdpd/quintic", 0))
    error->all(FLERR, "Fix {} needs pair style sdpd/quintic", STYLE);
  // Lees-Edwards shear: the ghost velocities of the body atoms must be shifted
  // by their image's velocity as the fluid's are (AtomVec does so for the deform group)
  if (domain->deform_vremap) {
    int outside = 0, outside_all = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && !(atom->mask[i] & domain->deform_groupbit)) outside = 1;
    MPI_Allreduce(&outside, &outside_all, 1, MPI_INT, MPI_MAX, world);
    if (outside_all)
      error->all(FLERR, "Fix {}: with fix deform remap v, the solids' atoms must be in the group "
                 "of fix deform", STYLE);
  }

  // fix rigid sums the body velocities from the atoms here; in shear they
  // are corrected in setup, once fix deform has set the box rates
  shear_correction_pending = (reinitflag || !setupflag) && !inpfile;
  FixRigid::init();    // bodies from the boundary particles (each run: reinit)
  full_solid_mass_and_inertia();
  set_wall_geometry();
  if (!checked) check_setup();
  checked = true;
}

std::vector<double> FixRigidNoslipBoundary::solid_densities() const
{
  if (density > 0.0) return std::vector<double>(nbody, density);
  // the pair's rho0 of the type of each body's particles: one pass over the atoms
  int dim;
  auto *rho0 = (double *) force->pair->extract("rho0", dim);
  std::vector<int> type_local(nbody, 0), type_body(nbody, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (body[i] >= 0) type_local[body[i]] = MAX(type_local[body[i]], atom->type[i]);
  MPI_Allreduce(type_local.data(), type_body.data(), nbody, MPI_INT, MPI_MAX, world);
  std::vector<double> rho(nbody, 0.0);
  for (int ib = 0; ib < nbody; ib++) {
    if (is_wall[ib]) continue;
    if (!rho0 || type_body[ib] < 1)
      error->all(FLERR, "Fix {}: cannot find rho0 of body {}", STYLE, ib + 1);
    rho[ib] = rho0[type_body[ib]];
  }
  return rho;
}

/* ----------------------------------------------------------------------
   replace the thin layer's mass and inertia with those of the full solid,
   keeping the body's velocity and angular velocity
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::full_solid_mass_and_inertia()
{
  // per-body radius: uniform, or the maximum of the per-atom property over the body
  if (!radius_property.empty()) {
    int flag, cols;
    const double *rad = atom->dvector[atom->find_custom(radius_property.c_str(), flag, cols)];
    std::vector<double> local(nbody, 0.0);
    for (int i = 0; i < atom->nlocal; i++)
      if (body[i] >= 0) local[body[i]] = MAX(local[body[i]], rad[i]);
    MPI_Allreduce(local.data(), body_radius.data(), nbody, MPI_DOUBLE, MPI_MAX, world);
  } else {
    for (int ib = 0; ib < nbody; ib++) body_radius[ib] = radius;
  }

  const std::vector<double> density_of = solid_densities();
  for (int ib = 0; ib < nbody; ib++) {
    // walls, and general shapes (mass and inertia from fix rigid: its atoms or infile)
    if (is_wall[ib] || shape == SHAPE_GENERAL) {
      // fix rigid sets omega only in its setup(), after our first pre_force
      body_radius[ib] = -1.0;
      if (shape == SHAPE_GENERAL && !is_wall[ib]) body_radius[ib] = 0.0;
      MathExtra::angmom_to_omega(angmom[ib], ex_space[ib], ey_space[ib], ez_space[ib],
                                 inertia[ib], omega[ib]);
      continue;
    }
    const double a = body_radius[ib];
    if (a <= 0.0) error->all(FLERR, "Fix {}: body {} has no radius > 0", STYLE, ib + 1);
    const double rho = density_of[ib];
    double mass, idiag[3];
    if (domain->dimension == 2) {
      // disk: M a^2/2 about the principal axis along z, M a^2/4 in the plane
      mass = rho * MY_PI * a * a;
      const double *axes[3] = {ex_space[ib], ey_space[ib], ez_space[ib]};
      int kz = 0;
      for (int k = 1; k < 3; k++)
        if (std::fabs(axes[k][2]) > std::fabs(axes[kz][2])) kz = k;
      for (int k = 0; k < 3; k++) idiag[k] = (k == kz ? 0.5 : 0.25) * mass * a * a;
    } else {
      mass = rho * 4.0 / 3.0 * MY_PI * a * a * a;
      idiag[0] = idiag[1] = idiag[2] = 0.4 * mass * a * a;
    }
    // angular velocity of the layer (fix rigid computed it from the atoms)
    double w[3];
    MathExtra::angmom_to_omega(angmom[ib], ex_space[ib], ey_space[ib], ez_space[ib], inertia[ib], w);
    masstotal[ib] = mass;
    for (int d = 0; d < 3; d++) inertia[ib][d] = idiag[d];
    MathExtra::omega_to_angmom(w, ex_space[ib], ey_space[ib], ez_space[ib], inertia[ib], angmom[ib]);
    omega[ib][0] = w[0];
    omega[ib][1] = w[1];
    omega[ib][2] = w[2];
  }
}

/* ----------------------------------------------------------------------
   wall planes in the body frame (normal and a surface point relative to xcm)
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::set_wall_geometry()
{
  for (const auto &w : walls) {
    const int ib = w.body - 1;
    const double *n = w.normal;
    const double dist = w.offset - MathExtra::dot3(n, xcm[ib]);
    const double off[3] = {dist * n[0], dist * n[1], dist * n[2]};
    MathExtra::transpose_matvec(ex_space[ib], ey_space[ib], ez_space[ib], n, &wall_normal_body[3 * ib]);
    MathExtra::transpose_matvec(ex_space[ib], ey_space[ib], ez_space[ib], off, &wall_offset_body[3 * ib]);
  }
}

// wall plane of body ib in the lab frame: unit normal n and a surface point xcm + off
void FixRigidNoslipBoundary::wall_plane(int ib, double n[3], double off[3]) const
{
  MathExtra::matvec(ex_space[ib], ey_space[ib], ez_space[ib], &wall_normal_body[3 * ib], n);
  MathExtra::matvec(ex_space[ib], ey_space[ib], ez_space[ib], &wall_offset_body[3 * ib], off);
}

/* ----------------------------------------------------------------------
   integration with an attached stage: fix rigid's half kick, the stage on
   the velocities (implicit lubrication), then fix rigid's drift and rotation.
   Without a stage this is fix rigid's step, operation for operation, but for
   the virial (tally_virial) and the velocities in Lees-Edwards shear.
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::initial_integrate(int vflag)
{
  for (int ib = 0; ib < nbody; ib++) {
    const double dtfm = dtf / masstotal[ib];
    for (int d = 0; d < 3; d++) {
      vcm[ib][d] += dtfm * fcm[ib][d] * fflag[ib][d];
      angmom[ib][d] += dtf * torque[ib][d] * tflag[ib][d];
    }
  }
  if (stage) stage->velocity_stage();
  for (int ib = 0; ib < nbody; ib++) {
    for (int d = 0; d < 3; d++) xcm[ib][d] += dtv * vcm[ib][d];
    MathExtra::angmom_to_omega(angmom[ib], ex_space[ib], ey_space[ib], ez_space[ib], inertia[ib],
                               omega[ib]);
    MathExtra::richardson(quat[ib], angmom[ib], omega[ib], inertia[ib], dtq);
    MathExtra::q_to_exyz(quat[ib], ex_space[ib], ey_space[ib], ez_space[ib]);
  }
  v_init(vflag);
  // fix rigid's constraint virial is replaced by this fix's (tally_virial)
  const int ev = evflag;
  evflag = 0;
  shift_atom_velocities(-1.0);
  set_xv();
  shift_atom_velocities(1.0);
  evflag = ev;
}

void FixRigidNoslipBoundary::compute_forces_and_torques()
{
  FixRigid::compute_forces_and_torques();
  if (stage) stage->body_forces();
}

void FixRigidNoslipBoundary::setup(int vflag)
{
  FixRigid::setup(vflag);    // sums the body forces itself, not through the function above
  shift_atom_velocities(1.0);    // set_v() set them in the centre's image
  if (stage) stage->body_forces();
  v_init(vflag);    // drops fix rigid's constraint virial of setup
  if (evflag) tally_virial();
}

/* ----------------------------------------------------------------------
   The virial of the solids, in place of fix rigid's constraint virial (which
   takes the layer atoms' m dv/dt, not the full solid's mass nor the forces an
   attached stage puts on the centres, at absolute positions): each body's
   internal stress, which carries the forces on its atoms to its centre,
   -sum_b (x_b - X) (x) f_b per atom (quasi-static: the solids' inertia is left
   out, O(Re)), and the stage's pair forces between centres (lubrication,
   repulsion; the same on every rank, so the global sum is tallied on rank 0;
   per atom half of a pair's to each body, spread evenly over its atoms).
   With the pair forces this is the suspension's stress, also across
   periodic boundaries.
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::tally_virial()
{
  double **x = atom->x, **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) {
    const int ib = body[i];
    if (ib < 0) continue;
    double unwrap[3], r[3];
    domain->unmap(x[i], xcmimage[i], unwrap);
    MathExtra::sub3(unwrap, xcm[ib], r);
    double vr[6] = {-r[0] * f[i][0], -r[1] * f[i][1], -r[2] * f[i][2],
                    -r[0] * f[i][1], -r[0] * f[i][2], -r[1] * f[i][2]};
    v_tally(1, &i, 1.0, vr);
  }
  if (!stage || !(vflag_global || vflag_atom)) return;
  stage_virial.assign(6 * nbody, 0.0);
  stage->add_body_virials(stage_virial.data());
  if (vflag_global && comm->me == 0)
    for (int ib = 0; ib < nbody; ib++)
      for (int k = 0; k < 6; k++) virial[k] += stage_virial[6 * ib + k];
  // per atom: a body's share spread evenly over its atoms
  if (vflag_atom)
    for (int i = 0; i < atom->nlocal; i++) {
      const int ib = body[i];
      if (ib < 0) continue;
      for (int k = 0; k < 6; k++) vatom[i][k] += stage_virial[6 * ib + k] / nrigid[ib];
    }
}

double FixRigidNoslipBoundary::compute_array(int i, int j)
{
  return j < 15 ? FixRigid::compute_array(i, j) : omega[i][j - 15];
}

double FixRigidNoslipBoundary::spin_z(int ib) const
{
  double w[3];
  MathExtra::angmom_to_omega(angmom[ib], ex_space[ib], ey_space[ib], ez_space[ib], inertia[ib], w);
  return w[2];
}

// I_zz = sum_k I_k (e_k . z)^2 over the principal axes e_k
double FixRigidNoslipBoundary::inertia_z(int ib) const
{
  const double *axes[3] = {ex_space[ib], ey_space[ib], ez_space[ib]};
  double izz = 0.0;
  for (int k = 0; k < 3; k++) izz += inertia[ib][k] * axes[k][2] * axes[k][2];
  return izz;
}

double FixRigidNoslipBoundary::wall_distance(int ib, const double *p, double n[3]) const
{
  double off[3];
  wall_plane(ib, n, off);
  double dist = 0.0;
  for (int d = 0; d < 3; d++) dist += (p[d] - xcm[ib][d] - off[d]) * n[d];
  return dist;
}

void FixRigidNoslipBoundary::check_search_reach(double reach, const char *kind, const char *style,
                                                const char *what) const
{
  const SDPD::PeriodicBox box = periodic_box();
  for (int d = 0; d < box.dim; d++)
    if (box.periodic[d] && reach >= 0.5 * box.width(d))
      error->all(FLERR, "{} {}: two radii plus {} ({}) exceed half the periodic box width {:.6g} in "
                 "dimension {} at step {}", kind, style, what, reach, box.width(d), d + 1, update->ntimestep);
}

SDPD::PeriodicBox FixRigidNoslipBoundary::periodic_box() const
{
  SDPD::PeriodicBox box;
  box.dim = domain->dimension;
  for (int d = 0; d < 3; d++) {
    box.lo[d] = domain->boxlo[d];
    box.len[d] = domain->prd[d];
    box.periodic[d] = domain->periodicity[d] != 0;
  }
  if (domain->triclinic) {
    box.tilt[0] = domain->yz;
    box.tilt[1] = domain->xz;
    box.tilt[2] = domain->xy;
  }
  return box;
}

/* ----------------------------------------------------------------------
   per-atom boundary data of owned atoms, then to the ghosts
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::setup_pre_force(int vflag)
{
  if (shear_correction_pending) correct_body_velocities();
  shear_correction_pending = false;
  if (surface_index >= 0) {
    frame_prev.resize(9 * nbody);
    for (int ib = 0; ib < nbody; ib++)
      for (int d = 0; d < 3; d++) {
        frame_prev[9 * ib + d] = ex_space[ib][d];
        frame_prev[9 * ib + 3 + d] = ey_space[ib][d];
        frame_prev[9 * ib + 6 + d] = ez_space[ib][d];
      }
  }
  pre_force(vflag);
}

void FixRigidNoslipBoundary::pre_force(int)
{
  if (atom->nmax > nmax_b) {
    nmax_b = atom->nmax;
    memory->destroy(solid);
    memory->destroy(bdata);
    memory->create(solid, nmax_b, "rigid/noslip-boundary:solid");
    memory->create(bdata, nmax_b, B_NCOL, "rigid/noslip-boundary:bdata");
  }
  if (surface_index >= 0) rotate_surface_data();
  fill_boundary_data();
  comm->forward_comm(this);
}

// general shapes: the per-atom surface vectors (lab frame) follow the rotation of
// their body since the last update, so the property always holds current values
// (and restart files and later runs see them)
void FixRigidNoslipBoundary::rotate_surface_data()
{
  double **surf = atom->darray[surface_index];
  for (int i = 0; i < atom->nlocal; i++) {
    const int ib = body[i];
    if (ib < 0 || is_wall[ib]) continue;
    const double *p = &frame_prev[9 * ib];
    for (int k = 0; k < 2; k++) {
      double *v = surf[i] + 3 * k, local[3];
      MathExtra::transpose_matvec(p, p + 3, p + 6, v, local);
      MathExtra::matvec(ex_space[ib], ey_space[ib], ez_space[ib], local, v);
    }
    double *n = surf[i] + 3;
    const double len = std::sqrt(MathExtra::lensq3(n));
    if (len > 0.0) MathExtra::scale3(1.0 / len, n);
  }
  for (int ib = 0; ib < nbody; ib++)
    for (int d = 0; d < 3; d++) {
      frame_prev[9 * ib + d] = ex_space[ib][d];
      frame_prev[9 * ib + 3 + d] = ey_space[ib][d];
      frame_prev[9 * ib + 6 + d] = ez_space[ib][d];
    }
}

void FixRigidNoslipBoundary::fill_boundary_data()
{
  const double *const *const x = atom->x;
  // wall planes in the lab frame, once per body
  std::vector<double> plane(6 * nbody, 0.0);
  for (int ib = 0; ib < nbody; ib++)
    if (is_wall[ib]) wall_plane(ib, &plane[6 * ib], &plane[6 * ib + 3]);

  for (int i = 0; i < atom->nlocal; i++) {
    const int ib = body[i];
    solid[i] = ib;
    if (ib < 0) continue;
    double *b = bdata[i];
    double unwrap[3];
    domain->unmap(x[i], xcmimage[i], unwrap);
    double dv[3];    // V in the image the atom sits in (Lees-Edwards shear; else 0)
    atom_image_velocity(i, dv);
    for (int d = 0; d < 3; d++) {
      b[B_CENTER + d] = xcm[ib][d] - unwrap[d];
      b[B_VEL + d] = vcm[ib][d] + dv[d];
      b[B_OMEGA + d] = omega[ib][d];
    }
    b[B_RADIUS] = body_radius[ib];
    for (int d = 0; d < 3; d++) b[B_CURVE + d] = b[B_CENTER + d];
    if (surface_index >= 0 && !is_wall[ib]) {
      // general shape: the osculating circle/sphere at the particle's nearest
      // surface point s where a radius of curvature is given, else the tangent
      // plane there (which puts fluid particles beside s too close to the
      // surface: the drag on a sphere of radius 4.7 dx is 10 % high, 3D)
      const double *sv = atom->darray[surface_index][i];
      const double rho = surface_curvature ? sv[6] : 0.0;
      b[B_RADIUS] = rho > 0.0 ? rho : -1.0;
      for (int d = 0; d < 3; d++) {
        b[B_NORMAL + d] = sv[3 + d];
        b[B_CURVE + d] = sv[d] - rho * sv[3 + d];
      }
      b[B_DEPTH] = MathExtra::dot3(sv, sv + 3);
    } else if (is_wall[ib]) {
      const double *n = &plane[6 * ib], *off = &plane[6 * ib + 3];
      // depth of the particle below the plane through xcm + off
      double depth = 0.0;
      for (int d = 0; d < 3; d++) {
        b[B_NORMAL + d] = n[d];
        depth += (b[B_CENTER + d] + off[d]) * n[d];
      }
      b[B_DEPTH] = depth;
    } else {
      b[B_NORMAL] = b[B_NORMAL + 1] = b[B_NORMAL + 2] = b[B_DEPTH] = 0.0;
    }
  }
}

// variable size per atom: the body index, then the record only for boundary
// particles (most ghosts are fluid); comm_forward is the maximum
int FixRigidNoslipBoundary::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  // a ghost across a periodic boundary in Lees-Edwards shear: V of its image,
  // as AtomVec shifts the ghost velocities
  double dv[3] = {0.0, 0.0, 0.0};
  if (pbc_flag && domain->deform_vremap) {
    const double *rate = domain->h_rate;
    dv[0] = pbc[0] * rate[0] + pbc[5] * rate[5] + pbc[4] * rate[4];
    dv[1] = pbc[1] * rate[1] + pbc[3] * rate[3];
    dv[2] = pbc[2] * rate[2];
  }
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    buf[m++] = solid[i];
    if (solid[i] < 0) continue;
    for (int c = 0; c < B_NCOL; c++) buf[m++] = bdata[i][c];
    for (int d = 0; d < 3; d++) buf[m - B_NCOL + B_VEL + d] += dv[d];
  }
  return m;
}

void FixRigidNoslipBoundary::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    solid[i] = (int) std::lround(buf[m++]);
    if (solid[i] >= 0)
      for (int c = 0; c < B_NCOL; c++) bdata[i][c] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   setup checks: overlapping solids, fluid inside a solid, thin boundary layer
------------------------------------------------------------------------- */

void FixRigidNoslipBoundary::check_setup()
{
  const double *const *const x = atom->x;
  const int nlocal = atom->nlocal;
  int dim;
  auto **cut = (double **) force->pair->extract("cut", dim);
  double cutmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) cutmax = MAX(cutmax, cut ? cut[i][j] : 0.0);

  const SDPD::PeriodicBox box = periodic_box();
  auto surface_distance = [&](int ib, const double *p) {
    double n[3];
    if (is_wall[ib]) return wall_distance(ib, p, n);
    double d[3] = {p[0] - xcm[ib][0], p[1] - xcm[ib][1], p[2] - xcm[ib][2]};
    box.minimum_image(d);
    return std::sqrt(MathExtra::lensq3(d)) - body_radius[ib];
  };

  // disks and spheres (general shapes are not checked), on a cell list of
  // their centres, and the walls
  std::vector<int> spheres, walls;
  for (int ib = 0; ib < nbody; ib++)
    if (is_wall[ib])
      walls.push_back(ib);
    else if (shape != SHAPE_GENERAL)
      spheres.push_back(ib);
  double radius_max = 0.0;
  for (int ib : spheres) radius_max = MAX(radius_max, body_radius[ib]);
  const SDPD::CentreGrid grid(box, spheres, xcm, radius_max);

  // overlapping solids
  auto overlap = [&](int a, int b, double gap) {
    error->all(FLERR, "Fix {}: solids {} and {} overlap (gap {:.6g})", STYLE,
               body2mol ? body2mol[a] : a + 1, body2mol ? body2mol[b] : b + 1, gap);
  };
  SDPD::for_each_near_pair(box, spheres, xcm, body_radius.data(), 0.0,
                           [&](int a, int b, const double *, double gap) { overlap(a, b, gap); });
  for (int a : spheres)
    for (int w : walls) {
      const double gap = surface_distance(w, xcm[a]) - body_radius[a];
      if (gap < 0.0) overlap(a, w, gap);
    }

  // boundary layer thickness and fluid particles inside solids
  std::vector<double> depth_max(nbody, 0.0), depth_min(nbody, 1e300), all_max(nbody), all_min(nbody);
  // fluid atoms inside solids: deeper than r_c/3 is an error (a wrong data file);
  // shallower is the surface penetration a sheared dense suspension can have
  // when a run continues from its state: a warning
  const double deep = cutmax / 3.0;
  tagint inside_local = 0;
  bigint shallow_local = 0;
  double shallow_depth_local = 0.0;
  double curvature_min_local = HUGE_VAL;    // smallest radius of curvature of general shapes
  for (int i = 0; i < nlocal; i++) {
    double unwrap[3];
    if (body[i] >= 0) {
      domain->unmap(x[i], xcmimage[i], unwrap);
      double depth = -surface_distance(body[i], unwrap);
      if (surface_index >= 0 && !is_wall[body[i]]) {
        const double *sv = atom->darray[surface_index][i];
        depth = MathExtra::dot3(sv, sv + 3);
        if (surface_curvature && sv[6] > 0.0) curvature_min_local = MIN(curvature_min_local, sv[6]);
      }
      depth_max[body[i]] = MAX(depth_max[body[i]], depth);
      depth_min[body[i]] = MIN(depth_min[body[i]], depth);
    } else {
      auto inside_by = [&](double dist) {
        if (-dist > deep) {
          inside_local = MAX(inside_local, atom->tag[i]);
        } else {
          shallow_local++;
          shallow_depth_local = MAX(shallow_depth_local, -dist);
        }
      };
      for (int w : walls) {
        const double dist = surface_distance(w, x[i]);
        if (dist < 0.0) inside_by(dist);
      }
      SDPD::for_each_solid_near_point(grid, box, spheres, xcm, body_radius.data(), x[i], 0.0,
                                      [&](int, double dist) { inside_by(dist); });
    }
  }
  tagint inside = 0;
  MPI_Allreduce(&inside_local, &inside, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (inside)
    error->all(FLERR, "Fix {}: fluid atom {} lies inside a solid by more than r_c/3 (remove fluid "
               "atoms inside the solids)", STYLE, inside);
  bigint shallow = 0;
  double shallow_depth = 0.0;
  MPI_Allreduce(&shallow_local, &shallow, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&shallow_depth_local, &shallow_depth, 1, MPI_DOUBLE, MPI_MAX, world);
  if (shallow && comm->me == 0)
    error->warning(FLERR, "Fix {}: {} fluid atoms lie inside solids, by at most {:.3g} (< r_c/3: "
                   "surface penetration, accepted)", STYLE, shallow, shallow_depth);
  double curvature_min = HUGE_VAL;
  MPI_Allreduce(&curvature_min_local, &curvature_min, 1, MPI_DOUBLE, MPI_MIN, world);
  if (curvature_min < cutmax && comm->me == 0)
    error->warning(FLERR, "Fix {}: the smallest radius of curvature of the surfaces, {:.6g}, is "
                   "below the cutoff {:.6g} (boundary layers cross, the no-slip surface is "
                   "ill-defined)", STYLE, curvature_min, cutmax);
  MPI_Allreduce(depth_max.data(), all_max.data(), nbody, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(depth_min.data(), all_min.data(), nbody, MPI_DOUBLE, MPI_MIN, world);
  for (int ib = 0; ib < nbody; ib++) {
    if (all_min[ib] < 0.0)
      error->all(FLERR, "Fix {}: a boundary particle of body {} lies outside its surface (by {:.6g})",
                 STYLE, ib + 1, -all_min[ib]);
    // the layer reaches half a spacing below its deepest particle
    const double thickness = all_max[ib] + all_min[ib];
    if (thickness < cutmax * (1.0 - 1e-6) && comm->me == 0)
      error->warning(FLERR, "Fix {}: boundary layer of body {} is {:.6g} thick, thinner than the "
                     "cutoff {:.6g}", STYLE, ib + 1, thickness, cutmax);
  }
}

/* ---------------------------------------------------------------------- */

void *FixRigidNoslipBoundary::extract(const char *name, int &dim)
{
  if (strcmp(name, "solid") == 0) {
    dim = 1;
    return (void *) solid;
  }
  if (strcmp(name, "boundary") == 0) {
    dim = 2;
    return (void *) bdata;
  }
  if (strcmp(name, "radius") == 0) {
    dim = 1;
    return (void *) body_radius.data();
  }
  return FixRigid::extract(name, dim);
}

double FixRigidNoslipBoundary::memory_usage()
{
  return FixRigid::memory_usage() + (double) nmax_b * (sizeof(int) + B_NCOL * sizeof(double)) +
      (double) stage_virial.capacity() * sizeof(double);
}
