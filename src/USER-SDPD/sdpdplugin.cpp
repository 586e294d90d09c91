/* ----------------------------------------------------------------------
   USER-SDPD package for LAMMPS: plugin entry point, so that a LAMMPS built
   with the PLUGIN package can use the styles with "plugin load sdpdplugin.so".
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_hydrocluster.h"
#include "fix_lubricate_split.h"
#include "fix_rigid_noslip_boundary.h"
#include "pair_sdpd_quintic.h"

using namespace LAMMPS_NS;

static Pair *sdpd_quintic_creator(LAMMPS *lmp)
{
  return new PairSDPDQuintic(lmp);
}

static Fix *noslip_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRigidNoslipBoundary(lmp, argc, argv);
}

static Fix *lubricate_split_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixLubricateSplit(lmp, argc, argv);
}

static Compute *hydrocluster_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeHydrocluster(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.handle = handle;
  plugin.author = "USER-SDPD developers";

  plugin.style = "pair";
  plugin.name = "sdpd/quintic";
  plugin.info = "USER-SDPD smoothed dissipative particle dynamics, quintic kernel";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sdpd_quintic_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "rigid/noslip-boundary";
  plugin.info = "USER-SDPD rigid solids with an exact no-slip surface";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &noslip_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "lubricate/split";
  plugin.info = "USER-SDPD implicit pairwise lubrication and repulsion between solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &lubricate_split_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "hydrocluster";
  plugin.info = "USER-SDPD hydrocluster statistics of the solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &hydrocluster_creator;
  (*register_plugin)(&plugin, lmp);
}
