/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// Riemann solvers for the pair (i = left, j = right, u along e_ij pointing from i to j).
// They return the contact pressure P* and normal velocity u*; a Lagrangian scheme always
// uses the star state, whatever the wave speeds.

#ifndef LMP_CSPH_RIEMANN_H
#define LMP_CSPH_RIEMANN_H

#include <cfloat>

namespace LAMMPS_NS {
namespace CSPH {

  enum SolverType { ACOUSTIC = 0, IMPEDANCE = 1, HLLC = 2 };

  struct State {
    double rho, u, p, c;
  };

  // linearised (acoustic) solution with impedances zl, zr
  static inline void acoustic(const State &l, const State &r, double zl, double zr, double &ps,
                              double &us)
  {
    const double inv = 1.0 / (zl + zr + DBL_MIN);
    us = (zl * l.u + zr * r.u + l.p - r.p) * inv;
    ps = (zr * l.p + zl * r.p + zl * zr * (l.u - r.u)) * inv;
  }

  template <int SOLVER> struct Riemann;

  template <> struct Riemann<ACOUSTIC> {
    static inline void solve(const State &l, const State &r, double, double, double &ps,
                             double &us)
    {
      acoustic(l, r, l.rho * l.c, r.rho * r.c, ps, us);
    }
  };

  // shock impedance Z = rho (c + s du): du is the compression each side sees in the acoustic
  // solution (two-shock approximation, one iterate); s = 0 reduces to the acoustic solver
  template <> struct Riemann<IMPEDANCE> {
    static inline void solve(const State &l, const State &r, double sl, double sr, double &ps,
                             double &us)
    {
      acoustic(l, r, l.rho * l.c, r.rho * r.c, ps, us);
      const double dl = l.u - us > 0.0 ? l.u - us : 0.0;
      const double dr = us - r.u > 0.0 ? us - r.u : 0.0;
      acoustic(l, r, l.rho * (l.c + sl * dl), r.rho * (r.c + sr * dr), ps, us);
    }
  };

  // HLLC (Toro) with Davis wave-speed estimates: S* is the contact speed
  template <> struct Riemann<HLLC> {
    static inline void solve(const State &l, const State &r, double, double, double &ps,
                             double &us)
    {
      const double sl = (l.u - l.c < r.u - r.c) ? l.u - l.c : r.u - r.c;
      const double sr = (l.u + l.c > r.u + r.c) ? l.u + l.c : r.u + r.c;
      const double ml = l.rho * (sl - l.u);    // <= 0
      const double mr = r.rho * (sr - r.u);    // >= 0
      us = (r.p - l.p + ml * l.u - mr * r.u) / (ml - mr - DBL_MIN);
      ps = l.p + ml * (us - l.u);
    }
  };

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
