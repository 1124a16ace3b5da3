/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// jh2 D1 D2 [efmin EFMIN] [beta BETA] [nonlocal yes|no]
// The damage of JH-2 (Johnson & Holmquist 1994), for a type with strength jh2 (its P_HEL and
// T normalise the pressure): D += d(eps_p) / eps_f with the failure strain
//   eps_f = max(D1 (P* + T*)^D2, efmin),  P* = P / P_HEL, T* = T / P_HEL;
// at P* + T* <= 0 (tension beyond T) with efmin = 0 the particle fractures at once.
// Bulking (beta > 0, default 1 as in the published sets): the elastic energy the strength
// loses as D grows, dU = (Y(D_old)^2 - Y(D_new)^2) / (6 G) per unit volume, goes in part beta
// into a pressure increment dP that fix csph adds to the equation of state:
//   dP_new = -K1 mu + sqrt((K1 mu + dP_old)^2 + 2 beta K1 dU),
// K1 the bulk modulus of the type's equation of state at rho0, mu = rho/rho0 - 1.
// nonlocal yes: the strength takes the kernel average of D (pair_csph_damage.cpp); the
// bulking and the tension limit follow the particle's own D. Not the default: it stops the
// localisation of fracture into single rows, but it also lets damage spread into an elastic
// precursor that sits on the yield surface, which then decays (doc/fix_csph_damage.rst).

#include "csph_damage.h"

#include "csph_strength.h"

#include <cmath>

using namespace LAMMPS_NS::CSPH;

namespace {

class DamageJH2 : public Damage {
 public:
  double d1 = 0.0, d2 = 0.0, efmin = 0.0;
  double update(double d, const DamageState &st) const override
  {
    if (!(st.depsp > 0.0)) return d;
    const Strength &s = *st.strength;
    const double x = (st.p + s.tensile_strength) / s.pressure_scale;
    double epsf = x > 0.0 ? d1 * std::pow(x, d2) : 0.0;
    if (epsf < efmin) epsf = efmin;
    const double next = epsf > 0.0 ? d + st.depsp / epsf : 1.0;
    return next < 1.0 ? next : 1.0;
  }
  const char *needs_strength() const override { return "jh2"; }
  std::vector<FieldSpec> fields() const override
  {
    std::vector<FieldSpec> f = Damage::fields();
    // dP of the particle (the step's end updates it) and the one in effect in the step
    if (bulking > 0.0) {
      f.push_back({"csph_bulk", 0, false, "DAMAGE"});
      f.push_back({"csph_bulk_eval", 0, false, "DAMAGE"});
    }
    // the average (taken of csph_damage_eval, D as the step began)
    if (nonlocal) f.push_back({"csph_damage_nl", 0, true, "DAMAGE"});
    return f;
  }
};

}    // namespace

std::unique_ptr<Damage> LAMMPS_NS::CSPH::parse_damage_jh2(const std::vector<std::string> &w,
                                                          int &i)
{
  auto m = std::make_unique<DamageJH2>();
  m->d1 = parse_number(w, i++, "D1");
  m->d2 = parse_number(w, i++, "D2");
  if (!(m->d1 > 0.0)) throw ParseError{1, "D1 must be > 0 (the failure strain at P* + T* = 1)"};
  if (!(m->d2 >= 0.0)) throw ParseError{2, "D2 must be >= 0"};
  m->bulking = 1.0;
  m->nonlocal = false;
  while (i < (int) w.size()) {
    if (w[i] == "nonlocal") {
      if (i + 1 >= (int) w.size() || (w[i + 1] != "yes" && w[i + 1] != "no"))
        throw ParseError{i + 1, "nonlocal must be yes or no"};
      m->nonlocal = w[i + 1] == "yes";
      i += 2;
      continue;
    }
    const int before = i;
    parse_keywords(w, i, {{"efmin", &m->efmin}, {"beta", &m->bulking}});
    if (!(m->efmin >= 0.0)) throw ParseError{i - 1, "efmin must be >= 0"};
    if (!(m->bulking >= 0.0 && m->bulking <= 1.0))
      throw ParseError{i - 1, "beta must be within [0, 1] (the share of the lost elastic energy)"};
    if (i == before) break;
  }
  m->coeffs = {m->d1, m->d2, m->efmin, m->bulking, m->nonlocal ? 1.0 : 0.0};
  return m;
}
