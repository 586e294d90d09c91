/* -*- c++ -*- ----------------------------------------------------------
   USER-SDPD package for LAMMPS
   fix lubricate/split: lubrication correction and short-range repulsion
   between the solids (and walls) of a fix rigid/noslip-boundary, the
   lubrication integrated implicitly pair by pair with an adaptive number of
   sweeps (Bian and Ellero, Comput. Phys. Commun. 185, 53, 2014).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(lubricate/split,FixLubricateSplit);
// clang-format on
#else

#ifndef LMP_FIX_LUBRICATE_SPLIT_H
#define LMP_FIX_LUBRICATE_SPLIT_H

#include "fix_rigid_noslip_boundary.h"
#include "sdpd_lubrication.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixLubricateSplit : public Fix, public FixRigidNoslipBoundary::BodyStage {
 public:
  FixLubricateSplit(class LAMMPS *, int, char **);
  ~FixLubricateSplit() override;
  int setmask() override;
  void init() override;
  void velocity_stage() override;
  void body_forces() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 private:
  // a pair of solids near contact: b may be a wall; e points from b to a
  struct NearPair {
    int a, b;
    double e[3];
    double gap;
    double c;    // lubrication correction coefficient C(gap) - C(s_c)
  };

  std::string rigid_id;
  FixRigidNoslipBoundary *rigid;
  int dim;

  // settings
  double sc;                 // lubrication cutoff gap s_c (< 0: r_c/2 of the pair)
  double eta;                // viscosity (< 0: the pair's)
  double f0;                 // repulsion strength (0: no repulsion)
  double rep_length;         // 1/tau (< 0: 0.01 times the smallest radius)
  double rep_cut_factor;     // repulsion acts for gap <= rep_cut_factor/tau
  double tol;                // eps of the adaptive sweep count (0: fixed count)
  int exp_first, exp_max;    // initial and maximum sweep counts as powers of 2
  int explicit_substeps;     // > 0: explicit sub-stepping instead of sweeps
  double gap_tol;            // passes of a sweep converge to this fraction of each gap per step
  int pass_max;              // at most this many passes per sweep
  bool kick_first;           // the step's body-force kick before the sweeps (else one part per sweep)

  // values in use, from the settings or the pair style (init())
  double eta_used, sc_used, tau_inv;

  // per body, refreshed in init()
  std::vector<int> active;            // body takes part (has atoms in the fix group)
  std::vector<double> inv_mass;       // 3 per body: fflag/M (0: prescribed motion)
  double rep_cut;                     // repulsion range in gap
  double radius_max;

  int sweep_exp;    // current m: 2^m sweeps
  std::vector<NearPair> pairs;         // within the search range (last find_pairs)
  std::vector<NearPair> lubricated;    // gap < s_c, with their coefficients
  bigint search_step = -1;             // step of the last find_pairs
  std::vector<double> v_start, v_fine, v_coarse, v_trial;     // 3 per body
  std::vector<double> j_fine, j_coarse, j_trial;              // impulses on prescribed bodies
  std::vector<double> prescribed_force;                       // lubrication on prescribed bodies
  std::vector<double> explicit_impulse;
  std::vector<double> step_kick, kick_part;    // 3 per body: dt F/M of the step, and a sweep's part
  std::vector<SDPD::CoupledPair> coupled;    // the lubricated pairs as the sub-step solver takes them
  std::vector<double> held;                  // per lubricated pair: its impulse in the sub-step

  // output
  bigint steps, sweeps_total, steps_at_max;
  int last_sweeps, n_lubricated, n_repelling;
  double last_residual, min_gap;
  double stage_time;    // wall time in this fix during the run
  bool warned_max;
  bigint substeps_total, passes_total, substeps_at_pass_max;
  bool warned_passes;

  void find_pairs();
  void solve_implicit(int nsweep, std::vector<double> &v, std::vector<double> &j);
  void spread_kick();
  const double *kick_of(int nsub);
  void solve_explicit(int nsub, std::vector<double> &v, std::vector<double> &j);
  void accumulate_prescribed(const NearPair &p, double impulse, std::vector<double> &j) const;
  double relative_change(const std::vector<double> &fine, const std::vector<double> &coarse) const;
  void adaptive_solve();
};

}    // namespace LAMMPS_NS

#endif
#endif
