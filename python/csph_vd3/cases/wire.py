"""The energy balance of the wire explosion (examples/csph_wire): the radial speed that the
deposited energy gives a Mie-Grueneisen wire that expands along its isentrope down to the
cavitation density of the pair fracture rule.

A wire at chi rho0 with the specific energy e0 (deposited at once, isochorically) expands; its
internal energy does the work of the expansion, de = -P dv along the isentrope (no shock, no
plastic work: the wire is molten). Where the pairs break, at rho0 / f, the fragments fly apart
and keep the energy e_s(rho0 / f) of the isentrope there, bound in them (their heat and the
stretch they relax from); the rest is the kinetic energy of the radial motion:

    u_rms = sqrt(2 (e0 - e_s(rho0 / f)))

the mass-weighted rms radial speed. Between P = 0 and rho0 / f the tension takes some of the
speed back, which the estimate includes.
"""
import math

from csph_vd3.cases.ceramics import entry


def mie_gruneisen(name="Al"):
    """(rho0, c0, s, Gamma0) of a Mie-Grueneisen entry of potentials/csph.eos"""
    w = entry("csph.eos", name)
    if w[0] != "mie/gruneisen":
        raise ValueError(f"csph.eos entry {name} is {w[0]}, not mie/gruneisen")
    return tuple(float(x) for x in w[1:5])


def pressure(rho, e, mg):
    """P(rho, e) of the Mie-Grueneisen model of fix csph/eos (s2 = 0, no tension cut-off)"""
    rho0, c0, s, g0 = mg
    eta = 1.0 - rho0 / rho
    k = rho0 * c0 * c0
    ph = k * eta / (1.0 - s * eta) ** 2 if eta > 0.0 else k * eta
    return ph + g0 * rho0 * (e - 0.5 * ph * eta / rho0)


def isentrope_energy(rho_a, e_a, rho_b, mg, steps=4000):
    """e at rho_b on the isentrope through (rho_a, e_a): de/dv = -P, fourth-order Runge-Kutta in
    the specific volume v"""
    v, e = 1.0 / rho_a, e_a
    h = (1.0 / rho_b - v) / steps
    f = lambda vv, ee: -pressure(1.0 / vv, ee, mg)
    for _ in range(steps):
        k1 = f(v, e)
        k2 = f(v + 0.5 * h, e + 0.5 * h * k1)
        k3 = f(v + 0.5 * h, e + 0.5 * h * k2)
        k4 = f(v + h, e + h * k3)
        e += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        v += h
    return e


def radial_speed_estimate(chi, e0, f, name="Al"):
    """(u_rms, e_bound, P0): the rms radial speed of the energy balance, the energy that stays
    bound at the cavitation density rho0 / f and the pressure of the start"""
    mg = mie_gruneisen(name)
    rho0 = mg[0]
    eb = isentrope_energy(chi * rho0, e0, rho0 / f, mg)
    return math.sqrt(2.0 * (e0 - eb)), eb, pressure(chi * rho0, e0, mg)
