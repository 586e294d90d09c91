/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS
   fix rigid/noslip-boundary: rigid solids (disks, spheres, plane walls) made
   of frozen boundary particles, with the data the sdpd/quintic pair style
   needs for an exact no-slip surface, and the mass and inertia of the full
   solid. Built on fix rigid (bodies, quaternions, integration, output).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rigid/noslip-boundary,FixRigidNoslipBoundary);
// clang-format on
#else

#ifndef LMP_FIX_RIGID_NOSLIP_BOUNDARY_H
#define LMP_FIX_RIGID_NOSLIP_BOUNDARY_H

#include "fix_rigid.h"
#include "sdpd_body_pairs.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Splits the fix arguments into ours and fix rigid's before FixRigid's
// constructor runs (a base class is constructed before the members).
struct NoslipBoundaryArgs {
  struct Wall {
    int body;            // 1-based body index, as fix rigid's force/torque keywords
    double normal[3];    // unit normal pointing out of the solid, into the fluid
    double offset;       // surface: normal . x = offset at setup
  };
  std::vector<std::string> rigid_args;    // what fix rigid parses
  std::vector<char *> rigid_argv;
  int shape = 0;                          // SHAPE_DISK, SHAPE_SPHERE or SHAPE_GENERAL
  double radius = 0.0;                    // uniform radius, or
  std::string radius_property;            // per-atom radius d_name
  std::string surface_property;           // general: per-atom d2_name[6], s - r_b and n (lab)
  double density = -1.0;                  // solid density; < 0: rho0 of the pair
  std::vector<Wall> walls;
  std::vector<int> fixed_bodies;          // bodies with prescribed V and Omega

  NoslipBoundaryArgs(class LAMMPS *, int narg, char **arg);
};

class FixRigidNoslipBoundary : private NoslipBoundaryArgs, public FixRigid {
 public:
  // A stage acting on the body velocities inside the step (fix lubricate/split):
  // velocity_stage() runs after the half kick and before the drift (positions
  // R^n, velocities V^n + F^n dt/M), body_forces() after the body forces are
  // summed at R^(n+1) (and in setup), to add forces to them.
  class BodyStage {
   public:
    virtual void velocity_stage() = 0;
    virtual void body_forces() = 0;
    // adds each body's share of the virial of the stage's pair forces between
    // bodies in the last step (6 per body: xx yy zz xy xz yz, r_x F_y for
    // xy), half of each pair's to each of its two bodies; the same on every rank
    virtual void add_body_virials(double *) const {}

   protected:
    ~BodyStage() = default;    // never deleted through this interface
  };
  void attach_stage(BodyStage *s) { stage = s; }
  const BodyStage *attached_stage() const { return stage; }

  // body data for the stage, identical on every rank (fix rigid replicates it)
  int body_count() const { return nbody; }
  double **body_center() { return xcm; }
  double **body_velocity() { return vcm; }
  double **body_force() { return fcm; }
  const double *body_mass() const { return masstotal; }
  double **body_force_flags() { return fflag; }
  double **body_torque() { return torque; }
  double **body_torque_flags() { return tflag; }
  // spin about z (2D, planar bodies): Omega_z from the angular momentum, the
  // moment of inertia about z, and Omega_z set (through the angular momentum)
  double spin_z(int ib) const;
  double inertia_z(int ib) const;
  void set_spin_z(int ib, double w) { angmom[ib][2] = inertia_z(ib) * w; }
  double radius_of(int ib) const { return body_radius[ib]; }
  const double *body_radii() const { return body_radius.data(); }
  bool is_plane_wall(int ib) const { return is_wall[ib] != 0; }
  bool is_general_shape() const { return shape == SHAPE_GENERAL; }
  void wall_plane(int ib, double n[3], double off[3]) const;
  // signed distance of point p from the surface of wall ib (> 0 in the fluid); n = its normal
  double wall_distance(int ib, const double *p, double n[3]) const;
  // the simulation box for the pair search between body centres (tilted if triclinic)
  SDPD::PeriodicBox periodic_box() const;
  // error (naming the command, e.g. "Fix" "lubricate/split") unless a pair
  // search of reach (two radii plus the range, named what) fits in the box's
  // minimum image: reach below half of every periodic face width (a box
  // tilting in Lees-Edwards shear narrows: check every search)
  void check_search_reach(double reach, const char *kind, const char *style, const char *what) const;
  // the velocity of the periodic image n (box vectors) of a point relative
  // to the point: in Lees-Edwards shear (fix deform remap v) the images move
  // with the box's rate of change; zero otherwise
  void image_velocity(const int n[3], double dv[3]) const;
  tagint body_id(int ib) const { return body2mol ? body2mol[ib] : ib + 1; }
  const int *atom_body() const { return body; }

  FixRigidNoslipBoundary(class LAMMPS *, int, char **);
  ~FixRigidNoslipBoundary() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void pre_neighbor() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double compute_array(int, int) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  enum { SHAPE_NONE, SHAPE_DISK, SHAPE_SPHERE, SHAPE_GENERAL };

 protected:
  std::vector<double> body_radius;          // per body; < 0 for walls
  std::vector<double> wall_normal_body;     // per body, 3: normal in the body frame
  std::vector<double> wall_offset_body;     // per body, 3: a surface point - xcm, body frame
  std::vector<int> is_wall;
  int nmax_b;
  int *solid;           // per atom (local + ghost): body index, -1 if none
  double **bdata;       // per atom: the record of sdpd_boundary.h (SDPD::B_NCOL columns)
  bool checked;
  BodyStage *stage;

  int surface_index;                        // custom array of the general-shape surface data
  bool surface_curvature = false;           // its 7th column: the radius of curvature at s
  std::vector<double> frame_prev;           // per body, 9: ex ey ez at the last surface update

  void compute_forces_and_torques() override;
  // Lees-Edwards shear (fix_rigid_noslip_boundary_shear.cpp): the velocity
  // of a body atom (and its record's V) is that of the image the atom sits in
  bool shear_images() const;
  void atom_image_velocity(int i, double dv[3]) const;    // of body atom i's image, relative to its centre
  void shift_atom_velocities(double sign);
  void correct_body_velocities();
  void tally_virial();
  std::vector<double> stage_virial;    // per body, 6: the stage's pair virial (tally_virial)
  bool shear_correction_pending = false;
  void rotate_surface_data();
  void full_solid_mass_and_inertia();
  void set_wall_geometry();
  void fill_boundary_data();
  void check_setup();
  std::vector<double> solid_densities() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
