"""Shock relations of a dusty gas (a suspension of particles in an ideal gas), for the
suspension scene (examples/csph_suspension) and its tests.

The two limits of a suspension that a shock meets:

* frozen: the particles have not yet moved; the gas between them jumps as a gas without
  particles (the front of a partly dispersed shock is an ordinary gas shock);
* equilibrium: gas and particles move together (velocity equilibrium).  Marble (1970) writes
  the mixture as a gas of density rho_g (1 + eta), eta = the mass loading (particle mass per
  gas mass), with the effective ratio of specific heats
  gamma_e = (c_p + eta c_s) / (c_v + eta c_s)  (c_s the particles' specific heat), and the
  equilibrium sound speed a_e^2 = gamma_e p / (rho_g (1 + eta)).  With a finite particle volume
  fraction phi (Rudinger 1965) the incompressible particles are a covolume b = Y / rho_p per
  unit mixture mass (Y the particle mass fraction): p (v - b) = (gamma_e - 1)(e - e_p0), so
  a_e^2 = gamma_e p / (rho_g (1 + eta) (1 - phi)^2) and the Rankine-Hugoniot relations are
  those of the ideal gas in the variable w = v - b (Toro's covolume gas, ch. 4.7).

The thermal limit used by default is c_s = 0 (gamma_e = gamma): the particles exchange
momentum with the gas but no heat, as in an inviscid, non-conducting simulation (CSPH), where
the drag work ends up in the gas.  Pass gamma_e for a thermally relaxed mixture.

The relaxation zone of a partly dispersed shock (a frozen gas shock followed by a zone in
which drag brings the particles to the gas velocity) is integrated as a steady structure in
the frame of the shock (Rudinger 1964; Marble 1970 section 5): mass of each phase, total
momentum and total energy are conserved fluxes; the particles obey
J_p dw_p/dx = n F_drag - phi dp/dx with the quadratic drag F = C_d rho_g |w_g - w_p|
(w_g - w_p) A / 2 (A = d per unit length of a cylinder in 2-D, pi d^2/4 for a sphere).
At the front the gas jumps as a gas (its own Rankine-Hugoniot relations at the front's Mach
number) and the pressure-gradient force of that jump kicks the particles by
dw_p = -(p_f - p_1)/(rho_p w_1), which keeps the total momentum flux.

References: F. E. Marble, Dynamics of dusty gases, Annu. Rev. Fluid Mech. 2, 397-446 (1970);
G. Rudinger, Some properties of shock relaxation in gas flows carrying small particles,
Phys. Fluids 7, 658-663 (1964); G. Rudinger, Some effects of finite particle volume on the
dynamics of gas-particle mixtures, AIAA J. 3, 1217-1222 (1965); E. F. Toro, Riemann Solvers and
Numerical Methods for Fluid Dynamics, 3rd ed. (2009), ch. 4.7.
"""
from dataclasses import dataclass
from math import e as EULER, pi, sqrt

from csph_vd3.exact.roots import rising_root


@dataclass(frozen=True)
class Suspension:
    """A suspension at rest (or moving at u): gas of material density rho_g and pressure p,
    incompressible particles of density rho_p at volume fraction phi."""
    rho_g: float
    p: float
    gamma: float
    phi: float = 0.0
    rho_p: float = 1.0
    u: float = 0.0

    @property
    def rho_m(self):
        """mixture density (mass per total volume)"""
        return (1.0 - self.phi) * self.rho_g + self.phi * self.rho_p

    @property
    def eta(self):
        """mass loading: particle mass per gas mass"""
        return self.phi * self.rho_p / ((1.0 - self.phi) * self.rho_g)

    @property
    def covolume(self):
        """b = particle volume per unit mixture mass"""
        return self.phi / self.rho_m

    @property
    def c_frozen(self):
        """sound speed of the gas between the particles"""
        return sqrt(self.gamma * self.p / self.rho_g)


def gamma_equilibrium(gamma, eta, cs_over_cv=0.0):
    """Marble's effective ratio of specific heats (c_p + eta c_s)/(c_v + eta c_s), with
    c_s/c_v the particle specific heat in units of the gas c_v (0: no heat exchange)."""
    d = cs_over_cv
    return (gamma + eta * d) / (1.0 + eta * d)


def c_equilibrium(s: Suspension, gamma_e=None):
    """Equilibrium sound speed of the suspension: gamma_e p / (rho_g (1 + eta) (1 - phi)^2)."""
    g = s.gamma if gamma_e is None else gamma_e
    return sqrt(g * s.p / (s.rho_m * (1.0 - s.phi)))


def _w_ratio(p2, p1, g):
    """w2 / w1 across a shock (the ideal-gas Hugoniot in w = v - b)."""
    return ((g - 1.0) * p2 + (g + 1.0) * p1) / ((g + 1.0) * p2 + (g - 1.0) * p1)


def shock(s: Suspension, p2, gamma_e=None):
    """The equilibrium shock from state s to pressure p2 >= s.p, running in +x: dict with the
    shock speed U (lab frame), the velocity behind u, the mixture density rho_m, gas density
    rho_g, particle volume fraction phi and pressure p behind it."""
    g = s.gamma if gamma_e is None else gamma_e
    v1, b = 1.0 / s.rho_m, s.covolume
    w1 = v1 - b
    w2 = w1 * _w_ratio(p2, s.p, g)
    v2 = w2 + b
    j = sqrt((p2 - s.p) / (v1 - v2)) if p2 > s.p else s.rho_m * c_equilibrium(s, gamma_e)
    du = (p2 - s.p) / j if p2 > s.p else 0.0
    rho_m2 = 1.0 / v2
    phi2 = b * rho_m2
    y = s.phi * s.rho_p / s.rho_m
    return dict(U=s.u + j * v1, u=s.u + du, p=p2, rho_m=rho_m2, phi=phi2,
                rho_g=(1.0 - y) * rho_m2 / (1.0 - phi2))


def shock_from_speed(s: Suspension, U, gamma_e=None):
    """The equilibrium shock of lab speed U (> the equilibrium sound speed) into s."""
    g = s.gamma if gamma_e is None else gamma_e
    m = (U - s.u) / c_equilibrium(s, gamma_e)
    if m <= 1.0:
        raise ValueError("shock speed below the equilibrium sound speed")
    # the ideal-gas relation in w holds with the equilibrium Mach number
    return shock(s, s.p * (2.0 * g * m * m - (g - 1.0)) / (g + 1.0), gamma_e)


def shock_from_piston(s: Suspension, u_piston, gamma_e=None):
    """The equilibrium shock a piston moving at u_piston (> s.u) drives into s."""
    hi = s.p
    while shock(s, hi, gamma_e)["u"] < u_piston:
        hi = 2.0 * hi
    return shock(s, rising_root(lambda p: shock(s, p, gamma_e)["u"] - u_piston, s.p, hi), gamma_e)


def velocity_jump(s: Suspension, p, gamma_e=None):
    """Toro's f_K(p) of a covolume gas: the velocity change across the wave (shock for
    p > s.p, isentropic rarefaction below) that takes s to pressure p."""
    g = s.gamma if gamma_e is None else gamma_e
    if p >= s.p:
        return shock(s, p, gamma_e)["u"] - s.u
    c = c_equilibrium(s, gamma_e)
    return 2.0 * c * (1.0 - s.phi) / (g - 1.0) * ((p / s.p) ** ((g - 1.0) / (2.0 * g)) - 1.0)


def reflection(gas: Suspension, mixture: Suspension, gamma_e=None):
    """A gas state `gas` (moving at gas.u toward +x) meets the suspension `mixture` (to its
    right) in equilibrium: the Riemann problem of the two covolume gases.  Returns (p3, u3):
    the pressure behind the wave reflected into the gas (a shock if p3 > gas.p) and behind the
    equilibrium shock transmitted into the suspension, and the velocity of their contact."""
    def mismatch(p):
        return (gas.u - velocity_jump(gas, p)) - (mixture.u + velocity_jump(mixture, p, gamma_e))
    lo, hi = 1e-6 * min(gas.p, mixture.p), max(gas.p, mixture.p)
    while mismatch(hi) > 0.0:
        hi = 2.0 * hi
    p3 = rising_root(lambda p: -mismatch(p), lo, hi)
    return p3, mixture.u + velocity_jump(mixture, p3, gamma_e)


def relaxation_length_estimate(rho_p, rho_g, d, cd, dim=2):
    """u_rel tau_v, the distance over which drag alone would stop the relative motion at its
    initial rate: tau_v = m_p u_rel / F_drag, so u_rel tau_v = m_p / (C_d rho_g A / 2),
    independent of u_rel: pi rho_p d / (2 C_d rho_g) for a cylinder (2-D), 4 rho_p d /
    (3 C_d rho_g) for a sphere."""
    if dim == 2:
        return pi * rho_p * d / (2.0 * cd * rho_g)
    return 4.0 * rho_p * d / (3.0 * cd * rho_g)


def relaxation_zone(s: Suspension, U, d, cd, dim=2, gamma_e=None, rel_tol=1e-3, n_max=200000):
    """The steady partly dispersed shock of lab speed U into the suspension s at rest:
    the frozen gas shock at x = 0 and the relaxation zone behind it (x > 0 = distance behind
    the front).  Returns a dict of lists x, u_g, u_p (lab frame), p, rho_g, phi, and the frozen
    and equilibrium states.  Raises if U is not above the frozen sound speed (fully dispersed)."""
    g = s.gamma
    if U - s.u <= s.c_frozen:
        raise ValueError("shock speed not above the frozen sound speed: fully dispersed wave")
    w1 = U - s.u
    jg = s.rho_g * (1.0 - s.phi) * w1
    jp = s.rho_p * s.phi * w1
    mom = (jg + jp) * w1 + s.p
    ene = jg * (g / (g - 1.0) * s.p / s.rho_g + 0.5 * w1 * w1) + jp * (s.p / s.rho_p + 0.5 * w1 * w1)
    area = d if dim == 2 else pi * d * d / 4.0
    vol = pi * d * d / 4.0 if dim == 2 else pi * d ** 3 / 6.0

    def gas(wp):
        """gas speed (subsonic root), pressure, density and phi at particle speed wp"""
        phi = jp / (s.rho_p * wp)
        k = g / (g - 1.0) * (1.0 - phi)
        a = mom - jp * wp
        q = jp / s.rho_p
        qa, qb, qc = jg * (0.5 - k), k * a - q * jg, q * a + 0.5 * jp * wp * wp - ene
        disc = max(qb * qb - 4.0 * qa * qc, 0.0)
        roots = sorted(((-qb + sgn * sqrt(disc)) / (2.0 * qa)) for sgn in (1.0, -1.0))
        wg = roots[0] if roots[0] > 0.0 else roots[1]
        p = a - jg * wg
        return wg, p, jg / ((1.0 - phi) * wg), phi

    def rate(wp):
        wg, _, rg, phi = gas(wp)
        h = 1e-7 * w1
        dpdw = (gas(wp + h)[1] - gas(wp - h)[1]) / (2.0 * h)
        force = 0.5 * cd * rg * abs(wg - wp) * (wg - wp) * area
        return (phi / vol) * force / (jp + phi * dpdw)

    # the front: the gas between the particles jumps as a gas (its Rankine-Hugoniot relations at
    # Mach w1/c); the pressure-gradient force of that jump gives each particle it runs over the
    # kick J_p dw_p = -phi dp, dw_p = -(p_f - p) / (rho_p w1), which keeps the total momentum
    m2 = (w1 / s.c_frozen) ** 2
    p_jump = s.p * (2.0 * g * m2 - (g - 1.0)) / (g + 1.0)
    wp = w1 - (p_jump - s.p) / (s.rho_p * w1) if s.phi > 0.0 else w1
    wg0, p0, rg0, _ = gas(wp)
    eq = shock_from_speed(s, U, gamma_e=gamma_e)
    w_eq = U - eq["u"]
    x = 0.0
    out = dict(x=[], u_g=[], u_p=[], p=[], rho_g=[], phi=[])

    def record(xx, wpp):
        wg, p, rg, phi = gas(wpp)
        for key, val in zip(out, (xx, U - wg, U - wpp, p, rg, phi)):
            out[key].append(val)
        return wg

    dw0 = w1 - wg0
    wg = record(x, wp)
    for _ in range(n_max):
        rel = wp - wg
        if rel <= rel_tol * dw0:
            break
        dx = 0.02 * rel / abs(rate(wp))
        k1 = rate(wp)
        k2 = rate(wp + 0.5 * dx * k1)
        k3 = rate(wp + 0.5 * dx * k2)
        k4 = rate(wp + dx * k3)
        wp = wp + dx * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0
        x += dx
        wg = record(x, wp)
    out["frozen"] = dict(u_g=U - wg0, u_p=out["u_p"][0],
                         p=p0, rho_g=rg0, mach=w1 / s.c_frozen)
    out["equilibrium"] = dict(eq, w=w_eq)
    return out


def efold_length(x, u_rel):
    """The distance at which u_rel first falls below u_rel[0]/e (linear interpolation)."""
    target = u_rel[0] / EULER
    for k in range(1, len(x)):
        if u_rel[k] <= target:
            f = (u_rel[k - 1] - target) / (u_rel[k - 1] - u_rel[k])
            return x[k - 1] + f * (x[k] - x[k - 1])
    return float("nan")
