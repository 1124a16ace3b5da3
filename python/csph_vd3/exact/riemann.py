"""Exact Riemann solver for the ideal gas (Toro, Riemann Solvers and Numerical Methods for
Fluid Dynamics, 3rd ed. 2009, ch. 4): star state by Newton iteration on the pressure
function, and sampling of the self-similar solution.  Shared by tests and benchmarks.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class State:
    rho: float
    u: float
    p: float


def _fk(p, s: State, g):
    """Toro's f_K(p) and its derivative: velocity jump across the K wave."""
    c = np.sqrt(g * s.p / s.rho)
    if p > s.p:  # shock
        a = 2.0 / ((g + 1.0) * s.rho)
        b = (g - 1.0) / (g + 1.0) * s.p
        q = np.sqrt(a / (p + b))
        return (p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (b + p))
    pr = p / s.p  # rarefaction
    return (2.0 * c / (g - 1.0) * (pr ** ((g - 1.0) / (2.0 * g)) - 1.0),
            1.0 / (s.rho * c) * pr ** (-(g + 1.0) / (2.0 * g)))


def star_state(left: State, right: State, gamma=1.4, tol=1e-14):
    """(p*, u*) of the Riemann problem; raises if the data generate vacuum."""
    g = gamma
    cl, cr = np.sqrt(g * left.p / left.rho), np.sqrt(g * right.p / right.rho)
    if 2.0 * (cl + cr) / (g - 1.0) <= right.u - left.u:
        raise ValueError("initial data generate vacuum")
    # two-rarefaction guess (Toro 4.46): robust for all of Toro's tests
    z = (g - 1.0) / (2.0 * g)
    p = ((cl + cr - 0.5 * (g - 1.0) * (right.u - left.u))
         / (cl / left.p ** z + cr / right.p ** z)) ** (1.0 / z)
    p = max(p, 1e-12 * min(left.p, right.p))
    for _ in range(100):
        fl, dl = _fk(p, left, g)
        fr, dr = _fk(p, right, g)
        pn = p - (fl + fr + right.u - left.u) / (dl + dr)
        pn = max(pn, 1e-3 * p)
        if abs(pn - p) <= tol * 0.5 * (pn + p):
            p = pn
            break
        p = pn
    fl, _ = _fk(p, left, g)
    fr, _ = _fk(p, right, g)
    return p, 0.5 * (left.u + right.u) + 0.5 * (fr - fl)


def star_densities(left: State, right: State, gamma=1.4):
    p, u = star_state(left, right, gamma)
    g = gamma

    def rho(s):
        if p > s.p:
            q, k = p / s.p, (g - 1.0) / (g + 1.0)
            return s.rho * (q + k) / (k * q + 1.0)
        return s.rho * (p / s.p) ** (1.0 / g)
    return rho(left), rho(right)


def sample(x, t, left: State, right: State, x0=0.5, gamma=1.4):
    """Density, velocity, pressure of the exact solution at positions x (array) and time t."""
    x = np.asarray(x, dtype=float)
    g = gamma
    if t <= 0:  # the initial data (x0 itself belongs to the left state)
        lm = x <= x0
        return (np.where(lm, left.rho, right.rho), np.where(lm, left.u, right.u),
                np.where(lm, left.p, right.p))
    p_s, u_s = star_state(left, right, g)
    s = (x - x0) / t
    rho = np.empty_like(x)
    u = np.empty_like(x)
    p = np.empty_like(x)

    def side(state: State, sign, mask):
        # sign = -1 for the left wave, +1 for the right one (Toro 4.5, mirrored)
        c = np.sqrt(g * state.p / state.rho)
        sk = s[mask]
        r, v, pp = np.empty_like(sk), np.empty_like(sk), np.empty_like(sk)
        if p_s > state.p:  # shock
            q = p_s / state.p
            k = (g - 1.0) / (g + 1.0)
            ss = state.u + sign * c * np.sqrt((g + 1.0) / (2.0 * g) * q + (g - 1.0) / (2.0 * g))
            ahead = sign * (sk - ss) > 0
            r[:], v[:], pp[:] = state.rho * (q + k) / (k * q + 1.0), u_s, p_s
            r[ahead], v[ahead], pp[ahead] = state.rho, state.u, state.p
        else:  # rarefaction
            c_s = c * (p_s / state.p) ** ((g - 1.0) / (2.0 * g))
            head, tail = state.u + sign * c, u_s + sign * c_s
            r[:], v[:], pp[:] = state.rho * (p_s / state.p) ** (1.0 / g), u_s, p_s
            ahead = sign * (sk - head) > 0
            fan = ~ahead & (sign * (sk - tail) > 0)
            r[ahead], v[ahead], pp[ahead] = state.rho, state.u, state.p
            sf = sk[fan]
            cf = 2.0 / (g + 1.0) * (c - sign * 0.5 * (g - 1.0) * (state.u - sf))
            v[fan] = 2.0 / (g + 1.0) * (-sign * c + 0.5 * (g - 1.0) * state.u + sf)
            r[fan] = state.rho * (cf / c) ** (2.0 / (g - 1.0))
            pp[fan] = state.p * (cf / c) ** (2.0 * g / (g - 1.0))
        rho[mask], u[mask], p[mask] = r, v, pp

    left_of_contact = s <= u_s
    side(left, -1.0, left_of_contact)
    side(right, +1.0, ~left_of_contact)
    return rho, u, p


def wave_speeds(left: State, right: State, gamma=1.4):
    """Characteristic speeds of the solution: dict with keys 'left' and 'right' (each a
    tuple: (S,) for a shock, (head, tail) for a rarefaction) and 'contact'."""
    g = gamma
    p_s, u_s = star_state(left, right, g)
    out = {"contact": u_s}
    for name, st, sign in (("left", left, -1.0), ("right", right, 1.0)):
        c = np.sqrt(g * st.p / st.rho)
        if p_s > st.p:
            q = p_s / st.p
            out[name] = (st.u + sign * c * np.sqrt((g + 1.0) / (2.0 * g) * q
                                                    + (g - 1.0) / (2.0 * g)),)
        else:
            c_s = c * (p_s / st.p) ** ((g - 1.0) / (2.0 * g))
            out[name] = (st.u + sign * c, u_s + sign * c_s)
    return out


def conserved(rho, u, p, gamma=1.4):
    """Conserved densities (mass, momentum, total energy per volume) of a 1-D ideal gas."""
    rho, u, p = (np.asarray(a, dtype=float) for a in (rho, u, p))
    return rho, rho * u, p / (gamma - 1.0) + 0.5 * rho * u * u


def flux(rho, u, p, gamma=1.4):
    """Euler fluxes (mass, momentum, energy) of a 1-D ideal gas."""
    m, mom, en = conserved(rho, u, p, gamma)
    return mom, mom * u + p, (en + p) * u


# Toro (2009) Table 4.1 tests 1-5 and the classic Sod time
TORO_TESTS = {
    "sod": (State(1.0, 0.0, 1.0), State(0.125, 0.0, 0.1), 0.25),
    "123": (State(1.0, -2.0, 0.4), State(1.0, 2.0, 0.4), 0.15),
    "blast_left": (State(1.0, 0.0, 1000.0), State(1.0, 0.0, 0.01), 0.012),
    "blast_right": (State(1.0, 0.0, 0.01), State(1.0, 0.0, 100.0), 0.035),
    "collision": (State(5.99924, 19.5975, 460.894), State(5.99242, -6.19633, 46.0950), 0.035),
}
