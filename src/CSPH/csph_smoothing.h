/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// The smoothing-length rule of CSPH, used by the pair style (the kernel of each pair), the hub
// (time step) and compute csph/atom (h). The pair style owns it (pair_style h, pair_coeff)
// and hands the hub a copy in init_style; the calls go one way only, pair style -> hub (the
// pair style reads the hub's state and material table), so the hub never includes the pair
// style and the two cannot come to depend on each other's order of initialisation.

#ifndef LMP_CSPH_SMOOTHING_H
#define LMP_CSPH_SMOOTHING_H

#include <cmath>
#include <vector>

namespace LAMMPS_NS {
namespace CSPH {

  struct SmoothingLength {
    double eta = 0.0;         // h = eta (m/rho)^(1/d) within [hmin, hmax] x the pair_coeff h; 0 = fixed h
    double hmin = 1.0, hmax = 2.0;    // factors of the pair_coeff h (h adaptive)
    double hsoft = 0.0;       // relative width of the smooth lower bound (0: h is cut at hmin)
    bool uniaxial = false;    // growth beyond the pair_coeff h as if the expansion were uniaxial
    int dimension = 3;
    std::vector<double> h;    // per type: the pair_coeff h of the type with itself

    bool valid(int ntypes) const { return (int) h.size() == ntypes + 1; }
    // smoothing length of a particle of type t, mass m, density rho: h adaptive follows
    // eta (m/rho)^(1/d) within [hmin, hmax] times the pair_coeff h. The lower bound keeps the
    // kernel consistent under one-dimensional compression: a shock that compresses 6x along x
    // leaves the spacing across it unchanged, and an h shrunk by sqrt(6) would sample the rows
    // across the shock at 1.5 h (sum_j V_j G x_j^2/r = 1.16 along, 0.29 across, instead of 1).
    // Growth (expansion uniaxial; isotropic is the default): above the pair_coeff h, h grows
    // with the volume, h = h0 (hv/h0)^d, not with its d-th root. In a one-dimensional expansion (a rarefaction, the
    // side of a contact that was released) the spacing grows along one axis only, by the full
    // volume ratio, and an h that grows by the d-th root of it leaves the kernel with ~1 spacing
    // along that axis: the Sod strip's released gas (spacing 2.35x along x) then sits at a
    // density 2.5 % above the exact one at every resolution. The uniaxial rule is the worst case
    // of the spacing, so the kernel keeps >= eta spacings in every direction; an isotropic
    // expansion only gets more neighbours than it needs (up to hmax). Not the default: h then
    // follows the density twice as steeply, which smooths a smooth wave more (the simple wave's
    // L1 +50 % at 400 per unit) and makes a hot periodic blast far more sensitive to round-off.
    double h_particle(int t, double m, double rho) const
    {
      if (eta <= 0.0) return h[t];
      double hv = eta * (dimension == 3 ? std::cbrt(m / rho) : std::sqrt(m / rho));
      if (uniaxial && hv > h[t]) {
        const double r = hv / h[t];
        hv = h[t] * (dimension == 3 ? r * r * r : r * r);
      }
      const double lo = hmin * h[t], hi = hmax * h[t];
      // the lower bound, smooth (hsoft > 0): below lo, h = lo (1 + w expm1((hv/lo - 1)/w)),
      // which meets hv at lo with the same slope and tends to (1 - w) lo under strong
      // compression. A cut (h = max(hv, lo)) has a kink where the density crosses its value at
      // rest, and the kink's error held a smooth wave's order at 1.4 (1.9 with w = 0.02)
      if (hv < lo) return hsoft > 0.0 ? lo * (1.0 + hsoft * std::expm1((hv / lo - 1.0) / hsoft)) : lo;
      return hv > hi ? hi : hv;
    }
  };

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
