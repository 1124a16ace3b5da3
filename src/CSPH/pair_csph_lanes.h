/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// two doubles in the lanes of one SSE2 register for the passes of pair csph (the gradients,
// the range scan, the order-2 pairs of contact_pairs), and the slope limiters on them

#ifndef LMP_PAIR_CSPH_LANES_H
#define LMP_PAIR_CSPH_LANES_H

#include "pair_csph.h"

#include "csph_kernel.h"

#include <cfloat>
#include <cmath>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace LAMMPS_NS {
namespace CSPH {

// (GCC vector extensions) the order-2 passes work on pairs of values together, lane by lane
// the scalar operations in their order, so the results are the same bits
typedef double v2d __attribute__((vector_size(16)));
typedef long long v2i __attribute__((vector_size(16)));
inline v2d load2(const double *p)
{
  v2d v;
  memcpy(&v, p, sizeof(v));
  return v;
}
inline void store2(double *p, v2d v) { memcpy(p, &v, sizeof(v)); }
// the square roots of both lanes (sqrtpd: each lane rounded as sqrtsd rounds it)
inline v2d sqrt2(v2d x)
{
#ifdef __SSE2__
  return (v2d) _mm_sqrt_pd((__m128d) x);
#else
  return v2d{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
// the kernel's shape f(q) and gradient factor g(q) of two pairs: the polynomial kernels lane by
// lane in one register, the piecewise cubic spline per lane
template <int K> inline v2d kernel_f2(v2d q)
{
  if constexpr (K == CUBIC)
    return v2d{Kernel<K>::f(q[0]), Kernel<K>::f(q[1])};
  else
    return Kernel<K>::f(q);
}
template <int K> inline v2d kernel_g2(v2d q)
{
  if constexpr (K == CUBIC)
    return v2d{Kernel<K>::g(q[0]), Kernel<K>::g(q[1])};
  else
    return Kernel<K>::g(q);
}

/* ----------------------------------------------------------------------
   the reconstruction works on i's and j's side of a pair together (v2d lane 0 i, lane 1 j):
   half the instructions, and van Leer's two divisions in one packed division (divpd costs
   what one divsd does)
------------------------------------------------------------------------- */

// the changes over half the pair distance, sum_a g[a] w[a] for i's and j's gradients
// the weights of e.grad(v).d/2 from the symmetric part of grad v (xx yy (zz) xy (xz yz)) for
// the half distance hw = d/2 along e: the order-2 reconstruction of the velocity (T = double for
// one pair, v2d for two; the same operations, so the same bits)
template <bool D3, class T> inline void halfstep_weights(const T *hw, T ex, T ey, T ez, T *ew)
{
  ew[0] = hw[0] * ex;
  ew[1] = hw[1] * ey;
  if constexpr (D3) {
    ew[2] = hw[2] * ez;
    ew[3] = 2.0 * hw[0] * ey;
    ew[4] = 2.0 * hw[0] * ez;
    ew[5] = 2.0 * hw[1] * ez;
  } else {
    ew[2] = 2.0 * hw[0] * ey;
  }
}

template <int N> inline v2d slope_pair(const double *gi, const double *gj, const double *w)
{
  v2d s = v2d{gi[0], gj[0]} * w[0];
  for (int a = 1; a < N; a++) s += v2d{gi[a], gj[a]} * w[a];
  return s;
}

// slope limiters, lane by lane, on half-distance changes s against the jumps dd = (f_j - f_i)/2
// (limit_pair: both sides of one pair, limit_lanes: one side of two pairs): minmod, the
// one of smaller magnitude if both have one sign, else 0 (min and copysign, i.e. bit
// operations: copysign(m, s) for m >= 0 is m with the sign bit of s); van Leer, the harmonic
// mean 2sd/(s+d) when s, d have one sign, else 0. Branch-free: the signs are data, and a
// mispredicted branch per pair costs more than the arithmetic
template <int RECON> inline v2d limit_lanes(v2d s, v2d dd)
{
  const v2i sign = {(long long) 0x8000000000000000ULL, (long long) 0x8000000000000000ULL};
  const v2d as = (v2d) ((v2i) s & ~sign), ad = (v2d) ((v2i) dd & ~sign);
  if constexpr (RECON == PairCSPH::VANLEER) {
    const v2d tiny = {DBL_MIN, DBL_MIN};
    return (s * ad + as * dd) / (as + ad + tiny);
  } else {
    const v2d m = as < ad ? as : ad;
    return 0.5 * ((v2d) ((v2i) m | ((v2i) s & sign)) + (v2d) ((v2i) m | ((v2i) dd & sign)));
  }
}
// the same limiter of two sides against one jump d (the i and j sides of one pair)
template <int RECON> inline v2d limit_pair(v2d s, double d) { return limit_lanes<RECON>(s, v2d{d, d}); }

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
