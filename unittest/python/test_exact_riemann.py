"""The exact ideal-gas Riemann solver (python/csph_vd3/exact/riemann.py) against Toro's
published star states and wave speeds (Toro 2009, Tables 4.1/4.3),
and the self-consistency of its sampled solution with the Euler flux balance."""
import numpy as np
import pytest

from csph_vd3.exact.riemann import (TORO_TESTS, State, conserved, flux, sample, star_densities,
                                    star_state, wave_speeds)

# Toro Table 4.3 (5-6 significant digits): p*, u*, rho*L, rho*R
TORO_STAR = {
    "sod": (0.30313, 0.92745, 0.42632, 0.26557),
    "123": (0.00189, 0.0, 0.02185, 0.02185),
    "blast_left": (460.894, 19.5975, 0.57506, 5.99924),
    "blast_right": (46.0950, -6.19633, 5.99242, 0.57511),
    "collision": (1691.64, 8.68975, 14.2823, 31.0426),
}
# wave speeds of the same tests (an independent computation, 5-6 digits): left wave, contact,
# right wave
TORO_WAVES = {
    "sod": ((-1.18322, -0.07027), 0.92745, (1.75216,)),
    "123": ((-2.74833, -0.34833), 0.0, (2.74833, 0.34833)),
    "blast_left": ((-37.4166, -13.8996), 19.5975, (23.5175,)),
    "blast_right": ((-7.43748,), -6.19633, (11.8322, 4.39657)),
    "collision": ((0.78959,), 8.68975, (12.2508,)),
}


def _close(value, ref, rel=0.0):
    """Published values are rounded: agree to half a unit of the last printed digit (read off
    the literal, e.g. 0.00189 -> 5e-6, 1691.64 -> 5e-3); exact zeros to 1e-10."""
    if ref == 0.0:
        return abs(value) <= 1e-10
    text = repr(abs(ref))
    decimals = len(text.split(".")[1]) if "." in text else 0
    return abs(value - ref) <= max(0.5 * 10.0 ** (-decimals) * 1.0001, rel * abs(ref))


# Test 5's initial data are themselves the rounded (6-digit) star states of tests 3 and 4, and
# Toro's tabulated p* = 1691.64, u* = 8.68975 differ from the converged solution of those rounded
# data by 4e-6 relative (an independent recomputation gives u* = 8.68977, as we do).  Input
# rounding of 1e-6 amplified through the two strong shocks allows 1e-5 relative there.
REL = {"collision": 1e-5}


@pytest.mark.parametrize("name", list(TORO_STAR))
def test_star_state_matches_toro(name):
    left, right, _ = TORO_TESTS[name]
    p, u = star_state(left, right)
    rl, rr = star_densities(left, right)
    for got, ref in zip((p, u, rl, rr), TORO_STAR[name]):
        assert _close(got, ref, REL.get(name, 0.0)), (name, got, ref)


@pytest.mark.parametrize("name", list(TORO_WAVES))
def test_wave_speeds_match_toro(name):
    left, right, _ = TORO_TESTS[name]
    w = wave_speeds(left, right)
    ref_l, ref_c, ref_r = TORO_WAVES[name]
    assert len(w["left"]) == len(ref_l) and len(w["right"]) == len(ref_r)
    for got, ref in zip(w["left"] + (w["contact"],) + w["right"], ref_l + (ref_c,) + ref_r):
        assert _close(got, ref, REL.get(name, 0.0)), (name, got, ref)


@pytest.mark.parametrize("name", list(TORO_TESTS))
def test_sampled_waves_at_published_positions(name):
    """Just outside each wave the sampled solution is the constant state next to it."""
    left, right, t = TORO_TESTS[name]
    w = wave_speeds(left, right)
    rl, rr = star_densities(left, right)
    eps = 1e-6
    outer_l, inner_l = min(w["left"]), max(w["left"])
    outer_r, inner_r = max(w["right"]), min(w["right"])
    xs = 0.5 + t * np.array([outer_l - eps, inner_l + eps, w["contact"] - eps,
                             w["contact"] + eps, inner_r - eps, outer_r + eps])
    rho, u, p = sample(xs, t, left, right)
    p_s, u_s = star_state(left, right)
    np.testing.assert_allclose(rho, [left.rho, rl, rl, rr, rr, right.rho], rtol=1e-5)
    np.testing.assert_allclose(u, [left.u, u_s, u_s, u_s, u_s, right.u], rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(p, [left.p, p_s, p_s, p_s, p_s, right.p], rtol=1e-5)


def test_sod_classic_positions_t02():
    """Toro's test 1 (Sod) at t = 0.2 (independent computation): shock 0.85043, contact 0.68549, fan 0.26336-0.48595."""
    left, right, _ = TORO_TESTS["sod"]
    w = wave_speeds(left, right)
    x = lambda s: 0.5 + 0.2 * s  # noqa: E731
    assert abs(x(w["right"][0]) - 0.85043) < 1e-5
    assert abs(x(w["contact"]) - 0.68549) < 1e-5
    assert abs(x(w["left"][0]) - 0.26336) < 1e-5 and abs(x(w["left"][1]) - 0.48595) < 1e-5


@pytest.mark.parametrize("name", list(TORO_TESTS))
def test_sampled_solution_conserves_mass_momentum_energy(name):
    """d/dt ∫U dx over [a, b] = F(U_a) - F(U_b) when a, b lie outside the wave fan: the
    sampled solution at time t must hold exactly the initial content plus t times the net
    flux.  Midpoint quadrature on 2e6 cells: the error is O(dx) at the 4-5 jumps, i.e.
    about |jump| * dx ~ 1e-6 of the total; tolerance 1e-5 relative."""
    left, right, t = TORO_TESTS[name]
    w = wave_speeds(left, right)
    a = 0.5 + t * min(w["left"]) - 0.1
    b = 0.5 + t * max(w["right"]) + 0.1
    n = 2_000_000
    xc = a + (np.arange(n) + 0.5) * (b - a) / n
    now = [q.sum() * (b - a) / n for q in conserved(*sample(xc, t, left, right))]
    init = [q.sum() * (b - a) / n for q in conserved(*sample(xc, 0.0, left, right))]
    fl, fr = flux(left.rho, left.u, left.p), flux(right.rho, right.u, right.p)
    for k in range(3):
        expect = init[k] + t * (fl[k] - fr[k])
        scale = max(abs(q) for q in (init[k], now[k], t * fl[k], t * fr[k]))
        assert abs(now[k] - expect) <= 1e-5 * scale, (name, k, now[k], expect)


def test_solution_is_self_similar_and_mirror_symmetric():
    """The 123 problem is symmetric: rho(x) = rho(1-x), u(x) = -u(1-x)."""
    left, right, t = TORO_TESTS["123"]
    x = np.linspace(0.0, 1.0, 1001)
    rho, u, p = sample(x, t, left, right)
    np.testing.assert_allclose(rho, rho[::-1], rtol=1e-12)
    np.testing.assert_allclose(u, -u[::-1], atol=1e-12)
    # self-similarity: the solution at 2t on (x - 0.5) * 2 equals that at t on x - 0.5
    r2, u2, p2 = sample(0.5 + 2.0 * (x - 0.5), 2.0 * t, left, right)
    np.testing.assert_allclose(r2, rho, rtol=1e-12)


def test_vacuum_generating_data_are_refused():
    with pytest.raises(ValueError, match="vacuum"):
        star_state(State(1.0, -10.0, 0.4), State(1.0, 10.0, 0.4))
