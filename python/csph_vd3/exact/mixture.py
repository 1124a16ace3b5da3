"""Shock Hugoniot of a mixture of materials and the impedance match of a planar shock into and out
of a mixture layer, for materials of the plugin's Mie-Grueneisen model (linear Us = c0 + s up).

Mixture Hugoniot (additive volumes at equal pressure): at a pressure P every component is on
its own principal Hugoniot, and the mixture's specific volume is the mass-weighted sum,
v(P) = sum_i Y_i v_i(P), Y_i = phi_i rho0_i / rho0 (phi_i volume fractions, rho0 = sum phi_i
rho0_i). The jump conditions of the mixture as one material then give up = sqrt(P (v0 - v)) and
Us = v0 sqrt(P / (v0 - v)). It ignores the thermal and velocity non-equilibrium of the components
and the porosity of the layer (there is none: the voids of the packing are filled by the medium).
In the weak-shock limit Us tends to Wood's sound speed, 1/(rho0 c^2) = sum_i phi_i/(rho0_i c0_i^2).

Impedance match (1-D, no reverberation): a shock (P1, u1) in the medium meets a layer of the
mixture at rest: a shock (P2, u2) goes into the mixture (on its Hugoniot) and a shock goes back
into the shocked medium (its exact Rankine-Hugoniot curve from state 1 with the Mie-Grueneisen
EOS). At the exit face the shocked mixture releases into the medium at rest; its release
isentrope is approximated by the mirror image of its Hugoniot about u2, u = 2 u2 - up_mix(P),
and the transmitted shock (P3, u3) lies on the medium's principal Hugoniot.
"""
import math
from dataclasses import dataclass


def _bisect(f, lo, hi, tol=1e-12, it=200):
    """Root of f in [lo, hi] (f(lo), f(hi) of opposite signs), to a relative tolerance."""
    flo = f(lo)
    if flo == 0.0:
        return lo
    if flo * f(hi) > 0.0:
        raise ValueError("root not bracketed")
    for _ in range(it):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if fm == 0.0 or (hi - lo) <= tol * max(abs(mid), 1e-300):
            return mid
        if (fm > 0.0) == (flo > 0.0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class MieGruneisen:
    """The plugin's mie/gruneisen model with a linear Us-up Hugoniot (fix csph/eos)."""
    rho0: float
    c0: float
    s: float
    g0: float

    def pressure(self, rho, e):
        eta = 1.0 - self.rho0 / rho
        k = self.rho0 * self.c0 ** 2
        ph = k * eta / (1.0 - self.s * eta) ** 2 if eta > 0.0 else k * eta
        return ph + self.g0 * self.rho0 * (e - 0.5 * ph * eta / self.rho0)

    # principal Hugoniot from (rho0, e = 0, P = 0)
    def hugoniot_p(self, up):
        return self.rho0 * (self.c0 + self.s * up) * up

    def hugoniot_up(self, p):
        """Particle velocity on the principal Hugoniot at pressure p >= 0."""
        s, r, c = self.s, self.rho0, self.c0
        if s == 0.0:
            return p / (r * c)
        return (-c + math.sqrt(c * c + 4.0 * s * p / r)) / (2.0 * s)

    def hugoniot_v(self, p):
        """Specific volume on the principal Hugoniot at pressure p >= 0."""
        up = self.hugoniot_up(p)
        return (1.0 - up / (self.c0 + self.s * up)) / self.rho0

    def shocked(self, up):
        """(rho, e, P) behind a shock of particle velocity up into the material at rest."""
        us = self.c0 + self.s * up
        return self.rho0 * us / (us - up), 0.5 * up * up, self.rho0 * us * up

    def second_shock_v(self, state, p2):
        """Specific volume after a second shock from state (rho1, e1, P1) to the pressure p2 > P1
        (Rankine-Hugoniot with this EOS: e2 = e1 + (P1 + P2)(v1 - v2)/2)."""
        rho1, e1, p1 = state
        v1 = 1.0 / rho1
        if p2 <= p1:
            return v1

        def f(v2):
            return self.pressure(1.0 / v2, e1 + 0.5 * (p1 + p2) * (v1 - v2)) - p2

        vmin = (1.0 - 1.0 / self.s) / self.rho0 * (1.0 + 1e-9) if self.s > 1.0 else 1e-6 * v1
        return _bisect(f, vmin, v1)


@dataclass(frozen=True)
class Mixture:
    """Components (MieGruneisen) at volume fractions phi (summing to 1)."""
    components: tuple
    phi: tuple

    def __post_init__(self):
        if len(self.components) != len(self.phi) or abs(sum(self.phi) - 1.0) > 1e-9:
            raise ValueError("one volume fraction per component, summing to 1")

    @property
    def rho0(self):
        return sum(f * m.rho0 for m, f in zip(self.components, self.phi))

    @property
    def mass_fractions(self):
        r = self.rho0
        return tuple(f * m.rho0 / r for m, f in zip(self.components, self.phi))

    def wood_speed(self):
        """Wood's sound speed of the mixture (the weak-shock limit of its Us)."""
        compress = sum(f / (m.rho0 * m.c0 ** 2) for m, f in zip(self.components, self.phi))
        return 1.0 / math.sqrt(self.rho0 * compress)

    def hugoniot_v(self, p):
        return sum(y * m.hugoniot_v(p) for m, y in zip(self.components, self.mass_fractions))

    def hugoniot_up(self, p):
        return math.sqrt(max(p * (1.0 / self.rho0 - self.hugoniot_v(p)), 0.0))

    def hugoniot_us(self, p):
        v0 = 1.0 / self.rho0
        if p <= 0.0:
            return self.wood_speed()
        return v0 * math.sqrt(p / (v0 - self.hugoniot_v(p)))


def layer_match(medium, mixture, u0):
    """The 1-D estimate of a shock of particle velocity u0 in `medium` (MieGruneisen) crossing a
    layer of `mixture`: dict of the incident (P1, Us1), the shock in the layer (P2, u2, Us2, rho2)
    and the transmitted shock into the medium behind it (P3, u3, Us3)."""
    st1 = medium.shocked(u0)
    p1 = st1[2]
    v1 = 1.0 / st1[0]

    def u_back(p2):       # particle velocity after the shock reflected into the shocked medium
        return u0 - math.sqrt(max((p2 - p1) * (v1 - medium.second_shock_v(st1, p2)), 0.0))

    # the mixture is stiffer (p2 > p1) or softer (p2 < p1: a release back into the medium,
    # approximated by the mirror of the medium's Hugoniot about u0)
    if mixture.hugoniot_up(p1) < u0:
        p2 = _bisect(lambda p: mixture.hugoniot_up(p) - u_back(p), p1, 100.0 * p1)
    else:
        p2 = _bisect(lambda p: mixture.hugoniot_up(p) - (2.0 * u0 - medium.hugoniot_up(p)), 0.0, p1)
    u2 = mixture.hugoniot_up(p2)
    # exit face: the mixture (p2, u2) releases into the medium at rest (or is recompressed, if the
    # medium is the stiffer) along the mirror of its Hugoniot about u2
    p3 = _bisect(lambda p: medium.hugoniot_up(p) - (2.0 * u2 - mixture.hugoniot_up(p)), 0.0, 4.0 * p2)
    u3 = medium.hugoniot_up(p3)
    return {"P1": p1, "u1": u0, "Us1": medium.c0 + medium.s * u0,
            "P2": p2, "u2": u2, "Us2": mixture.hugoniot_us(p2), "rho2": 1.0 / mixture.hugoniot_v(p2),
            "P3": p3, "u3": u3, "Us3": medium.c0 + medium.s * u3, "rho_mix": mixture.rho0}
