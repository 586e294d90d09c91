/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS
   compute hydrocluster: clusters of solids (of a fix rigid/noslip-boundary)
   whose surface gaps are below a threshold, periodic images included:
   statistics, the size distribution p(N), wall-to-wall spanning, and a
   cluster ID for every atom of a solid.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(hydrocluster,ComputeHydrocluster);
// clang-format on
#else

#ifndef LMP_COMPUTE_HYDROCLUSTER_H
#define LMP_COMPUTE_HYDROCLUSTER_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeHydrocluster : public Compute {
 public:
  ComputeHydrocluster(class LAMMPS *, int, char **);
  ~ComputeHydrocluster() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  std::string rigid_id;
  class FixRigidNoslipBoundary *rigid;
  double gap_factor;       // threshold = gap_factor (a_i + a_j)/2, or
  double gap_absolute;     // > 0: this threshold for every pair
  double wall_factor;      // > 0: a solid touches a wall below wall_factor a_i
  bigint last_step;        // step of the last clustering

  std::vector<int> solids, walls;       // body indices taking part
  std::vector<int> label;               // per body: cluster ID (smallest body ID), 0 if none
  std::vector<double> distribution;     // p(N) for N = 1 .. nsolid
  int nmax_atom;
  double *cluster_atom;

  // structure factor (keyword sq): the global array is S(k) instead of p(N)
  int sq_grid;             // grid points per dimension, 0: off
  void *sq_plan;           // fftw_plan
  double *sq_in;           // real grid
  void *sq_out;            // fftw_complex half spectrum
  int sq_rows;
  void structure_factor();

  void find_members();
  double search_reach = 0.0;    // two radii plus the threshold: below half the box width
  void cluster();
  double threshold(int a, int b) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
