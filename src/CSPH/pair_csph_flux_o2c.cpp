/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// the pair loops of order 2 with the kernel correction (pair_style csph correction kernel;
// pair_csph_flux.h), in a file of their own so that they compile in parallel with the others
// and cost nothing in runs that do not ask for them

#include "pair_csph_flux.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CSPH;

template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::MINMOD, ACOUSTIC>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::MINMOD, IMPEDANCE>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::MINMOD, HLLC>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::MINMOD, EXACT>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::VANLEER, ACOUSTIC>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::VANLEER, IMPEDANCE>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::VANLEER, HLLC>(int) const;
template PairCSPH::Loop PairCSPH::select_corrected_eval<PairCSPH::VANLEER, EXACT>(int) const;
