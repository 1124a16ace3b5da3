"""The particle methods a verification case can be run with, each rendering the method-specific
parts of a LAMMPS input: atom style, materials and states, pair/fix lines, run control, the final
dump, and the translation of the dump back to (x, v, rho, p, e).

Names:  "lammps-sph"                       LAMMPS's SPH package (pair sph/rhosum + sph/idealgas,
                                           fix sph; gamma = 1.4 is hard-coded there)
        "csph-default"                     our CSPH at the package default (pair_style csph alone)
        "csph-default-o1"                  the default at order 1 (pair_style csph order 1)
        "csph-o<1|2>-<solver>[-<limiter>][-cont|-hadapt]"  our CSPH (fix csph, pair csph), e.g.
                                           csph-o1-acoustic, csph-o2-hllc-vanleer: summation
                                           density; -cont: continuity density; -riemann:
                                           continuity with the Riemann u* (`density riemann`
                                           of plugins after 23:15 UTC); -hadapt:
                                           continuity + per-particle h = 1.6 (m/rho)^(1/d), at
                                           most 3 spacings
The smoothing scale is given the same way for all methods: `support` = kernel support radius
(interaction cut-off) in initial particle spacings, so equal `support` means equal neighbours.
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class Material:
    """A particle type: mass per particle and its equation of state."""
    mass: float
    gamma: float = 1.4
    eos: str | None = None  # CSPH EOS line arguments instead of ideal gas (e.g. "mie/gruneisen file Sn")


class Method:
    name = "?"
    atom_style = "atomic"
    adaptive = False
    support = 4.0  # default kernel support radius in spacings

    def preamble(self, dim, units="lj"):
        return f"units {units}\ndimension {dim}\natom_style {self.atom_style}\n"

    def materials(self, mats: dict) -> str:
        raise NotImplementedError

    def set_state(self, select: str, rho: float, e: float, mass: float) -> str:
        """Lines setting density rho and specific internal energy e on `select` (e.g. 'type 1',
        'region hot')."""
        raise NotImplementedError

    def physics(self, dx: float, support: float, dim: int, walls=()) -> str:
        """Pair/neighbour lines; walls: rigid mirror planes ((face, coord), e.g. ("xlo", 0.0))."""
        raise NotImplementedError

    def run(self, t_end: float, dt: float) -> str:
        raise NotImplementedError

    def dump(self) -> str:
        raise NotImplementedError

    def state(self, d: dict, mats: dict) -> dict:
        raise NotImplementedError


class LammpsSPH(Method):
    """LAMMPS SPH: Lucy kernel with cut-off `support`*dx, summation density every step,
    Monaghan artificial viscosity alpha (0.75 as in examples/PACKAGES/sph/shock_tube),
    fixed time step dt = cfl * dx / max(|u| + c) with cfl 0.3 (the example runs at 0.06;
    on Sod, 123 and the collision the L1 errors at 0.1, 0.2, 0.3 and 0.4 agree to a few %, so
    0.3 is not a handicap in the work-precision comparison)."""
    name = "lammps-sph"
    atom_style = "sph"
    cfl = 0.3
    support = 4.0  # as in examples/PACKAGES/sph/shock_tube

    def __init__(self, alpha=0.75):
        self.alpha = alpha

    def materials(self, mats):
        for m in mats.values():
            if abs(m.gamma - 1.4) > 1e-12 or m.eos:
                raise ValueError("LAMMPS pair sph/idealgas has gamma = 1.4 hard-coded")
        return "".join(f"mass {t} {float(m.mass)!r}\n" for t, m in mats.items())

    def set_state(self, select, rho, e, mass):
        # LAMMPS SPH stores the internal energy per particle (esph = m e)
        return f"set {select} sph/rho {float(rho)!r}\nset {select} sph/e {float(mass * e)!r}\n"

    def physics(self, dx, support, dim, walls=()):
        if walls:
            raise ValueError("LAMMPS SPH has no mirror walls (pair sph/idealgas)")
        H = support * dx
        return (f"pair_style hybrid/overlay sph/rhosum 1 sph/idealgas\n"
                f"pair_coeff * * sph/rhosum {float(H)!r}\n"
                f"pair_coeff * * sph/idealgas {float(self.alpha)!r} {float(H)!r}\n"
                "compute rho all sph/rho/atom\ncompute e all sph/e/atom\n"
                f"neighbor {float(0.25 * H)!r} bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix integrate all sph\n")

    def run(self, t_end, dt):
        n = max(1, int(np.ceil(t_end / dt)))
        return (f"timestep {float(t_end / n)!r}\nthermo {max(1, n // 10)}\n"
                f"thermo_style custom step time cpu\nrun {n}\n"
                "print \"CASE_FINAL_TIME $(time:%.17g)\"\n")

    def dump(self):
        return "write_dump all custom final.dump id type mass x y z vx vy vz c_rho c_e modify sort id format float %.15g\n"

    def state(self, d, mats):
        m = d["mass"]
        e = d["c_e"] / m
        return {"x": d["x"], "y": d["y"], "z": d["z"], "vx": d["vx"], "vy": d["vy"],
                "vz": d["vz"], "rho": d["c_rho"], "e": e, "p": 0.4 * d["c_rho"] * e, "m": m}


def _walls(walls):
    """The pair_style csph wall keywords of (face, coord) pairs."""
    return "".join(f" wall {face} {float(coord)!r}" for face, coord in walls)


class CSPH(Method):
    """Our CSPH (syntax: doc/pair_csph.rst, doc/fix_csph.rst).  Adaptive step (fix csph cfl), run
    stopped by fix halt once the simulated time reaches t_end."""
    atom_style = "atomic"
    adaptive = True
    support = 3.2  # h = 1.6 dx (support 2h), as doc/pair_csph.rst recommends (1.2 dx is too few)

    def __init__(self, order=1, solver="acoustic", limiter=None, kernel="wendland/c2",
                 kernel_radius=2.0, cfl=0.3, density="summation", hadapt=None, hmax=3.0):
        self.order, self.solver, self.limiter = order, solver, limiter
        self.kernel, self.kernel_radius, self.cfl, self.density = kernel, kernel_radius, cfl, density
        # per-particle h_i = hadapt (m_i/rho_i)^(1/d), capped at hmax spacings (pair_coeff)
        self.hadapt, self.hmax = hadapt, hmax
        if hadapt:
            density = self.density = "continuity"  # per-particle h needs the continuity density
        self.name = f"csph-o{order}-{solver}" + (f"-{limiter}" if limiter else "") + \
            ("-hadapt" if hadapt else "-cont" if density == "continuity" else
             "-riemann" if density == "riemann" else "")

    def materials(self, mats):
        out = "".join(f"mass {t} {float(m.mass)!r}\n" for t, m in mats.items())
        out += f"fix hub all csph cfl {float(self.cfl)!r} density {self.density}\n"
        for t, m in mats.items():
            model = m.eos or f"ideal/gas {float(m.gamma)!r}"
            if self.solver == "impedance" and not m.eos:
                # strong-shock limit of the ideal-gas Hugoniot: Us = c + (gamma+1)/2 up
                model += f" s {float(0.5 * (m.gamma + 1.0))!r}"
            out += f"fix eos{t} all csph/eos {t} {model}\n"
        return out

    def set_state(self, select, rho, e, mass):
        return f"set {select} d_csph_rho {float(rho)!r}\nset {select} d_csph_e {float(e)!r}\n"

    def physics(self, dx, support, dim, walls=()):
        h = support * dx / self.kernel_radius
        order = f"order {self.order}" + (f" limiter {self.limiter}" if self.limiter else "")
        if self.order == 2:
            # the named variants were measured without the kernel correction (the package's
            # default at order 2; csph-default runs it)
            order += " correction none"
        hopt = " h fixed"
        if self.hadapt:
            # h_i = hadapt (m_i/rho_i)^(1/d) up to the pair_coeff h = hmax spacings, with no lower
            # bound (hmin 0.001), and the run's kernel for the number density (ndensity kernel:
            # with h capped at the pair_coeff value every particle would count as compressed):
            # the rule these named methods were measured with
            hopt, h = f" h adaptive {float(self.hadapt)!r} hmin 0.001 hmax 1 ndensity kernel", self.hmax * dx
        return (f"pair_style csph kernel {self.kernel} solver {self.solver} {order}{hopt}"
                f"{_walls(walls)}\n"
                f"pair_coeff * * {float(h)!r}\n"
                f"neighbor {float(0.25 * support * dx)!r} bin\nneigh_modify every 1 delay 0 check yes\n")

    def run(self, t_end, dt):
        # dt: the fixed-step estimate; the run may take up to ~cfl/0.1 times fewer steps
        nmax = int(50 * np.ceil(t_end / dt)) + 1000
        return (f"timestep {float(dt)!r}\nvariable tnow equal time\n"
                f"fix stop all halt 1 v_tnow >= {float(t_end)!r} error continue\n"
                f"thermo {max(1, nmax // 500)}\nthermo_style custom step time dt cpu\n"
                f"run {nmax}\nprint \"CASE_FINAL_TIME $(time:%.17g)\"\n")

    def dump(self):
        return ("write_dump all custom final.dump id type mass x y z vx vy vz "
                "d_csph_rho d_csph_e d_csph_p modify sort id format float %.15g\n")

    def state(self, d, mats):
        return {"x": d["x"], "y": d["y"], "z": d["z"], "vx": d["vx"], "vy": d["vy"],
                "vz": d["vz"], "rho": d["d_csph_rho"], "e": d["d_csph_e"], "p": d["d_csph_p"],
                "m": d["mass"]}


class CSPHDefault(CSPH):
    """CSPH at the package's default setting: `pair_style csph` with no keywords (HLLC, order 2,
    van Leer, h adaptive 1.6 within [1, 2] x the pair_coeff h), pair_coeff h = 1.6 spacings
    (support 3.2 at rest), fix csph density continuity (its default)."""
    support = 3.2

    def __init__(self):
        super().__init__(order=2, solver="hllc", limiter="vanleer", density="continuity")
        self.name = "csph-default"

    def physics(self, dx, support, dim, walls=()):
        # the pair_coeff h is the smoothing length at rest; the cases' `support` (the LAMMPS
        # SPH cut-off they share) does not set it: the default setting has its own h
        h = 1.6 * dx
        return (f"pair_style csph{_walls(walls)}\npair_coeff * * {float(h)!r}\n"
                f"neighbor {float(0.5 * dx)!r} bin\nneigh_modify every 1 delay 0 check yes\n")


class CSPHDefaultVariant(CSPHDefault):
    """The default setting with extra `pair_style csph` keywords (walls kept), for the
    diagnostics that vary one setting of the default; name csph-default[keywords] unless given."""

    def __init__(self, keywords, name=None):
        super().__init__()
        self.keywords = keywords
        self.name = name or f"csph-default[{keywords}]"

    def physics(self, dx, support, dim, walls=()):
        return super().physics(dx, support, dim, walls).replace(
            "pair_style csph", f"pair_style csph {self.keywords}", 1)


class CSPHDefaultOrder1(CSPHDefaultVariant):
    """The default setting at order 1 (`pair_style csph order 1`), the order of the walls'
    mirror images: a case with walls is then its mirrored scene (sedov_3d_octant = sedov_3d)."""

    def __init__(self):
        super().__init__("order 1", "csph-default-o1")
        self.order = 1


def method(name: str) -> Method:
    """Method object from its name (see module doc)."""
    if name == "lammps-sph":
        return LammpsSPH()
    if name == "csph-default":
        return CSPHDefault()
    if name == "csph-default-o1":
        return CSPHDefaultOrder1()
    parts = name.split("-")
    hadapt, density = None, "summation"
    if parts[-1] == "hadapt":  # per-particle smoothing length, h_i = 1.6 (m_i/rho_i)^(1/d)
        parts, hadapt, density = parts[:-1], 1.6, "continuity"
    elif parts[-1] == "cont":  # CSPH continuity-equation density instead of the kernel sum
        parts, density = parts[:-1], "continuity"
    elif parts[-1] == "riemann":  # continuity rate with the Riemann u* (fix csph density riemann)
        parts, density = parts[:-1], "riemann"
    if parts[0] == "csph" and len(parts) in (3, 4) and parts[1] in ("o1", "o2"):
        return CSPH(order=int(parts[1][1]), solver=parts[2], density=density,
                    limiter=parts[3] if len(parts) == 4 else None, hadapt=hadapt)
    raise ValueError(f"unknown method {name!r}")
