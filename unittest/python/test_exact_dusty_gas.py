"""The dusty-gas relations (python/csph_vd3/exact/dusty_gas.py) against hand cases: the mixture
properties of the suspension example, the ideal-gas limits (no particles; particles of vanishing
volume, Marble's dusty gas), the strong-shock limit of the covolume Hugoniot, the reflection
from a suspension too heavy to move (the reflected-shock relation of a rigid wall), and the
steady relaxation zone (frozen gas jump at its front, the equilibrium shock at its end, length
proportional to d / C_d)."""
from math import sqrt

import pytest

from csph_vd3.exact import dusty_gas as dg
from csph_vd3.exact.tin_air import air_shock

G = 1.4


def test_mixture_of_the_example():
    # rho_g 70, p 5.6 MPa, phi 0.05 of water (1000): by hand
    s = dg.Suspension(70.0, 5.6e6, G, 0.05, 1000.0)
    assert s.rho_m == pytest.approx(0.95 * 70.0 + 50.0)                  # 116.5 kg/m^3
    assert s.eta == pytest.approx(50.0 / 66.5)                           # 0.7519
    assert s.c_frozen == pytest.approx(sqrt(1.4 * 5.6e6 / 70.0))         # 334.66 m/s
    # gamma p / (rho_g (1 + eta) (1 - phi)^2) = 7.84e6 / 110.675
    assert dg.c_equilibrium(s) == pytest.approx(sqrt(7.84e6 / 110.675), rel=1e-12)
    assert dg.c_equilibrium(s) == pytest.approx(266.15, abs=0.01)
    # Marble: thermal equilibrium with c_s = c_v lowers gamma_e to (1.4 + eta)/(1 + eta)
    assert dg.gamma_equilibrium(G, s.eta, 1.0) == pytest.approx((1.4 + s.eta) / (1.0 + s.eta))
    assert dg.gamma_equilibrium(G, s.eta) == G


def test_gas_limit_is_the_piston_shock():
    gas = dg.Suspension(70.0, 5.6e6, G)
    sh = dg.shock_from_piston(gas, 600.0)
    p, rho, us = air_shock(600.0, 70.0, 5.6e6, G)
    assert sh["U"] == pytest.approx(us, rel=1e-9)
    assert sh["p"] == pytest.approx(p, rel=1e-9)
    assert sh["rho_g"] == pytest.approx(rho, rel=1e-9)


def test_marble_limit_of_small_particles():
    # phi -> 0 at fixed eta: an ideal gas of density rho_g (1 + eta)
    eta, phi = 1.0, 1e-7
    s = dg.Suspension(1.0, 1.0, G, phi, eta * (1.0 - phi) / phi)
    assert s.eta == pytest.approx(eta)
    sh = dg.shock_from_piston(s, 1.0)
    a = 0.25 * (G + 1.0)
    ce2 = G / (1.0 + eta)
    assert sh["U"] == pytest.approx(a + sqrt(a * a + ce2), rel=1e-6)
    assert dg.c_equilibrium(s) == pytest.approx(sqrt(ce2), rel=1e-6)


def test_strong_shock_limit_of_the_covolume_hugoniot():
    s = dg.Suspension(70.0, 5.6e6, G, 0.05, 1000.0)
    sh = dg.shock(s, 1e9 * s.p)
    b, w1 = s.covolume, 1.0 / s.rho_m - s.covolume
    assert 1.0 / sh["rho_m"] == pytest.approx(b + w1 * (G - 1.0) / (G + 1.0), rel=1e-8)
    # the particles are incompressible: phi grows as the mixture density
    assert sh["phi"] == pytest.approx(0.05 * sh["rho_m"] / s.rho_m)


def test_reflection_from_a_rigid_suspension():
    # a suspension too heavy to move reflects as a wall: p5/p2 = ((3g-1)M^2 - 2(g-1))/((g-1)M^2 + 2)
    gas1 = dg.Suspension(1.0, 1.0, G)
    inc = dg.shock_from_piston(gas1, 2.0)
    ms = inc["U"] / gas1.c_frozen
    gas2 = dg.Suspension(inc["rho_g"], inc["p"], G, u=inc["u"])
    heavy = dg.Suspension(1.0, 1.0, G, 0.5, 1e12)
    p3, u3 = dg.reflection(gas2, heavy)
    wall = ((3 * G - 1) * ms ** 2 - 2 * (G - 1)) / ((G - 1) * ms ** 2 + 2)
    assert p3 / inc["p"] == pytest.approx(wall, rel=1e-5)
    assert abs(u3) < 1e-4
    # the same gas without particles: no reflection
    p3, u3 = dg.reflection(gas2, gas1)
    assert p3 == pytest.approx(inc["p"], rel=1e-9)
    assert u3 == pytest.approx(inc["u"], rel=1e-9)


def test_relaxation_zone_ends_in_equilibrium():
    s = dg.Suspension(70.0, 5.6e6, G, 0.05, 1000.0)
    U = 760.0
    z = dg.relaxation_zone(s, U, 1e-5, 1.2)
    m = U / s.c_frozen                                      # the frozen gas shock at the front
    pf = s.p * (2 * G * m * m - (G - 1)) / (G + 1)
    assert z["frozen"]["p"] == pytest.approx(pf, rel=1e-3)
    assert U - z["frozen"]["u_p"] == pytest.approx(U - (pf - s.p) / (1000.0 * U), rel=1e-9)   # the kick
    eq = dg.shock_from_speed(s, U)
    assert z["p"][-1] == pytest.approx(eq["p"], rel=2e-3)
    assert z["u_p"][-1] == pytest.approx(eq["u"], rel=2e-3)
    assert z["u_g"][-1] == pytest.approx(eq["u"], rel=2e-3)
    assert z["rho_g"][-1] == pytest.approx(eq["rho_g"], rel=2e-3)
    rel = [a - b for a, b in zip(z["u_g"], z["u_p"])]
    length = dg.efold_length(z["x"], rel)
    # lengths scale with d / C_d; u_rel tau_v of the frozen state is of the same order
    z2 = dg.relaxation_zone(s, U, 2e-5, 2.4)
    assert dg.efold_length(z2["x"], [a - b for a, b in zip(z2["u_g"], z2["u_p"])]) == \
        pytest.approx(length, rel=1e-3)
    tau = dg.relaxation_length_estimate(1000.0, z["frozen"]["rho_g"], 1e-5, 1.2)
    assert 0.5 * tau < length < 3.0 * tau
    with pytest.raises(ValueError):
        dg.relaxation_zone(s, 0.9 * s.c_frozen, 1e-5, 1.2)
