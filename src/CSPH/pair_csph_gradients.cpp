/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "pair_csph.h"

#include "atom.h"
#include "comm.h"
#include "csph_correction.h"
#include "fix_csph.h"
#include "force.h"
#include "neigh_list.h"
#include "pair_csph_lanes.h"

#include <cmath>
#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CSPH;

/* ----------------------------------------------------------------------
   particle gradients grad f_i = sum_j m_j/rho_j (f_j - f_i) grad_i W_ij of P, v (and rho).
   With several materials (F_MAT) only neighbours of the particle's own material count: a
   slope taken across a material interface carries the other material's state into this one
   (tin's GPa into air next to it, whose reconstructed pressure then sets P* of the pair)
------------------------------------------------------------------------- */

template <int FLAGS> void PairCSPH::gradients()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall) memset(grad, 0, sizeof(double) * ngrad_of((FLAGS & F_2D) == 0, (FLAGS & F_GRHO) != 0,
                                                      (FLAGS & F_KGC) != 0) * nall);
  constexpr int S = PG_STRIDE;
  for (int ii = 0; ii < list->inum; ii++)
    gradient_sums<FLAGS>(list->ilist[ii], pair_j.data() + pair_off[ii],
                         pair_geom.data() + S * pair_off[ii], (int) (pair_off[ii + 1] - pair_off[ii]));
  gradients_end<FLAGS>();
}

/* ----------------------------------------------------------------------
   the gradient sums of atom i over its n stored pairs (j in jl, (1/r, G) in pg), for i and,
   newton on or j local, for j
------------------------------------------------------------------------- */

template <int FLAGS>
void PairCSPH::gradient_sums(int i, const int *jl, const double *pg, int n)
{
  constexpr bool D3 = (FLAGS & F_2D) == 0;
  constexpr bool RHO = (FLAGS & F_GRHO) != 0;
  constexpr bool MAT = (FLAGS & F_MAT) != 0;
  constexpr bool KGC = (FLAGS & F_KGC) != 0;    // correction kernel: the moment matrix too
  constexpr int NG = ngrad_of(D3, RHO, KGC);
  constexpr int S = PG_STRIDE;
  const int *type = atom->type;
  const int *mat = hub->materials().index();
  // offsets: grad P, symmetric grad v, grad rho
  constexpr int GP = 0, GV = D3 ? 3 : 2, GR = D3 ? 9 : 5;
  constexpr int GB = kgc_of(D3, RHO), NB = nkgc_of(D3);
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  double *gf = grad;
  const double *q0 = pk[0];
  const double *x0 = atom->x[0];
  double *vs0 = vsig;
  const double *qi = q0 + NPACK * i;
  const double voli = qi[PVOL];
  const double rhoi = qi[PRHO], pi = qi[PP], vxi = qi[PV], vyi = qi[PV + 1], vzi = qi[PV + 2];
  const double xi = x0[3 * i], yi = x0[3 * i + 1], zi = x0[3 * i + 2];
  double gi[NG] = {0.0};
  const int mati = MAT ? mat[type[i]] : 0;
  double vsi = 0.0;
  // the signal speed here only in the runs with strength (the fluids' order-2 pair loop takes
  // it from contact_pairs' u_i, u_j: the same values)
  auto sums = [&](auto with_vsig) {
    for (int k = 0; k < n; k++) {
      const int j = jl[k];
      // G e = grad_i W_ij, e = (x_j - x_i)/r
      const double *g = pg + S * k;
      const double gr = g[PG_G] * g[PG_RINV];
      const double rx = x0[3 * j] - xi, ry = x0[3 * j + 1] - yi;
      const double rz = D3 ? x0[3 * j + 2] - zi : 0.0;
      const double gx = gr * rx, gy = gr * ry, gz = gr * rz;
      const double *qj = q0 + NPACK * j;
      const double volj = qj[PVOL];
      // the time step's signal speed at order 2, the largest relative normal speed
      // |u_i - u_j| of the pairs (every pair, as the pair loop sees them, in its arithmetic)
      if constexpr (decltype(with_vsig)::value) {
        const double rinv = g[PG_RINV];
        const double ex = rx * rinv, ey = ry * rinv, ez = D3 ? rz * rinv : 0.0;
        const double ui = D3 ? vxi * ex + vyi * ey + vzi * ez : vxi * ex + vyi * ey;
        const double uj = D3 ? qj[PV] * ex + qj[PV + 1] * ey + qj[PV + 2] * ez
                             : qj[PV] * ex + qj[PV + 1] * ey;
        const double app = std::fabs(ui - uj);
        vsi = app > vsi ? app : vsi;
        if (newton || j < nlocal) vs0[j] = app > vs0[j] ? app : vs0[j];
      }
      if constexpr (KGC) {
        // the moment matrix of every neighbour (the pair force sees them all): (x_j - x_i) G e,
        // the same for j (both factors change sign)
        double mm[6];
        mm[0] = rx * gx;
        mm[1] = ry * gy;
        if constexpr (D3) {
          mm[2] = rz * gz;
          mm[3] = rx * gy;
          mm[4] = rx * gz;
          mm[5] = ry * gz;
        } else {
          mm[2] = rx * gy;
        }
        // and the number-weighted moment matrix N of the own material (the neighbours the
        // density rate sums over): r G e e, no volumes, so that the rate follows the positions
        // alone. M and N in the two lanes of a v2d, entry by entry (the sums' layout until
        // finish_correction: M_a at GB + 2a, N_a at GB + 2a + 1), weights (V_j, 1) and (V_i, 1):
        // 1 mm is mm. A pair of two materials adds 0 mm to N: a sum that starts at +0 never is
        // -0, so adding a zero of either sign leaves its bits as they were
        double *mj = gf + NG * j + GB;
        const double own = (!MAT || mat[type[j]] == mati) ? 1.0 : 0.0;
        const v2d wi = {volj, own}, wj = {voli, own};
        for (int a = 0; a < NB; a++) store2(gi + GB + 2 * a, load2(gi + GB + 2 * a) + wi * mm[a]);
        if (newton || j < nlocal)
          for (int a = 0; a < NB; a++) store2(mj + 2 * a, load2(mj + 2 * a) + wj * mm[a]);
      }
      if constexpr (MAT)
        if (mat[type[j]] != mati) continue;
      const double dp = qj[PP] - pi;
      const double dvx = qj[PV] - vxi, dvy = qj[PV + 1] - vyi;
      // the x, y components in the two lanes of a register (v2d, as in eval), z alone; every
      // piece is read and written with one width at one place (store forwarding)
      const v2d gxy = {gx, gy};
      const v2d tp = dp * gxy, tv = v2d{dvx, dvy} * gxy;
      const double dvz = D3 ? qj[PV + 2] - vzi : 0.0;
      const double drh = RHO ? qj[PRHO] - rhoi : 0.0;
      const v2d to = 0.5 * (v2d{dvx, dvx} * v2d{gy, gz} + v2d{dvy, dvz} * v2d{gx, gx});
      const double txy = 0.5 * (dvx * gy + dvy * gx), tyz = 0.5 * (dvy * gz + dvz * gy);
      const v2d tr = drh * gxy;
      auto add = [&](double *y, double a) {
        store2(y + GP, load2(y + GP) + a * tp);
        store2(y + GV, load2(y + GV) + a * tv);
        if constexpr (D3) {
          y[GP + 2] += a * (dp * gz);
          y[GV + 2] += a * (dvz * gz);
          store2(y + GV + 3, load2(y + GV + 3) + a * to);
          y[GV + 5] += a * tyz;
        } else {
          y[GV + 2] += a * txy;
        }
        if constexpr (RHO) {
          store2(y + GR, load2(y + GR) + a * tr);
          if constexpr (D3) y[GR + 2] += a * (drh * gz);
        }
      };
      add(gi, volj);
      // grad_j W_ji = -grad_i W_ij and f_i - f_j = -(f_j - f_i): same sign
      if (newton || j < nlocal) add(gf + NG * j, voli);
    }
  };
  if (vsig_in_sums) {
    sums(std::true_type());
    vs0[i] = vsi > vs0[i] ? vsi : vs0[i];
  } else {
    sums(std::false_type());
  }
  double *g = gf + NG * i;
  for (int a = 0; a < NG; a++) g[a] += gi[a];
}

/* ----------------------------------------------------------------------
   after the sums of every entry: the ghosts' parts to their owners, the correction, the
   gradients to the ghosts
------------------------------------------------------------------------- */

template <int FLAGS> void PairCSPH::gradients_end()
{
  constexpr bool D3 = (FLAGS & F_2D) == 0;
  constexpr bool RHO = (FLAGS & F_GRHO) != 0;
  constexpr bool MAT = (FLAGS & F_MAT) != 0;
  constexpr bool KGC = (FLAGS & F_KGC) != 0;
  constexpr int NG = ngrad_of(D3, RHO, KGC);
  comm_mode = COMM_GRAD;
  if (force->newton_pair) comm->reverse_comm(this, NG);
  if constexpr (KGC) finish_correction<D3, RHO, MAT>();
  comm->forward_comm(this, NG);
}

/* ----------------------------------------------------------------------
   the kernel correction of every local atom (csph_correction.h): its moment matrix M, summed
   with the gradients, becomes B, and with one material the gradients are multiplied by B. With several materials the slopes stay the sums of the
   own material's neighbours (a one-sided neighbourhood at an interface, whose moment matrix is
   not M), while the contact force still takes B from all neighbours
------------------------------------------------------------------------- */

template <bool D3, bool RHO, bool MAT> void PairCSPH::finish_correction()
{
  constexpr int NG = ngrad_of(D3, RHO, true), GB = kgc_of(D3, RHO), GN = kgn_of(D3, RHO);
  constexpr int ND = D3 ? 3 : 2;
  constexpr int GV = D3 ? 3 : 2, GR = D3 ? 9 : 5;
  for (int i = 0; i < atom->nlocal; i++) {
    double *g = grad + NG * i;
    double *bc = g + GB;
    // the sums' interleaved M and N (gradient_sums) apart
    constexpr int NB = nkgc_of(D3);
    double ms[NB], ns[NB];
    for (int a = 0; a < NB; a++) {
      ms[a] = bc[2 * a];
      ns[a] = bc[2 * a + 1];
    }
    // M in, B out (the identity where the correction is blended off)
    double m[6], b[6];
    sym_unpack(ms, ND, 1.0, m);
    const double phi = kernel_correction(m, ND, b);
    sym_pack(b, ND, bc);
    // N in, C = N^-1 out (2-D: zz padded at the scale of xx, yy, so that the singularity test
    // is relative to them); a singular N (too few neighbours) gives C = 0, which compute()
    // recognises as a rate far from the number-density one and does not use
    double *nc = g + GN, nm[6], cm[6];
    sym_unpack(ns, ND, 0.5 * (ns[0] + ns[1]), nm);
    if (!invert_sym(nm, cm))
      for (int a = 0; a < 6; a++) cm[a] = 0.0;
    sym_pack(cm, ND, nc);
    if (phi == 0.0 || MAT) continue;
    double t[3];
    sym_times(b, g, ND, t);
    for (int a = 0; a < ND; a++) g[a] = t[a];
    if (RHO) {
      sym_times(b, g + GR, ND, t);
      for (int a = 0; a < ND; a++) g[GR + a] = t[a];
    }
    double sv[6];
    sym_unpack(g + GV, ND, 0.0, sv);
    correct_sym_tensor(b, sv);
    sym_pack(sv, ND, g + GV);
  }
}

// 2-D or 3-D, grad rho or not (solver), one or more materials, correction kernel or none
#define CSPH_GRAD(F)                                                                        \
  template void PairCSPH::gradients<F>();                                                   \
  template void PairCSPH::gradient_sums<F>(int, const int *, const double *, int);          \
  template void PairCSPH::gradients_end<F>();
#define CSPH_GRAD_KGC(F) CSPH_GRAD(F) CSPH_GRAD(F | PairCSPH::F_KGC)
#define CSPH_GRAD_MAT(F) CSPH_GRAD_KGC(F) CSPH_GRAD_KGC(F | PairCSPH::F_MAT)
#define CSPH_GRAD_RHO(F) CSPH_GRAD_MAT(F) CSPH_GRAD_MAT(F | PairCSPH::F_GRHO)
CSPH_GRAD_RHO(0)
CSPH_GRAD_RHO(PairCSPH::F_2D)
#undef CSPH_GRAD_RHO
#undef CSPH_GRAD_MAT
#undef CSPH_GRAD_KGC
#undef CSPH_GRAD
