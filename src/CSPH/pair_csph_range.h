/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// the neighbour range scan of pair csph (gather), included by the passes that scan: the pair
// collection (pair_csph_range.cpp) and the order-1 pair loop (pair_csph_flux.h)

#ifndef LMP_PAIR_CSPH_RANGE_H
#define LMP_PAIR_CSPH_RANGE_H

#include "pair_csph.h"

#include "atom.h"
#include "csph_kernel.h"
#include "csph_material.h"
#include "fix_csph.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>
#include <type_traits>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   the in-range neighbours of i with their geometry; returns their number. OUT = 0: into the
   nb arrays (j, dx dy dz r 1/r G); OUT = 1: j into oj, (1/r, G) into og;
   OUT = 2: as 1, and the pair terms of the summation density into rho_eval (fixed h);
   OUT = 3: as 1, and the kernel values W into wout (solids: the artificial stress).
   The scan stores every entry and advances only on the in-range ones (no branch on data);
   list order is kept, so sums come out as with a plain loop over the list. With h adaptive
   the scan runs over the range list's entries of ii (update_range_list), a subsequence of the
   list that holds every pair in range. oj needs room for all entries scanned.
------------------------------------------------------------------------- */

template <int KERNEL, int FLAGS, int OUT>
inline int PairCSPH::gather(int ii, int i, int *oj, double *og)
{
  constexpr bool HVAR = (FLAGS & F_HVAR) != 0;
  constexpr bool D3 = (FLAGS & F_2D) == 0;
  constexpr bool NDENS = (FLAGS & F_NDENS) != 0;
  constexpr int S = PG_STRIDE;
  const double *x0 = atom->x[0];
  const int *type = atom->type;
  const int itype = type[i];
  const double *cut = cutsq[itype];
  const double *ha = hatom;
  const double xi = x0[3 * i], yi = x0[3 * i + 1], zi = x0[3 * i + 2];
  const double hai = HVAR ? ha[i] : 0.0;
  const int *jlist = list->firstneigh[i];
  // h adaptive: the range list's positions in jlist
  const int *rjj = HVAR ? range_jj.data() + range_off[ii] : nullptr;
  const int jnum = HVAR ? (int) (range_off[ii + 1] - range_off[ii]) : list->numneigh[i];
  int *bj = oj;
  double *bdx = nbd + NB_DX * nbcap, *bdy = nbd + NB_DY * nbcap, *bdz = nbd + NB_DZ * nbcap;
  double *brsq = nbd + NB_RSQ * nbcap, *bri = nbd + NB_RINV * nbcap, *bg = nbd + NB_G * nbcap;
  double *bh = nbd + NB_H * nbcap;
  // scan: keep j and r^2 of the entries in range. If every type pair of itype has the same
  // cut-off and h (one material, or equal h), the type of j is not needed at all.
  const bool uniform = type_uniform[itype];
  const double cut0 = cut[itype];
  const bool scatter = force->newton_pair != 0;
  const int nlocal = atom->nlocal;
  // the pair fracture rule (F_FRACT): i's flags of its list entries (1: broken), frel
  constexpr bool FRACT = (FLAGS & F_FRACT) != 0;
  int *hf = FRACT ? fix_history->firstflag[i] : nullptr;
  double *hv = FRACT ? fix_history->firstvalue[i] : nullptr;
  const double *fr = FRACT ? frel.data() : nullptr;
  double *nb = FRACT ? nbroke.data() : nullptr;
  const double fri = FRACT ? fr[i] : 0.0;
  int n = 0;
  auto scan = [&](auto same) {
    for (int s = 0; s < jnum; s++) {
      const int jj = HVAR ? rjj[s] : s;
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x0[3 * j] - xi, dy = x0[3 * j + 1] - yi;
      const double rsq = D3 ? dx * dx + dy * dy + (x0[3 * j + 2] - zi) * (x0[3 * j + 2] - zi)
                            : dx * dx + dy * dy;
      bj[n] = j;
      brsq[n] = rsq;
      bool in = rsq < (decltype(same)::value ? cut0 : cut[type[j]]);
      if (HVAR) {
        const double hij = 0.5 * (hai + ha[j]);
        bh[n] = hij;
        in = in & (rsq < 4.0 * hij * hij);
      }
      if constexpr (FRACT) {
        // a broken pair stays broken (out of range for every pass); a pair in range breaks
        // when its pair density is below rho0/f: frel_i + frel_j < 0
        if (in && !hf[jj] && fri + fr[j] < 0.0) {
          hf[jj] = 1;
          hv[jj] = 1.0;
          nb[i] += 1.0;
          if (scatter || j < nlocal) nb[j] += 1.0;
        }
        // newton off: a pair with a ghost is in the lists of both ranks
        if (hf[jj]) nkept += scatter || j < nlocal ? 1.0 : 0.5;
        in = in & !hf[jj];
      }
      n += in;
    }
  };
  if (uniform)
    scan(std::true_type());
  else
    scan(std::false_type());
  // geometry and kernel gradient of the pairs in range (OUT = 2: and the summation density,
  // in the order of density_start's former pair loop, so the sums are the same)
  const double *hinv_i = hinv[itype];
  const double *gnorm_i = gnorm[itype];
  const double *wnorm_i = wnorm[itype];
  const double *rmass = atom->rmass, *mass = atom->mass;
  double *rho = OUT == 2 ? hub->rho_eval() : nullptr;
  const double mi = OUT == 2 ? (rmass ? rmass[i] : mass[itype]) : 0.0;
  double rhoi = 0.0;
  double ni = 0.0;
  double *rr = NDENS ? rates[0] : nullptr;
  const int *mat = NDENS ? hub->materials().index() : nullptr;
  const int mati = NDENS ? mat[itype] : 0;
  // continuity: the step's drift of i and its neighbours, for the pair distance before it
  const double *drift0 = NDENS ? hub->drift()[0] : nullptr;
  const double *di = NDENS ? drift0 + 3 * i : nullptr;
  double dni = 0.0;
  // pairs of two materials (more than one material): i's volume, j's in the loop
  const double *pk0 = NDENS ? pk[0] : nullptr;
  const double vi = NDENS ? pk0[NPACK * i + PVOL] : 0.0;
  double nxi = 0.0;    // sum_j (V_j / V_i) W_ij over the other materials
  for (int k = 0; k < n; k++) {
    const int j = bj[k];
    const double r = std::sqrt(brsq[k]);
    double hi, gn, wn = 0.0;    // wn: the kernel's normalisation (OUT = 2 or NDENS)
    if (HVAR) {
      hi = 1.0 / bh[k];
      gn = knorm * hi * hi * hi;
      if (D3) gn *= hi;
      if (NDENS || OUT == 3) wn = gn * bh[k];
    } else {
      const int jtype = uniform ? itype : type[j];
      hi = hinv_i[jtype];
      gn = gnorm_i[jtype];
      if (OUT >= 2 || NDENS) wn = wnorm_i[jtype];
    }
    if constexpr (NDENS) {
      // own-material number density: the relative rate of a particle at a material interface
      // is the one-sided estimate of its own material (the other material's particles take no
      // part in its density rate: added on top of the normalised own-material part they
      // counted the divergence twice, the air next to tin at 9.2 instead of 6.5 kg/m^3)
      if (mat[type[j]] == mati) {
        const double w = wn * CSPH::Kernel<KERNEL>::f(r * hi);
        ni += w;
        // and the pair's part of the sum's change over the drift, W(r) - W(r before), at this
        // step's h. A pair that left the support during the drift is not in range: its W
        // before was within (drift/h)^4 of 0 (the kernels vanish to fourth order at q = 2)
        const double *dj = drift0 + 3 * j;
        const double ox = x0[3 * j] - xi - (dj[0] - di[0]);
        const double oy = x0[3 * j + 1] - yi - (dj[1] - di[1]);
        const double oz = D3 ? x0[3 * j + 2] - zi - (dj[2] - di[2]) : 0.0;
        const double qo = std::sqrt(ox * ox + oy * oy + oz * oz) * hi;
        const double dw = w - (qo < CSPH::KERNEL_SUPPORT ? wn * CSPH::Kernel<KERNEL>::f(qo) : 0.0);
        dni += dw;
        if (scatter || j < nlocal) {
          rr[NRATE * j + RATE_N] += w;
          dnk[j] += dw;
        }
      } else {
        // a pair of two materials: j counts as the V_j / V_i particles of i's material that
        // would fill its volume (and i in j's sum as V_i / V_j), so that n_i is the sum of a
        // complete neighbourhood; its rate is the flux loop's, at the contact velocity
        const double w = wn * CSPH::Kernel<KERNEL>::f(r * hi);
        const double vj = pk0[NPACK * j + PVOL];
        nxi += w * (vj / vi);
        if (scatter || j < nlocal) ncross[j] += w * (vi / vj);
      }
    }
    const double rinv = 1.0 / r;
    const double G = gn * CSPH::Kernel<KERNEL>::g(r * hi);
    if constexpr (OUT) {
      double *g = og + S * k;
      g[PG_RINV] = rinv;
      g[PG_G] = G;
      if constexpr (OUT == 3) wout[k] = wn * CSPH::Kernel<KERNEL>::f(r * hi);
      if constexpr (OUT == 2) {
        const double w = wn * CSPH::Kernel<KERNEL>::f(r * hi);
        rhoi += (rmass ? rmass[j] : mass[type[j]]) * w;
        if (scatter || j < nlocal) rho[j] += mi * w;
      }
    } else {
      bdx[k] = x0[3 * j] - xi;
      bdy[k] = x0[3 * j + 1] - yi;
      if (D3) bdz[k] = x0[3 * j + 2] - zi;
      bri[k] = rinv;
      bg[k] = G;
    }
  }
  if constexpr (OUT == 2) rho[i] += rhoi;
  if constexpr (NDENS) {
    rr[NRATE * i + RATE_N] += ni;
    dnk[i] += dni;
    if (nxi > 0.0) ncross[i] += nxi;
  }
  return n;
}

}    // namespace LAMMPS_NS

#endif
