/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// the registry of the strength family and the fields every strength model keeps

#include "csph_strength.h"

using namespace LAMMPS_NS::CSPH;

namespace {

// a new model: its file strength_<model>.cpp with the parser, the parser in csph_strength.h and
// one line here
const Registration<Strength> STRENGTH_MODELS[] = {
    {"elastic", &parse_strength_elastic},
    {"von/mises", &parse_strength_von_mises},
    {"johnson/cook", &parse_strength_johnson_cook},
    {"jh2", &parse_strength_jh2},
};

}    // namespace

std::vector<FieldSpec> Strength::fields() const
{
  // csph_S_eval: the deviatoric stress of the evaluation state, which the pair style reads on
  // ghosts (as csph_rho_eval); csph_dS its rate; csph_vgrad the velocity gradient of the last
  // evaluation (from the contact velocities), csph_epsdot its equivalent strain rate;
  // csph_vgrad_eval the one the evaluation of a step reads on ghosts too (the tangential
  // velocities at the contact: csph_flux.h): csph_vgrad as the step began, kept apart so that
  // a run that continues re-evaluates its last step with the same one; csph_yield_eval 1 where
  // the evaluation state was returned to the yield surface (the pair style reads it on ghosts
  // too: the density of a yielding pair in tension, pair_csph_flux.h)
  // (data files: S and eps_p the state, the evaluation state of the last step for a run that
  // continues; the rates and the gradient of the last evaluation are computed anew at setup)
  return {{"csph_S", 6, false, "STRESS"},
          {"csph_S_eval", 6, true, "STRESS_EVAL"},
          {"csph_dS", 6},
          {"csph_vgrad", 9},
          {"csph_vgrad_eval", 9, true, "VGRAD_EVAL"},
          {"csph_epsp", 0, false, "STRESS"},
          {"csph_epsdot", 0},
          {"csph_yield_eval", 0, true, "STRESS_EVAL"}};
}

const std::vector<std::string> &LAMMPS_NS::CSPH::strength_model_names()
{
  static const std::vector<std::string> names = model_names(STRENGTH_MODELS);
  return names;
}

std::unique_ptr<Strength> LAMMPS_NS::CSPH::make_strength(const std::vector<std::string> &w,
                                                         int &nused)
{
  return make_model(STRENGTH_MODELS, w, nused, "strength");
}
