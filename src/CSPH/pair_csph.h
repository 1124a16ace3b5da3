/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(csph,PairCSPH);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_H
#define LMP_PAIR_CSPH_H

#include "pair.h"

namespace LAMMPS_NS {

// Godunov SPH (Parshikov-Medin contact SPH): each pair exchanges momentum, energy and
// volume through the solution of a 1-D Riemann problem along the pair axis
class PairCSPH : public Pair {
 public:
  PairCSPH(class LAMMPS *);
  ~PairCSPH() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  double h_type(int t) const { return h[t][t]; }
  int kernel_type() const { return kernel; }

  enum { FIRST = 0, MINMOD = 1, VANLEER = 2 };

 protected:
  int kernel, solver, order, limiter;
  double **h, **hinv, **gnorm, **wnorm;
  class FixCSPH *hub;

  int comm_mode;
  int nmax_grad;
  // particle gradients (order 2), one row per atom: [0,3) rho, [3,6) P, [6,9) c,
  // [9,18) v with grad[i][9 + 3a + b] = dv_b/dx_a
  static constexpr int NGRAD = 18;
  double **grad;
  double *rhoinv;    // 1/rho of local + ghost atoms

  void allocate();
  void grow_grad();
  template <int RECON, int SOLVER, int KERNEL, int ENERGY> void eval();
  template <int KERNEL> void density_sum();
  template <int KERNEL> void gradients();
  using Loop = void (PairCSPH::*)();
  Loop select_loop(bool energy) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
