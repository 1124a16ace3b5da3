"""The shocked state of an Al 6061-T6 flyer plate with strength (issue 11): the plates of the
potentials/ entries Al (Mie-Grueneisen of Meyers 1994, Johnson-Cook) at +-500 m/s onto each
other (V = 1 km/s), a 10-row strip of 0.1 mm spacing (deck csph_vd3.cases.ceramics.plate_impact),
at 1 us.

* the normal stress behind the shock within 1 % of the bracket from the hydrodynamic Hugoniot
  rho0 Us up (Us = c0 + s up, up = 500 m/s: 8.13 GPa) to it plus the offset 2Y/3 of uniaxial
  strain at yield (Y = A = 0.324 GPa: 8.34 GPa): measured 8.114 GPa, -0.16 % of the
  hydrodynamic value, since the deviator relaxes behind the front (below);
* the plastic front's speed against Us = 6020 m/s (the front where the stress is half way
  between the elastic precursor and the shocked state; in the lab frame the target moves at
  -up): 6000 m/s, -0.33 %;
* open (xfail): behind the front the deviatoric stress relaxes, S_xx from -0.21 GPa (-2Y/3) at
  the front to ~0 within 1 mm (the mean pressure rises by as much, the normal stress stays).
  Measured: the front carries an overshoot (P 8.56 against 8.11 GPa behind it, the order-2
  spike of the spall bench); its elastic unloading in uniaxial strain moves S_xx by
  (4G/3)/(K + 4G/3) of the 0.45 GPa, +0.15 GPa. Not the pressure part of the contact velocity
  in the velocity gradient: with the impedance-weighted mean velocity there the profile is the
  same to 0.01 GPa.
"""
import numpy as np
import pytest

from csph_vd3.cases.ceramics import column_profile, entry, linear_hel, plate_impact
from csph_vd3.cases.measure import read_dump
from csph_vd3.runner import run_lammps

UP, DX, T_END = 500.0, 1e-4, 1.0e-6


@pytest.fixture(scope="module")
def shocked(tmp_path_factory):
    """one run for both tests: the final dump and its column profile"""
    folder = tmp_path_factory.mktemp("al_flyer")
    res = run_lammps(plate_impact(UP, dx=DX, length=0.01, t_end=T_END, name="Al"), cwd=folder)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    return read_dump(folder / "final.dump"), column_profile(folder / "final.dump", DX)


def test_al6061_shocked_state_on_the_hugoniot(shocked):
    rho0, c0, s = (float(v) for v in entry("csph.eos", "Al")[1:4])
    us = c0 + s * UP
    p_h = rho0 * us * UP
    d, (x, sx) = shocked
    behind = (d["x"] > 0.001) & (d["x"] < 0.004)
    sigma = -d["v_sx"][behind].mean()
    hel, nu = linear_hel("Al")
    mid = 0.5 * (hel + sigma)
    front = x[np.nonzero(-sx > mid)[0].max()]
    us_run = front / T_END + UP
    print(f"\nAl 6061 at 2 x {UP:g} m/s: normal stress {sigma / 1e9:.4f} GPa, Hugoniot "
          f"{p_h / 1e9:.4f} GPa ({sigma / p_h - 1:+.2%}); plastic front at {front * 1e3:.2f} mm, "
          f"{us_run:.0f} m/s against Us {us:.0f} m/s ({us_run / us - 1:+.2%})")
    y = hel * (1 - 2 * nu) / (1 - nu)    # the yield stress A of the entry
    assert 0.99 * p_h < sigma < 1.01 * (p_h + 2 * y / 3)
    assert abs(us_run / us - 1.0) < 0.03


@pytest.mark.xfail(strict=True, reason="open: the deviatoric stress of the shocked Al relaxes "
                   "behind the front (S_xx -0.21 GPa at the front, ~0 1 mm behind it)")
def test_al6061_deviator_behind_the_shock(shocked):
    d, _ = shocked
    behind = (d["x"] > 0.001) & (d["x"] < 0.004)
    sxx = (d["v_sx"] + d["c_p"])[behind].mean()
    hel, nu = linear_hel("Al")
    y = hel * (1 - 2 * nu) / (1 - nu)    # the yield stress A of the entry
    print(f"\nS_xx behind the shock {sxx / 1e9:.4f} GPa, -2Y/3 with Y = A: {-2 * y / 3e9:.4f} GPa")
    assert sxx < -0.5 * (2 * y / 3)
