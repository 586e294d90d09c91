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
  int shape = 0;                          // SHAPE_DISK or SHAPE_SPHERE
  double radius = 0.0;                    // uniform radius, or
  std::string radius_property;            // per-atom radius d_name
  double density = -1.0;                  // solid density; < 0: rho0 of the pair
  std::vector<Wall> walls;
  std::vector<int> fixed_bodies;          // bodies with prescribed V and Omega

  NoslipBoundaryArgs(class LAMMPS *, int narg, char **arg);
};

class FixRigidNoslipBoundary : private NoslipBoundaryArgs, public FixRigid {
 public:
  FixRigidNoslipBoundary(class LAMMPS *, int, char **);
  ~FixRigidNoslipBoundary() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  enum { SHAPE_NONE, SHAPE_DISK, SHAPE_SPHERE };

 protected:
  std::vector<double> body_radius;          // per body; < 0 for walls
  std::vector<double> wall_normal_body;     // per body, 3: normal in the body frame
  std::vector<double> wall_offset_body;     // per body, 3: a surface point - xcm, body frame
  std::vector<int> is_wall;
  int nmax_b;
  int *solid;           // per atom (local + ghost): body index, -1 if none
  double **bdata;       // per atom: the record of sdpd_boundary.h (SDPD::B_NCOL columns)
  bool checked;

  void full_solid_mass_and_inertia();
  void set_wall_geometry();
  void wall_plane(int ib, double n[3], double off[3]) const;
  void fill_boundary_data();
  void check_setup();
  double solid_density(int ibody) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
