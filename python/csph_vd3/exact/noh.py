"""Noh's implosion (W. F. Noh, J. Comput. Phys. 72 (1987) 78): cold ideal gas (p0 = 0) of
density rho0 moving at speed u0 toward the origin, in d = 1 (planar: two streams colliding at
x = 0), 2 (cylindrical) or 3 (spherical) dimensions.  A shock of speed (gamma - 1) u0 / 2
moves out from the origin; behind it the gas is at rest with
    rho2 = rho0 ((gamma + 1)/(gamma - 1))^d,  e2 = u0^2 / 2,  p2 = (gamma - 1) rho2 e2;
ahead of it the converging flow has rho = rho0 (1 + u0 t / r)^(d - 1), u = -u0, p = 0."""
import numpy as np


def shock_radius(t, gamma=5.0 / 3.0, u0=1.0):
    return 0.5 * (gamma - 1.0) * u0 * t


def post_shock(d, gamma=5.0 / 3.0, rho0=1.0, u0=1.0):
    """(rho2, u2, p2, e2) behind the shock."""
    rho2 = rho0 * ((gamma + 1.0) / (gamma - 1.0)) ** d
    e2 = 0.5 * u0 * u0
    return rho2, 0.0, (gamma - 1.0) * rho2 * e2, e2


def sample(r, t, d, gamma=5.0 / 3.0, rho0=1.0, u0=1.0):
    """(rho, u_r, p, e) at distances r >= 0 from the centre (plane, axis, point); u_r is the
    radial velocity (negative: inflow).  For d = 1, r = |x|."""
    r = np.abs(np.asarray(r, dtype=float))
    rs = shock_radius(t, gamma, u0)
    rho2, _, p2, e2 = post_shock(d, gamma, rho0, u0)
    inside = r < rs
    with np.errstate(divide="ignore"):
        rho_out = rho0 * (1.0 + u0 * t / np.where(r > 0, r, np.inf)) ** (d - 1)
    rho = np.where(inside, rho2, rho_out)
    u = np.where(inside, 0.0, -u0)
    p = np.where(inside, p2, 0.0)
    e = np.where(inside, e2, 0.0)
    return rho, u, p, e
