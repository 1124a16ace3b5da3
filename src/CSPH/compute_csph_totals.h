/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(csph/totals,ComputeCSPHTotals);
// clang-format on
#else

#ifndef LMP_COMPUTE_CSPH_TOTALS_H
#define LMP_COMPUTE_CSPH_TOTALS_H

#include "compute.h"

namespace LAMMPS_NS {

// global totals of a group: mass, momentum, kinetic, internal and total energy
class ComputeCSPHTotals : public Compute {
 public:
  ComputeCSPHTotals(class LAMMPS *, int, char **);
  ~ComputeCSPHTotals() override;
  void init() override;
  void compute_vector() override;

 private:
  int ie;
};

}    // namespace LAMMPS_NS

#endif
#endif
