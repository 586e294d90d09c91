/* ----------------------------------------------------------------------
   USER-SDPD package for LAMMPS

   compute hydrocluster (Bian, Litvinov, Ellero, Wagner, J. Non-Newtonian
   Fluid Mech. 213, 39, 2014): two solids belong to the same cluster when
   their surface gap is below a threshold (default 0.05 times their mean
   radius), transitively, periodic images included. fix rigid replicates the
   body data on every rank, so every rank finds the same clusters (union-find
   over the pairs of a cell list, linear in the number of solids).
------------------------------------------------------------------------- */

#include "compute_hydrocluster.h"

#include "fix_rigid_noslip_boundary.h"
#include "sdpd_body_pairs.h"
#include "sdpd_structure_factor.h"

#include "atom.h"
#include "citeme.h"
#include "domain.h"
#include "error.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>

#include <fftw3.h>

using namespace LAMMPS_NS;

namespace {
const char cite_hydrocluster[] =
    "compute hydrocluster command (Bian et al., J. Non-Newtonian Fluid Mech. 2014)\n\n"
    "@Article{Bian2014b,\n"
    " author = {X. Bian and S. Litvinov and M. Ellero and N. J. Wagner},\n"
    " title = {Hydrodynamic shear thickening of particulate suspension under confinement},\n"
    " journal = {J.\\ Non-Newtonian Fluid Mech.}, year = 2014, volume = 213, pages = {39--49}\n}\n\n";
const char *const STYLE = "hydrocluster";
enum { NVECTOR = 6 };
}    // namespace

/* ----------------------------------------------------------------------
   compute ID group hydrocluster rigid-ID [gap f | distance d] [wallgap g] [sq M]
------------------------------------------------------------------------- */

ComputeHydrocluster::ComputeHydrocluster(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), rigid(nullptr), gap_factor(0.05), gap_absolute(0.0), wall_factor(0.0),
    last_step(-1),
    nmax_atom(0), cluster_atom(nullptr), sq_grid(0), sq_plan(nullptr), sq_in(nullptr),
    sq_out(nullptr), sq_rows(0)
{
  if (lmp->citeme) lmp->citeme->add(cite_hydrocluster);
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute hydrocluster", error);
  rigid_id = arg[3];
  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string kw = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute hydrocluster " + kw, error);
    if (kw == "gap") {
      gap_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gap_factor <= 0.0)
        error->all(FLERR, "Compute {}: gap must be > 0, got {}", STYLE, arg[iarg + 1]);
      gap_absolute = 0.0;
    } else if (kw == "wallgap") {
      wall_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (wall_factor <= 0.0)
        error->all(FLERR, "Compute {}: wallgap must be > 0, got {}", STYLE, arg[iarg + 1]);
    } else if (kw == "sq") {
      sq_grid = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (sq_grid < 4 || sq_grid % 2)
        error->all(FLERR, "Compute {}: sq grid must be even and >= 4, got {}", STYLE, arg[iarg + 1]);
    } else if (kw == "distance") {
      gap_absolute = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gap_absolute <= 0.0)
        error->all(FLERR, "Compute {}: distance must be > 0, got {}", STYLE, arg[iarg + 1]);
    } else {
      error->all(FLERR, "Compute {}: unknown keyword {}", STYLE, kw);
    }
  }

  find_members();    // the solids, so the array size is known to thermo and fix ave/time

  vector_flag = 1;
  size_vector = NVECTOR;
  extvector = 0;
  array_flag = 1;
  size_array_rows = (int) solids.size();
  size_array_cols = 2;
  if (sq_grid) {
    // the half spectrum of the real transform: (kx, ky, kz, S) per wave vector
    const int dim = domain->dimension;
    sq_rows = sq_grid * (dim == 3 ? sq_grid : 1) * (sq_grid / 2 + 1);
    size_array_rows = sq_rows;
    size_array_cols = 4;
    const size_t nreal = (size_t) sq_grid * sq_grid * (dim == 3 ? sq_grid : 1);
    sq_in = fftw_alloc_real(nreal);
    sq_out = fftw_alloc_complex(sq_rows);
    if (dim == 2)
      sq_plan = fftw_plan_dft_r2c_2d(sq_grid, sq_grid, sq_in, (fftw_complex *) sq_out, FFTW_ESTIMATE);
    else
      sq_plan = fftw_plan_dft_r2c_3d(sq_grid, sq_grid, sq_grid, sq_in, (fftw_complex *) sq_out,
                                     FFTW_ESTIMATE);
  }
  extarray = 0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  memory->create(vector, NVECTOR, "hydrocluster:vector");
  memory->create(array, MAX(1, size_array_rows), size_array_cols, "hydrocluster:array");
}

ComputeHydrocluster::~ComputeHydrocluster()
{
  memory->destroy(vector);
  memory->destroy(array);
  memory->destroy(cluster_atom);
  if (sq_plan) fftw_destroy_plan((fftw_plan) sq_plan);
  if (sq_in) fftw_free(sq_in);
  if (sq_out) fftw_free(sq_out);
}

void ComputeHydrocluster::find_members()
{
  auto *fix = modify->get_fix_by_id(rigid_id);
  if (!fix) error->all(FLERR, "Compute {}: rigid fix ID {} does not exist", STYLE, rigid_id);
  rigid = dynamic_cast<FixRigidNoslipBoundary *>(fix);
  if (!rigid)
    error->all(FLERR, "Compute {}: fix {} is {}, not rigid/noslip-boundary", STYLE, rigid_id,
               fix->style);
  if (rigid->is_general_shape())
    error->all(FLERR, "Compute {}: needs disks or spheres (fix {} has shape general)", STYLE, rigid_id);

  // solids and walls with atoms in the group
  const int nbody = rigid->body_count();
  const int *body = rigid->atom_body();
  std::vector<int> local(nbody, 0), member(nbody, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (body[i] >= 0 && (atom->mask[i] & groupbit)) local[body[i]] = 1;
  MPI_Allreduce(local.data(), member.data(), nbody, MPI_INT, MPI_MAX, world);
  const size_t nsolid_before = solids.size();
  const bool first = label.empty();
  solids.clear();
  walls.clear();
  for (int ib = 0; ib < nbody; ib++) {
    if (!member[ib]) continue;
    (rigid->is_plane_wall(ib) ? walls : solids).push_back(ib);
  }
  if (!first && solids.size() != nsolid_before)
    error->all(FLERR, "Compute {}: the number of solids changed from {} to {}", STYLE,
               nsolid_before, solids.size());
  label.assign(nbody, 0);
  distribution.assign(solids.size() + 1, 0.0);
}

void ComputeHydrocluster::init()
{
  find_members();
  double rmax = 0.0;
  for (int ib : solids) rmax = MAX(rmax, rigid->radius_of(ib));
  search_reach = 2.0 * rmax + (gap_absolute > 0.0 ? gap_absolute : gap_factor * rmax);
  rigid->check_search_reach(search_reach, "Compute", STYLE, "the threshold");
  last_step = -1;
}

double ComputeHydrocluster::threshold(int a, int b) const
{
  if (b < 0 && wall_factor > 0.0) return wall_factor * rigid->radius_of(a);
  if (gap_absolute > 0.0) return gap_absolute;
  const double rb = b >= 0 ? rigid->radius_of(b) : rigid->radius_of(a);
  return gap_factor * 0.5 * (rigid->radius_of(a) + rb);
}

/* ----------------------------------------------------------------------
   clusters of the current body positions (once per step)
------------------------------------------------------------------------- */

void ComputeHydrocluster::cluster()
{
  if (last_step == update->ntimestep) return;
  last_step = update->ntimestep;
  const int nsolid = (int) solids.size();
  double **x = rigid->body_center();
  const double *radius = rigid->body_radii();

  std::vector<int> index(rigid->body_count(), -1);    // body -> position in solids
  for (int k = 0; k < nsolid; k++) index[solids[k]] = k;

  double rmax = 0.0;
  for (int ib : solids) rmax = MAX(rmax, radius[ib]);
  SDPD::WrappingSets sets(nsolid);
  const double range = gap_absolute > 0.0 ? gap_absolute : gap_factor * rmax;
  rigid->check_search_reach(search_reach, "Compute", STYLE, "the threshold");
  const SDPD::PeriodicBox box = rigid->periodic_box();
  SDPD::for_each_near_pair(box, solids, x, radius, range,
                           [&](int a, int b, const double *e, double gap) {
                             if (gap >= threshold(a, b)) return;
                             const double dist = radius[a] + radius[b] + gap;
                             const double d[3] = {dist * e[0], dist * e[1], dist * e[2]};
                             sets.unite(index[a], index[b], d, box);
                           });

  // wall contacts: a bit per wall index (up to 32 walls) on each cluster root
  std::vector<unsigned> touches(nsolid, 0u);
  for (size_t kw = 0; kw < walls.size() && kw < 32; kw++) {
    double n[3];
    for (int k = 0; k < nsolid; k++) {
      const int a = solids[k];
      const double gap = rigid->wall_distance(walls[kw], x[a], n) - radius[a];
      if (gap < threshold(a, -1)) touches[sets.find(k)] |= 1u << kw;
    }
  }

  // labels: the smallest body ID of each cluster; sizes and statistics
  std::vector<tagint> smallest(nsolid, 0);
  for (int k = 0; k < nsolid; k++) {
    const int root = sets.find(k);
    const tagint id = rigid->body_id(solids[k]);
    if (smallest[root] == 0 || id < smallest[root]) smallest[root] = id;
  }
  std::fill(distribution.begin(), distribution.end(), 0.0);
  std::fill(label.begin(), label.end(), 0);
  int nclusters = 0, largest = 0, nroots = 0, in_clusters = 0;
  double sum_sq = 0.0;
  bool spanning = false;
  for (int k = 0; k < nsolid; k++) {
    const int root = sets.find(k);
    label[solids[k]] = (int) smallest[root];
    if (root != k) continue;
    const int size = sets.size(root);
    nroots++;
    distribution[size] += size;
    sum_sq += (double) size * size;
    largest = MAX(largest, size);
    if (size >= 2) {
      nclusters++;
      in_clusters += size;
    }
    // touching two different walls; without walls, joined to its own image
    // along y (wrapping around the periodic box across the shear gradient)
    if (walls.empty() ? (sets.wraps(root) & 2u) != 0 : (touches[root] & (touches[root] - 1u)) != 0)
      spanning = true;
  }
  for (auto &p : distribution) p /= MAX(nsolid, 1);

  vector[0] = nclusters;
  vector[1] = largest;
  vector[2] = nroots ? (double) nsolid / nroots : 0.0;
  vector[3] = nsolid ? sum_sq / nsolid : 0.0;
  vector[4] = spanning ? 1.0 : 0.0;
  vector[5] = nsolid ? (double) in_clusters / nsolid : 0.0;
  if (sq_grid) {
    structure_factor();
  } else {
    for (int n = 1; n <= nsolid; n++) {
      array[n - 1][0] = n;
      array[n - 1][1] = distribution[n];
    }
  }
}

/* ----------------------------------------------------------------------
   S(k) of the solid centres on the FFT grid of the box (every dimension
   treated as periodic): cloud-in-cell deposit, FFTW, window divided out
------------------------------------------------------------------------- */

void ComputeHydrocluster::structure_factor()
{
  const int dim = domain->dimension, m = sq_grid;
  double **x = rigid->body_center();
  // the grid spans the box along its edges: deposit fractional coordinates
  // (a tilted box's wave vectors are its reciprocal lattice vectors)
  const SDPD::PeriodicBox box = rigid->periodic_box();
  std::vector<double> fraction(3 * solids.size());
  std::vector<const double *> points;
  for (size_t k = 0; k < solids.size(); k++) {
    box.fraction(x[solids[k]], &fraction[3 * k]);
    points.push_back(&fraction[3 * k]);
  }
  const double unit_lo[3] = {0.0, 0.0, 0.0}, unit_len[3] = {1.0, 1.0, 1.0};
  std::vector<double> grid;
  // the plain grid, then the interlaced one (shifted by half a cell)
  SDPD::cic_deposit(dim, m, unit_lo, unit_len, 0.0, points, grid);
  std::copy(grid.begin(), grid.end(), sq_in);
  fftw_execute((fftw_plan) sq_plan);
  const auto *out = (const fftw_complex *) sq_out;
  std::vector<double> plain(2 * (size_t) sq_rows);
  for (int r = 0; r < sq_rows; r++) {
    plain[2 * r] = out[r][0];
    plain[2 * r + 1] = out[r][1];
  }
  SDPD::cic_deposit(dim, m, unit_lo, unit_len, 0.5, points, grid);
  std::copy(grid.begin(), grid.end(), sq_in);
  fftw_execute((fftw_plan) sq_plan);
  const int nz = m / 2 + 1, ny = dim == 3 ? m : 1;
  const double npoints = MAX(1.0, (double) points.size());
  int row = 0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < ny; j++)
      for (int k = 0; k < nz; k++, row++) {
        // row-major r2c output: the last dimension is halved
        const int nk[3] = {SDPD::wave_number(i, m), dim == 3 ? SDPD::wave_number(j, m) : k,
                           dim == 3 ? k : 0};
        double phase = 0.0, kvec[3];
        box.wave_vector(nk, kvec);
        for (int d = 0; d < 3; d++) {
          array[row][d] = kvec[d];
          phase += MathConst::MY_PI * nk[d] / m;    // k.h/2 along each edge
        }
        const double c = std::cos(phase), s = std::sin(phase);
        const double re = 0.5 * (plain[2 * row] + out[row][0] * c - out[row][1] * s);
        const double im = 0.5 * (plain[2 * row + 1] + out[row][0] * s + out[row][1] * c);
        array[row][3] = (re * re + im * im) / npoints / SDPD::cic_window_sq(dim, nk, m);
      }
}

void ComputeHydrocluster::compute_vector()
{
  invoked_vector = update->ntimestep;
  cluster();
}

void ComputeHydrocluster::compute_array()
{
  invoked_array = update->ntimestep;
  cluster();
}

void ComputeHydrocluster::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  cluster();
  if (atom->nmax > nmax_atom) {
    nmax_atom = atom->nmax;
    memory->destroy(cluster_atom);
    memory->create(cluster_atom, nmax_atom, "hydrocluster:cluster_atom");
    vector_atom = cluster_atom;
  }
  const int *body = rigid->atom_body();
  for (int i = 0; i < atom->nlocal; i++)
    cluster_atom[i] = (body[i] >= 0 && (atom->mask[i] & groupbit)) ? label[body[i]] : 0.0;
}

double ComputeHydrocluster::memory_usage()
{
  return (double) nmax_atom * sizeof(double) +
      (double) (label.size() * sizeof(int) + 3 * distribution.size() * sizeof(double));
}
