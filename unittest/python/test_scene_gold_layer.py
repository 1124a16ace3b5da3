"""The gold-layer scene (examples/csph_gold_layer, ./run.sh csph_gold_layer): its ballistic
deposition (csph_vd3.packing), its mixture-Hugoniot estimate (csph_vd3.exact.mixture) against
hand calculations and limits, and a short two-material run (4 particles per gold diameter,
2 880 particles, a few seconds) that conserves mass and energy and prints its GOLD lines."""
import math

import numpy as np
import pytest

from csph_vd3 import scenes
from csph_vd3.exact.mixture import MieGruneisen, Mixture, layer_match
from csph_vd3.packing import ballistic_deposition, band_fraction, min_gap
from csph_vd3.runner import parse_thermo

AU = MieGruneisen(19240.0, 3060.0, 1.57, 3.1)
PMMA = MieGruneisen(1185.0, 2572.0, 1.536, 0.97)


def test_mixture_hugoniot_hand_case():
    # 10 GPa, by hand: up = (-c0 + sqrt(c0^2 + 4 s P / rho0)) / (2 s), v = (1 - up/Us) / rho0
    # gold: up = 157.18 m/s, Us = 3306.8 m/s, v = 4.9505e-5; PMMA: up = 1651.7 m/s,
    # Us = 5109.1 m/s, v = 5.7106e-4 m^3/kg. Half and half by volume: rho0 = 10212.5 kg/m^3,
    # mass fractions 0.94198 / 0.05802, v0 = 9.7919e-5, v = 7.9764e-5, up = sqrt(P (v0 - v))
    # = 426.1 m/s, Us = v0 sqrt(P / (v0 - v)) = 2298.1 m/s
    assert AU.hugoniot_up(10e9) == pytest.approx(157.18, abs=0.01)
    assert AU.hugoniot_v(10e9) == pytest.approx(4.9505e-5, rel=1e-4)
    assert PMMA.hugoniot_up(10e9) == pytest.approx(1651.7, abs=0.1)
    assert PMMA.hugoniot_v(10e9) == pytest.approx(5.7106e-4, rel=1e-4)
    m = Mixture((AU, PMMA), (0.5, 0.5))
    assert m.rho0 == pytest.approx(10212.5)
    assert m.mass_fractions[0] == pytest.approx(0.94198, abs=1e-5)
    assert m.hugoniot_v(10e9) == pytest.approx(7.9764e-5, rel=1e-4)
    assert m.hugoniot_up(10e9) == pytest.approx(426.1, abs=0.1)
    assert m.hugoniot_us(10e9) == pytest.approx(2298.1, abs=0.1)
    # the jump conditions of the mixture hold: P = rho0 Us up
    assert m.rho0 * m.hugoniot_us(10e9) * m.hugoniot_up(10e9) == pytest.approx(10e9, rel=1e-9)


def test_mixture_limits():
    # a mixture of one material is that material: Us = c0 + s up on its Hugoniot
    same = Mixture((PMMA, PMMA), (0.3, 0.7))
    up = same.hugoniot_up(5e9)
    assert same.hugoniot_us(5e9) == pytest.approx(PMMA.c0 + PMMA.s * up, rel=1e-9)
    # weak shocks travel at Wood's sound speed
    m = Mixture((AU, PMMA), (0.43, 0.57))
    assert m.hugoniot_us(1e5) == pytest.approx(m.wood_speed(), rel=1e-3)
    # with Gamma0 = 0 the pressure depends on the density alone: a second shock stays on the
    # principal Hugoniot; with Gamma0 > 0 two shocks heat less than one to the same pressure
    # (closer to the isentrope), so they compress more
    cold = MieGruneisen(1185.0, 2572.0, 1.536, 0.0)
    assert cold.second_shock_v(cold.shocked(1000.0), 12e9) == pytest.approx(cold.hugoniot_v(12e9), rel=1e-9)
    assert PMMA.second_shock_v(PMMA.shocked(1000.0), 12e9) < PMMA.hugoniot_v(12e9)
    # a layer of the medium itself transmits the shock unchanged
    r = layer_match(PMMA, same, 1000.0)
    assert r["P2"] == pytest.approx(r["P1"], rel=1e-6) and r["P3"] == pytest.approx(r["P1"], rel=1e-6)
    # acoustic limit: transmission 2 Z2 / (Z1 + Z2) in, 2 Z1 / (Z1 + Z2) out
    r = layer_match(PMMA, m, 1.0)
    z1, z2 = PMMA.rho0 * PMMA.c0, m.rho0 * m.wood_speed()
    assert r["P2"] / r["P1"] == pytest.approx(2 * z2 / (z1 + z2), rel=2e-3)
    assert r["P3"] / r["P1"] == pytest.approx(4 * z1 * z2 / (z1 + z2) ** 2, rel=2e-3)


def test_ballistic_deposition():
    d, w, h = 1.0, 12.0, 5.0
    c = ballistic_deposition(d, w, h, seed=3)
    assert np.all(c[:, 0] <= h) and np.all(c[:, 0] >= 0.5 * d - 1e-12)
    assert min_gap(c, d, w) > -1e-9                         # no two disks overlap
    # every disk rests on the floor or touches a disk below it (sticking on first contact)
    for i, (x, y) in enumerate(c):
        if abs(x - 0.5 * d) < 1e-12:
            continue
        dy = np.abs(c[:, 1] - y)
        dy = np.minimum(dy, w - dy)
        dist = np.hypot(c[:, 0] - x, dy)
        assert np.any((np.abs(dist - d) < 1e-9) & (c[:, 0] < x)), f"disk {i} floats"
    # the band fraction against a pixel count of the disks (and their periodic images)
    gx, gy = np.meshgrid(np.linspace(0, h, 501), np.linspace(0, w, 1201, endpoint=False))
    inside = np.zeros(gx.shape, bool)
    for x, y in c:
        for s in (-w, 0.0, w):
            inside |= (gx - x) ** 2 + (gy - y - s) ** 2 < 0.25 * d * d
    assert band_fraction(c, d, w, 0.0, h) == pytest.approx(inside.mean(), abs=0.005)
    # sticking deposition leaves a porous layer, well below the densest packing of disks
    assert 0.25 < band_fraction(c, d, w, 0.0, h) < 0.6


def test_gold_layer_quick_run():
    r = scenes.run_scene("csph_gold_layer", nprocs=1, variables={"res": 4}, timeout=300)
    assert r["ok"], r["stdout"][-3000:] + r["stderr"][-2000:]
    print("\n" + "\n".join(r["lines"]))
    rows = parse_thermo(r["stdout"])[-1]
    mass = [row["c_tot[1]"] for row in rows]
    energy = [row["c_tot[7]"] for row in rows]
    assert max(mass) - min(mass) <= 1e-12 * mass[0]              # two materials, mass per particle
    assert max(energy) - min(energy) <= 1e-8 * energy[0]         # the mirror wall does no work
    assert rows[-1]["c_tot[2]"] > rows[0]["c_tot[2]"]            # the wall stops the sample
    phi = r["packing fraction"]
    assert 0.40 < phi < 0.46                                     # the committed layer: 0.426 geometric
    inc, ref = r["incident shock speed"]
    assert abs(inc / ref - 1) < 0.03
    tr, ref = r["transmitted shock speed"]
    assert abs(tr / ref - 1) < 0.10
    lay, ref = r["layer shock speed"]
    assert math.isfinite(lay) and lay > ref                      # through the gold chains, faster
