// Scale model of VD3's per-rank geometry (built and run by scale_model.py): one process
// plays one rank, "home", among P generators, with the code of src/VD3/vd3_cells.cpp.
// Timed per rank, for the atoms of home's cell:
//   owner_all   the owner search of main (b82452f): VD3::nearest over all P generators
//   owner_ring  OwnerSearch::find: home's cell and its face neighbours, bins if uncertain
//   ring_build  OwnerSearch::prepare + set_ring (generator bins, ring, face lists), once per
//               cell rebuild
//   cells_all   VD3::compute_cells: every cell, as every rank built them before (ea7d147)
//   links_all   the link build before: pieces and planes of all P cells, home's links to all
//               P and every rank's links to home (its receive counts), VD3::links_between
//   cells_near  the cell build of main: VD3::own_cell, then VD3::near_cells with the largest
//               cell radius as the reach (an allreduce in comm vd3, taken here from all cells)
//               and their pieces and planes (VD3::cell_geometry); mean over 16 ranks (home's
//               last, so that home's cells and links are those compared with before)
//   links_near  the link build of main: VD3::home_links over those cells (the receive counts
//               travel in messages from the senders in comm vd3: not timed here)
//   cells_loc   the cell build now: VD3::near_cells with the rank's own cell radius as the
//               reach, its tells (VD3::must_tell) and the cells of the ranks that tell it
//               (VD3::add_cells; who tells it from the cells of all P, untimed); links_loc
//               the link build over those; both paths' links compared for all 16 ranks
//   trial_all   one trial step of fix vd3/balance's centroidal move before: the trial owner
//               of every atom by VD3::nearest over all P (power weights, generators moved)
//   trial_bins  the same step with the generator bins (the move of 3a1d0e1): VD3::GenBins
//               of the trial generators, then VD3::nearest_binned from each atom's last owner
//   move_all    one whole step of the centroidal move as it was: trial_bins, the sums of
//               all P trial cells (6 P doubles, which an allreduce over all ranks summed) and
//               VD3::centroidal_step over all P generators
//   move_local  the same step now (fix vd3/balance centroidal): VD3::TrialOwners among the
//               generators of home's neighbourhood (OwnerSearch::neighbourhood: its cell's
//               face neighbours and theirs), the sums of those cells, and home's own step
//               (cell_spread, weight_change, its split record merged once); the messages are
//               counted: sums to every generator followed, and its new generator back from
//               each (the neighbourhood relation is symmetric)
// Output: one JSON object per line.
#include "vd3_cells.h"
#include "vd3_genset.h"
#include "vd3_centroidal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <unordered_map>
#include <random>
#include <vector>

using namespace LAMMPS_NS;

static double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int main(int argc, char **argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: scale_model DIM P NPERRANK [cells 0|1] [seed]\n");
    return 1;
  }
  const int dim = std::atoi(argv[1]), P = std::atoi(argv[2]), nper = std::atoi(argv[3]);
  const int docells = argc > 4 ? std::atoi(argv[4]) : 1;
  const unsigned seed = argc > 5 ? std::atoi(argv[5]) : 12345;

  // box of one unit of volume per rank, periodic with images, like vd3's default
  VD3::Box b;
  b.dimension = dim;
  const double L = std::pow((double) P, 1.0 / dim);
  for (int k = 0; k < 3; k++) {
    const bool on = k < dim;
    b.lo[k] = 0.0;
    b.hi[k] = on ? L : 1.0;
    b.prd[k] = b.hi[k] - b.lo[k];
    b.periodic[k] = b.images[k] = on ? 1 : 0;
  }

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> gen(3 * P), w(P, 0.0);
  for (int i = 0; i < P; i++)
    for (int k = 0; k < 3; k++) gen[3 * i + k] = k < dim ? u(rng) * L : 0.5;
  const int home = P / 2;

  // the cells and links of home, before (all P) and now (the cells near home); the owner
  // search below uses the ring of the cells built now
  const double cut = dim == 2 ? 2.8 * std::sqrt(0.8442 / nper) : 2.8 * std::cbrt(0.8442 / nper);
  std::vector<VD3::Cell> cells;
  double t_cells = -1.0, t_links = -1.0, rhomax = 0.0;
  std::size_t mem_before = 0, mem_now = 0, recv_links = 0;
  std::vector<VD3::Link> links_all, links_near;
  auto cell_bytes = [](const VD3::Cell &c) {
    return sizeof(VD3::Cell) + c.verts.size() * sizeof(double) + c.facevert.size() * sizeof(int) +
        c.faces.size() * sizeof(VD3::Face);
  };
  auto geom_bytes = [](const VD3::CellGeom &g) {
    return sizeof(VD3::CellGeom) + (g.pieces.size() + g.pack.size()) * sizeof(double);
  };
  auto link_bytes = [](const std::vector<VD3::Link> &ls) {
    std::size_t n = 0;
    for (const auto &l : ls) {
      n += sizeof(VD3::Link);
      for (const auto &z : l.zones) n += sizeof(VD3::Zone) + z.planes.size() * sizeof(double);
    }
    return n;
  };
  if (docells) {
    double t0 = now();
    VD3::compute_cells(b, P, gen.data(), w.data(), cells);
    t_cells = now() - t0;
    t0 = now();
    std::vector<VD3::CellGeom> geoms(P);
    for (int i = 0; i < P; i++) VD3::cell_geometry(b, cells[i], 1, geoms[i]);
    std::vector<VD3::Link> theirs;
    for (int i = 0; i < P; i++) {
      VD3::links_between(b, geoms[home], geoms[i], i, i == home, cut, links_all);
      if (i == home) continue;
      theirs.clear();
      VD3::links_between(b, geoms[i], geoms[home], home, false, cut, theirs);
      recv_links += theirs.size();
    }
    t_links = now() - t0;
    for (int i = 0; i < P; i++) {
      rhomax = std::max(rhomax, VD3::cell_radius(cells[i]));
      mem_before += cell_bytes(cells[i]) + geom_bytes(geoms[i]);
    }
    mem_before += link_bytes(links_all);
  }
  double t0 = now();
  VD3::OwnerSearch search;
  search.prepare(b, P, gen.data(), w.data());
  const double t_bins = now() - t0;
  // the cells and links of 16 ranks (home last), timed and counted per rank on average: a
  // few milliseconds each, which the load of a shared machine would otherwise blur. Two
  // paths side by side: as main (the reach of the near cells the largest cell radius of all
  // P, an allreduce in comm vd3, taken here from all cells) and now (the reach the rank's own
  // cell radius, the cells it must tell, VD3::must_tell, and the cells that tell it, which it
  // adds). Who tells a rank is found from the cells of all P (model bookkeeping, untimed:
  // VD3::tells over the cells main's path finds, which hold every cell that can link); the
  // messages are counted. Both paths' links are compared for every rank
  const int nhomes = std::min(P, 16);
  double t_near = 0.0, t_links_near = 0.0, nnear = 0.0;       // main's path (largest radius)
  double t_loc = 0.0, t_links_loc = 0.0, nloc = 0.0, ntold = 0.0, ntell = 0.0, reach = 0.0;
  std::size_t mem_loc = 0;
  VD3::CellSet near;
  std::vector<std::vector<int>> told_of(nhomes);    // the ranks that tell rank r (global ids)
  int mode = 0, loc_differ = 0;
  auto same_links = [](const std::vector<VD3::Link> &p, const std::vector<VD3::Link> &q) {
    if (p.size() != q.size()) return false;
    for (std::size_t l = 0; l < p.size(); l++) {
      if (p[l].proc != q[l].proc || p[l].zones.size() != q[l].zones.size()) return false;
      for (int k = 0; k < 3; k++)
        if (p[l].shift[k] != q[l].shift[k]) return false;
    }
    return true;
  };
  // four passes, the first to warm up (caches, the heap: at P = 64 the loop would otherwise
  // start right after the process did), each rank's times the least of the other three (the
  // machine is shared), counted in the last
  const int NPASS = 4;
  std::vector<double> m_near(nhomes, 1e30), m_lnear(nhomes, 1e30), m_loc(nhomes, 1e30),
      m_lloc(nhomes, 1e30);
  for (int pass = 0; pass < NPASS; pass++)
  for (int r = nhomes - 1; r >= 0; r--) {
    const int h = (home + r * 7919) % P;
    if (pass == NPASS - 1 && r == nhomes - 1) {
      nnear = nloc = ntold = ntell = reach = 0.0;
      mem_now = mem_loc = 0;
      mode = loc_differ = 0;
      for (auto &t : told_of) t.clear();
    }
    auto keep = [&](std::vector<double> &m, double t) {
      if (pass > 0) m[r] = std::min(m[r], t);
    };
    t0 = now();
    VD3::Cell own;
    VD3::own_cell(b, P, gen.data(), w.data(), search, h, own);
    mode |= VD3::near_cells(b, P, gen.data(), w.data(), search, own, h, cut, rhomax, near);
    std::vector<VD3::CellGeom> ngeoms(near.ids.size());
    for (std::size_t i = 0; i < near.ids.size(); i++)
      VD3::cell_geometry(b, near.cells[i], 1, ngeoms[i]);
    keep(m_near, now() - t0);
    t0 = now();
    std::vector<int> nsend;
    VD3::home_links(b, near, ngeoms, h, cut, links_near, nsend);
    keep(m_lnear, now() - t0);
    nnear += near.ids.size();
    for (std::size_t i = 0; i < near.ids.size(); i++)
      mem_now += cell_bytes(near.cells[i]) + geom_bytes(ngeoms[i]);
    mem_now += link_bytes(links_near);

    // now: the rank's own radius as the reach, then the cells that tell it
    std::vector<int> &told = told_of[r];
    if (docells)
      for (int j : near.ids)
        if (j != h && VD3::tells(b, cells[j], cells[h], cut)) told.push_back(j);
    t0 = now();
    VD3::Cell own2;
    VD3::own_cell(b, P, gen.data(), w.data(), search, h, own2);
    const double rho = VD3::cell_radius(own2);
    VD3::CellSet loc;
    VD3::near_cells(b, P, gen.data(), w.data(), search, own2, h, cut, rho, loc);
    ntell += VD3::must_tell(b, loc, h, cut).size();
    std::vector<int> add;
    for (int j : told)
      if (loc.index(j) < 0) add.push_back(j);
    VD3::add_cells(b, P, gen.data(), w.data(), search, add, loc);
    std::vector<VD3::CellGeom> lgeoms(loc.ids.size());
    for (std::size_t i = 0; i < loc.ids.size(); i++)
      VD3::cell_geometry(b, loc.cells[i], 1, lgeoms[i]);
    keep(m_loc, now() - t0);
    t0 = now();
    std::vector<VD3::Link> links_loc;
    VD3::home_links(b, loc, lgeoms, h, cut, links_loc, nsend);
    keep(m_lloc, now() - t0);
    nloc += loc.ids.size();
    ntold += add.size();
    reach += rho;
    for (std::size_t i = 0; i < loc.ids.size(); i++)
      mem_loc += cell_bytes(loc.cells[i]) + geom_bytes(lgeoms[i]);
    mem_loc += link_bytes(links_loc);
    if (docells && !same_links(links_near, links_loc)) loc_differ++;
  }
  for (int r = 0; r < nhomes; r++)
    t_near += m_near[r], t_links_near += m_lnear[r], t_loc += m_loc[r], t_links_loc += m_lloc[r];
  t_near /= nhomes;
  t_links_near /= nhomes;
  nnear /= nhomes;
  mem_now /= nhomes;
  t_loc /= nhomes, t_links_loc /= nhomes, nloc /= nhomes, ntold /= nhomes, ntell /= nhomes;
  reach /= nhomes;
  mem_loc /= nhomes;
  // main's near cells give home the links of all P: same ranks and shifts in the same order
  int link_differ = 0;
  if (docells) link_differ = !same_links(links_all, links_near) + loc_differ;
  const VD3::Cell &mine = near.cells[near.index(home)];

  // the rank's atoms: uniform in home's cell (rejection in its bounding box), then moved by
  // up to 5 % of a cell's size, as between two reneighbourings
  std::vector<double> x;
  x.reserve(3 * nper);
  const double step = 0.05;
  int tries = 0;
  while ((int) x.size() < 3 * nper && tries < 1000 * nper) {
    tries++;
    double p[3];
    for (int k = 0; k < 3; k++)
      p[k] = k < dim ? mine.bbox[k] + u(rng) * (mine.bbox[3 + k] - mine.bbox[k]) : 0.5;
    // inside the cell: behind every face plane (vertices are unwrapped around g)
    bool in = true;
    for (const auto &f : mine.faces) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += f.n[k] * (p[k] - mine.g[k]);
      if (s > f.d) in = false;
    }
    if (!in) continue;
    for (int k = 0; k < dim; k++) {
      p[k] += (2.0 * u(rng) - 1.0) * step;
      p[k] -= std::floor(p[k] / L) * L;
    }
    x.insert(x.end(), p, p + 3);
  }
  const int n = x.size() / 3;

  t0 = now();
  search.set_ring(near, home);
  const double t_ring_build = now() - t0 + t_bins;

  // the search over all P is timed on a subset of the atoms beyond P = 1024 (it costs
  // n P distances) and scaled to all n; the owners are compared on that subset
  const int nall = P <= 1024 ? n : std::max(std::min(n, 200), (int) ((double) n * 1024 / P));
  std::vector<int> a(n), c(n);
  t0 = now();
  for (int i = 0; i < nall; i++) a[i] = VD3::nearest(b, P, gen.data(), w.data(), &x[3 * i]);
  const double t_all = (now() - t0) * n / nall;
  t0 = now();
  for (int i = 0; i < n; i++) c[i] = search.find(b, gen.data(), w.data(), &x[3 * i]);
  const double t_ring = now() - t0;
  int differ = 0, away = 0;
  for (int i = 0; i < nall; i++) differ += a[i] != c[i], away += a[i] != home;

  // a trial step of the centroidal move: every generator moved by up to 10 % of a cell's
  // size, power weights up to 0.2 of a cell's area (the scale of a balancing move)
  std::vector<double> tgen(gen), tw(P);
  for (int i = 0; i < P; i++) {
    tw[i] = 0.2 * u(rng);
    for (int k = 0; k < dim; k++) {
      tgen[3 * i + k] += 0.1 * (2.0 * u(rng) - 1.0);
      tgen[3 * i + k] -= std::floor(tgen[3 * i + k] / L) * L;
    }
  }
  double wmax = 0.0;
  for (double v : tw) wmax = std::max(wmax, v);
  std::vector<int> ta(n), tc(n);
  t0 = now();
  for (int i = 0; i < nall; i++) ta[i] = VD3::nearest(b, P, tgen.data(), tw.data(), &x[3 * i]);
  const double t_trial_all = (now() - t0) * n / nall;
  t0 = now();
  VD3::GenBins tbins;
  tbins.build(b, P, tgen.data());
  const double t_trial_build = now() - t0;
  for (int i = 0; i < n; i++)
    tc[i] = VD3::nearest_binned(b, tbins, tgen.data(), tw.data(), wmax, &x[3 * i], home);
  const double t_trial_bins = now() - t0;
  int tdiffer = 0;
  for (int i = 0; i < nall; i++) tdiffer += ta[i] != tc[i];
  differ += tdiffer + link_differ;

  // one whole step of the centroidal move, as it was (over all P) and now (home's own)
  const int axis[3] = {1, dim > 1 ? 1 : 0, dim > 2 ? 1 : 0};
  t0 = now();
  std::vector<double> sums(VD3::NSUM * P, 0.0);
  for (int i = 0; i < n; i++) {
    double d[3];
    for (int k = 0; k < 3; k++) d[k] = x[3 * i + k] - tgen[3 * tc[i] + k];
    VD3::minimg(b, d);
    VD3::add_sum(sums.data() + VD3::NSUM * tc[i], d, 1.0);
  }
  // the other ranks' sums (their atoms) as the allreduce would bring them: a cell's worth each
  for (int p = 0; p < P; p++)
    if (sums[VD3::NSUM * p + 1] == 0.0) sums[VD3::NSUM * p] = sums[VD3::NSUM * p + 1] = nper;
  const double t_sums_all = now() - t0;
  std::vector<double> sgen(tgen), sw(tw);
  t0 = now();
  VD3::centroidal_step(b, axis, P, sums.data(), 0.3, 0.5, sgen.data(), sw.data());
  const double t_move_all = t_trial_bins + t_sums_all + (now() - t0);

  t0 = now();
  VD3::TrialOwners tr;
  tr.ids = search.neighbourhood(home);
  for (int q : tr.ids) {
    tr.g.insert(tr.g.end(), tgen.begin() + 3 * q, tgen.begin() + 3 * q + 3);
    tr.w.push_back(tw[q]);
  }
  const int self = tr.slot(home), nfollow = tr.ids.size();
  tr.prepare(b, self);
  std::vector<double> part(VD3::NSUM * nfollow, 0.0);
  std::vector<int> tl(n);
  for (int i = 0; i < n; i++) {
    const int j = tr.find(b, &x[3 * i], self);
    tl[i] = tr.ids[j];
    double d[3];
    for (int k = 0; k < 3; k++) d[k] = x[3 * i + k] - tr.g[3 * j + k];
    VD3::minimg(b, d);
    VD3::add_sum(part.data() + VD3::NSUM * j, d, 1.0);
  }
  {
    double *s = part.data() + VD3::NSUM * self, *gme = tr.g.data() + 3 * self;
    const double spread = VD3::cell_spread(s);
    for (int k = 0; k < 3; k++) gme[k] += 0.3 * s[2 + k] / s[1];
    double rec[VD3::NSPLIT], merged[VD3::NSPLIT];
    VD3::split_record(home, P, s, 0.3, gme, spread, tr.w[self], rec);
    VD3::split_record(home + 1, P, s, 0.3, gme, spread, tr.w[self], merged);
    VD3::merge_splits(rec, merged);
    tr.w[self] += VD3::weight_change(s, spread, nper, dim, 0.5);
  }
  const double t_move_local = now() - t0;
  int ldiffer = 0;
  for (int i = 0; i < nall; i++) ldiffer += ta[i] != tl[i];

  // ---------------------------------------------------------------------------------
  // this branch: the rank holds only the generators within R of its own (vd3_genset.h).
  // Per rank, for the same 16 homes: the held set (model bookkeeping from all P, untimed),
  // then timed on the held set alone: the bins (of all P's geometry, occupied ones only),
  // own cell, near cells and links (checked equal to all P's), and for home the owner search
  // (checked equal to all P's); the end-of-move update of the held set after the trial move
  // above: round 1 (every move) and round 2 (when the set would shrink below the need)
  const double need = VD3::held_radius(b, rhomax, cut, 0.0), R = VD3::HELD_GROW * need;
  VD3::GenSet allset, allnew;
  for (int i = 0; i < P; i++) allset.add(i, &gen[3 * i], w[i]), allnew.add(i, &tgen[3 * i], 0.0);
  double t_hcells = 0.0, t_hbins = 0.0, nheld = 0.0;
  int hdiffer = 0;
  std::vector<int> hown(n);
  double t_howner = 0.0;
  for (int r = nhomes - 1; r >= 0; r--) {
    const int h = (home + r * 7919) % P;
    VD3::GenSet H;
    VD3::held_select(b, allset, h, R, H);
    nheld += H.size();
    const int hl = H.slot(h), nh = H.size();
    const double wrange[2] = {0.0, 0.0};
    t0 = now();
    VD3::OwnerSearch hs;
    hs.prepare(b, nh, H.g.data(), H.w.data(), P, wrange);
    t_hbins += now() - t0;
    VD3::Cell own;
    VD3::CellSet hnear;
    VD3::own_cell(b, nh, H.g.data(), H.w.data(), hs, hl, own);
    VD3::near_cells(b, nh, H.g.data(), H.w.data(), hs, own, hl, cut, VD3::cell_radius(own),
                    hnear);
    std::vector<int> hadd;    // the ranks that tell h, by their held slots
    for (int j : told_of[r]) {
      const int sj = H.slot(j);
      if (sj < 0) hdiffer |= 1;    // comm vd3 would gather: the model's held set too small
      else hadd.push_back(sj);
    }
    VD3::add_cells(b, nh, H.g.data(), H.w.data(), hs, hadd, hnear);
    std::vector<VD3::CellGeom> hg(hnear.ids.size());
    for (std::size_t i = 0; i < hnear.ids.size(); i++)
      VD3::cell_geometry(b, hnear.cells[i], 1, hg[i]);
    std::vector<int> nsend;
    std::vector<VD3::Link> hl_links;
    VD3::home_links(b, hnear, hg, hl, cut, hl_links, nsend);
    t_hcells += now() - t0;
    if (r == 0) {
      // home: links as all P's, owners as all P's
      if (docells) {
        hdiffer |= hl_links.size() != links_all.size();
        for (std::size_t l = 0; !hdiffer && l < hl_links.size(); l++) {
          hdiffer |= H.ids[hl_links[l].proc] != links_all[l].proc;
          for (int k = 0; k < 3; k++) hdiffer |= hl_links[l].shift[k] != links_all[l].shift[k];
        }
      }
      hs.set_ring(hnear, hl);
      t0 = now();
      for (int i = 0; i < n; i++) hown[i] = H.ids[hs.find(b, H.g.data(), H.w.data(), &x[3 * i])];
      t_howner = now() - t0;
      for (int i = 0; i < nall; i++) hdiffer |= hown[i] != a[i];
    }
  }
  t_hcells /= nhomes;
  t_hbins /= nhomes;
  nheld /= nhomes;

  // the end-of-move update at home after the trial move (every generator moved by up to 0.1)
  VD3::GenSet Hold;
  VD3::held_select(b, allset, home, R, Hold);
  double dmax = 0.0;
  for (int i = 0; i < P; i++)
    dmax = std::max(dmax, VD3::gen_dist(b, i, allset.pos(i), i, allnew.pos(i)));
  VD3::GenSet known, out1, out2, none;
  // round 1: my record to |H| - 1 ranks, theirs from them (what the messages bring)
  t0 = now();
  std::vector<double> myrec;
  allnew.pack(home, myrec);
  for (int s2 = 0; s2 < Hold.size(); s2++) {
    std::vector<double> m;
    allnew.pack(Hold.ids[s2], m);
    known.unpack(m);
  }
  known.sort();
  const VD3::GenPlan plan = VD3::gen_plan(b, R, need, dmax, rhomax);
  const double R1 = R - 2.0 * dmax - 1e-9 * L;
  VD3::gen_finish(b, home, known, {}, none, R1, out1);
  const double t_round1 = now() - t0;
  // round 2 (grows the set back to HELD_GROW need): my messages as a sender, no jumps
  t0 = now();
  std::vector<int> dest2;
  std::vector<std::vector<double>> msg2;
  VD3::round2_messages(b, home, Hold, known, none, R, R, rhomax, dest2, msg2);
  const double t_round2 = now() - t0;
  std::size_t bytes2 = 0;
  for (const auto &m : msg2) bytes2 += m.size() * sizeof(double);
  {
    VD3::GenSet ref;
    VD3::held_select(b, allnew, home, R1, ref);
    hdiffer |= ref.ids != out1.ids;
  }
  differ += hdiffer;
  const std::size_t bytes1 = 2 * (Hold.size() - 1) * VD3::GENREC * sizeof(double);

  // round 1 through the relay (VD3::Relay) for the 16 homes: the messages and bytes each
  // sends (its asks, then one message per hop to each rank that takes records from it while
  // it owes it some) and receives, and the hops, from the parents of every rank on the chains
  // (VD3::relay_parent; face neighbours from the cells of all P: model bookkeeping, untimed)
  double r_sent = 0.0, r_recv = 0.0, r_bytes = 0.0, r_direct = 0.0, d_msgs = 0.0;
  int r_sent_max = 0, r_hops = 0;
  if (docells) {
    std::vector<std::vector<int>> nbr(P);
    for (int i = 0; i < P; i++) {
      for (const auto &f : cells[i].faces)
        if (f.nbr >= 0 && f.nbr != i) nbr[i].push_back(f.nbr);
      std::sort(nbr[i].begin(), nbr[i].end());
      nbr[i].erase(std::unique(nbr[i].begin(), nbr[i].end()), nbr[i].end());
    }
    std::unordered_map<long long, int> arrive;    // (m, k) -> the hop in which m gets k
    std::function<int(int, int)> hop_of = [&](int m, int k) -> int {
      if (m == k) return 0;
      const long long key = (long long) m * P + k;
      auto it = arrive.find(key);
      if (it != arrive.end()) return it->second;
      const int q = VD3::relay_parent(b, allset, m, k, nbr[m], R);
      const int a = q == k ? 1 : 1 + hop_of(q, k);
      arrive[key] = a;
      return a;
    };
    for (int r = 0; r < nhomes; r++) {
      const int h = (home + r * 7919) % P;
      VD3::GenSet Hh;
      VD3::held_select(b, allset, h, R, Hh);
      d_msgs += Hh.size() - 1;
      VD3::Relay rel;
      rel.plan(b, h, Hh, nbr[h], R);
      int sent = rel.from.size(), recv = 0;
      double bytes = (Hh.size() - 1) * sizeof(double);
      for (std::size_t p = 0; p < rel.from.size(); p++) {
        int last = 0;
        for (double k : rel.wants[p]) last = std::max(last, hop_of(h, (int) k));
        recv += last;
        r_hops = std::max(r_hops, last);
        if (std::binary_search(nbr[h].begin(), nbr[h].end(), rel.from[p]) == false)
          r_direct += rel.wants[p].size();
      }
      // the ranks that take records from h: its face neighbours (any k), and any holder of h
      // that takes h directly
      for (int s2 = 0; s2 < Hh.size(); s2++) {
        const int c = Hh.ids[s2];
        if (c == h) continue;
        const bool nb = std::binary_search(nbr[h].begin(), nbr[h].end(), c);
        int last = 0, owed = 0;
        if (nb) {
          VD3::GenSet Hc;
          VD3::held_select(b, allset, c, R, Hc);
          for (int t = 0; t < Hc.size(); t++) {
            const int k = Hc.ids[t];
            if (k == c || VD3::relay_parent(b, allset, c, k, nbr[c], R) != h) continue;
            owed++;
            last = std::max(last, hop_of(h, k) + 1);
          }
        } else if (VD3::relay_parent(b, allset, c, h, nbr[c], R) == h)
          owed = 1, last = 1;
        sent += last;
        bytes += owed * VD3::GENREC * sizeof(double);
      }
      r_sent += sent;
      r_recv += recv;
      r_bytes += bytes;
      r_sent_max = std::max(r_sent_max, sent);
    }
    r_sent /= nhomes, r_recv /= nhomes, r_bytes /= nhomes, r_direct /= nhomes, d_msgs /= nhomes;
  }

  // the install (the vd3 command and the first rebuild, what stays O(P) per rank once): the
  // sweep for coincident generators (a sort of all P along x, as vd3.cpp), the bins of all P,
  // home's own and near cells from them, and the cut to the held set (held_select over all
  // P); the arrays that hold all P meanwhile: the command's fractions, weights and sort
  // order, the comm's ids, fractions, coordinates and weights (the bins not counted)
  double t_install = 0.0;
  int coincident = 0;    // generators at the x of the previous one in the sweep
  {
    t0 = now();
    std::vector<int> order(P);
    for (int p = 0; p < P; p++) order[p] = p;
    std::sort(order.begin(), order.end(), [&](int a2, int b2) {
      return gen[3 * a2] < gen[3 * b2] || (gen[3 * a2] == gen[3 * b2] && a2 < b2);
    });
    for (int a2 = 0; a2 + 1 < P; a2++) coincident += gen[3 * order[a2 + 1]] == gen[3 * order[a2]];
    VD3::OwnerSearch is;
    is.prepare(b, P, gen.data(), w.data());
    VD3::Cell own;
    VD3::CellSet inear;
    VD3::own_cell(b, P, gen.data(), w.data(), is, home, own);
    VD3::near_cells(b, P, gen.data(), w.data(), is, own, home, cut, VD3::cell_radius(own), inear);
    VD3::add_cells(b, P, gen.data(), w.data(), is, told_of[0], inear);
    VD3::GenSet cutset;
    VD3::held_select(b, allset, home, R, cutset);
    t_install = now() - t0;
  }
  const std::size_t install_bytes =
      (std::size_t) P * (4 * sizeof(double) + sizeof(int)) +
      (std::size_t) P * (sizeof(int) + 7 * sizeof(double));

  std::printf("{\"install_s\": %.6g, \"install_bytes\": %zu, \"coincident\": %d, ", t_install,
              install_bytes, coincident);
  std::printf("\"relay_sent\": %.1f, \"relay_sent_max\": %d, \"relay_recv\": %.1f, "
              "\"relay_bytes\": %.0f, \"relay_direct\": %.1f, \"relay_hops\": %d, "
              "\"direct_msgs\": %.1f, ", r_sent, r_sent_max, r_recv, r_bytes, r_direct, r_hops,
              d_msgs);
  std::printf("\"dim\": %d, \"P\": %d, \"atoms\": %d, \"compared\": %d, \"moved_away\": %d, "
              "\"owner_all_s\": %.6g, \"owner_ring_s\": %.6g, \"ring_build_s\": %.6g, "
              "\"cells_all_s\": %.6g, \"ring\": %zu, \"wide\": %ld, \"differ\": %d, "
              "\"gen_bytes\": %zu, \"trial_all_s\": %.6g, \"trial_bins_s\": %.6g, "
              "\"trial_bins_build_s\": %.6g, \"trial_differ\": %d, \"links_all_s\": %.6g, "
              "\"cells_near_s\": %.6g, \"links_near_s\": %.6g, \"bins_s\": %.6g, "
              "\"near\": %.1f, \"whole_box\": %d, \"rhomax\": %.4g, \"links\": %zu, "
              "\"mem_before_bytes\": %zu, \"mem_now_bytes\": %zu, \"link_differ\": %d, "
              "\"recv_links_all\": %zu, \"move_all_s\": %.6g, \"move_local_s\": %.6g, "
              "\"follow\": %d, \"local_differ\": %d, \"held\": %.1f, \"held_R\": %.4g, "
              "\"held_bins_s\": %.6g, \"held_cells_s\": %.6g, \"held_owner_s\": %.6g, "
              "\"round1_s\": %.6g, \"round1_bytes\": %zu, \"round2_s\": %.6g, "
              "\"round2_bytes\": %zu, \"round2_plan\": %d, \"held_differ\": %d, "
              "\"cells_loc_s\": %.6g, \"links_loc_s\": %.6g, \"loc\": %.1f, \"told\": %.2f, "
              "\"tell\": %.2f, \"reach\": %.4g, \"mem_loc_bytes\": %zu, \"loc_differ\": %d}\n",
              dim, P, n, nall, away, t_all, t_ring, t_ring_build, t_cells, search.ring.size(),
              search.nwide, differ, (size_t) (4 * P * sizeof(double)), t_trial_all,
              t_trial_bins, t_trial_build, tdiffer, t_links, t_near, t_links_near, t_bins,
              nnear, mode, rhomax, links_near.size(), mem_before, mem_now, link_differ, recv_links,
              t_move_all, t_move_local, nfollow, ldiffer, nheld, R, t_hbins, t_hcells, t_howner,
              t_round1, bytes1, t_round2, bytes2, plan.round2 ? 1 : 0, hdiffer, t_loc,
              t_links_loc, nloc, ntold, ntell, reach, mem_loc, loc_differ);
  return differ ? 2 : 0;
}
