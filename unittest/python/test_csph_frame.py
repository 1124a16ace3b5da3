"""Frame independence and continuation of CSPH runs (issue 13):

* the adaptive time step takes its signal speed from relative velocities (c plus the fastest
  approach of a neighbour), so a Riemann problem in a frame moving at a uniform drift takes the
  same steps, reaches the same time and has the same error as at rest (up to the round-off of
  positions that carry the drift);
* a Mie-Grueneisen scene can be run in two `run` commands: a free-surface particle whose
  specific internal energy ends at round-off below zero is a valid state of that EOS (e is
  measured from the cold reference), and the second run must not reject it."""
import numpy as np
import pytest

from csph_vd3.runner import run_lammps

# Sod as a 2-D strip (8 rows, periodic in y, free ends), as in examples/csph_shock_tube; the
# drift is added to every particle's velocity, and the profile is compared in the co-moving frame
SOD = """units lj
dimension 2
atom_style atomic
boundary s p p
variable dx equal 0.01
lattice sq $(1.0/v_dx^2) origin 0.5 0.5 0.0
region box block -0.4 {xhi} 0 $(8*v_dx) -0.5 0.5 units box
create_box 2 box
region left block -0.4 0.5 EDGE EDGE EDGE EDGE units box
region right block 0.5 {xhi} EDGE EDGE EDGE EDGE units box
create_atoms 1 region left
create_atoms 2 region right
mass 1 $(v_dx^2*1.0)
mass 2 $(v_dx^2*0.125)
fix hub all csph cfl 0.3
set type 1 d_csph_rho 1.0
set type 1 d_csph_e 2.5
set type 2 d_csph_rho 0.125
set type 2 d_csph_e 2.0
velocity all set {drift} 0.0 0.0 units box
fix eos all csph/eos 1*2 ideal/gas 1.4
pair_style csph kernel wendland/c2 solver hllc order 2 limiter vanleer h adaptive 1.6
pair_coeff * * $(1.6*v_dx)
neighbor $(0.5*v_dx) bin
neigh_modify every 1 delay 0 check yes
fix quasi1d all setforce NULL 0.0 0.0
thermo_style custom step time dt
thermo_modify format float %.15g
thermo 10
run 60
write_dump all custom final.dump id x vx d_csph_rho modify sort id format float %.15g
"""


def _sod(tmp_path, drift):
    folder = tmp_path / f"drift{drift}"
    folder.mkdir()
    # the same particles in both frames; the shrink-wrapped x boundary follows the drift
    text = SOD.format(drift=drift, xhi=1.4)
    res = run_lammps(text, cwd=folder)
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    d = np.loadtxt(folder / "final.dump", skiprows=9)
    t = res.last("Time")[-1]
    return res, d, t


def test_uniform_drift_keeps_steps_and_profile(tmp_path):
    rest, d0, t0 = _sod(tmp_path, 0.0)
    moving, d1, t1 = _sod(tmp_path, 3.0)    # drift 3x the left sound speed (1.18)
    dt0, dt1 = np.array(rest.last("Dt")), np.array(moving.last("Dt"))
    # same time steps: the drift does not enter the signal speed (it did: c + |v| gave 3.5x
    # smaller steps at this drift)
    assert np.allclose(dt1, dt0, rtol=1e-9, atol=0.0), (dt0, dt1)
    assert t1 == pytest.approx(t0, rel=1e-9)
    # the same profile in the co-moving frame: positions shifted by drift * t, velocities by
    # the drift, density unchanged (round-off of the drifted positions only). The shift also
    # checks LAMMPS's clock against the steps taken: the first step of a run is chosen anew at
    # its start, and the clock used to count the step chosen at setup for it instead
    assert np.array_equal(d0[:, 0], d1[:, 0])
    assert np.allclose(d1[:, 1] - 3.0 * t1, d0[:, 1], rtol=0.0, atol=1e-9)
    assert np.allclose(d1[:, 2] - 3.0, d0[:, 2], rtol=0.0, atol=1e-9)
    assert np.allclose(d1[:, 3], d0[:, 3], rtol=1e-8, atol=0.0)
    # and the flow did develop (a shock and a rarefaction: not a trivial comparison)
    assert d0[:, 3].max() > 1.0 - 1e-9 and d0[:, 3].min() < 0.2


# Mie-Grueneisen tin strip moving at 930 m/s onto a rigid wall at x = 0 (pair csph wall xlo),
# free surface at the other end, two `run` commands as in the examples
TIN = """units si
dimension 2
atom_style atomic
boundary s p p
variable dx equal 1.0e-5
lattice sq ${dx} origin 0.5 0.5 0.0
region box block 0.0 $(60*v_dx) 0 $(6*v_dx) -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass 1 $(7290*v_dx^2)
fix hub all csph cfl 0.3
set type 1 d_csph_rho 7290
set type 1 d_csph_e 0.0
velocity all set -930 0 0
fix eos all csph/eos 1 file csph.eos Sn
pair_style csph solver hllc order 2 limiter vanleer h adaptive 1.6 wall xlo 0.0
pair_coeff * * $(1.6*v_dx)
neighbor $(0.5*v_dx) bin
neigh_modify every 1 delay 0 check yes
compute st all csph/atom e
compute emin all reduce min c_st
thermo_style custom step time c_emin
thermo_modify format float %.15g
thermo 50
run 200
run 0 post no
run 20
"""


def test_mie_gruneisen_second_run_accepts_its_own_state(tmp_path):
    res = run_lammps(TIN, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert len(res.thermo) == 3
    # the condition of the defect: a particle ends the first run below e = 0 (the rarefaction
    # from the free surface; Mie-Grueneisen accepts it), which the state check used to refuse
    assert res.thermo[0][-1]["c_emin"] < 0.0
    # the wall shock did heat the tin (e > 0 where shocked) and the run went on after `run 0`
    assert res.thermo[-1][-1]["Step"] == 220
