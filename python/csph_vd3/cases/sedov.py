"""Sedov-Taylor blast in 2-D (cylindrical), gamma = 1.4 ('sedov') or 5/3 ('sedov_53', xi0 =
1.15379; CSPH only, LAMMPS SPH has gamma = 1.4 fixed): periodic square [-1, 1]^2, rho0 = 1,
cold background (e0 = 1e-5), E = 1 per unit length deposited as internal energy, evenly (per
mass), in the particles with r < R_DEP = 0.1 = R/7 (at least 2 dx; the lattice is centred on the
origin: 12 particles at 20/unit, 32 at 30, 112 at 60), run to t = 0.4865 where the exact shock
radius is R = xi0 (E t^2 / rho0)^(1/4) = 0.70 (xi0 = 1.00402).
Why a fixed physical deposit radius: the hot particles must expand enormously to give up their
energy (in the exact solution the inner 0.87 % of the mass holds 19 % of E at r < 0.55 R, with
rho -> 0 at the centre).  A deposit into a fixed number of particles (12 within 2 dx, the former
set-up) makes that mass fraction shrink with resolution while an SPH particle with a fixed h
cannot expand below the self term of its kernel sum (0.218 rho0 at h = 1.6 dx) and is isolated
there: the 12 hot particles kept 42 % / 39 % of E at 30 / 60 per unit and the radius error grew
with resolution (o1 hllc: 3.3 / 9.5 / 12.7 / 16.4 % at 20 / 30 / 40 / 60).  With R_DEP = 0.1 and a
per-particle h (method suffix -hadapt), o2 hllc van Leer: 0.97 / 0.61 / 0.07 / 0.12 %; with a
fixed h it still does not converge (o1 hllc 3.2 / 5.4 / 6.8 / 7.5 %).
Measured: 'R' = |R_num/R - 1|, with R_num where the radially binned density, outward of its
peak, falls through the half height between the peak and rho0; and L1 errors of rho, u_r, p
against the self-similar profile (python/csph_vd3/exact/sedov.py) for r <= 0.9."""
import numpy as np

from csph_vd3.cases.lattice import box_lattice, lattice_points, radial_bins
from csph_vd3.cases.measure import Measurement, final_time, l1, loop_stats, read_dump, run_input
from csph_vd3.cases.methods import method as get_method
from csph_vd3.exact import sedov as exact

GAMMAS = {"sedov": 1.4, "sedov_53": 5.0 / 3.0}
E_BLAST = 1.0
E0 = 1e-5
R_DEP = 0.1  # deposit radius (length); at least R_DEP_MIN spacings
R_DEP_MIN = 2.0
R_TARGET = 0.70
WINDOW = 0.9
CASES = {"sedov": 2, "sedov_53": 2}


def t_end(gamma):
    """Time at which the exact shock radius is R_TARGET (rho0 = 1)."""
    return (R_TARGET / exact.xi0(2, gamma)) ** 2 * np.sqrt(1.0 / E_BLAST)


def input_text(case, meth, resolution, support=None):
    support = support or meth.support
    GAMMA = GAMMAS[case]
    T_END = t_end(GAMMA)
    dx = 1.0 / resolution
    lo, hi = (-1.0, -1.0), (1.0, 1.0)
    text, mats = box_lattice(meth, lo, hi, dx, "p p p", 1.0, GAMMA)
    X, Y = lattice_points(lo, hi, dx)
    r_dep = max(R_DEP, R_DEP_MIN * dx)
    n_hot = int(np.sum(np.hypot(X, Y) < r_dep))
    m = mats[1].mass
    e_hot = E_BLAST / (n_hot * m) + E0
    c_hot = np.sqrt(GAMMA * (GAMMA - 1.0) * e_hot)
    body = [text, meth.set_state("type 1", 1.0, E0, m),
            f"region hot cylinder z 0.0 0.0 {float(r_dep)!r} EDGE EDGE side in units box\n",
            meth.set_state("region hot", 1.0, e_hot, m),
            meth.physics(dx, support, 2),
            meth.run(T_END, (meth.cfl if not meth.adaptive else 0.1) * dx / c_hot), meth.dump()]
    return "".join(body), mats, n_hot


def shock_radius(r, rho, vol, dr):
    c, rb = radial_bins(r, rho, vol, dr, WINDOW)
    k = int(np.argmax(rb))
    half = 0.5 * (rb[k] + 1.0)
    for j in range(k, len(rb) - 1):
        if rb[j] >= half > rb[j + 1]:
            return float(c[j] + (rb[j] - half) / (rb[j] - rb[j + 1]) * (c[j + 1] - c[j]))
    return float("nan")


def run(case="sedov", method="csph-o1-acoustic", resolution=40, support=None, nprocs=1,
        cwd=None, keep_log=False) -> Measurement:
    meth = get_method(method) if isinstance(method, str) else method
    GAMMA = GAMMAS[case]
    T_END = t_end(GAMMA)
    text, mats, n_hot = input_text(case, meth, resolution, support)
    res, folder, pwall = run_input(text, nprocs=nprocs, cwd=cwd)
    wall, steps, natoms, np_, mem = loop_stats(res.stdout)
    st = meth.state(read_dump(folder / "final.dump"), mats)
    t = final_time(res.stdout, T_END)
    r = np.hypot(st["x"], st["y"])
    with np.errstate(invalid="ignore", divide="ignore"):
        ur = np.where(r > 0, (st["vx"] * st["x"] + st["vy"] * st["y"]) / r, 0.0)
    rex, uex, pex = exact.sample(r, t, E=E_BLAST, d=2, gamma=GAMMA)
    vol = st["m"] / st["rho"]
    win = r <= WINDOW
    R_ex = exact.shock_radius(t, E=E_BLAST, d=2, gamma=GAMMA)
    R_num = shock_radius(r, st["rho"], vol, 1.0 / resolution)
    errs = {"R": abs(R_num / R_ex - 1.0),
            "rho": l1(st["rho"][win], rex[win], vol[win]),
            "u": l1(ur[win], uex[win], vol[win]),
            "p": l1(st["p"][win], pex[win], vol[win])}
    order = np.argsort(r, kind="stable")
    prof = {"x": r[order], "rho": st["rho"][order], "u": ur[order], "p": st["p"][order],
            "rho_ex": rex[order], "u_ex": uex[order], "p_ex": pex[order]}
    return Measurement(case, meth.name, resolution, natoms, steps, wall, errs, t, nprocs=np_,
                       process_wall=pwall, memory_mb=mem, profile=prof,
                       extra={"R_num": R_num, "R_exact": R_ex, "n_hot": n_hot},
                       log=res.stdout if keep_log else "")
