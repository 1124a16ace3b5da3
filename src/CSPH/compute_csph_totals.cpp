/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// compute ID group csph/totals
// vector: [1] mass [2-4] momentum [5] kinetic [6] internal [7] total energy

#include "compute_csph_totals.h"

#include "atom.h"
#include "error.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeCSPHTotals::ComputeCSPHTotals(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), ie(-1)
{
  if (narg != 3) error->all(FLERR, "Illegal compute csph/totals command: no arguments");
  vector_flag = 1;
  size_vector = 7;
  extvector = 1;
  vector = new double[7];
}

ComputeCSPHTotals::~ComputeCSPHTotals()
{
  delete[] vector;
}

void ComputeCSPHTotals::init()
{
  int flag, cols;
  ie = atom->find_custom("csph_e", flag, cols);
  if (ie < 0) error->all(FLERR, "Compute csph/totals requires fix csph");
}

void ComputeCSPHTotals::compute_vector()
{
  invoked_vector = update->ntimestep;
  double local[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double **v = atom->v;
  const double *e = atom->dvector[ie];
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double ke = 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    local[0] += m;
    local[1] += m * v[i][0];
    local[2] += m * v[i][1];
    local[3] += m * v[i][2];
    local[4] += ke;
    local[5] += m * e[i];
  }
  local[6] = local[4] + local[5];
  MPI_Allreduce(local, vector, 7, MPI_DOUBLE, MPI_SUM, world);
}
