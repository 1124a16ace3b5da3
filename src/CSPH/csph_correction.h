/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// The kernel correction of CSPH: pure functions on symmetric 3 x 3 matrices stored as
// xx yy zz xy xz yz (2-D: zz = 1, xz = yz = 0), used by pair csph (the fluid contact force and
// the order-2 slopes, the solid velocity gradient) and unit-tested on their own.
//
// The moment matrix of a particle, M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, is the
// identity when the kernel is sampled finely and evenly; a lattice stretched or compressed in
// one direction (the rows behind a shock, a rarefaction, the two sides of a contact) samples it
// unevenly, M_xx != M_yy, and a pair sum of pressure forces then leaves a pressure jump at a
// contact (Sod: 9 %, resolution-independent). B = M^-1 makes sum_j V_j (f_j - f_i) B grad_i W
// exact for linear f on any arrangement (Bonet & Lok 1999). At a free surface M is short by the
// missing half of the kernel (M_nn ~ 1/2): there the pair sum without B already gives the
// surface its pressure force and B would double it, so B is blended to the identity where the
// smallest eigenvalue of M drops from CORRECTION_FULL to CORRECTION_NONE.

#ifndef LMP_CSPH_CORRECTION_H
#define LMP_CSPH_CORRECTION_H

#include <cmath>

namespace LAMMPS_NS {
namespace CSPH {

  // full correction above this smallest eigenvalue of M, none below CORRECTION_NONE; a
  // complete neighbourhood on the lattices of a shock tube has 0.93-1.07, a free surface ~0.5
  constexpr double CORRECTION_FULL = 0.8;
  constexpr double CORRECTION_NONE = 0.6;

  enum { SXX = 0, SYY, SZZ, SXY, SXZ, SYZ };

  // The density rate of correction kernel. The number-density rate sum_j G (u_i - u_j) / n_i
  // is the rate of the kernel sum at fixed h: for a linear velocity field it is -div v times
  // tr N / (d n) (N = sum_j G r e (x) e), 0.99 on a square lattice at h = 1.6 dx, so a smooth
  // wave loses 1 % of its density amplitude per period at every resolution. The linear-exact
  // rate sum_j G (v_i - v_j).N^-1 e is exact there, but at a shock front it over-compresses
  // the leading particle (a strong shock stops with a negative energy). The rate used is the
  // number-density one plus phi times the difference, with phi = 1 - (s / SMOOTH_RATE)^2 of the
  // relative compression rate per sound crossing of h, s = |rate| h / c (a wave of relative
  // amplitude a and wave number k has s ~ a k h), and 0 where the two rates differ by more than
  // SMOOTH_DIFF of the number-density one (a singular N gives 0 there: no use)
  constexpr double SMOOTH_RATE = 0.02;
  constexpr double SMOOTH_DIFF = 0.25;

  inline double smooth_density_rate(double rate_n, double rate_c, double h, double c)
  {
    const double q = std::fabs(rate_n) * h / (c * SMOOTH_RATE);
    if (!(q < 1.0) || !(std::fabs(rate_c - rate_n) <= SMOOTH_DIFF * std::fabs(rate_n)))
      return rate_n;
    return rate_n + (1.0 - q * q) * (rate_c - rate_n);
  }

  // The density rate where the lattice is stretched. A particle that has expanded beyond its
  // spacing at rest (h adaptive: h above the pair_coeff h, its value at rest) sits on a
  // lattice stretched along the expansion: in a planar rarefaction the rows are up to 2.35
  // spacings apart along the tube (Sod) and
  // unchanged across, so its kernel sum samples the rows along the stretch coarsely and the
  // number-density rate carries the sampling error of that sum: the released gas of Sod
  // settled 2.5 % dense at every resolution. While such a particle expands further the
  // linear-exact rate is used instead (it takes the lattice's moments into N^-1), blended in
  // as the spacing ratio x = h / h_type rises from EXPANDED_FROM to EXPANDED_FULL, and
  // only where it is within SMOOTH_DIFF of the number-density rate, and not at h's upper
  // bound (hmax): there h stops following the spacing and the kernel holds fewer rows as the
  // particle expands (the hot centre of a Sedov blast; with the rate there too its front fell
  // further behind, -0.96 % instead of -0.85 % at 30 per unit). Compression keeps the
  // number-density rate: a shock must follow the positions (and a compressed particle has h
  // at or below its value at rest, x <= 1); so does the slight expansion of a particle
  // released to about its rest density (x < EXPANDED_FROM: shocked tin at a free surface).
  constexpr double EXPANDED_FROM = 1.05;
  constexpr double EXPANDED_FULL = 1.2;

  inline double expanded_density_rate(double rate, double rate_n, double rate_c, double x)
  {
    if (!(rate_n < 0.0) || !(x > EXPANDED_FROM) ||
        !(std::fabs(rate_c - rate_n) <= SMOOTH_DIFF * std::fabs(rate_n)))
      return rate;
    const double psi = x >= EXPANDED_FULL ? 1.0
                                          : (x - EXPANDED_FROM) / (EXPANDED_FULL - EXPANDED_FROM);
    return rate + psi * (rate_c - rate);
  }

  // m^-1 of a symmetric m into out; false (out unchanged) when m is singular relative to its
  // trace (an atom with too few neighbours to span the space)
  inline bool invert_sym(const double *m, double *out)
  {
    const double cxx = m[SYY] * m[SZZ] - m[SYZ] * m[SYZ];
    const double cxy = m[SXZ] * m[SYZ] - m[SXY] * m[SZZ];
    const double cxz = m[SXY] * m[SYZ] - m[SYY] * m[SXZ];
    const double det = m[SXX] * cxx + m[SXY] * cxy + m[SXZ] * cxz;
    const double tr = m[SXX] + m[SYY] + m[SZZ];
    if (!(std::fabs(det) > 1e-6 * tr * tr * tr)) return false;
    const double id = 1.0 / det;
    out[SXX] = cxx * id;
    out[SXY] = cxy * id;
    out[SXZ] = cxz * id;
    out[SYY] = (m[SXX] * m[SZZ] - m[SXZ] * m[SXZ]) * id;
    out[SYZ] = (m[SXY] * m[SXZ] - m[SXX] * m[SYZ]) * id;
    out[SZZ] = (m[SXX] * m[SYY] - m[SXY] * m[SXY]) * id;
    return true;
  }

  // a lower bound of the smallest eigenvalue of a symmetric m (Gershgorin's discs; exact for a
  // diagonal m), over the first nd dimensions
  inline double min_eigen_bound(const double *m, int nd)
  {
    const double rx = std::fabs(m[SXY]) + (nd == 3 ? std::fabs(m[SXZ]) : 0.0);
    const double ry = std::fabs(m[SXY]) + (nd == 3 ? std::fabs(m[SYZ]) : 0.0);
    double lo = m[SXX] - rx;
    if (m[SYY] - ry < lo) lo = m[SYY] - ry;
    if (nd == 3) {
      const double rz = std::fabs(m[SXZ]) + std::fabs(m[SYZ]);
      if (m[SZZ] - rz < lo) lo = m[SZZ] - rz;
    }
    return lo;
  }

  // the correction B of a moment matrix m: m^-1 blended to the identity as its smallest
  // eigenvalue falls from CORRECTION_FULL to CORRECTION_NONE; returns the weight of m^-1 (0: B
  // is the identity)
  inline double kernel_correction(const double *m, int nd, double *b)
  {
    b[SXX] = b[SYY] = b[SZZ] = 1.0;
    b[SXY] = b[SXZ] = b[SYZ] = 0.0;
    double phi = (min_eigen_bound(m, nd) - CORRECTION_NONE) / (CORRECTION_FULL - CORRECTION_NONE);
    if (!(phi > 0.0)) return 0.0;
    if (phi > 1.0) phi = 1.0;
    double inv[6];
    if (!invert_sym(m, inv)) return 0.0;
    for (int a = 0; a < 6; a++) b[a] = (a < 3 ? 1.0 - phi : 0.0) + phi * inv[a];
    return phi;
  }

  // a symmetric matrix of the compact per-atom layout (3-D: xx yy zz xy xz yz; 2-D: xx yy xy)
  // as six components; zz2 stands for zz in 2-D (1 for a moment matrix, 0 for a velocity
  // gradient), xz = yz = 0
  inline void sym_unpack(const double *c, int nd, double zz2, double *s)
  {
    if (nd == 3) {
      for (int a = 0; a < 6; a++) s[a] = c[a];
    } else {
      s[SXX] = c[0];
      s[SYY] = c[1];
      s[SZZ] = zz2;
      s[SXY] = c[2];
      s[SXZ] = s[SYZ] = 0.0;
    }
  }

  // the inverse of sym_unpack (2-D: xx yy xy)
  inline void sym_pack(const double *s, int nd, double *c)
  {
    if (nd == 3) {
      for (int a = 0; a < 6; a++) c[a] = s[a];
    } else {
      c[0] = s[SXX];
      c[1] = s[SYY];
      c[2] = s[SXY];
    }
  }

  // o = b v (b symmetric), the first nd components
  inline void sym_times(const double *b, const double *v, int nd, double *o)
  {
    const double vz = nd == 3 ? v[2] : 0.0;
    o[0] = b[SXX] * v[0] + b[SXY] * v[1] + b[SXZ] * vz;
    o[1] = b[SXY] * v[0] + b[SYY] * v[1] + b[SYZ] * vz;
    if (nd == 3) o[2] = b[SXZ] * v[0] + b[SYZ] * v[1] + b[SZZ] * vz;
  }

  // the symmetric part of a velocity gradient from its raw sum t = sym(L M): (b t + t b) / 2,
  // exact when M is diagonal in the frame of L's principal axes, first order in M - I otherwise
  inline void correct_sym_tensor(const double *b, double *t)
  {
    const double B[3][3] = {{b[SXX], b[SXY], b[SXZ]}, {b[SXY], b[SYY], b[SYZ]}, {b[SXZ], b[SYZ], b[SZZ]}};
    const double T[3][3] = {{t[SXX], t[SXY], t[SXZ]}, {t[SXY], t[SYY], t[SYZ]}, {t[SXZ], t[SYZ], t[SZZ]}};
    double U[3][3];
    for (int a = 0; a < 3; a++)
      for (int c = 0; c < 3; c++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += B[a][k] * T[k][c] + T[a][k] * B[k][c];
        U[a][c] = 0.5 * s;
      }
    t[SXX] = U[0][0];
    t[SYY] = U[1][1];
    t[SZZ] = U[2][2];
    t[SXY] = U[0][1];
    t[SXZ] = U[0][2];
    t[SYZ] = U[1][2];
  }

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
