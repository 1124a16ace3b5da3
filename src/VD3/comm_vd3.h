/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// Voronoi domain decomposition: rank k owns the atoms nearest (power distance, periodic
// images) to generator k, stored unwrapped in the image of its cell around the generator
// (a cell crossing a periodic face stays whole). Installed by the vd3 command; moved by fix
// vd3/balance.
// Reuses CommTiled's forward/reverse comm, which only walk the swap lists built here:
// every ghost is sent directly by its owner, so each (destination, periodic shift) link is
// one message; all messages to other ranks travel in swap 0.

#ifndef LMP_COMM_VD3_H
#define LMP_COMM_VD3_H

#include "comm_tiled.h"
#include "vd3_cells.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class CommVD3 : public CommTiled {
 public:
  CommVD3(class LAMMPS *, class Comm *);
  ~CommVD3() override;

  void init() override;
  void setup() override;
  void exchange() override;
  void borders() override;
  // the per-step comms: one message per neighbour rank, links packed back to back
  void forward_comm(int dummy = 0) override;
  void reverse_comm() override;
  void forward_comm(class Pair *, int size = 0) override;
  void reverse_comm(class Pair *, int size = 0) override;
  void forward_comm(class Fix *, int size = 0) override;
  void reverse_comm(class Fix *, int size = 0) override;
  void forward_comm(class Compute *, int size = 0) override;
  void reverse_comm(class Compute *, int size = 0) override;
  using CommTiled::forward_comm;
  using CommTiled::reverse_comm;

  void coord2proc_setup() override {}
  int coord2proc(double *, int &, int &, int &) override;
  double memory_usage() override;

  // The generators (box fractions, 3 per rank) and power weights (length^2) of every rank:
  // the comm holds those of its neighbourhood only (held(): within heldradius of mine, see
  // vd3_genset.h), all P only from set_generators() to the next rebuild.
  // set_generators: all P (the vd3 command, a restart, the shift and grid moves)
  void set_generators(const std::vector<double> &frac, const std::vector<double> &weights);
  // every rank's generator and weight by one allgather: O(P), for the paths that need all
  // (restart file, shift and grid moves, vd3 again); counted in ngather
  void gather_generators(std::vector<double> &frac, std::vector<double> &weights);
  // my new generator after a move (box fractions, weight), the held sets updated by messages
  // between held ranks (VD3::gen_plan); a gather only where the plan cannot carry the move
  void move_generator(const double *frac, double weight);
  const std::vector<int> &held() const { return hid; }    // ids of the held generators
  int held_slot(int id) const;                             // -1: not held
  const double *held_frac(int id) const { return genfrac.data() + 3 * held_slot(id); }
  double held_weight(int id) const { return wgt[held_slot(id)]; }
  double held_radius() const { return heldradius; }
  const VD3::Cell &cell() { return mycell; }
  // the cells of all ranks from all generators (gather_generators), built on the first call
  // after a rebuild (the shift move of fix vd3/balance moves every generator from its cell's
  // faces); O(P): the comm itself needs only the cells near mine
  const std::vector<VD3::Cell> &all_cells(const std::vector<double> &frac,
                                          const std::vector<double> &weights);
  const VD3::Box &box() const { return vbox; }
  // my cell's face neighbours and theirs, with me, ascending (from the last rebuild; just me
  // before any): the ranks whose trial generators the centroidal move of fix vd3/balance
  // follows
  std::vector<int> neighbourhood() const;

  // cells near mine, sub-box, from the current generators and box, for ghost cutoff cut
  void rebuild(double cut);
  void migrate();               // send every owned atom to its owner now (any distance)
  int owner(const double *x) const;
  void unwrap(int k, double *x, imageint &image) const;    // into the image of cell k
  void unwrap_at(const double *g, double *x, imageint &image) const;    // ... of generator g

  std::string cell_text() const;
  void check_styles();    // refuse styles that need brick comm or read the RCB split    // this rank's cell geometry, one block of text

  int prevlayout;     // layout of the comm vd3 replaced (to go back to it)
  int images;            // 1: cells wrap around periodic faces, 0: cells end at box faces
  int chamfer;           // 1: ghost zones cut at the cell edges (fewer ghosts)
  int zoneatoms;         // 1: ghost zones around the receiver's atoms, not its whole cell
  int slab;              // generators kept in the mid-plane normal to this axis (-1: none)
  int relaymin;          // round 1 through the relay when a held set holds about this many
  double time_cells;     // wall time spent building cells and links (cumulative)
  bigint nmigrated;      // atoms this rank sent away in the last exchange
  int nlinks;          // ghost messages this rank sends per forward comm
  // counters since vd3 was installed (this rank): exchanges with the exchange neighbours only
  // and through Irregular, messages and bytes this rank sent in the former
  bigint nexch_local, nexch_irregular, nexch_messages, nexch_bytes;
  long owner_ring() const { return search.nring; }    // owners found in the ring
  long owner_wide() const { return search.nwide; }    // owners that needed a wider search
  int exchange_neighbours_count() const { return xchgprocs.size(); }
  int forward_messages() const { return sendgroups.size(); }    // per forward comm
  int cells_built() const { return nearcells.ids.size(); }      // at the last rebuild
  int cells_mode;    // last rebuild: 1 if some near cells came from a container of all ranks
  int ncells_told;   // last rebuild: near cells added because their rank told mine (larger)
  // counters since vd3 was installed (this rank): gathers of all generators (held sets that
  // could not carry a move or a rebuild, owners beyond them, and the global paths), atoms
  // whose owner lay beyond the held set, and held-set updates by round 2
  bigint ngather, nowner_far, nround2;
  // round 1 after a move (this rank): moves, moves sent directly (held sets below relaymin,
  // or the relay refused), refused by the relay, the messages and bytes this rank sent (the
  // relay's asks and hops, or the direct records) and the messages a direct round 1 sends
  // (held set - 1)
  bigint nround1, nround1_direct, nround1_refused, nround1_messages, nround1_bytes,
      nround1_heldmsgs;

 private:
  // the held generators: ids ascending, box fractions, box coordinates (from the last
  // rebuild), weights; full: all P (set_generators, a fallback) until the next rebuild
  std::vector<int> hid;
  std::vector<double> genfrac, gen, wgt;
  bool full;
  double heldradius;                 // the held sets' radius (the same on all ranks)
  double rhomax_last, wspread_last;  // largest cell radius, weight range at the last rebuild
  double heldneed() const;           // the radius the cells of the last rebuild need
  double wrap_frac(double f, int k) const;    // a box fraction as the cells take it
  void trim_held();                  // the held set within heldradius of mine
  bool covered(const VD3::CellSet &near, double rhomax, double wmax, double cut,
               bool always) const;
  int rebuild_depth = 0;
  std::vector<double> allgen;       // all generators of a gather for far owners (box coords)
  VD3::Box vbox;
  VD3::Cell mycell;
  VD3::CellSet nearcells;           // my cell and every cell that can link with it
  std::vector<VD3::CellGeom> geoms;    // their pieces and planes (nearcells order)
  std::vector<VD3::Cell> cells;     // all ranks' cells, for all_cells() (empty until asked)
  bool cells_valid;
  VD3::OwnerSearch search;          // owners from my cell's ring of neighbours first
  bool has_coincident() const;
  std::vector<int> xchgprocs;    // ranks I exchange atoms with (ascending): linked either way
  std::vector<std::vector<double>> xchgsend;
  std::vector<double> xchgrecv;
  std::vector<int> xchgcount;
  void exchange_neighbours();
  double cutlinks;                  // ghost cutoff the links were built for
  double linkbox[6];                // box the links were built for

  std::vector<VD3::Link> links;
  std::vector<std::vector<int>> swaplink;    // swap -> send slot -> link index
  int nswap_vd3;

  // swap-0 entries grouped by rank: {rank, first entry, end entry, atoms}
  struct Group {
    int proc, first, last, natoms;
  };
  std::vector<Group> sendgroups, recvgroups;
  std::vector<double> aggsend, aggrecv;
  std::vector<MPI_Request> aggreq;
  std::vector<MPI_Status> aggstat;
  template <class Pack, class Unpack> void aggregate_forward(Pack, Unpack, int);
  template <class Pack, class Unpack> void aggregate_reverse(Pack, Unpack, int);
  void make_groups();

  bigint natoms_seen;    // atom count and largest atom ID after the last exchange
  tagint maxtag_seen;
  std::vector<int> boundary;    // owned atoms within the ghost cutoff of my cell's faces
  std::vector<int> procassign;
  class Irregular *irregular;

  int warned_origin;
  double subfrac[3][2];             // my cell's bounding box in box fractions (unclipped)
  void remove_copies();
  static bool exact_images(double lo, double hi, double L);
  void set_vbox();
  void set_subbox(int whole);
  void build_links(double);

  // zone atoms: every receiver tells its senders how far its atoms reach along each of its
  // cell planes, at every borders(); the senders move the zone planes in by the rest
  std::vector<int> tightto, tightfrom;          // ranks I send ghosts to / that send me ghosts
  std::vector<double> tightmine, tightrecv;     // my reach per plane; theirs (tightto order)
  std::vector<int> tightstart;                  // tightto[i] -> first plane in tightrecv
  std::vector<MPI_Request> tightreq;
  void tight_zones();

  // neighbor bins: a ghost shifted by k box lengths must land in its owner's bin shifted by
  // k bin counts (half lists with newton on rely on it); at a round-off tie the sender
  // computes the coordinate that does, and the receiver overwrites the ghost's with it
  struct BinGrid {
    double lo[3], hi[3], inv[3];
    int n[3];
  };
  std::vector<BinGrid> grids;                             // every distinct bin grid in use
  std::vector<std::vector<std::vector<double>>> placed;    // swap, send slot -> (3 q + k, x)
  std::vector<int> cntsend, cntrecv;
  std::vector<double> placedrecv;
  std::vector<MPI_Request> placedreq;
  bigint nplaced;    // ghost coordinates moved onto their bin (cumulative, this rank)
  int warned_bins;
  void bin_grids();
  void place_ghosts(const int *list, int n, const int *shift, std::vector<double> &out);
  void apply_placed(int first, const double *pc, int n);
};

}    // namespace LAMMPS_NS

#endif
