/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// rigid planar walls of pair csph: mirror interactions in the pair terms and in the
// summation density

#include "pair_csph.h"

#include "atom.h"
#include "csph_flux.h"
#include "csph_kernel.h"
#include "fix_csph.h"
#include "force.h"
#include "neigh_list.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CSPH;

/* ----------------------------------------------------------------------
   mirror interactions with rigid walls. For a pair (i, j) near a wall, the image j' of j
   (normal velocity reversed) acts on i and the image i' acts on j; |x_i - x_j'| = |x_j - x_i'|
   and both problems are mirror images, so the energy they give i and j cancels (a rigid wall
   does no work) and only the normal momentum goes to the wall. The half list holds each pair
   once; j = i gives the self image.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the images, chosen at init: each wall's, and where walls on different axes meet, the image
   across their edge (reflected in both) and across their corner (in all three), so that the
   flow at an edge or a corner is the mirror-symmetric continuation of the scene, as at a
   wall. The composed reflection M is diagonal with M^2 = 1, like a single one: a pair's two
   problems (a, M b) and (b, M a) are still mirror images (u* of one is -u* of the other), so
   their energies cancel and the momentum they give is along the reflected axes alone. Walls
   on one axis (xlo and xhi) give no double image: it would be two channel widths away, out
   of range unless the channel is narrower than the cut-off.
------------------------------------------------------------------------- */

void PairCSPH::build_mirrors()
{
  mirrors.clear();
  const int nw = walls.size();
  auto add = [&](std::initializer_list<int> ws) {
    Mirror m{};
    int nf = 0;
    for (int w : ws) {
      const Wall &wl = walls[w];
      if (m.mask & (1 << wl.dim)) return;    // two walls on one axis: no image
      m.dim[m.n] = wl.dim;
      m.side[m.n] = wl.side;
      m.coord[m.n] = wl.coord;
      m.mask |= 1 << wl.dim;
      if (wl.mu > 0.0) {
        nf++;
        m.fric = m.n;
        m.mu = wl.mu;
      }
      m.n++;
    }
    // friction: an edge or corner image is the image across the one wall with friction of the
    // particle mirrored in the others (symmetry planes, free slip); where two walls with
    // friction meet, their edge is no mirror-symmetric continuation and its image is free slip
    if (nf != 1) m.fric = -1, m.mu = 0.0;
    mirrors.push_back(m);
  };
  for (int a = 0; a < nw; a++) add({a});
  for (int a = 0; a < nw; a++)
    for (int b = a + 1; b < nw; b++) add({a, b});
  for (int a = 0; a < nw; a++)
    for (int b = a + 1; b < nw; b++)
      for (int c = b + 1; c < nw; c++) add({a, b, c});
}

PairCSPH::WallLoop PairCSPH::select_wall_loop() const
{
#define CSPH_WE(S, K) &PairCSPH::wall_terms<S, K>
#define CSPH_WK(S)                                                     \
  (kernel == WENDLAND_C2 ? CSPH_WE(S, WENDLAND_C2)                     \
                         : (kernel == WENDLAND_C4 ? CSPH_WE(S, WENDLAND_C4) : CSPH_WE(S, CUBIC)))
  if (solver == ACOUSTIC) return CSPH_WK(ACOUSTIC);
  if (solver == IMPEDANCE) return CSPH_WK(IMPEDANCE);
  if (solver == HLLC) return CSPH_WK(HLLC);
  return CSPH_WK(EXACT);
#undef CSPH_WK
#undef CSPH_WE
}

/* ----------------------------------------------------------------------
   virial of a mirror interaction: the pair (a, image of b) of the mirrored system, half of
   it to the real side (its mirror pair (b, image of a) is the other half); f_a = -d fp/r
   with d = x_b' - x_a
------------------------------------------------------------------------- */

// the same for a force fa on a that is not along d (a wall's friction): -d (x) fa / 2
void PairCSPH::wall_virial_xyz(int a, const double *fa, double dx, double dy, double dz)
{
  const double v[6] = {-0.5 * dx * fa[0], -0.5 * dy * fa[1], -0.5 * dz * fa[2],
                       -0.5 * dx * fa[1], -0.5 * dx * fa[2], -0.5 * dy * fa[2]};
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += v[k];
  if (vflag_atom && (force->newton_pair || a < atom->nlocal))
    for (int k = 0; k < 6; k++) vatom[a][k] += v[k];
}

void PairCSPH::wall_virial(int a, double fr, double dx, double dy, double dz)
{
  const double s = 0.5 * fr;
  const double v[6] = {s * dx * dx, s * dy * dy, s * dz * dz,
                       s * dx * dy, s * dx * dz, s * dy * dz};
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += v[k];
  if (vflag_atom && (force->newton_pair || a < atom->nlocal))
    for (int k = 0; k < 6; k++) vatom[a][k] += v[k];
}

/* ----------------------------------------------------------------------
   every particle i of the list within the cut-off of a mirror's walls with itself (j = i),
   then its neighbours j whose image can be in range (image distance >= d_i + d_j along each
   reflected axis)
------------------------------------------------------------------------- */

template <class Visit> void PairCSPH::each_wall_pair(Visit visit) const
{
  double **x = atom->x;
  const double reach = cutforce;
  for (const auto &m : mirrors) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      double di[3];    // > 0 on the fluid side
      bool near = true;
      for (int k = 0; k < m.n; k++) {
        di[k] = m.depth(k, x[i]);
        near = near && di[k] < reach;
      }
      if (!near) continue;
      visit(i, i, m);
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        bool in = true;
        for (int k = 0; k < m.n && in; k++)
          in = di[k] + m.depth(k, x[j]) < reach;
        if (in) visit(i, j, m);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   summation density next to rigid walls: the mirror images of a particle and of its
   neighbours belong to its kernel sum, as they take part in its pair terms; without them the
   particles at a wall sum to ~0.75 of the density (Mie-Grueneisen tin at 50/mm: 5467 instead
   of 7290 kg/m^3, torn off the wall at step 2). Fixed h (summation forbids h adaptive).
------------------------------------------------------------------------- */

template <int KERNEL> void PairCSPH::wall_density()
{
  double **x = atom->x;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  double *rho = hub->rho_eval();
  auto w_image = [&](int a, int b, const Mirror &m) {
    const int ta = type[a], tb = type[b];
    double d[3] = {x[b][0], x[b][1], x[b][2]};
    m.reflect(d);
    for (int k = 0; k < 3; k++) d[k] -= x[a][k];
    const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (rsq >= cutsq[ta][tb]) return 0.0;
    return wnorm[ta][tb] * Kernel<KERNEL>::f(std::sqrt(rsq) * hinv[ta][tb]);
  };
  each_wall_pair([&](int i, int j, const Mirror &m) {
    const double mi = rmass ? rmass[i] : mass[type[i]];
    if (j == i) {
      rho[i] += mi * w_image(i, i, m);
      return;
    }
    // |x_i - x_j'| = |x_j - x_i'|: one kernel value for both
    const double wij = w_image(i, j, m);
    rho[i] += (rmass ? rmass[j] : mass[type[j]]) * wij;
    if (newton || j < nlocal) rho[j] += mi * wij;
  });
}

template <int SOLVER, int KERNEL> void PairCSPH::wall_terms()
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  const double *rho = hub->rho_eval();
  const double *p = hub->p();
  const double *c = hub->c();
  double **v = hub->v_eval();
  const RiemannParams *rp = hub->materials().riemann();
  const bool hvar = eta > 0.0;
  const bool dri = hub->density_riemann();
  const bool summ = hub->summation();
  const int *mat = hub->materials().index();
  const bool solid = hub->strength();
  double **drift = (!summ && !dri) ? hub->drift() : nullptr;

  // solids: a particle's stress S (qs, pack_solid) mirrored in the planes of mask (bit d:
  // reflected along d): M S M with M = diag(+-1), so a shear component S_kl changes sign when
  // exactly one of k, l is reflected (an edge xy: S_xz, S_yz; a corner: none)
  auto mirrored_stress = [&](int a, int mask, double *sm) {
    const double *q = qs + NQS * a + QS_S;
    static constexpr int PAIR[3][2] = {{0, 1}, {0, 2}, {1, 2}};    // xy xz yz
    for (int k = 0; k < 3; k++) sm[k] = q[k];
    for (int k = 0; k < 3; k++) {
      const bool flip = ((mask >> PAIR[k][0]) ^ (mask >> PAIR[k][1])) & 1;
      sm[3 + k] = flip ? -q[3 + k] : q[3 + k];
    }
  };
  // e.S.e of a particle's stress, mirrored by mask for an image
  auto normal_stress = [&](int a, double ex, double ey, double ez, int mask) {
    double q[6];
    mirrored_stress(a, mask, q);
    return q[0] * ex * ex + q[1] * ey * ey + q[2] * ez * ez +
        2.0 * (q[3] * ex * ey + q[4] * ex * ez + q[5] * ey * ez);
  };

  // one mirror problem: particle a (gets the terms) and the image of b (reflected in the
  // mirror's walls: one, an edge's two or a corner's three)
  auto image = [&](int a, int b, const Mirror &m) {
    const int ta = type[a], tb = type[b];
    double xb[3] = {x[b][0], x[b][1], x[b][2]};
    double vb[3] = {v[b][0], v[b][1], v[b][2]};
    m.reflect(xb);
    m.flip(vb);
    double dx = xb[0] - x[a][0], dy = xb[1] - x[a][1], dz = xb[2] - x[a][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (rsq >= cutsq[ta][tb] || rsq == 0.0) return;
    // a particle driven across the plane (as at the rim of a Taylor bar's mushroom) has its
    // own image on the fluid side, receding from it as it moves on: that problem's tension
    // held it beyond the plane and drained its internal energy until it left its equation of
    // state. Its self-image problem is taken as that of the particle reflected to the fluid
    // side (e along the wall's outward normal): moving further out is then an approach to the
    // wall, which pushes it back, and the wall never pulls it (P* >= 0); its density is left
    // to its real neighbours (the image of a particle beyond the plane is not a neighbour in
    // the continuity sum: it moved its density with every crossing). An edge or corner image:
    // reflected to the fluid side of each of its planes that the particle is beyond
    bool beyond = false;
    if (a == b) {
      double *d3[3] = {&dx, &dy, &dz};
      for (int k = 0; k < m.n; k++)
        if (m.depth(k, x[a]) < 0.0) {
          beyond = true;
          *d3[m.dim[k]] = -*d3[m.dim[k]];
        }
    }
    double hi, gn;
    if (hvar) {
      if (!pair_kernel<1>(a, b, ta, tb, rsq, hi, gn)) return;
    } else {
      pair_kernel<0>(a, b, ta, tb, rsq, hi, gn);
    }
    const double r = std::sqrt(rsq);
    const double ex = dx / r, ey = dy / r, ez = dz / r;
    const double G = gn * Kernel<KERNEL>::g(r * hi);
    const double ua = v[a][0] * ex + v[a][1] * ey + v[a][2] * ez;
    const double ub = vb[0] * ex + vb[1] * ey + vb[2] * ez;
    // a solid's normal problem carries P - e.S.e; without friction the wall takes no shear
    // (free slip)
    double pa = p[a], pb = p[b];
    if (solid) {
      pa -= normal_stress(a, ex, ey, ez, 0);
      pb -= normal_stress(b, ex, ey, ez, m.mask);
    }
    const State L{rho[a], ua, pa, c[a]}, R{rho[b], ub, pb, c[b]};
    double ps, us;
    FluidFlux::contact<SOLVER>(L, R, rp[ta], rp[tb], ps, us);
    const double pf = rp[ta].pfloor > rp[tb].pfloor ? rp[ta].pfloor : rp[tb].pfloor;
    if (ps < pf) ps = pf;
    if (beyond && ps < 0.0) ps = 0.0;
    const double fp = 2.0 * G * pk[a][PVOL] * pk[b][PVOL] * ps;
    f[a][0] -= fp * ex;
    f[a][1] -= fp * ey;
    f[a][2] -= fp * ez;
    if (vflag_either) wall_virial(a, fp / r, dx, dy, dz);
    // a wall with friction, two solids (a and the image of b): Coulomb friction in the wall's
    // frame. The wall-tangential traction t* of the shear problem of a against the no-slip
    // image of b (the wall at rest: velocity -v_b, traction S_b.n, impedance Z_b; for a = b
    // the rigid wall, t* = t_a - Z_a w_a, w* = 0), at most mu P* (P* > 0, the pair's
    // compressive normal contact stress; none in tension), with the weight of the pair's
    // normal force on the wall, 2 G V_a V_b |e.n|. Its power is not in the energy rate: the
    // wall at rest does no work, and the kinetic energy friction takes from a goes into a's
    // internal energy. dva: a's tangential velocity change at the contact, (t* - t_a)/Z_a (the
    // characteristic of a's side: 0 - w_a for a sticking self image, the wall at rest), added
    // to the contact velocity of a's velocity gradient (with t*/Z_a instead, the wall layer's
    // shear stress fed its own contact velocity and a sticking slab blew up in 20 steps).
    // An edge or corner image with one wall with friction (build_mirrors): the image across
    // that wall of b mirrored in the others (symmetry planes): its stress and velocity
    // mirrored in them
    double dva[3];
    bool fric = false;
    if (solid && m.fric >= 0) {
      const double za = qs[NQS * a + QS_ZS], zb = qs[NQS * b + QS_ZS];
      if (za > 0.0 && zb > 0.0) {
        fric = true;
        const int wd = m.dim[m.fric], wside = m.side[m.fric];
        double sta[3], stb[3], wa[3], wb[3], ts[3], ws[3], sb[6];
        const double *sa = qs + NQS * a + QS_S;
        mirrored_stress(b, m.mask & ~(1 << wd), sb);
        // (S n) for n = side along wd: the row wd of S (xx yy zz xy xz yz); vb is v_b
        // reflected in the mirror's planes, so its components along wd's plane are those of
        // v_b reflected in the others
        static constexpr int IDX[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
        for (int k = 0; k < 3; k++) {
          const bool t = k != wd;
          sta[k] = t ? wside * sa[IDX[wd][k]] : 0.0;
          stb[k] = t ? wside * sb[IDX[wd][k]] : 0.0;
          wa[k] = t ? v[a][k] : 0.0;
          wb[k] = t ? -vb[k] : 0.0;
        }
        SolidFlux::tangential<3>(sta, stb, wa, wb, za, zb, ts, ws);
        const double tmax = m.mu * (ps > 0.0 ? ps : 0.0);
        const double tn = std::sqrt(ts[0] * ts[0] + ts[1] * ts[1] + ts[2] * ts[2]);
        const double cap = tn > tmax ? tmax / tn : 1.0;
        const double en = wd == 0 ? ex : (wd == 1 ? ey : ez);
        const double wt = 2.0 * G * pk[a][PVOL] * pk[b][PVOL] * std::fabs(en);
        double ft[3];
        for (int k = 0; k < 3; k++) {
          ts[k] *= cap;
          ft[k] = wt * ts[k];
          f[a][k] += ft[k];
          dva[k] = (ts[k] - sta[k]) / za;
        }
        if (vflag_either) wall_virial_xyz(a, ft, dx, dy, dz);
      }
    }
    // density rate as in eval(): continuity: the images of the own material in the number
    // density and its rate; density riemann: the image's volume and u*; none with summation
    if (!summ && !beyond) {
      if (!dri) {
        if (mat[ta] == mat[tb]) {
          const double wk = gn / hi * Kernel<KERNEL>::f(r * hi);
          rates[a][RATE_N] += wk;
          rates[a][RATE_D] += G * (ua - ub);
          // the image's part of the sum's change over the drift (eval(): gather)
          double o[3];
          for (int k = 0; k < 3; k++) o[k] = x[b][k] - drift[b][k];
          m.reflect(o);
          for (int k = 0; k < 3; k++) o[k] -= x[a][k] - drift[a][k];
          const double qo = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) * hi;
          dnk[a] += wk - (qo < KERNEL_SUPPORT ? gn / hi * Kernel<KERNEL>::f(qo) : 0.0);
          // and the C4 parts of the number-density kernel W_n (ndensity compressed, wendland/c2)
          if (ndens_w) {
            using K4 = Kernel<WENDLAND_C4>;
            const double q = r * hi;
            const double w4 = gn / hi * K4::f(q);
            double *ra = rates4 + NR4 * a;
            ra[R4_N] += w4;
            ra[R4_D] += gn * K4::g(q) * (ua - ub);
            ra[R4_K] += w4 - (qo < KERNEL_SUPPORT ? gn / hi * K4::f(qo) : 0.0);
          }
        }
      } else {
        rates[a][RATE_D] += 2.0 * G * rho[a] * pk[b][PVOL] * (ua - us);
      }
    }
    rates[a][RATE_E] -= fp * us;    // also without an energy equation: compute() drops it
    if (solid) {
      // the image in a's velocity gradient (as eval()): v* = u* e + the mean tangential part
      const double e3[3] = {ex, ey, ez};
      const double g2 = 2.0 * G * pk[b][PVOL];
      double *lga = vgrad + NVG * a;
      for (int k = 0; k < 3; k++) {
        double vs = us * e3[k] + 0.5 * (v[a][k] - ua * e3[k] + vb[k] - ub * e3[k]);
        if (fric) vs += dva[k];
        for (int l = 0; l < 3; l++) lga[3 * k + l] += g2 * (vs - v[a][k]) * e3[l];
      }
      const double ee[6] = {ex * ex, ey * ey, ez * ez, ex * ey, ex * ez, ey * ez};
      for (int k = 0; k < 6; k++) lga[VG_B + k] += 0.5 * g2 * r * ee[k];
    }
    if (std::fabs(ua - ub) > vsig[a]) vsig[a] = std::fabs(ua - ub);
  };

  each_wall_pair([&](int i, int j, const Mirror &m) {
    image(i, j, m);
    if (j != i && (newton || j < nlocal)) image(j, i, m);
  });
}

template void PairCSPH::wall_density<WENDLAND_C2>();
template void PairCSPH::wall_density<WENDLAND_C4>();
template void PairCSPH::wall_density<CUBIC>();
