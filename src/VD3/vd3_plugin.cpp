/* ----------------------------------------------------------------------
   CSPH & VD3 -- LAMMPS plugins for Godunov SPH and Voronoi dynamic decomposition
   Copyright (2025) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License version 2 (GPL-2.0).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "vd3.h"

using namespace LAMMPS_NS;

static Command *vd3_creator(LAMMPS *lmp)
{
  return new VD3Command(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "command";
  plugin.name = "vd3";
  plugin.info = "install the Voronoi dynamic domain decomposition";
  plugin.author = "CSPH & VD3 contributors";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &vd3_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}
