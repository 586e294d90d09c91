/* ----------------------------------------------------------------------
   USER-SDPD package for LAMMPS

   fix lubricate/split (Bian and Ellero, Comput. Phys. Commun. 185, 53, 2014):
   below a gap s_c the analytic squeeze force, shifted by its value at s_c
   (the part SPH resolves), acts between solids and between solids and
   walls. It is integrated implicitly, pair by pair in sequence, over
   2^m sweeps of dt/2^m, m chosen each step by comparing with 2^(m-1)
   sweeps; within a sweep (sub-step) the coupled pair equations are solved
   by repeated passes until every pair's relative velocity is converged on
   the scale of its gap. With tangential yes (2D) each pair also resists
   sliding and pumping below sc_tangential (sdpd_lubrication.h), and the
   disks' spin takes part in the sweeps. A DLVO-type repulsion enters the
   body forces (velocity Verlet).

   fix rigid replicates all body data on every rank, so every rank does the
   same work on the same numbers and holds identical body velocities; no
   communication is needed. Pairs are found with a cell list of the body
   centres (linear in the number of solids).
------------------------------------------------------------------------- */

#include "fix_lubricate_split.h"

#include "sdpd_body_pairs.h"
#include "sdpd_lubrication.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "platform.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using SDPD::SOLID_DOF;
using SDPD::SqueezeResistance;
using SDPD::TangentialResistance;

namespace {
const char cite_split[] =
    "fix lubricate/split command (Bian and Ellero, Comput. Phys. Commun. 2014)\n\n"
    "@Article{Bian2014,\n"
    " author = {X. Bian and M. Ellero},\n"
    " title = {A splitting integration scheme for the {SPH} simulation of concentrated"
    " particle suspensions},\n"
    " journal = {Comput.\\ Phys.\\ Commun.}, year = 2014, volume = 185, pages = {53--62}\n}\n\n";
const char *const STYLE = "lubricate/split";
enum { NVECTOR = 10 };
// default sc_tangential / s_c: SPH alone already lags the 2D sliding force
// above s_c (0.87 of it at 0.3 a, dx 0.2), so a shift at s_c counts the part
// it still gains below s_c twice; 0.8 s_c holds slide2d's force within 4 %
// from r_c/4 to 0.05 a at dx 0.2 and 0.5 % at 0.1 a at dx 0.1
constexpr double TANGENTIAL_SC_FRACTION = 0.8;

int exponent_of(LAMMPS *lmp, const char *word, const char *what)
{
  const int n = utils::inumeric(FLERR, word, false, lmp);
  int m = 0;
  while ((1 << m) < n && m < 30) m++;
  if (n < 1 || (1 << m) != n)
    lmp->error->all(FLERR, "Fix {}: {} sweep count must be a power of 2, got {}", STYLE, what, word);
  return m;
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group lubricate/split rigid-ID keyword value ...
------------------------------------------------------------------------- */

FixLubricateSplit::FixLubricateSplit(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rigid(nullptr), dim(domain->dimension), sc(-1.0), eta(-1.0), f0(0.0),
    rep_length(-1.0), rep_cut_factor(5.0), tol(1e-3), exp_first(1), exp_max(12),
    explicit_substeps(0), gap_tol(1e-6), pass_max(1000), kick_first(false), tangential(false),
    sc_tangential(-1.0), eta_used(0.0), sc_used(0.0), sct_used(0.0), tau_inv(0.0), rep_cut(0.0),
    radius_max(0.0), sweep_exp(1), steps(0), sweeps_total(0), steps_at_max(0), last_sweeps(0),
    n_lubricated(0), n_repelling(0), last_residual(0.0),
    min_gap(0.0), stage_time(0.0), warned_max(false), substeps_total(0), passes_total(0),
    substeps_at_pass_max(0), warned_passes(false)
{
  if (lmp->citeme) lmp->citeme->add(cite_split);
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix lubricate/split", error);
  rigid_id = arg[3];

  int iarg = 4;
  auto need = [&](int n, const char *kw) {
    if (iarg + n > narg) utils::missing_cmd_args(FLERR, std::string("fix lubricate/split ") + kw, error);
  };
  // the value of a keyword that takes one number > 0
  auto positive_value = [&](const char *kw) {
    need(2, kw);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (value <= 0.0) error->all(FLERR, "Fix {}: {} must be > 0, got {}", STYLE, kw, arg[iarg + 1]);
    iarg += 2;
    return value;
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "sc") {
      sc = positive_value("sc");
    } else if (kw == "eta") {
      eta = positive_value("eta");
    } else if (kw == "repulsion") {
      need(3, "repulsion");
      f0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (f0 < 0.0) error->all(FLERR, "Fix {}: repulsion F0 must be >= 0, got {}", STYLE, arg[iarg + 1]);
      if (strcmp(arg[iarg + 2], "auto") != 0) {
        rep_length = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (rep_length <= 0.0)
          error->all(FLERR, "Fix {}: repulsion length 1/tau must be > 0, got {}", STYLE, arg[iarg + 2]);
      }
      iarg += 3;
    } else if (kw == "rep_cut") {
      rep_cut_factor = positive_value("rep_cut");
    } else if (kw == "tol") {
      need(2, "tol");
      tol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tol < 0.0 || tol >= 1.0)
        error->all(FLERR, "Fix {}: tol must be >= 0 and < 1, got {}", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "sweeps") {
      need(3, "sweeps");
      exp_first = exponent_of(lmp, arg[iarg + 1], "initial");
      exp_max = exponent_of(lmp, arg[iarg + 2], "maximum");
      if (exp_max < exp_first)
        error->all(FLERR, "Fix {}: maximum sweep count {} is below the initial one {}", STYLE,
                   arg[iarg + 2], arg[iarg + 1]);
      iarg += 3;
    } else if (kw == "gap_tol") {
      gap_tol = positive_value("gap_tol");
    } else if (kw == "passes") {
      need(2, "passes");
      pass_max = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (pass_max < 1) error->all(FLERR, "Fix {}: passes must be >= 1, got {}", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "kick") {
      need(2, "kick");
      if (strcmp(arg[iarg + 1], "spread") == 0)
        kick_first = false;
      else if (strcmp(arg[iarg + 1], "first") == 0)
        kick_first = true;
      else
        error->all(FLERR, "Fix {}: kick must be spread or first, got {}", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "tangential") {
      need(2, "tangential");
      tangential = utils::logical(FLERR, arg[iarg + 1], false, lmp) == 1;
      if (tangential && dim != 2)
        error->all(FLERR, "Fix {}: tangential yes is for 2D disks (in 3D the shear resistance diverges "
                   "only logarithmically and SPH carries it)", STYLE);
      iarg += 2;
    } else if (kw == "sc_tangential") {
      sc_tangential = positive_value("sc_tangential");
    } else if (kw == "explicit") {
      need(2, "explicit");
      explicit_substeps = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (explicit_substeps < 1)
        error->all(FLERR, "Fix {}: explicit sub-step count must be >= 1, got {}", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix {}: unknown keyword {}", STYLE, kw);
    }
  }
  // the adaptive search compares 2^m with 2^(m-1) sweeps
  if (tol > 0.0) {
    exp_first = MAX(exp_first, 1);
    exp_max = MAX(exp_max, exp_first);
  }
  sweep_exp = exp_first;

  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  dynamic_group_allow = 0;
}

FixLubricateSplit::~FixLubricateSplit()
{
  // detach from the rigid fix if it still exists
  auto *fix = modify ? modify->get_fix_by_id(rigid_id) : nullptr;
  auto *r = dynamic_cast<FixRigidNoslipBoundary *>(fix);
  if (r && r->attached_stage() == this) r->attach_stage(nullptr);
}

int FixLubricateSplit::setmask()
{
  return 0;    // called by the rigid fix inside its integration
}

/* ---------------------------------------------------------------------- */

void FixLubricateSplit::init()
{
  auto *fix = modify->get_fix_by_id(rigid_id);
  if (!fix) error->all(FLERR, "Fix {}: rigid fix ID {} does not exist", STYLE, rigid_id);
  rigid = dynamic_cast<FixRigidNoslipBoundary *>(fix);
  if (!rigid)
    error->all(FLERR, "Fix {}: fix {} is {}, not rigid/noslip-boundary", STYLE, rigid_id, fix->style);
  if (rigid->is_general_shape())
    error->all(FLERR, "Fix {}: needs disks or spheres (fix {} has shape general)", STYLE, rigid_id);
  if (rigid->attached_stage() && rigid->attached_stage() != this)
    error->all(FLERR, "Fix {}: fix {} already has a lubrication fix", STYLE, rigid_id);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix {} does not support run_style respa", STYLE);
  rigid->attach_stage(this);

  // viscosity and cutoff of the pair style
  int pdim;
  double rc = 0.0;
  auto **cut = force->pair ? (double **) force->pair->extract("cut", pdim) : nullptr;
  if (cut)
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++) rc = MAX(rc, cut[i][j]);
  if (eta < 0.0) {
    auto *visc = force->pair ? (double *) force->pair->extract("viscosity", pdim) : nullptr;
    if (!visc) error->all(FLERR, "Fix {}: no viscosity: use pair style sdpd/quintic or keyword eta", STYLE);
    eta_used = *visc;
  } else {
    eta_used = eta;
  }
  sc_used = sc > 0.0 ? sc : 0.5 * rc;
  if (sc_used <= 0.0) error->all(FLERR, "Fix {}: no pair cutoff to take s_c from: give sc", STYLE);
  if (rc > 0.0 && sc_used > rc)
    error->all(FLERR, "Fix {}: sc {} is beyond the pair cutoff {}", STYLE, sc_used, rc);
  if (sc_tangential > 0.0 && !tangential)
    error->all(FLERR, "Fix {}: sc_tangential {} needs tangential yes", STYLE, sc_tangential);
  sct_used = sc_tangential > 0.0 ? sc_tangential : TANGENTIAL_SC_FRACTION * sc_used;
  if (rc > 0.0 && sct_used > rc)
    error->all(FLERR, "Fix {}: sc_tangential {} is beyond the pair cutoff {}", STYLE, sct_used, rc);

  // bodies: which take part, inverse masses, radii
  const int nbody = rigid->body_count();
  std::vector<int> local(nbody, 0);
  const int *body = rigid->atom_body();
  for (int i = 0; i < atom->nlocal; i++)
    if (body[i] >= 0 && (atom->mask[i] & groupbit)) local[body[i]] = 1;
  active.assign(nbody, 0);
  MPI_Allreduce(local.data(), active.data(), nbody, MPI_INT, MPI_MAX, world);

  inv_mass.assign(SOLID_DOF * nbody, 0.0);
  double **fflag = rigid->body_force_flags();
  double **tflag = rigid->body_torque_flags();
  const double *mass = rigid->body_mass();
  double radius_min = 1e300;
  radius_max = 0.0;
  for (int ib = 0; ib < nbody; ib++) {
    for (int d = 0; d < 3; d++) inv_mass[SOLID_DOF * ib + d] = fflag[ib][d] / mass[ib];
    // the spin entry is the surface speed a Omega_z: its inverse mass is a^2/I_z
    const double a = rigid->radius_of(ib);
    if (tangential && !rigid->is_plane_wall(ib) && a > 0.0)
      inv_mass[SOLID_DOF * ib + 3] = tflag[ib][2] * a * a / rigid->inertia_z(ib);
    if (active[ib] && !rigid->is_plane_wall(ib)) {
      radius_min = MIN(radius_min, rigid->radius_of(ib));
      radius_max = MAX(radius_max, rigid->radius_of(ib));
    }
  }
  if (radius_max == 0.0) radius_min = 0.0;
  tau_inv = rep_length > 0.0 ? rep_length : 0.01 * radius_min;
  rep_cut = (f0 > 0.0 && tau_inv > 0.0) ? rep_cut_factor * tau_inv : 0.0;

  // pairs are found by minimum image: the range must stay below half the box
  search_reach = 2.0 * radius_max + MAX(lubrication_range(), rep_cut);
  rigid->check_search_reach(search_reach, "Fix", STYLE, "the interaction range");

  v_start.assign(SOLID_DOF * nbody, 0.0);
  v_fine = v_coarse = v_trial = step_kick = v_start;
  j_fine = j_coarse = j_trial = v_start;
  prescribed_force.assign(SOLID_DOF * nbody, 0.0);
  // kept over runs: the setup of the next run reports the last step's virial
  if (lub_virial.size() != 6 * static_cast<size_t>(nbody)) {
    lub_virial.assign(6 * nbody, 0.0);
    rep_virial.assign(6 * nbody, 0.0);
  }
  steps = sweeps_total = steps_at_max = 0;
  substeps_total = passes_total = substeps_at_pass_max = 0;
  stage_time = 0.0;
  warned_max = warned_passes = false;
}

/* ----------------------------------------------------------------------
   pairs of active solids (and solid-wall pairs) with gap below the search
   range max(lubrication range, repulsion range), at the current body
   positions, in an order that depends only on the body data (identical on
   every rank)
------------------------------------------------------------------------- */

void FixLubricateSplit::find_pairs()
{
  const double range = MAX(lubrication_range(), rep_cut);
  pairs.clear();
  min_gap = range;
  const int nbody = rigid->body_count();
  double **x = rigid->body_center();

  rigid->check_search_reach(search_reach, "Fix", STYLE, "the interaction range");
  const SDPD::PeriodicBox box = rigid->periodic_box();
  auto add_pair = [&](int a, int b, const double e[3], double gap) {
    if (gap <= 0.0)
      error->all(FLERR, "Fix {}: solids {} and {} overlap (gap {:.6g}) at step {}", STYLE,
                 rigid->body_id(a), rigid->body_id(b), gap, update->ntimestep);
    min_gap = MIN(min_gap, gap);
    const bool wall = rigid->is_plane_wall(b);
    const double dist = rigid->radius_of(a) + gap + (wall ? 0.0 : rigid->radius_of(b));
    NearPair p{a, b, {e[0], e[1], e[2]}, gap, {0.0, 0.0, 0.0}, {dist * e[0], dist * e[1], dist * e[2]}};
    if (!wall) {
      // the velocity of the image of b that the pair search took
      double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      int image[3];
      box.minimum_image(del, image);
      rigid->image_velocity(image, p.dv);
    }
    pairs.push_back(p);
  };

  // solid-wall
  std::vector<int> spheres, walls;
  for (int ib = 0; ib < nbody; ib++)
    if (active[ib]) (rigid->is_plane_wall(ib) ? walls : spheres).push_back(ib);
  for (int a : spheres)
    for (int w : walls) {
      double n[3];
      const double gap = rigid->wall_distance(w, x[a], n) - rigid->radius_of(a);
      if (gap < range) add_pair(a, w, n, gap);
    }

  // solid-solid: cell list of the centres (sdpd_body_pairs.h)
  SDPD::for_each_near_pair(box, spheres, x, rigid->body_radii(), range,
                           [&](int a, int b, const double *e, double gap) { add_pair(a, b, e, gap); });
  search_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   the lubrication stage on the body velocities (after the half kick)
------------------------------------------------------------------------- */

namespace {
// adds the wall time of its scope to a counter
struct ScopedTimer {
  double &total;
  const double start;
  explicit ScopedTimer(double &t) : total(t), start(platform::walltime()) {}
  ~ScopedTimer() { total += platform::walltime() - start; }
};
}    // namespace

void FixLubricateSplit::velocity_stage()
{
  ScopedTimer timer(stage_time);
  steps++;
  std::fill(prescribed_force.begin(), prescribed_force.end(), 0.0);
  std::fill(lub_virial.begin(), lub_virial.end(), 0.0);
  // the positions are those of the last body_forces() (end of the previous
  // step, or setup): reuse its pairs
  if (search_step != update->ntimestep - 1) find_pairs();
  collect_modes();
  last_sweeps = 0;
  last_residual = 0.0;
  if (modes.empty()) return;

  load_velocities();
  spread_kick();

  if (explicit_substeps > 0) {
    solve_explicit(explicit_substeps, v_fine, j_fine);
    last_sweeps = explicit_substeps;
  } else if (tol == 0.0) {
    solve_implicit(1 << sweep_exp, v_fine, j_fine);
    last_sweeps = 1 << sweep_exp;
  } else {
    adaptive_solve();
  }
  sweeps_total += last_sweeps;

  store_velocities();
  const double dt = update->dt;
  for (size_t k = 0; k < prescribed_force.size(); k++) prescribed_force[k] = j_fine[k] / dt;
  // each mode's force on a, lambda ja / dt, at the lever from b to a
  const size_t tail = prescribed_force.size();
  for (size_t k = 0; k < modes.size(); k++) {
    const SDPD::PairMode &m = modes[k].mode;
    const double *r = pairs[modes[k].pair].lever, lambda = j_fine[tail + k] / dt;
    add_virial(m.a, m.b, r, lambda * m.ja[0], lambda * m.ja[1], lambda * m.ja[2], lub_virial);
  }
}

// half of r (x) F to each of bodies a and b in v (6 per body: xx yy zz xy xz
// yz, LAMMPS's order; xy = r_x F_y), as a pair style splits a pair's virial
void FixLubricateSplit::add_virial(int a, int b, const double r[3], double fx, double fy, double fz,
                                   std::vector<double> &v)
{
  const double half[6] = {0.5 * r[0] * fx, 0.5 * r[1] * fy, 0.5 * r[2] * fz,
                          0.5 * r[0] * fy, 0.5 * r[0] * fz, 0.5 * r[1] * fz};
  for (int k = 0; k < 6; k++) {
    v[6 * a + k] += half[k];
    v[6 * b + k] += half[k];
  }
}

void FixLubricateSplit::add_body_virials(double *v) const
{
  for (size_t k = 0; k < lub_virial.size(); k++) v[k] += lub_virial[k] + rep_virial[k];
}

double FixLubricateSplit::lubrication_range() const
{
  return tangential ? MAX(sc_used, sct_used) : sc_used;
}

// the pairs with gap below the lubrication range (counted in n_lubricated):
// the squeeze of each below s_c, and with tangential yes its sliding and
// pumping modes (TangentialResistance) below sc_tangential, each shifted by
// its value at its cutoff
void FixLubricateSplit::collect_modes()
{
  modes.clear();
  n_lubricated = 0;
  const double dt = update->dt;
  for (size_t ip = 0; ip < pairs.size(); ip++) {
    const NearPair &p = pairs[ip];
    if (p.gap >= lubrication_range()) continue;
    n_lubricated++;
    const double allowed = gap_tol * p.gap / dt;
    const bool wall = rigid->is_plane_wall(p.b);
    const double ra = rigid->radius_of(p.a), rb = wall ? -1.0 : rigid->radius_of(p.b);
    auto add_mode = [&](SDPD::PairMode m, double c) {
      SDPD::set_image_velocity(m, p.dv);
      modes.push_back(ModeTerm{m, c, allowed, ip});
    };
    if (p.gap < sc_used)
      add_mode(SDPD::squeeze_mode(p.a, p.b, p.e),
               SqueezeResistance::correction(dim, eta_used, ra, rb, p.gap, sc_used));
    if (!tangential || p.gap >= sct_used) continue;
    add_mode(SDPD::sliding_mode(p.a, p.b, p.e, wall),
             TangentialResistance::sliding_correction(eta_used, ra, rb, p.gap, sct_used));
    add_mode(SDPD::pumping_mode(p.a, p.b, p.e, ra, rb),
             TangentialResistance::pumping_correction(eta_used, ra, rb, p.gap, sct_used));
  }
}

// body velocities (and with tangential yes the disks' surface spin speed
// a Omega_z) into v_start, and back from v_fine
void FixLubricateSplit::load_velocities()
{
  double **v = rigid->body_velocity();
  for (int ib = 0; ib < rigid->body_count(); ib++) {
    double *x = &v_start[SOLID_DOF * ib];
    for (int d = 0; d < 3; d++) x[d] = v[ib][d];
    const double a = rigid->radius_of(ib);
    x[3] = (tangential && !rigid->is_plane_wall(ib) && a > 0.0) ? a * rigid->spin_z(ib) : 0.0;
  }
}

void FixLubricateSplit::store_velocities()
{
  double **v = rigid->body_velocity();
  for (int ib = 0; ib < rigid->body_count(); ib++) {
    const int k = SOLID_DOF * ib;
    for (int d = 0; d < 3; d++) v[ib][d] = v_fine[k + d];
    // the solved spin, absolute as V (v_start lacks the kick spread_kick took
    // out); fix rigid integrates the angular momentum and takes Omega from it
    if (inv_mass[k + 3] > 0.0) rigid->set_spin_z(ib, v_fine[k + 3] / rigid->radius_of(ib));
  }
}

// 2^m against 2^(m-1) sweeps; coarser while that stays below tol, finer until
// it does (or the maximum); keep the finer of the last compared pair
void FixLubricateSplit::adaptive_solve()
{
  int m = MAX(sweep_exp, 1);
  solve_implicit(1 << m, v_fine, j_fine);
  solve_implicit(1 << (m - 1), v_coarse, j_coarse);
  double e = relative_change(v_fine, v_coarse);
  if (e < tol) {
    while (m > 1) {
      solve_implicit(1 << (m - 2), v_trial, j_trial);
      const double e2 = relative_change(v_coarse, v_trial);
      if (e2 >= tol) break;
      std::swap(v_fine, v_coarse);
      std::swap(j_fine, j_coarse);
      std::swap(v_coarse, v_trial);
      std::swap(j_coarse, j_trial);
      e = e2;
      m--;
    }
  } else {
    while (e >= tol && m < exp_max) {
      m++;
      std::swap(v_coarse, v_fine);
      std::swap(j_coarse, j_fine);
      solve_implicit(1 << m, v_fine, j_fine);
      e = relative_change(v_fine, v_coarse);
    }
    if (e >= tol) {
      steps_at_max++;
      if (!warned_max && comm->me == 0)
        error->warning(FLERR, "Fix {}: {} sweeps did not reach tol {} at step {} (change {:.3g}); "
                       "further such steps are counted in the fix output", STYLE, 1 << m, tol,
                       update->ntimestep, e);
      warned_max = true;
    }
  }
  sweep_exp = m;
  last_sweeps = 1 << m;
  last_residual = e;
}

void FixLubricateSplit::accumulate_prescribed(const SDPD::PairMode &m, double impulse,
                                              std::vector<double> &j) const
{
  const int a = SOLID_DOF * m.a, b = SOLID_DOF * m.b;
  for (int d = 0; d < SOLID_DOF; d++) {
    if (inv_mass[a + d] == 0.0) j[a + d] += impulse * m.ja[d];
    if (inv_mass[b + d] == 0.0) j[b + d] += impulse * m.jb[d];
  }
}

// The velocities reach the stage with the kick dt F/M of this step's body
// forces (F^SPH, repulsion) already in (fix rigid's half kicks). With kick
// spread it is taken out again and given back in equal parts, one per
// sub-step, so N sub-steps integrate M dV/dt = F - C V and a pair near contact
// approaches at the quasi-static F/C(s) for any N. Given all before the sweeps
// (the published order, kick first), N sub-steps damp it N times, and such a
// pair approaches at only F/C times C dt/mu/((1 + C dt/(N mu))^N - 1): muted by
// orders of magnitude for N >= 2, so the repulsion could not move it either.
void FixLubricateSplit::spread_kick()
{
  if (kick_first) return;
  double **fcm = rigid->body_force();
  double **torque = rigid->body_torque();
  const double dt = update->dt;
  for (int ib = 0; ib < rigid->body_count(); ib++) {
    const int k = SOLID_DOF * ib;
    for (int d = 0; d < 3; d++) step_kick[k + d] = dt * fcm[ib][d] * inv_mass[k + d];
    // the spin entry a Omega_z: generalized force T_z/a
    const double a = rigid->radius_of(ib);
    step_kick[k + 3] = inv_mass[k + 3] > 0.0 ? dt * torque[ib][2] / a * inv_mass[k + 3] : 0.0;
    for (int d = 0; d < SOLID_DOF; d++) v_start[k + d] -= step_kick[k + d];
  }
}

// the kick of one of nsub sub-steps (null with kick first)
const double *FixLubricateSplit::kick_of(int nsub)
{
  if (kick_first) return nullptr;
  kick_part.resize(step_kick.size());
  for (size_t k = 0; k < step_kick.size(); k++) kick_part[k] = step_kick[k] / nsub;
  return kick_part.data();
}

// nsweep sweeps (sub-steps) of dt/nsweep. In each, the pairs' implicit
// equations are coupled through shared solids and are solved by repeated
// Gauss-Seidel passes (SDPD::solve_coupled_substep) until no pair would move by
// more than gap_tol of its gap over the step. One pass is the published scheme,
// but what it leaves of a pair's equation is of the order of the momentum the
// later pairs move, which for a pair near contact is far more than its gap
// allows: in dense clusters such pairs closed at ~1e-3 of their gap per step,
// whatever the repulsion, until two solids touched.
void FixLubricateSplit::solve_implicit(int nsweep, std::vector<double> &v, std::vector<double> &j)
{
  v = v_start;
  const int n = (int) modes.size();
  const size_t tail = prescribed_force.size();
  j.assign(tail + n, 0.0);
  const double dts = update->dt / nsweep;
  coupled.resize(n);
  held.resize(n);
  for (int k = 0; k < n; k++) coupled[k] = SDPD::CoupledPair{modes[k].mode, modes[k].c * dts, modes[k].allowed};
  for (int s = 0; s < nsweep; s++) {
    const int passes =
        SDPD::solve_coupled_substep(coupled.data(), n, v.data(), inv_mass.data(), kick_of(nsweep),
                                    rigid->body_count(), held.data(), pass_max);
    for (int k = 0; k < n; k++) {
      accumulate_prescribed(modes[k].mode, held[k], j);
      j[tail + k] += held[k];
    }
    substeps_total++;
    passes_total += std::abs(passes);
    if (passes < 0 && pass_max > 1) {
      substeps_at_pass_max++;
      if (!warned_passes && comm->me == 0)
        error->warning(FLERR, "Fix {}: {} passes did not reach gap_tol {} at step {}; further such "
                       "sub-steps are counted in the fix output", STYLE, pass_max, gap_tol,
                       update->ntimestep);
      warned_passes = true;
    }
  }
}

// forward Euler sub-steps: all pair impulses from the same velocities
void FixLubricateSplit::solve_explicit(int nsub, std::vector<double> &v, std::vector<double> &j)
{
  v = v_start;
  const size_t tail = prescribed_force.size();
  j.assign(tail + modes.size(), 0.0);
  explicit_impulse.resize(modes.size());
  const double dts = update->dt / nsub;
  const double *kick = kick_of(nsub);
  for (int s = 0; s < nsub; s++) {
    if (kick)
      for (size_t k = 0; k < v.size(); k++) v[k] += kick[k];
    for (size_t k = 0; k < modes.size(); k++) {
      const auto &m = modes[k].mode;
      explicit_impulse[k] = SDPD::explicit_mode(m, modes[k].c * dts, &v[SOLID_DOF * m.a], &v[SOLID_DOF * m.b]);
    }
    for (size_t k = 0; k < modes.size(); k++) {
      const auto &m = modes[k].mode;
      const int a = SOLID_DOF * m.a, b = SOLID_DOF * m.b;
      SDPD::apply_mode_impulse(m, explicit_impulse[k], &v[a], &inv_mass[a], &v[b], &inv_mass[b]);
      accumulate_prescribed(m, explicit_impulse[k], j);
      j[tail + k] += explicit_impulse[k];
    }
  }
}

// ||fine - coarse|| / ||fine|| over the velocities of all free bodies
double FixLubricateSplit::relative_change(const std::vector<double> &fine,
                                          const std::vector<double> &coarse) const
{
  double diff = 0.0, norm = 0.0;
  for (size_t k = 0; k < fine.size(); k++) {
    if (inv_mass[k] == 0.0) continue;
    diff += (fine[k] - coarse[k]) * (fine[k] - coarse[k]);
    norm += fine[k] * fine[k];
  }
  if (diff == 0.0) return 0.0;
  return norm > 0.0 ? std::sqrt(diff / norm) : 1e300;
}

/* ----------------------------------------------------------------------
   repulsion at the current positions into the body forces; the lubrication
   impulse of the step on prescribed bodies (walls) as a force, for output
------------------------------------------------------------------------- */

void FixLubricateSplit::body_forces()
{
  ScopedTimer timer(stage_time);
  find_pairs();
  double **fcm = rigid->body_force();
  n_repelling = 0;
  std::fill(rep_virial.begin(), rep_virial.end(), 0.0);
  if (f0 > 0.0) {
    const double tau = 1.0 / tau_inv;
    for (const auto &p : pairs) {
      if (p.gap > rep_cut) continue;
      n_repelling++;
      const double f = SDPD::repulsion(f0, tau, p.gap);
      for (int d = 0; d < 3; d++) {
        fcm[p.a][d] += f * p.e[d];
        fcm[p.b][d] -= f * p.e[d];
      }
      add_virial(p.a, p.b, p.lever, f * p.e[0], f * p.e[1], f * p.e[2], rep_virial);
    }
  }
  // the spin entry's generalized force is T_z/a
  double **torque = rigid->body_torque();
  for (int ib = 0; ib < rigid->body_count(); ib++) {
    for (int d = 0; d < 3; d++) fcm[ib][d] += prescribed_force[SOLID_DOF * ib + d];
    if (!rigid->is_plane_wall(ib)) torque[ib][2] += prescribed_force[SOLID_DOF * ib + 3] * rigid->radius_of(ib);
  }
}

/* ---------------------------------------------------------------------- */

double FixLubricateSplit::compute_vector(int i)
{
  switch (i) {
    case 0:
      return steps ? (double) sweeps_total / steps : 0.0;
    case 1:
      return last_sweeps;
    case 2:
      return last_residual;
    case 3:
      return n_lubricated;
    case 4:
      return n_repelling;
    case 5:
      return min_gap;
    case 6:
      return (double) steps_at_max;
    case 7:
      return stage_time;
    case 8:
      return substeps_total ? (double) passes_total / substeps_total : 0.0;
    default:
      return (double) substeps_at_pass_max;
  }
}

// the current sweep exponent, so a restarted run takes the same sweeps
void FixLubricateSplit::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[1] = {(double) sweep_exp};
  int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 1, fp);
}

void FixLubricateSplit::restart(char *buf)
{
  const auto *list = (double *) buf;
  sweep_exp = MAX(0, MIN(exp_max, (int) list[0]));
}

double FixLubricateSplit::memory_usage()
{
  return (double) (pairs.capacity() * sizeof(NearPair)) +
      (double) (modes.capacity() * sizeof(ModeTerm)) +
      (double) (10 * v_start.size() + explicit_impulse.capacity() + held.capacity() + lub_virial.size() +
                rep_virial.size()) * sizeof(double);
}
