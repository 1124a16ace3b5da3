/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "vd3.h"

#include "atom.h"
#include "comm_brick.h"
#include "comm_tiled.h"
#include "comm_vd3.h"
#include "domain.h"
#include "error.h"
#include "irregular.h"
#include "nbin.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "npair.h"
#include "random_park.h"
#include "text_file_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void VD3Command::command(int narg, char **arg)
{
  if (!domain->box_exist) error->all(FLERR, "The vd3 command comes before the simulation box");
  if (narg >= 1 && strcmp(arg[0], "off") == 0) {
    uninstall(narg, arg);
    return;
  }
  if (narg >= 1 && strcmp(arg[0], "stats") == 0) {
    if (narg > 1) error->all(FLERR, 1, "vd3 stats takes no arguments");
    stats();
    return;
  }
  if (atom->natoms == 0)
    error->all(FLERR, "The vd3 command needs atoms: use it after read_data or create_atoms");
  if (domain->triclinic)
    error->all(FLERR, "The vd3 decomposition does not support triclinic boxes");

  const int nprocs = comm->nprocs;
  const int dim = domain->dimension;
  std::vector<double> frac(3 * nprocs, 0.5);
  auto *vd3 = dynamic_cast<CommVD3 *>(comm);
  int slab = -1;
  int images = vd3 ? vd3->images : 1;
  int chamfer = vd3 ? vd3->chamfer : 1;
  int zoneatoms = vd3 ? vd3->zoneatoms : 0;
  int relaymin = vd3 ? vd3->relaymin : 128;

  enum { CENTRES, LATTICE, RANDOM, FILE } init = CENTRES;
  int nlat[3] = {1, 1, 1}, seed = 0;
  std::string file;

  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "init") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 init", error);
      if (strcmp(arg[iarg + 1], "centres") == 0 || strcmp(arg[iarg + 1], "centers") == 0) {
        init = CENTRES;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "lattice") == 0) {
        if (iarg + 5 > narg) utils::missing_cmd_args(FLERR, "vd3 init lattice", error);
        init = LATTICE;
        for (int k = 0; k < 3; k++) nlat[k] = utils::inumeric(FLERR, arg[iarg + 2 + k], false, lmp);
        if (dim == 2 && nlat[2] != 1)
          error->all(FLERR, iarg + 4, "vd3 init lattice needs Nz = 1 in 2d");
        if (nlat[0] < 1 || nlat[1] < 1 || nlat[2] < 1 || nlat[0] * nlat[1] * nlat[2] != nprocs)
          error->all(FLERR, iarg + 2, "vd3 init lattice {}x{}x{} does not match {} MPI ranks",
                     nlat[0], nlat[1], nlat[2], nprocs);
        iarg += 5;
      } else if (strcmp(arg[iarg + 1], "random") == 0) {
        if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "vd3 init random", error);
        init = RANDOM;
        seed = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
        if (seed <= 0) error->all(FLERR, iarg + 2, "vd3 init random seed must be > 0");
        iarg += 3;
      } else if (strcmp(arg[iarg + 1], "file") == 0) {
        if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "vd3 init file", error);
        init = FILE;
        file = arg[iarg + 2];
        iarg += 3;
      } else
        error->all(FLERR, iarg + 1, "Unknown vd3 init style {}", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "images") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 images", error);
      images = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "chamfer") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 chamfer", error);
      chamfer = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "zone") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 zone", error);
      if (strcmp(arg[iarg + 1], "cell") == 0) zoneatoms = 0;
      else if (strcmp(arg[iarg + 1], "atoms") == 0) zoneatoms = 1;
      else error->all(FLERR, iarg + 1, "vd3 zone must be cell or atoms");
      iarg += 2;
    } else if (strcmp(arg[iarg], "relay") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 relay", error);
      relaymin = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (relaymin < 0) error->all(FLERR, iarg + 1, "vd3 relay must be >= 0");
      iarg += 2;
    } else if (strcmp(arg[iarg], "slab") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "vd3 slab", error);
      if (strcmp(arg[iarg + 1], "x") == 0) slab = 0;
      else if (strcmp(arg[iarg + 1], "y") == 0) slab = 1;
      else if (strcmp(arg[iarg + 1], "z") == 0) slab = 2;
      else error->all(FLERR, iarg + 1, "vd3 slab axis must be x, y or z");
      if (dim == 2) error->all(FLERR, iarg, "vd3 slab is for 3d boxes (2d already is planar)");
      iarg += 2;
    } else
      error->all(FLERR, iarg, "Unknown vd3 keyword {}", arg[iarg]);
  }

  if (init == CENTRES) {
    if (vd3) {
      std::vector<double> w;
      vd3->gather_generators(frac, w);
    } else {
      double mine[3];
      for (int k = 0; k < 3; k++)
        mine[k] = 0.5 * (domain->sublo[k] + domain->subhi[k] - 2.0 * domain->boxlo[k]) /
            domain->prd[k];
      MPI_Allgather(mine, 3, MPI_DOUBLE, frac.data(), 3, MPI_DOUBLE, world);
    }
  } else if (init == LATTICE) {
    for (int p = 0; p < nprocs; p++) {
      const int ix = p % nlat[0], iy = (p / nlat[0]) % nlat[1], iz = p / (nlat[0] * nlat[1]);
      frac[3 * p] = (ix + 0.5) / nlat[0];
      frac[3 * p + 1] = (iy + 0.5) / nlat[1];
      frac[3 * p + 2] = (iz + 0.5) / nlat[2];
    }
  } else if (init == RANDOM) {
    RanPark rng(lmp, seed);
    for (auto &f : frac) f = rng.uniform();
  } else {
    frac = read_file(file.c_str());
  }

  if (dim == 2)
    for (int p = 0; p < nprocs; p++) frac[3 * p + 2] = 0.5;
  if (slab >= 0)
    for (int p = 0; p < nprocs; p++) frac[3 * p + slab] = 0.5;

  // coincident generators make an ill-defined diagram: a sweep along x (O(P log P), once)
  std::vector<int> order(nprocs);
  for (int p = 0; p < nprocs; p++) order[p] = p;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return frac[3 * a] < frac[3 * b] || (frac[3 * a] == frac[3 * b] && a < b);
  });
  for (int a = 0; a < nprocs; a++)
    for (int b = a + 1; b < nprocs && frac[3 * order[b]] - frac[3 * order[a]] < 1.0e-8; b++) {
      const int p = std::min(order[a], order[b]), q = std::max(order[a], order[b]);
      double r2 = 0.0;
      for (int k = 0; k < 3; k++) r2 += std::pow(frac[3 * p + k] - frac[3 * q + k], 2);
      if (r2 < 1.0e-16)
        error->all(FLERR, "vd3 generators of ranks {} and {} coincide", p, q);
    }

  std::vector<double> weights(nprocs, 0.0);
  if (!vd3) {
    Comm *oldcomm = comm;
    vd3 = new CommVD3(lmp, oldcomm);
    comm = vd3;
    delete oldcomm;
  } else {
    std::vector<double> f;
    vd3->gather_generators(f, weights);
  }
  vd3->check_styles();
  vd3->slab = slab;
  vd3->images = images;
  vd3->chamfer = chamfer;
  vd3->zoneatoms = zoneatoms;
  vd3->relaymin = relaymin;
  vd3->set_generators(frac, weights);
  vd3->migrate();

  bigint n = atom->nlocal, ntotal;
  MPI_Allreduce(&n, &ntotal, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (ntotal != atom->natoms)
    error->all(FLERR, "vd3 lost atoms while installing: {} of {}", ntotal, atom->natoms);
  if (comm->me == 0)
    utils::logmesg(lmp, "vd3: Voronoi decomposition over {} generators installed\n", nprocs);
}

/* ---------------------------------------------------------------------- */

std::vector<double> VD3Command::read_file(const char *name)
{
  const int nprocs = comm->nprocs;
  std::vector<double> frac(3 * nprocs, 0.5);
  int count = 0, bad = -1;
  std::string msg;
  if (comm->me == 0) {
    try {
      TextFileReader reader(name, "vd3 generators");
      reader.ignore_comments = true;
      char *line;
      while ((line = reader.next_line())) {
        ValueTokenizer values(line);
        if (!values.has_next()) continue;
        double x[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < domain->dimension; k++) x[k] = values.next_double();
        if (count < nprocs)
          for (int k = 0; k < 3; k++) {
            if (k < domain->dimension && (x[k] < domain->boxlo[k] || x[k] > domain->boxhi[k]))
              if (bad < 0) bad = count;
            frac[3 * count + k] = (x[k] - domain->boxlo[k]) / domain->prd[k];
          }
        count++;
      }
    } catch (std::exception &e) {
      msg = e.what();
    }
  }
  int nmsg = msg.size();
  MPI_Bcast(&nmsg, 1, MPI_INT, 0, world);
  if (nmsg) error->all(FLERR, "Cannot read vd3 generator file {}: {}", name, msg);
  MPI_Bcast(&count, 1, MPI_INT, 0, world);
  MPI_Bcast(&bad, 1, MPI_INT, 0, world);
  if (count != nprocs)
    error->all(FLERR, "vd3 generator file {} has {} points for {} MPI ranks", name, count, nprocs);
  if (bad >= 0)
    error->all(FLERR, "vd3 generator file {}: point {} lies outside the box", name, bad + 1);
  MPI_Bcast(frac.data(), 3 * nprocs, MPI_DOUBLE, 0, world);
  return frac;
}

/* ---------------------------------------------------------------------- */

void VD3Command::uninstall(int narg, char **arg)
{
  auto *vd3 = dynamic_cast<CommVD3 *>(comm);
  if (!vd3) error->all(FLERR, "vd3 off: the vd3 decomposition is not installed");
  bool tiled = false;
  if (narg > 2) error->all(FLERR, "Illegal vd3 off command");
  if (narg == 2) {
    if (strcmp(arg[1], "tiled") == 0) tiled = true;
    else if (strcmp(arg[1], "brick") != 0)
      error->all(FLERR, 1, "vd3 off goes back to brick or tiled, not {}", arg[1]);
  }

  // back to the grid the run started with (an RCB tiling is not kept: start uniform)
  comm->layout = vd3->prevlayout == Comm::LAYOUT_TILED ? Comm::LAYOUT_UNIFORM : vd3->prevlayout;
  if (vd3->prevlayout == Comm::LAYOUT_TILED) {
    for (int i = 0; i <= comm->procgrid[0]; i++) comm->xsplit[i] = (double) i / comm->procgrid[0];
    for (int i = 0; i <= comm->procgrid[1]; i++) comm->ysplit[i] = (double) i / comm->procgrid[1];
    for (int i = 0; i <= comm->procgrid[2]; i++) comm->zsplit[i] = (double) i / comm->procgrid[2];
  }
  Comm *oldcomm = comm;
  if (tiled) comm = new CommTiled(lmp, oldcomm);
  else {
    // CommBrick's copy constructor leaves localsendlist uninitialised (comm_brick.cpp:90-99)
    // and its destructor frees it: build it in zeroed memory so that pointer is null
    void *mem = ::operator new(sizeof(CommBrick));
    memset(mem, 0, sizeof(CommBrick));
    comm = new (mem) CommBrick(lmp, oldcomm);
  }
  delete oldcomm;

  domain->pbc();
  domain->set_local_box();
  Irregular irregular(lmp);
  irregular.migrate_atoms(1);
  if (comm->me == 0)
    utils::logmesg(lmp, "vd3: back to comm_style {}\n", tiled ? "tiled" : "brick");
}

/* ----------------------------------------------------------------------
   counters of the decomposition since it was installed, summed or maximised over the ranks
------------------------------------------------------------------------- */

void VD3Command::stats()
{
  auto *vd3 = dynamic_cast<CommVD3 *>(comm);
  if (!vd3) error->all(FLERR, "vd3 stats: the vd3 decomposition is not installed");
  const int nprocs = comm->nprocs;
  // sums: owners from the ring, from a wider search, exchange messages and bytes, exchange
  // neighbours, forward-comm messages; maxima of the last three
  // the local bins of the first binned neighbor list (its last setup_bins()) and the bins
  // over the whole box
  double mbins = 0.0, nbins = 0.0;
  for (int i = 0; i < neighbor->nlist && nbins == 0.0; i++) {
    NeighList *list = neighbor->lists[i];
    if (!list || !list->np || !list->np->nb || list->np->nb->mbins <= 0) continue;
    const NBin *nb = list->np->nb;
    mbins = nb->mbins;
    nbins = (double) nb->nbinx * nb->nbiny * nb->nbinz;
  }
  // and the cells each rank built at its last rebuild, whether from the whole box, and how
  // many of them it added as told by a larger cell
  // and the generators each rank holds, the atoms whose owner lay beyond them
  double mine[12] = {(double) vd3->owner_ring(), (double) vd3->owner_wide(),
                    (double) vd3->nexch_messages, (double) vd3->nexch_bytes,
                    (double) vd3->exchange_neighbours_count(), (double) vd3->forward_messages(),
                    mbins, (double) vd3->cells_built(), vd3->cells_mode ? 1.0 : 0.0,
                    (double) vd3->held().size(), (double) vd3->nowner_far,
                    (double) vd3->ncells_told};
  double sum[12], most[12];
  MPI_Allreduce(mine, sum, 12, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(mine, most, 12, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0) {
    const double nlocal = std::max<double>(1.0, (double) vd3->nexch_local);
    utils::logmesg(lmp,
                   "vd3 stats: owners {:.0f} from the ring, {:.0f} by a wider search\n"
                   "vd3 stats: exchanges {} with neighbours only, {} through Irregular\n"
                   "vd3 stats: exchange neighbours per rank {:.4g} mean {:.0f} max; per "
                   "neighbour exchange {:.4g} messages and {:.4g} bytes sent per rank (mean)\n"
                   "vd3 stats: forward comm messages per rank {:.4g} mean {:.0f} max\n",
                   sum[0], sum[1], vd3->nexch_local, vd3->nexch_irregular, sum[4] / nprocs,
                   most[4], sum[2] / nprocs / nlocal, sum[3] / nprocs / nlocal, sum[5] / nprocs,
                   most[5]);
    if (nbins > 0.0)
      utils::logmesg(lmp, "vd3 stats: neighbor bins per rank {:.4g} mean {:.0f} max, {:.0f} "
                     "over the box\n", sum[6] / nprocs, most[6], nbins);
    utils::logmesg(lmp, "vd3 stats: cells built per rank {:.4g} mean {:.0f} max of {}, {:.0f} "
                   "ranks from a whole-box container, {:.0f} cells added as told by a larger "
                   "one\n", sum[7] / nprocs, most[7], nprocs, sum[8], sum[11]);
    // the gathers are collective: every rank counts the same
    utils::logmesg(lmp, "vd3 stats: generators held per rank {:.4g} mean {:.0f} max of {}; "
                   "gathers of all generators {}, held-set updates by round 2 {}, owners "
                   "beyond the held set {:.0f}\n", sum[9] / nprocs, most[9], nprocs,
                   vd3->ngather, vd3->nround2, sum[10]);
  }
  // round 1 of the held-set updates: the relay's messages against one to every held rank
  double r1[3] = {(double) vd3->nround1_messages, (double) vd3->nround1_bytes,
                  (double) vd3->nround1_heldmsgs}, r1sum[3], r1max[3];
  MPI_Allreduce(r1, r1sum, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(r1, r1max, 3, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0 && vd3->nround1 > 0) {
    const double per = (double) nprocs * vd3->nround1;
    utils::logmesg(lmp, "vd3 stats: round 1 after {} moves ({} sent directly, {} refused by the "
                   "relay): per rank and move {:.4g} messages mean {:.4g} max, {:.4g} bytes mean; "
                   "directly to every held rank {:.4g} messages mean {:.4g} max\n",
                   vd3->nround1, vd3->nround1_direct, vd3->nround1_refused,
                   r1sum[0] / per, r1max[0] / vd3->nround1, r1sum[1] / per, r1sum[2] / per,
                   r1max[2] / vd3->nround1);
  }
}
