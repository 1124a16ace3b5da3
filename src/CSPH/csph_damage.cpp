/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// the registry of the damage family and the field every damage model keeps

#include "csph_damage.h"

using namespace LAMMPS_NS::CSPH;

namespace {

// a new model: its file damage_<model>.cpp with the parser, the parser in csph_damage.h and one
// line here
const Registration<Damage> DAMAGE_MODELS[] = {
    {"spall", &parse_damage_spall},
    {"johnson/cook", &parse_damage_johnson_cook},
    {"jh2", &parse_damage_jh2},
};

}    // namespace

std::vector<FieldSpec> Damage::fields() const
{
  // csph_damage_eval: D as the step began, which the pair style reads on ghosts too (a failed
  // neighbour has no shear impedance and takes no tension), kept apart from D (updated at the
  // end of the step) so that a continued run re-evaluates its last step with the same one
  return {{"csph_damage", 0, false, "DAMAGE"}, {"csph_damage_eval", 0, true, "DAMAGE"}};
}

const std::vector<std::string> &LAMMPS_NS::CSPH::damage_model_names()
{
  static const std::vector<std::string> names = model_names(DAMAGE_MODELS);
  return names;
}

std::unique_ptr<Damage> LAMMPS_NS::CSPH::make_damage(const std::vector<std::string> &w,
                                                     int &nused)
{
  return make_model(DAMAGE_MODELS, w, nused, "damage");
}
