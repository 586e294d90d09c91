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
  void add_body_virials(double *) const override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 private:
  // a pair of solids near contact: b may be a wall; e points from b to a
  // (b's nearest image), whose velocity is V_b + dv (Lees-Edwards shear);
  // lever runs from b (its image's centre, or the wall plane) to a's centre
  struct NearPair {
    int a, b;
    double e[3];
    double gap;
    double dv[3];
    double lever[3];
  };

  // one resisted mode of a lubricated pair (the squeeze, and in 2D with
  // tangential yes the sliding and pumping modes) and its coefficient
  struct ModeTerm {
    SDPD::PairMode mode;
    double c;
    double allowed;    // converged change of its velocity over a step (gap_tol gap/dt)
    size_t pair;       // its index in pairs (whose lever gives the virial)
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
  bool tangential;           // 2D: also correct the sliding and pumping modes (with the disks' spin)
  double sc_tangential;      // their cutoff gap (< 0: TANGENTIAL_SC_FRACTION of s_c)

  // values in use, from the settings or the pair style (init())
  double eta_used, sc_used, sct_used, tau_inv;
  double lubrication_range() const;    // the largest gap any mode is corrected at

  // per body, refreshed in init()
  std::vector<int> active;            // body takes part (has atoms in the fix group)
  // SOLID_DOF per body (V, a Omega_z; sdpd_lubrication.h): fflag/M, and
  // a^2/I_z for a free disk's spin with tangential yes (0: prescribed or unused)
  std::vector<double> inv_mass;
  double rep_cut;                     // repulsion range in gap
  double radius_max;
  double search_reach = 0.0;          // two radii plus the larger range: below half the box width

  int sweep_exp;    // current m: 2^m sweeps
  std::vector<NearPair> pairs;         // within the search range (last find_pairs)
  std::vector<ModeTerm> modes;         // the resisted modes of the pairs with gap < s_c
  bigint search_step = -1;             // step of the last find_pairs
  // SOLID_DOF per body: generalized velocities, the generalized impulses on
  // prescribed entries (j_*; then one entry per mode: its impulse over the
  // step), and the lubrication force (and torque/a) on them
  std::vector<double> v_start, v_fine, v_coarse, v_trial;
  std::vector<double> j_fine, j_coarse, j_trial;
  std::vector<double> prescribed_force;
  std::vector<double> explicit_impulse;
  std::vector<double> step_kick, kick_part;    // SOLID_DOF per body: dt F/M of the step, and a sweep's part
  std::vector<SDPD::CoupledPair> coupled;    // the modes as the sub-step solver takes them
  std::vector<double> held;                  // per mode: its impulse in the sub-step
  // per body, 6 each (xx yy zz xy xz yz): its half of the virial of its
  // pairs' lubrication impulses (/dt) in the last step, and of their repulsion
  std::vector<double> lub_virial, rep_virial;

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
  void collect_modes();
  void load_velocities();
  void store_velocities();
  void accumulate_prescribed(const SDPD::PairMode &m, double impulse, std::vector<double> &j) const;
  double relative_change(const std::vector<double> &fine, const std::vector<double> &coarse) const;
  void adaptive_solve();
  static void add_virial(int a, int b, const double r[3], double fx, double fy, double fz, std::vector<double> &v);
};

}    // namespace LAMMPS_NS

#endif
#endif
