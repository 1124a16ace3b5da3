/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// Fracture family of the CSPH sub-models (chosen per atom type by fix csph/fracture): a rule
// by which a pair of solid particles stops interacting, kept per pair by pair csph (a broken
// pair stays broken, in a fix NEIGH_HISTORY). Unlike damage (csph_damage.h), which acts on a
// particle, a fracture rule acts on pairs; a type may have both.
//
// density f: the pair i-j breaks when its pair density falls below the reference density
// over f, rho_ij < rho0 / f, with rho_ij / rho0 = (rho_i / rho0_i + rho_j / rho0_j) / 2 and,
// for two types, 1 / f the mean of theirs; for one material rho_ij = (rho_i + rho_j) / 2.

#ifndef LMP_CSPH_FRACTURE_H
#define LMP_CSPH_FRACTURE_H

#include "csph_submodel.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace CSPH {

  class Fracture : public SubModel {
   public:
    Family family() const override { return Family::FRACTURE; }
    // csph_broken: the number of pairs of the particle that have broken (local atoms only)
    std::vector<FieldSpec> fields() const override { return {{"csph_broken", 0, false, "FRACTURE"}}; }
    double inv_f = 0.0;    // density: a pair breaks below rho0 inv_f (inv_f = 1 / f)
  };

  std::unique_ptr<Fracture> make_fracture(const std::vector<std::string> &words, int &nused);
  const std::vector<std::string> &fracture_model_names();

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
