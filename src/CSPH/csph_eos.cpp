/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "csph_eos.h"

#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CSPH;

namespace {

double number(const std::vector<std::string> &w, int i, const char *what)
{
  if (i >= (int) w.size()) throw ParseError{i, std::string("missing ") + what};
  if (!utils::is_double(w[i])) throw ParseError{i, std::string("expected a number for ") + what};
  return std::stod(w[i]);
}

// P = (g-1) rho e - g pinf ; c^2 = g (P + pinf) / rho  (ideal gas: pinf = 0)
class StiffenedGas : public EOS {
 public:
  double g, pinf;
  bool compute(double rho, double e, double &p, double &c) const override
  {
    p = (g - 1.0) * rho * e - g * pinf;
    const double c2 = g * (p + pinf) / rho;
    c = std::sqrt(c2 > 0.0 ? c2 : 0.0);
    return (rho > 0.0) && (e >= 0.0) && std::isfinite(p);
  }
  double energy(double rho, double p) const override { return (p + g * pinf) / ((g - 1.0) * rho); }
  bool gas(double &gamma, double &p_inf) const override
  {
    gamma = g;
    p_inf = pinf;
    return true;
  }
};

// barotropic Tait: P = p0 + (rho0 c0^2 / g) ((rho/rho0)^g - 1) ; c^2 = c0^2 (rho/rho0)^(g-1)
class Tait : public EOS {
 public:
  double rho0, c0, g, p0;
  bool barotropic() const override { return true; }
  bool compute(double rho, double, double &p, double &c) const override
  {
    const double x = rho / rho0;
    const double xg = std::pow(x, g);
    p = p0 + rho0 * c0 * c0 / g * (xg - 1.0);
    c = c0 * std::sqrt(xg / x);
    return (rho > 0.0) && std::isfinite(p);
  }
  double energy(double, double) const override { return 0.0; }
};

// Mie-Grueneisen with a Us-up Hugoniot reference, Us = c0 + s up + s2 up^2 / c0, and
// Gamma rho = Gamma0 rho0: P = PH(eta) + Gamma0 rho0 (e - eH(eta)), eta = 1 - rho0/rho,
// eH = PH eta / (2 rho0). Expansion (eta < 0) uses the acoustic branch PH = rho0 c0^2 eta.
// P is cut at pmin (tension cut-off).
class MieGruneisen : public EOS {
 public:
  double rho0, c0, s1, s2, g0, pmin;
  // Hugoniot pressure and its derivative wrt eta
  void hugoniot(double eta, double &ph, double &dph) const
  {
    const double k = rho0 * c0 * c0;
    if (eta <= 0.0) {
      ph = k * eta;
      dph = k;
    } else if (s2 == 0.0) {
      const double a = 1.0 - s1 * eta;
      ph = k * eta / (a * a);
      dph = k * (1.0 + s1 * eta) / (a * a * a);
    } else {
      // up = Us eta ; q eta^2 Us^2 + (s1 eta - 1) Us + c0 = 0, q = s2 / c0 (smaller root)
      const double q = s2 / c0;
      const double b = 1.0 - s1 * eta;
      const double disc = b * b - 4.0 * q * c0 * eta * eta;
      const double us = 2.0 * c0 / (b + std::sqrt(disc > 0.0 ? disc : 0.0));
      const double dus = -(2.0 * q * eta * us * us + s1 * us) / (2.0 * q * eta * eta * us - b);
      ph = rho0 * us * us * eta;
      dph = rho0 * (2.0 * us * dus * eta + us * us);
    }
  }
  bool compute(double rho, double e, double &p, double &c) const override
  {
    const double eta = 1.0 - rho0 / rho;
    double ph, dph;
    hugoniot(eta, ph, dph);
    const double eh = 0.5 * ph * eta / rho0;
    const double deh = 0.5 * (dph * eta + ph) / rho0;
    p = ph + g0 * rho0 * (e - eh);
    // c^2 = dP/drho|e + P/rho^2 dP/de|rho, with deta/drho = rho0/rho^2
    const double c2 = (rho0 / (rho * rho)) * (dph - g0 * rho0 * deh) + p * g0 * rho0 / (rho * rho);
    c = std::sqrt(c2 > 0.0 ? c2 : 0.0);
    if (p < pmin) p = pmin;
    const bool hugoniot_ok = (s2 != 0.0) || (s1 * eta < 1.0);
    // e is measured from the cold reference: small negative values (cold metal) are valid
    return (rho > 0.0) && hugoniot_ok && std::isfinite(p) && (c > 0.0);
  }
  double energy(double rho, double p) const override
  {
    const double eta = 1.0 - rho0 / rho;
    double ph, dph;
    hugoniot(eta, ph, dph);
    return 0.5 * ph * eta / rho0 + (p - ph) / (g0 * rho0);
  }
};

// optional trailing keywords: name -> where to store
void keywords(const std::vector<std::string> &w, int &i,
              const std::vector<std::pair<std::string, double *>> &kw)
{
  while (i < (int) w.size()) {
    bool found = false;
    for (const auto &k : kw)
      if (w[i] == k.first) {
        *k.second = number(w, i + 1, k.first.c_str());
        i += 2;
        found = true;
        break;
      }
    if (!found) return;
  }
}

}    // namespace

const std::vector<std::string> &LAMMPS_NS::CSPH::eos_model_names()
{
  static const std::vector<std::string> names{"ideal/gas", "stiffened/gas", "tait",
                                              "mie/gruneisen"};
  return names;
}

std::unique_ptr<EOS> LAMMPS_NS::CSPH::make_eos(const std::vector<std::string> &w, int &nused)
{
  if (w.empty()) throw ParseError{0, "missing equation-of-state model"};
  const std::string &model = w[0];
  int i = 1;
  std::unique_ptr<EOS> out;
  if (model == "ideal/gas" || model == "stiffened/gas") {
    auto m = std::make_unique<StiffenedGas>();
    m->g = number(w, i++, "gamma");
    if (m->g <= 1.0) throw ParseError{i - 1, "gamma must be > 1"};
    m->pinf = 0.0;
    if (model == "stiffened/gas") {
      m->pinf = number(w, i++, "p_inf");
      if (m->pinf < 0.0) throw ParseError{i - 1, "p_inf must be >= 0"};
    }
    m->coeffs = {m->g, m->pinf};
    keywords(w, i, {{"s", &m->s}});
    m->pfloor = (model == "ideal/gas") ? 0.0 : -m->pinf;
    out = std::move(m);
  } else if (model == "tait") {
    auto m = std::make_unique<Tait>();
    m->rho0 = number(w, i++, "rho0");
    m->c0 = number(w, i++, "c0");
    m->g = number(w, i++, "gamma");
    m->p0 = 0.0;
    if (m->rho0 <= 0.0) throw ParseError{1, "rho0 must be > 0"};
    if (m->c0 <= 0.0) throw ParseError{2, "c0 must be > 0"};
    if (m->g <= 0.0) throw ParseError{3, "gamma must be > 0"};
    keywords(w, i, {{"p0", &m->p0}, {"s", &m->s}});
    m->coeffs = {m->rho0, m->c0, m->g, m->p0};
    out = std::move(m);
  } else if (model == "mie/gruneisen") {
    auto m = std::make_unique<MieGruneisen>();
    m->rho0 = number(w, i++, "rho0");
    m->c0 = number(w, i++, "c0");
    m->s1 = number(w, i++, "s");
    m->g0 = number(w, i++, "gamma0");
    if (m->rho0 <= 0.0) throw ParseError{1, "rho0 must be > 0"};
    if (m->c0 <= 0.0) throw ParseError{2, "c0 must be > 0"};
    if (m->s1 < 0.0) throw ParseError{3, "s must be >= 0"};
    if (m->g0 < 0.0) throw ParseError{4, "gamma0 must be >= 0"};
    m->s2 = 0.0;
    m->pmin = -DBL_MAX;
    keywords(w, i, {{"s2", &m->s2}, {"pmin", &m->pmin}});
    if (m->s2 < 0.0) throw ParseError{i - 1, "s2 must be >= 0"};
    m->s = m->s1;
    m->pfloor = m->pmin;
    m->coeffs = {m->rho0, m->c0, m->s1, m->g0, m->s2, m->pmin};
    out = std::move(m);
  } else {
    throw ParseError{0, "unknown equation-of-state model " + model};
  }
  out->name = model;
  nused = i;
  return out;
}
