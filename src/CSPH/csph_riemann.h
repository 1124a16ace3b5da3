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
#include <cmath>

namespace LAMMPS_NS {
namespace CSPH {

  enum SolverType { ACOUSTIC = 0, IMPEDANCE = 1, HLLC = 2, EXACT = 3 };

  struct State {
    double rho, u, p, c;
  };

  // stiffened-gas parameters of the two sides (exact solver only)
  struct Gas {
    double g, pinf;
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
    static inline void solve(const State &l, const State &r, double, double, const Gas &,
                             const Gas &, double &ps, double &us)
    {
      acoustic(l, r, l.rho * l.c, r.rho * r.c, ps, us);
    }
  };

  // shock impedance Z = rho (c + s du): du is the compression each side sees in the acoustic
  // solution (two-shock approximation, one iterate); s = 0 reduces to the acoustic solver
  template <> struct Riemann<IMPEDANCE> {
    static inline void solve(const State &l, const State &r, double sl, double sr, const Gas &,
                             const Gas &, double &ps, double &us)
    {
      acoustic(l, r, l.rho * l.c, r.rho * r.c, ps, us);
      const double dl = l.u - us > 0.0 ? l.u - us : 0.0;
      const double dr = us - r.u > 0.0 ? us - r.u : 0.0;
      acoustic(l, r, l.rho * (l.c + sl * dl), r.rho * (r.c + sr * dr), ps, us);
    }
  };

  // HLLC (Toro) with Davis wave-speed estimates: S* is the contact speed
  template <> struct Riemann<HLLC> {
    static inline void solve(const State &l, const State &r, double, double, const Gas &,
                             const Gas &, double &ps, double &us)
    {
      const double sl = (l.u - l.c < r.u - r.c) ? l.u - l.c : r.u - r.c;
      const double sr = (l.u + l.c > r.u + r.c) ? l.u + l.c : r.u + r.c;
      const double ml = l.rho * (sl - l.u);    // <= 0
      const double mr = r.rho * (sr - r.u);    // >= 0
      us = (r.p - l.p + ml * l.u - mr * r.u) / (ml - mr - DBL_MIN);
      ps = l.p + ml * (us - l.u);
    }
  };

  // Toro's pressure function f_K(p) and its derivative for a stiffened gas (p shifted by pinf)
  static inline void toro_f(double p, const State &s, const Gas &g, double &f, double &df)
  {
    const double pk = s.p + g.pinf, pp = p + g.pinf;
    if (pp > pk) {    // shock
      const double a = 2.0 / ((g.g + 1.0) * s.rho), b = (g.g - 1.0) / (g.g + 1.0) * pk;
      const double q = std::sqrt(a / (pp + b));
      f = (pp - pk) * q;
      df = q * (1.0 - 0.5 * (pp - pk) / (pp + b));
    } else {          // rarefaction
      const double ex = 0.5 * (g.g - 1.0) / g.g;
      const double ratio = std::pow(pp / pk, ex);
      f = 2.0 * s.c / (g.g - 1.0) * (ratio - 1.0);
      df = ratio / (s.rho * s.c) * pk / pp;
    }
  }

  // exact solution for two stiffened gases (Newton on the pressure from the acoustic guess);
  // a vacuum gap returns the lowest admissible pressure
  template <> struct Riemann<EXACT> {
    static inline void solve(const State &l, const State &r, double, double, const Gas &gl,
                             const Gas &gr, double &ps, double &us)
    {
      const double du = r.u - l.u;
      if (2.0 * l.c / (gl.g - 1.0) + 2.0 * r.c / (gr.g - 1.0) <= du) {
        ps = -(gl.pinf > gr.pinf ? gr.pinf : gl.pinf);
        us = 0.5 * (l.u + r.u);
        return;
      }
      acoustic(l, r, l.rho * l.c, r.rho * r.c, ps, us);
      const double pmin = -(gl.pinf < gr.pinf ? gl.pinf : gr.pinf) + 1.0e-12 * (l.p + r.p + gl.pinf + gr.pinf);
      double p = ps > pmin ? ps : pmin;
      double fl = 0.0, fr = 0.0, dfl, dfr;
      for (int it = 0; it < 30; it++) {
        toro_f(p, l, gl, fl, dfl);
        toro_f(p, r, gr, fr, dfr);
        double pn = p - (fl + fr + du) / (dfl + dfr);
        if (pn < pmin) pn = 0.5 * (p + pmin);
        const double change = std::fabs(pn - p) / (0.5 * (pn + p) + 0.5 * (gl.pinf + gr.pinf) + DBL_MIN);
        p = pn;
        if (change < 1.0e-10) break;
      }
      toro_f(p, l, gl, fl, dfl);
      toro_f(p, r, gr, fr, dfr);
      ps = p;
      us = 0.5 * (l.u + r.u) + 0.5 * (fr - fl);
    }
  };

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
