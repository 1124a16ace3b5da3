/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// The arithmetic of the order-2 fluid pairs that enters no sum (pair_csph_flux.h), two pairs
// of one particle at a time in the lanes of a v2d, before the pair loop that does the sums:
// the pair's direction e, u_i and u_j along it, the reconstruction to the midpoint, the
// contact solution, the force along e (or along (B_i + B_j)/2 e) and its power, and the
// linear-exact density rates of both sides. Lane by lane these are the operations of the
// scalar loop in their order, so the results are the same bits; i's gradients and matrices
// are one broadcast register per entry for all its pairs, and the divisions (van Leer, HLLC,
// acoustic) of two pairs take one divpd. The pair loop then adds the results to i's sums in
// pair order and scatters them to j.

#ifndef LMP_PAIR_CSPH_CONTACT_H
#define LMP_PAIR_CSPH_CONTACT_H

#include "pair_csph.h"

#include "atom.h"
#include "csph_material.h"
#include "csph_riemann.h"
#include "fix_csph.h"
#include "pair_csph_lanes.h"

#include <cfloat>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   the n stored pairs (j in jl, (1/r, G) in pg) of atom i into out: blocks of two pairs,
   CP_FIELDS fields of two lanes each (pair k's field F at out[CP_FIELDS * (k & ~1) + 2 F +
   (k & 1)]); an odd n is padded with its last pair (computed, never used). Fluids at order 2.
   CRATE: the linear-exact rates (correction kernel with continuity)
------------------------------------------------------------------------- */

template <class FLUX, int RECON, int SOLVER, bool D3, bool CRATE>
inline void PairCSPH::contact_pairs(int i, int n, const int *jl, const double *pg, double *out)
{
  using CSPH::v2d;
  constexpr int S = PG_STRIDE;
  constexpr bool RRHO = reconstructs_rho(SOLVER);
  constexpr bool CORRECTED = FLUX::CORRECTED;
  constexpr int NG = ngrad_of(D3, RRHO, CORRECTED);
  constexpr int ND = D3 ? 3 : 2, NV = D3 ? 6 : 3, NB = nkgc_of(D3);
  constexpr int GP = 0, GV = D3 ? 3 : 2, GR = D3 ? 9 : 5;
  constexpr int GB = kgc_of(D3, RRHO), GN = kgn_of(D3, RRHO);
  const double *x0 = atom->x[0];
  const double *q0 = pk[0];
  const double *gf = grad;
  const int *type = atom->type;
  const CSPH::RiemannParams *rp = hub->materials().riemann();
  auto all = [](double a) { return v2d{a, a}; };
  const double *qi = q0 + NPACK * i;
  const v2d vxi = all(qi[PV]), vyi = all(qi[PV + 1]), vzi = all(qi[PV + 2]);
  const v2d rhoi = all(qi[PRHO]), pi = all(qi[PP]), ci = all(qi[PC]);
  const v2d vi2 = all(2.0 * qi[PVOL]);
  const v2d xi = all(x0[3 * i]), yi = all(x0[3 * i + 1]), zi = all(x0[3 * i + 2]);
  const int itype = type[i];
  const CSPH::RiemannParams &rpi = rp[itype];
  const v2d pfi = all(rpi.pfloor);
  // i's gradient entries (grad P, the symmetric grad v, grad rho) and matrices (B, C), one
  // register each
  const double *gi = gf + NG * i;
  v2d gp[ND], gv[NV], gr[RRHO ? ND : 1], bi[CORRECTED ? NB : 1], cn[CRATE ? NB : 1];
  for (int a = 0; a < ND; a++) gp[a] = all(gi[GP + a]);
  for (int a = 0; a < NV; a++) gv[a] = all(gi[GV + a]);
  if constexpr (RRHO)
    for (int a = 0; a < ND; a++) gr[a] = all(gi[GR + a]);
  if constexpr (CORRECTED)
    for (int a = 0; a < NB; a++) bi[a] = all(gi[GB + a]);
  if constexpr (CRATE)
    for (int a = 0; a < NB; a++) cn[a] = all(gi[GN + a]);
  for (int k = 0; k < n; k += 2) {
    const int k1 = k + 1 < n ? k + 1 : k;
    const int j0 = jl[k], j1 = jl[k1];
    const double *qa = q0 + NPACK * j0, *qb = q0 + NPACK * j1;
    const double *ga = gf + NG * j0, *gb = gf + NG * j1;
    const double *xa = x0 + 3 * j0, *xb = x0 + 3 * j1;
    auto two = [](const double *a, const double *b, int f) { return v2d{a[f], b[f]}; };
    const v2d rinv = {pg[S * k + PG_RINV], pg[S * k1 + PG_RINV]};
    const v2d G = {pg[S * k + PG_G], pg[S * k1 + PG_G]};
    const v2d dx = two(xa, xb, 0) - xi, dy = two(xa, xb, 1) - yi;
    const v2d dz = D3 ? two(xa, xb, 2) - zi : all(0.0);
    const v2d ex = dx * rinv, ey = dy * rinv, ez = D3 ? dz * rinv : all(0.0);
    const v2d vxj = two(qa, qb, PV), vyj = two(qa, qb, PV + 1);
    const v2d vzj = D3 ? two(qa, qb, PV + 2) : all(0.0);
    v2d ui, uj;
    if constexpr (D3) {
      ui = vxi * ex + vyi * ey + vzi * ez;
      uj = vxj * ex + vyj * ey + vzj * ez;
    } else {
      ui = vxi * ex + vyi * ey;
      uj = vxj * ex + vyj * ey;
    }
    const v2d rhoj = two(qa, qb, PRHO), pj = two(qa, qb, PP), cj = two(qa, qb, PC);
    // the higher floor of the pair
    const int t0 = type[j0], t1 = type[j1];
    const v2d pfj = {rp[t0].pfloor, rp[t1].pfloor};
    const v2d pf = pfi > pfj ? pfi : pfj;
    // reconstruct u, P (and rho for hllc, exact) to the pair midpoint (c stays the
    // particle's); keep first order if non-physical. The changes over half the distance are
    // grad f . d/2 and e.grad(v).d/2 (d/2 = e r/2; the symmetric part of grad v with the
    // weights of xx yy (zz) xy (xz yz)), each side's sum in the order of slope_pair
    const v2d hw[3] = {0.5 * dx, 0.5 * dy, 0.5 * dz};
    v2d ew[6];
    CSPH::halfstep_weights<D3>(hw, ex, ey, ez, ew);
    auto slopes = [&](const v2d *g, int off, const v2d *w, int m, v2d &si, v2d &sj) {
      si = g[0] * w[0];
      sj = two(ga, gb, off) * w[0];
      for (int a = 1; a < m; a++) {
        si += g[a] * w[a];
        sj += two(ga, gb, off + a) * w[a];
      }
    };
    v2d spi, spj, sui, suj;
    slopes(gp, GP, hw, ND, spi, spj);
    slopes(gv, GV, ew, NV, sui, suj);
    const v2d dp = 0.5 * (pj - pi), du = 0.5 * (uj - ui);
    const v2d pl = pi + CSPH::limit_lanes<RECON>(spi, dp), pr = pj - CSPH::limit_lanes<RECON>(spj, dp);
    const v2d ul = ui + CSPH::limit_lanes<RECON>(sui, du), ur = uj - CSPH::limit_lanes<RECON>(suj, du);
    v2d rl = rhoi, rr = rhoj;
    auto ok = (pl >= pf) & (pr >= pf);
    if constexpr (RRHO) {
      v2d sri, srj;
      slopes(gr, GR, hw, ND, sri, srj);
      const v2d dr = 0.5 * (rhoj - rhoi);
      rl += CSPH::limit_lanes<RECON>(sri, dr);
      rr -= CSPH::limit_lanes<RECON>(srj, dr);
      ok = (rl > 0.0) & (rr > 0.0) & ok;
    }
    rl = ok ? rl : rhoi;
    rr = ok ? rr : rhoj;
    const v2d Lu = ok ? ul : ui, Lp = ok ? pl : pi, Ru = ok ? ur : uj, Rp = ok ? pr : pj;
    // the contact solution (csph_riemann.h): hllc and acoustic in the lanes, the others per
    // pair
    v2d ps, us;
    if constexpr (SOLVER == CSPH::HLLC) {
      const v2d sl = (Lu - ci < Ru - cj) ? Lu - ci : Ru - cj;
      const v2d sr = (Lu + ci > Ru + cj) ? Lu + ci : Ru + cj;
      const v2d ml = rl * (sl - Lu);
      const v2d mr = rr * (sr - Ru);
      us = (Rp - Lp + ml * Lu - mr * Ru) / (ml - mr - DBL_MIN);
      ps = Lp + ml * (us - Lu);
    } else if constexpr (SOLVER == CSPH::ACOUSTIC) {
      const v2d zl = rl * ci, zr = rr * cj;
      const v2d inv = 1.0 / (zl + zr + DBL_MIN);
      us = (zl * Lu + zr * Ru + Lp - Rp) * inv;
      ps = (zr * Lp + zl * Rp + zl * zr * (Lu - Ru)) * inv;
    } else {
      const int tj[2] = {t0, t1};
      for (int l = 0; l < 2; l++) {
        const CSPH::State L{rl[l], Lu[l], Lp[l], ci[l]}, R{rr[l], Ru[l], Rp[l], cj[l]};
        double p, u;
        FLUX::template contact<SOLVER>(L, R, rpi, rp[tj[l]], p, u);
        ps[l] = p;
        us[l] = u;
      }
    }
    ps = ps < pf ? pf : ps;
    // the force 2 G V_i V_j P* along e, or with the kernel correction along (B_i + B_j)/2 e
    // (fex fey fez), its power at the contact velocity u* e plus the pair's mean tangential
    // velocity: e^.v* = (u* - u_mean)(e^.e) + e^.v_mean
    const v2d gw = G * vi2 * two(qa, qb, PVOL);
    const v2d fp = gw * ps;
    v2d fex = ex, fey = ey, fez = ez, fue = us;
    if constexpr (CORRECTED) {
      v2d bs[NB];
      for (int a = 0; a < NB; a++) bs[a] = bi[a] + two(ga, gb, GB + a);
      const v2d vmx = vxi + vxj, vmy = vyi + vyj;
      if constexpr (D3) {
        const v2d vmz = vzi + vzj;
        fex = 0.5 * (bs[0] * ex + bs[3] * ey + bs[4] * ez);
        fey = 0.5 * (bs[3] * ex + bs[1] * ey + bs[5] * ez);
        fez = 0.5 * (bs[4] * ex + bs[5] * ey + bs[2] * ez);
        fue = (us - 0.5 * (ui + uj)) * (fex * ex + fey * ey + fez * ez) +
            0.5 * (fex * vmx + fey * vmy + fez * vmz);
      } else {
        fex = 0.5 * (bs[0] * ex + bs[2] * ey);
        fey = 0.5 * (bs[2] * ex + bs[1] * ey);
        fue = (us - 0.5 * (ui + uj)) * (fex * ex + fey * ey) + 0.5 * (fex * vmx + fey * vmy);
      }
    }
    double *o = out + CP_FIELDS * k;
    CSPH::store2(o + 2 * CP_UI, ui);
    CSPH::store2(o + 2 * CP_UJ, uj);
    CSPH::store2(o + 2 * CP_US, us);
    CSPH::store2(o + 2 * CP_FP, fp);
    CSPH::store2(o + 2 * CP_FX, fp * fex);
    CSPH::store2(o + 2 * CP_FY, fp * fey);
    CSPH::store2(o + 2 * CP_FZ, fp * fez);
    CSPH::store2(o + 2 * CP_FPU, fp * fue);
    if constexpr (CRATE) {
      // the linear-exact rates of both sides, G (v_i - v_j).C e (C = N^-1 of each side, the
      // compact layout: 3-D xx yy zz xy xz yz, 2-D xx yy xy)
      const v2d dvx = vxi - vxj, dvy = vyi - vyj, dvz = D3 ? vzi - vzj : all(0.0);
      auto rate = [&](auto c) {
        if constexpr (D3)
          return G * (dvx * (c(0) * ex + c(3) * ey + c(4) * ez) +
                      dvy * (c(3) * ex + c(1) * ey + c(5) * ez) +
                      dvz * (c(4) * ex + c(5) * ey + c(2) * ez));
        else
          return G * (dvx * (c(0) * ex + c(2) * ey) + dvy * (c(2) * ex + c(1) * ey));
      };
      CSPH::store2(o + 2 * CP_CI, rate([&](int a) { return cn[a]; }));
      CSPH::store2(o + 2 * CP_CJ, rate([&](int a) { return two(ga, gb, GN + a); }));
    }
  }
}

}    // namespace LAMMPS_NS

#endif
