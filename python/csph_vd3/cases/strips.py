"""Riemann problems as 2-D strips of many rows (default 10), square or hexagonal lattice, for the
accuracy work of CSPH's default setting against LAMMPS's SPH package, with both L1 definitions.

The strips of cases/riemann_problems.py have 4 staggered rows and a support of 6 spacings for every
method; these have the lattice a user would build (rows aligned, `rows` of them across the
periodic width) and each method at its own recommended smoothing:

* CSPH: the package default (pair_style csph with no keywords: HLLC, order 2, van Leer,
  h adaptive 1.6 within [1, 2] x the pair_coeff h = 1.6 dx; fix csph density continuity),
  adaptive time step (cfl 0.3);
* LAMMPS SPH: sph/rhosum + sph/idealgas with its cut-off h = 4 dx (as its shock-tube example),
  artificial viscosity alpha = 0.75, fixed dt = 0.3 dx / max(|u| + c).

Both read the same initial particles (lattice, masses, states) and are measured the same way on
x in the case's window shrunk by 5 % at each end: L1(rho) volume-weighted (sum V |rho - rho_ex|
/ sum V, V = m/rho: the integral of the error over the window divided by its length) and
particle-weighted (the mean over particles: weights the compressed regions by their particle
count). The run time is LAMMPS's loop time.

    from csph_vd3.cases import strips
    m = strips.run("blast_left", "csph", 200)             # Measurement; m.l1 has rho, rho_part
    m = strips.run("sod", "lammps-sph", 200, lattice="hex")
    m = strips.run("sod", "csph", 200, drift=3.0)          # the same problem in a moving frame
"""
from pathlib import Path

import numpy as np

from csph_vd3.cases import riemann_problems as R
from csph_vd3.cases.measure import Measurement, final_time, loop_stats, read_dump, run_input
from csph_vd3.cases.methods import LammpsSPH
from csph_vd3.exact.riemann import sample

ROWS = 10
CSPH_H = 1.6           # pair_coeff h in spacings (h at rest)
LAMMPS_SUPPORT = 4.0   # LAMMPS SPH cut-off in spacings (examples/PACKAGES/sph/shock_tube)


def csph_lines(dx, options, fix_options):
    """The hub and pair lines of CSPH at the strips' setting (pair_coeff h = CSPH_H spacings,
    adaptive step cfl 0.3) with extra pair_style and fix csph options."""
    return (f"fix hub all csph cfl 0.3 {fix_options}\n",
            f"pair_style csph {options}\npair_coeff * * {float(CSPH_H * dx)!r}\n"
            f"neighbor {float(0.5 * dx)!r} bin\nneigh_modify every 1 delay 0 check yes\n")


def csph_run_lines(t_end):
    """CSPH's run to t_end (adaptive step, stopped by fix halt) and its final dump."""
    return (f"variable tnow equal time\n"
            f"fix stop all halt 1 v_tnow >= {float(t_end)!r} error continue\n"
            "thermo 1000\nthermo_style custom step time dt cpu\nrun 10000000\n"
            "print \"CASE_FINAL_TIME $(time:%.17g)\"\n"
            "write_dump all custom final.dump id type mass x y z vx vy vz d_csph_rho "
            "d_csph_e d_csph_p modify sort id format float %.15g\n")


def final_state(folder, method):
    """(x, vx, m, rho, p) of the final dump of `method` ('csph' or 'lammps-sph')."""
    d = read_dump(Path(folder) / "final.dump")
    if method == "lammps-sph":
        st = LammpsSPH().state(d, None)
        return st["x"], st["vx"], st["m"], st["rho"], st["p"]
    return d["x"], d["vx"], d["mass"], d["d_csph_rho"], d["d_csph_p"]


def l1_errors(w, vol, rho, u, p, rex, uex, pex):
    """L1 over the particles selected by w: rho, u, p volume-weighted, rho_part the mean."""
    def l1v(f, fe):
        return float(np.sum(vol[w] * np.abs(f[w] - fe[w])) / np.sum(vol[w]))

    return {"rho": l1v(rho, rex), "rho_part": float(np.mean(np.abs(rho[w] - rex[w]))),
            "u": l1v(u, uex), "p": l1v(p, pex)}


def input_text(case, method, resolution, rows=ROWS, lattice="sq", drift=0.0, options="",
               fix_options="", dim=2):
    """LAMMPS input of `case` (key of riemann_problems.RIEMANN) for `method` ('csph' or 'lammps-sph');
    dim 3: a slab of rows x rows aligned rows (simple cubic lattice, periodic in y and z)."""
    spec = R.RIEMANN[case]
    xlo, xhi, dx = R.geometry(spec, resolution, 6.0)
    xlo -= abs(drift) * spec.t_end
    xhi += abs(drift) * spec.t_end
    g = spec.gamma
    if dim == 3:
        if lattice != "sq":
            raise ValueError(f"lattice {lattice!r}: the 3-D slabs are simple cubic (sq)")
        width = rows * dx
        lat = f"lattice sc {float(dx ** -3)!r} origin 0.5 0.5 0.5\n"
    elif lattice == "hex":
        # rows dy = sqrt(3)/2 a apart, every other one shifted by a/2; area per particle dx^2
        a = float(dx * np.sqrt(2.0 / np.sqrt(3.0)))
        dy = float(a * np.sqrt(3.0) / 2.0)
        rows += rows % 2
        width = rows * dy
        # lj units: the scale is the number density, the cell (1 x sqrt 3, 2 atoms) is scaled
        # to it, i.e. to the spacing a
        lat = (f"lattice custom {float(dx ** -2)!r} a1 1 0 0 a2 0 {float(np.sqrt(3.0))!r} 0 "
               "a3 0 0 1 basis 0.25 0.25 0 basis 0.75 0.75 0\n")
    elif lattice == "sq":
        width = rows * dx
        lat = f"lattice sq {float(dx ** -2)!r} origin 0.5 0.5 0.0\n"
    else:
        raise ValueError(f"lattice {lattice!r}: sq or hex")
    mass = {1: spec.left.rho * dx ** dim, 2: spec.right.rho * dx ** dim}
    lam = method == "lammps-sph"
    if lam:
        meth = LammpsSPH()
        fixl, pairl = "", meth.physics(dx, LAMMPS_SUPPORT, dim)
    elif method == "csph":
        fixl, pairl = csph_lines(dx, options, fix_options)
    else:
        raise ValueError(f"method {method!r}: csph or lammps-sph")
    zlo, zhi = (0.0, width) if dim == 3 else (-0.5 * dx, 0.5 * dx)
    out = [f"units lj\ndimension {dim}\natom_style {'sph' if lam else 'atomic'}\nboundary s p p\n",
           f"region box block {float(xlo)!r} {float(xhi)!r} 0.0 {float(width)!r} "
           f"{float(zlo)!r} {float(zhi)!r} units box\n",
           "create_box 2 box\n", lat, "create_atoms 1 box\n",
           f"region right block {float(spec.x0)!r} EDGE EDGE EDGE EDGE EDGE units box\n"
           "set region right type 2\n",
           f"mass 1 {float(mass[1])!r}\nmass 2 {float(mass[2])!r}\n", fixl]
    for t, s in ((1, spec.left), (2, spec.right)):
        e = s.p / ((g - 1.0) * s.rho)
        if lam:
            out.append(meth.set_state(f"type {t}", s.rho, e, mass[t]))
        else:
            out.append(f"set type {t} d_csph_rho {float(s.rho)!r}\n"
                       f"set type {t} d_csph_e {float(e)!r}\n")
        if s.u + drift != 0.0:
            out.append(f"set type {t} vx {float(s.u + drift)!r}\n")
    if not lam:
        out.append(f"fix eos all csph/eos 1*2 ideal/gas {float(g)!r}\n")
    out.append(pairl)
    if dim == 3:
        # CSPH's cut-off is 2 hmax h = 6.4 spacings: ~1100 neighbours in 3-D at rest, 6 times
        # as many in the left blast's shocked shell
        out.append("neigh_modify one 20000 page 400000\n")
    out.append("fix quasi1d all setforce NULL 0.0 0.0\n")
    if lam:
        out.append(meth.run(spec.t_end, 0.3 * dx / (R.max_signal_speed(spec) + abs(drift))))
        out.append(meth.dump())
    else:
        out.append(csph_run_lines(spec.t_end))
    return "".join(out)


def run(case, method="csph", resolution=100, rows=ROWS, lattice="sq", drift=0.0, options="",
        fix_options="", nprocs=1, cwd=None, dim=2) -> Measurement:
    """Run and measure one strip; Measurement.l1 has 'rho' (volume-weighted), 'rho_part'
    (particle-weighted), 'u', 'p' (volume-weighted); extra: rho_max in the window."""
    spec = R.RIEMANN[case]
    text = input_text(case, method, resolution, rows, lattice, drift, options, fix_options, dim)
    if cwd is not None:
        Path(cwd).mkdir(parents=True, exist_ok=True)
    res, folder, pwall = run_input(text, nprocs=nprocs, cwd=cwd)
    wall, steps, natoms, np_, mem = loop_stats(res.stdout)
    t = final_time(res.stdout, spec.t_end)
    x, vx, m, rho, p = final_state(folder, method)
    x = x - drift * t
    o = np.argsort(x, kind="stable")
    x, u, rho, p, vol = x[o], vx[o] - drift, rho[o], p[o], (m / rho)[o]
    rex, uex, pex = sample(x, t, spec.left, spec.right, spec.x0, spec.gamma)
    lo, hi = spec.window
    lo, hi = lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo)
    w = (x >= lo) & (x <= hi)
    errs = l1_errors(w, vol, rho, u, p, rex, uex, pex)
    name = method if method == "lammps-sph" else ("csph" + (f" {options}" if options else ""))
    return Measurement(case, name, resolution, natoms, steps, wall, errs, t, nprocs=np_,
                       process_wall=pwall, memory_mb=mem,
                       extra={"rho_max": float(rho[w].max()), "lattice": lattice, "rows": rows,
                              "drift": drift, "dim": dim},
                       profile={"x": x, "rho": rho, "u": u, "p": p, "rho_ex": rex})


__all__ = ["run", "input_text", "ROWS"]
