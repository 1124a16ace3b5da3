"""Quasi-1-D Riemann problems (Sod, Toro 123, left blast, shock collision, and the shock tube of
LAMMPS's examples/PACKAGES/sph/shock_tube) as 2-D (or 3-D) strips: periodic in y (and z), free
ends in x placed far enough out that the rarefactions they launch cannot reach the measuring
window by the final time.  Same lattice spacing on both sides; the density jump is carried by
the particle masses (as in the LAMMPS example)."""
from dataclasses import dataclass

import numpy as np

from csph_vd3.cases.measure import Measurement, final_time, l1, loop_stats, read_dump, run_input
from csph_vd3.cases.methods import Material, method as get_method
from csph_vd3.exact.riemann import TORO_TESTS, State, sample, wave_speeds


@dataclass(frozen=True)
class RiemannSpec:
    left: State
    right: State
    t_end: float
    x0: float = 0.5
    window: tuple = (0.0, 1.0)   # where the L1 errors are measured
    domain: tuple | None = None  # fixed (xlo, xhi); None = window padded automatically
    gamma: float = 1.4
    length: float = 1.0          # resolution = particles per `length`
    stagger: bool = False        # row k shifted by k dx / STRIP_ROWS in x (see STAGGER below)


RIEMANN = {
    "sod": RiemannSpec(*TORO_TESTS["sod"][:2], 0.2),
    "123": RiemannSpec(*TORO_TESTS["123"], stagger=True),
    "blast_left": RiemannSpec(*TORO_TESTS["blast_left"]),
    "collision": RiemannSpec(*TORO_TESTS["collision"]),
    # examples/PACKAGES/sph/shock_tube/shock2d.lmp: x in [-100, 150], lattice 1, t = 20,
    # (rho, p) = (1, 1) | (0.25, 0.25) (its comment "p = 0.25" holds since esph is per particle),
    # exact_solution.dat spans [-50, 50].  resolution = particles per unit length (example: 1).
    "lammps_tube": RiemannSpec(State(1.0, 0.0, 1.0), State(0.25, 0.0, 0.25), 20.0, x0=0.5,
                               window=(-50.0, 50.0), domain=(-100.0, 150.0)),
}

# Kernel support for the strips, all methods: a 1-D expansion stretches the x-spacing (Sod: 2.35x
# in the left star region) while the y-spacing stays, so a support of 3-4 initial spacings
# covers fewer than 2 stretched spacings there and the error stops falling with resolution
# (measured, Sod L1(rho) at 200/400 per unit: LAMMPS SPH support 4: 0.0134/0.0129, support 6:
# 0.0087/0.0048; CSPH o1 support 3.2: 0.034/0.034, support 6: 0.0166/0.0105).
SUPPORT = 6.0
STRIP_ROWS = 4  # rows across the periodic width: the state is uniform in y, so more rows only
                # multiply the particle count (ghost images supply the neighbours)
# STAGGER (123): with aligned rows a 1-D expansion keeps STRIP_ROWS particles (and their periodic
# images) at every x, and the kernel sum over such a column, sum_k m W(k dx) = 0.248 rho0 for the
# Wendland C2 at support 6, is a floor for any density that stretches beyond the support in x:
# in the 123 centre (exact rho down to 0.02) CSPH held 0.25 and L1(rho) stalled (0.0457 /
# 0.0367 / 0.0352 at 100 / 200 / 400 per unit, o2 hllc vanleer; LAMMPS SPH, whose rows drift
# apart by themselves, 0.0119 at 400).  Shifting row k by k dx/4 interleaves the rows into one
# chain of spacing dx/4 along x: o2 hllc vanleer 0.0532 / 0.024 / 0.0152 / 0.0107 at 50 / 100 /
# 200 / 400, LAMMPS SPH 0.066 / 0.0263 / 0.0143 / 0.0092 (Sod is unaffected: 0.0126 vs 0.0122).


def _sound(s: State, g):
    return np.sqrt(g * s.p / s.rho)


def max_signal_speed(spec: RiemannSpec):
    """max(|u| + c) over the exact solution at t = 0 and t_end (for the fixed-step methods)."""
    x = np.linspace(*spec.window, 4001)
    rho, u, p = sample(x, spec.t_end, spec.left, spec.right, spec.x0, spec.gamma)
    c = np.sqrt(spec.gamma * p / rho)
    v0 = max(abs(s.u) + _sound(s, spec.gamma) for s in (spec.left, spec.right))
    return max(float(np.max(np.abs(u) + c)), v0)


def geometry(spec: RiemannSpec, resolution: int, support: float):
    """(xlo, xhi, dx): particles at x0 + (k + 1/2) dx, domain padded beyond the window by the
    distance the end rarefactions travel plus 3 supports."""
    dx = spec.length / resolution
    if spec.domain:
        xlo, xhi = spec.domain
    else:
        g, t = spec.gamma, spec.t_end
        margin = 3.0 * support * dx + 0.05 * (spec.window[1] - spec.window[0])
        pad_l = max(0.0, (spec.left.u + _sound(spec.left, g)) * t) + margin
        pad_r = max(0.0, (_sound(spec.right, g) - spec.right.u) * t) + margin
        # material that flows into the window during the run must exist at the start
        pad_l = max(pad_l, spec.left.u * t + margin)
        pad_r = max(pad_r, -spec.right.u * t + margin)
        xlo, xhi = spec.window[0] - pad_l, spec.window[1] + pad_r
    nl = int(np.ceil((spec.x0 - xlo) / dx))
    nr = int(np.ceil((xhi - spec.x0) / dx))
    return spec.x0 - nl * dx, spec.x0 + nr * dx, dx


def input_text(spec: RiemannSpec, meth, resolution: int, support=None, dim=2):
    support = support or SUPPORT
    xlo, xhi, dx = geometry(spec, resolution, support)
    w = STRIP_ROWS * dx
    g = spec.gamma
    mats = {1: Material(spec.left.rho * dx ** dim, g), 2: Material(spec.right.rho * dx ** dim, g)}
    zlo, zhi = (-0.5 * dx, 0.5 * dx) if dim == 2 else (0.0, w)
    # lattice points sit at (i + origin) dx from 0: put them at x0 + (k + 1/2) dx
    ox = (spec.x0 / dx + 0.5) % 1.0
    ox = 0.0 if min(ox, 1.0 - ox) < 1e-9 else ox
    origin = f"{float(ox)!r} 0.5 0.0" if dim == 2 else f"{float(ox)!r} 0.5 0.5"
    lat = "sq" if dim == 2 else "sc"
    out = [meth.preamble(dim),
           "boundary s p p\n",
           f"region box block {float(xlo)!r} {float(xhi)!r} 0.0 {float(w)!r} {float(zlo)!r} {float(zhi)!r} units box\n",
           "create_box 2 box\n",
           # lj units: the lattice scale is a number density, spacing = scale^(-1/dim)
           f"lattice {lat} {float(dx ** (-dim))!r} origin {origin}\n",
           "create_atoms 1 box\n",
           (f"variable shx atom (floor(y/{float(dx)!r})%{STRIP_ROWS})*{float(dx / STRIP_ROWS)!r}\n"
            "displace_atoms all move v_shx 0.0 0.0 units box\n" if spec.stagger else ""),
           f"region right block {float(spec.x0)!r} EDGE EDGE EDGE EDGE EDGE units box\n",
           "set region right type 2\n",
           meth.materials(mats)]
    for t, s in ((1, spec.left), (2, spec.right)):
        e = s.p / ((g - 1.0) * s.rho)
        out.append(meth.set_state(f"type {t}", s.rho, e, mats[t].mass))
        if s.u != 0.0:
            out.append(f"set type {t} vx {float(s.u)!r}\n")
    out.append(meth.physics(dx, support, dim))
    out.append("fix quasi1d all setforce NULL 0.0 0.0\n")
    dt = meth.cfl * dx / max_signal_speed(spec) if not meth.adaptive else \
        0.1 * dx / max_signal_speed(spec)
    out.append(meth.run(spec.t_end, dt))
    out.append(meth.dump())
    return "".join(out), mats


def run(case: str, method="lammps-sph", resolution=100, support=None, dim=2, nprocs=1,
        cwd=None, keep_log=False) -> Measurement:
    """Run Riemann case `case` (key of RIEMANN) with `method` at `resolution` particles per
    unit length; return the Measurement (L1 of rho, u, p over the window, loop wall time...)."""
    spec = RIEMANN[case]
    meth = get_method(method) if isinstance(method, str) else method
    support = support or SUPPORT
    text, mats = input_text(spec, meth, resolution, support, dim)
    res, folder, pwall = run_input(text, nprocs=nprocs, cwd=cwd)
    wall, steps, natoms, np_, mem = loop_stats(res.stdout)
    st = meth.state(read_dump(folder / "final.dump"), mats)
    t_final = final_time(res.stdout, spec.t_end)
    order = np.argsort(st["x"], kind="stable")
    x, rho, u, p = (st[k][order] for k in ("x", "rho", "vx", "p"))
    vol = st["m"][order] / rho
    rex, uex, pex = sample(x, t_final, spec.left, spec.right, spec.x0, spec.gamma)
    win = (x >= spec.window[0]) & (x <= spec.window[1])
    errs = {k: l1(f[win], fe[win], vol[win]) for k, f, fe in
            (("rho", rho, rex), ("u", u, uex), ("p", p, pex))}
    prof = {"x": x, "rho": rho, "u": u, "p": p, "rho_ex": rex, "u_ex": uex, "p_ex": pex}
    return Measurement(case, meth.name, resolution, natoms, steps, wall, errs, t_final,
                       nprocs=np_, process_wall=pwall, memory_mb=mem, profile=prof,
                       log=res.stdout if keep_log else "")


def exact_profile(case: str, x, t=None):
    spec = RIEMANN[case]
    return sample(np.asarray(x), spec.t_end if t is None else t, spec.left, spec.right,
                  spec.x0, spec.gamma)


__all__ = ["RIEMANN", "RiemannSpec", "run", "input_text", "exact_profile", "wave_speeds"]
