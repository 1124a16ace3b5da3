"""A smooth flow with an exact solution, for the order of accuracy that shocks hide: a
right-running isentropic simple wave of an ideal gas (gamma = 1.4) in a periodic 2-D strip of
`rows` rows (default 10), run to about half the time at which it would steepen into a shock.

Initial state on x in [0, 1) (periodic), uniform entropy p = rho^gamma (rho0 = p0 = 1):

    rho(x, 0) = 1 + a sin(2 pi x),   c = sqrt(gamma p / rho),   u = 2 (c - c0) / (gamma - 1)

(the Riemann invariant u - 2c/(gamma - 1) is the same everywhere, so only the C+ family
carries information). The solution keeps every value on its characteristic: a state f0(xi)
sits at x = xi + (u0(xi) + c0(xi)) t until the characteristics cross, at
t_s = 1 / max(-d(u + c)/dxi) = 1 / ((gamma + 1)/2 c0 2 pi a) (1.12 for a = 0.1); the run ends at
t = 0.5.  The particles have equal masses (square or hexagonal rows, positions()); their x positions put
the lattice's rows at the density: the mass coordinate of x, x - a (cos 2 pi x - 1) / (2 pi), is uniform. Both methods
read the same particles (a data file written here) and states, and are measured the same way
as the strips (cases/strips.py): L1(rho) volume-weighted and particle-weighted over the whole
period, L1(u), L1(p); LAMMPS SPH at its shock-tube smoothing (cut-off 4 dx, alpha 0.75).

    from csph_vd3.cases import smooth
    m = smooth.run("csph", 200)                    # Measurement; m.l1 has rho, rho_part, u, p
    m = smooth.run("lammps-sph", 200)
    m = smooth.run("csph", 200, drift=3.0)          # the same wave in a moving frame
"""
import tempfile
from pathlib import Path

import numpy as np

from csph_vd3.cases.measure import Measurement, final_time, loop_stats, run_input
from csph_vd3.cases.methods import LammpsSPH
from csph_vd3.cases.strips import (LAMMPS_SUPPORT, ROWS, csph_lines, csph_run_lines,
                                   final_state, l1_errors)

GAMMA = 1.4
AMPLITUDE = 0.1
T_END = 0.5


def _sound(rho):
    return np.sqrt(GAMMA * rho ** (GAMMA - 1.0))


def initial(x, a=AMPLITUDE):
    """(rho, u, p) of the wave at t = 0."""
    rho = 1.0 + a * np.sin(2.0 * np.pi * x)
    c, c0 = _sound(rho), _sound(1.0)
    return rho, 2.0 * (c - c0) / (GAMMA - 1.0), rho ** GAMMA


def exact(x, t, a=AMPLITUDE):
    """(rho, u, p) at positions x (any real numbers: the period is 1) and time t < t_s: the
    foot xi of the C+ characteristic through (x, t), xi + s(xi) t = x, by Newton's method
    (monotonic in xi before the characteristics cross)."""
    c0 = _sound(1.0)

    def speed(xi):
        rho, u, _ = initial(xi, a)
        return u + _sound(rho)

    def dspeed(xi):
        rho = 1.0 + a * np.sin(2.0 * np.pi * xi)
        return 0.5 * (GAMMA + 1.0) * c0 * rho ** (0.5 * (GAMMA - 3.0)) * a * 2.0 * np.pi * \
            np.cos(2.0 * np.pi * xi)

    xi = np.asarray(x, float) - c0 * t
    for _ in range(60):
        g = xi + speed(xi) * t - x
        xi = xi - g / (1.0 + dspeed(xi) * t)
        if np.max(np.abs(g)) < 1e-14:
            break
    return initial(xi, a)


def shock_time(a=AMPLITUDE):
    return 1.0 / (0.5 * (GAMMA + 1.0) * _sound(1.0) * 2.0 * np.pi * a)


def positions(resolution, rows=ROWS, a=AMPLITUDE, lattice="sq"):
    """Equal-mass particles of area 1/resolution^2 each, placed so that their mass coordinate
    is uniform along x; returns (x, y, dy), dy the row spacing. lattice 'sq': `resolution`
    columns, rows dy = 1/resolution apart. 'hex': the rows of a hexagonal lattice, n columns
    with n the integer nearest resolution (sqrt(3)/2)^(1/2) (spacing 1/n along x, exactly
    periodic), rows n / resolution^2 apart (sqrt(3)/2 of the column spacing to within 1/n),
    every second row shifted by half a column; `rows` must be even."""
    if lattice == "sq":
        n, dy, shift = resolution, 1.0 / resolution, 0.0
    elif lattice == "hex":
        if rows % 2:
            raise ValueError(f"rows {rows}: a periodic hexagonal strip needs an even number")
        n = int(round(resolution * np.sqrt(0.5 * np.sqrt(3.0))))
        dy, shift = n / resolution ** 2, 0.5
    else:
        raise ValueError(f"lattice {lattice!r}: sq or hex")
    X, Y = [], []
    for k in range(rows):
        xi = (np.arange(n) + 0.5 + (shift if k % 2 else 0.0)) / n
        x = xi.copy()
        for _ in range(100):    # x - a (cos 2 pi x - 1)/(2 pi) = xi, a contraction for a < 1
            x = xi + a * (np.cos(2.0 * np.pi * x) - 1.0) / (2.0 * np.pi)
        X.append(np.mod(x, 1.0))
        Y.append(np.full(n, (k + 0.5) * dy))
    return np.concatenate(X), np.concatenate(Y), dy


def write_data(path, resolution, rows, lam, lattice="sq"):
    x, y, dy = positions(resolution, rows, lattice=lattice)
    dz = 1.0 / resolution
    lines = ["simple wave (csph_vd3.cases.smooth)", "", f"{len(x)} atoms", "1 atom types", "",
             "0.0 1.0 xlo xhi", f"0.0 {float(rows * dy)!r} ylo yhi",
             f"{float(-0.5 * dz)!r} {float(0.5 * dz)!r} zlo zhi", "",
             f"Atoms # {'sph' if lam else 'atomic'}", ""]
    for k, (xk, yk) in enumerate(zip(x.tolist(), y.tolist())):
        if lam:    # id type rho esph cv x y z (the states are set afterwards)
            lines.append(f"{k + 1} 1 1.0 0.0 1.0 {xk!r} {yk!r} 0.0")
        else:
            lines.append(f"{k + 1} 1 {xk!r} {yk!r} 0.0")
    Path(path).write_text("\n".join(lines) + "\n")


def input_text(method, resolution, rows=ROWS, drift=0.0, options="", fix_options=""):
    """LAMMPS input of the wave for `method` ('csph' or 'lammps-sph'), reading wave.data."""
    dx = 1.0 / resolution
    mass = dx * dx    # the mean density is 1
    lam = method == "lammps-sph"
    a, g = AMPLITUDE, GAMMA
    # the states at each particle's x: rho, p = rho^gamma, e = p/((gamma-1) rho), u
    rho = f"(1.0+{a!r}*sin(2.0*PI*x))"
    c = f"sqrt({g!r}*{rho}^{g - 1.0!r})"
    c0 = float(np.sqrt(g))
    out = [f"units lj\ndimension 2\natom_style {'sph' if lam else 'atomic'}\nboundary p p p\n",
           "read_data wave.data\n", f"mass 1 {float(mass)!r}\n",
           f"variable rho atom {rho}\n",
           f"variable e atom {rho}^{g - 1.0!r}/{g - 1.0!r}\n",
           f"variable u atom 2.0*({c}-{c0!r})/{g - 1.0!r}+{float(drift)!r}\n"]
    if lam:
        meth = LammpsSPH()
        out.append(f"variable esph atom {float(mass)!r}*v_e\n"
                   "set group all sph/rho v_rho\nset group all sph/e v_esph\n")
    else:
        fixl, pairl = csph_lines(dx, options, fix_options)
        out.append(fixl)
        out.append("set group all d_csph_rho v_rho\nset group all d_csph_e v_e\n"
                   f"fix eos all csph/eos 1 ideal/gas {g!r}\n")
    out.append("velocity all set v_u 0.0 0.0 units box\n")
    out.append(meth.physics(dx, LAMMPS_SUPPORT, 2) if lam else pairl)
    out.append("fix quasi1d all setforce NULL 0.0 0.0\n")
    if lam:
        smax = 2.0 * _sound(1.0 + a) + abs(drift)
        out.append(meth.run(T_END, 0.3 * dx / smax))
        out.append(meth.dump())
    else:
        out.append(csph_run_lines(T_END))
    return "".join(out)


def run(method="csph", resolution=100, rows=ROWS, drift=0.0, options="", fix_options="",
        nprocs=1, cwd=None, lattice="sq") -> Measurement:
    """Run and measure the wave; Measurement.l1 has 'rho' (volume-weighted), 'rho_part'
    (particle-weighted), 'u', 'p' (volume-weighted). lattice: 'sq' or 'hex' (positions())."""
    folder = Path(cwd) if cwd is not None else Path(tempfile.mkdtemp(prefix="csph-wave-"))
    folder.mkdir(parents=True, exist_ok=True)
    lam = method == "lammps-sph"
    if not lam and method != "csph":
        raise ValueError(f"method {method!r}: csph or lammps-sph")
    write_data(folder / "wave.data", resolution, rows, lam, lattice)
    text = input_text(method, resolution, rows, drift, options, fix_options)
    res, folder, pwall = run_input(text, nprocs=nprocs, cwd=folder)
    wall, steps, natoms, np_, mem = loop_stats(res.stdout)
    t = final_time(res.stdout, T_END)
    x, vx, m, rho, p = final_state(folder, method)
    x = x - drift * t
    u = vx - drift
    vol = m / rho
    rex, uex, pex = exact(x, t)
    errs = l1_errors(np.ones(len(x), bool), vol, rho, u, p, rex, uex, pex)
    name = method if lam else ("csph" + (f" {options}" if options else ""))
    o = np.argsort(np.mod(x, 1.0), kind="stable")
    return Measurement("simple_wave", name, resolution, natoms, steps, wall, errs, t,
                       nprocs=np_, process_wall=pwall, memory_mb=mem,
                       extra={"rows": rows, "lattice": lattice, "drift": drift, "t_shock": shock_time(),
                              "rho_max": float(rho.max())},
                       profile={"x": np.mod(x, 1.0)[o], "rho": rho[o], "u": u[o], "p": p[o],
                                "rho_ex": rex[o]})


__all__ = ["run", "exact", "initial", "input_text", "positions", "shock_time"]
