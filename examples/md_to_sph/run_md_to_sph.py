"""The MD-to-SPH workflow in one command: MD Hugoniot and cavitation density of copper from an EAM
potential of the LAMMPS source tree, a fit of the Mie-Grueneisen parameters and the fracture
threshold, their CSPH entries, and a CSPH flyer plate that runs with them.

    build/venv/bin/python examples/md_to_sph/run_md_to_sph.py [--out DIR] [--np N] [--quick]
        [--var NAME VALUE ...]          # -var NAME VALUE: to the MD stages, and res V tend to the SPH one
    ./run.sh md_to_sph                  # the same as a scene (in build/main_job/md_to_sph)

Stages (each a run of build/lmp in its own folder under DIR, default out/ of this example):
  1. in.md_hugoniot: reference state (NPT, T0, P = 0), Gamma0 = V0 dP/dE (NVT at T0 and 3 T0 at V0)
     and one Hugoniot state per target pressure (fix nphug, hydrostatic);
  2. in.md_cavitation: uniform triaxial expansion; rho_cav at the pressure minimum;
  3. the fit: Us = c0 + s up by least squares over the Hugoniot states (Rankine-Hugoniot:
     up = sqrt(P (V0 - V)), Us = V0 sqrt(P / (V0 - V)), V per mass), f = rho0 / rho_cav; writes
     DIR/md.eos (with pmin, the tension cut-off, at the MD tensile strength) and DIR/md.fracture
     (CSPH material files, UNITS: si, with the provenance);
  4. in.md_to_sph: the CSPH flyer plate with those two entries;
  5. (--cylinder NP) in.md_cylinder: a heated Ni cylinder (the seed's metal) expanding into vacuum with VD3
     balancing the MD on NP ranks, its imbalance on the brick grid and with VD3.
Prints MD2SPH lines: each fitted value against the published one (potentials/csph.eos Cu), the
SPH observables and the wall time of each stage. --quick is the reduced version of the test
(108 atoms, three targets, short runs)."""
import argparse
import datetime
import re
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from csph_vd3.paths import POTENTIALS, lammps_paths
from csph_vd3.runner import run_lammps

HERE = Path(__file__).resolve().parent
POTENTIAL = "Cu_mishin1.eam.alloy"      # Mishin et al., Phys. Rev. B 63, 224106 (2001)
CYLINDER_POTENTIAL = "Ni_u3.eam"        # Foiles, Baskes, Daw, Phys. Rev. B 33, 7983 (1986)
MASS = 63.546                           # amu
AMU = 1.66053907e-27                    # kg
BAR_A3_PER_EV = 1.602176634e6           # 1 eV/A^3 in bar
ENTRY = "Cu_md"
# the published entry the fit is compared with (potentials/csph.eos, Steinberg 1996)
PUBLISHED_ENTRY = "Cu"
SEED_F = 1.1                            # the seed's fracture ratio (Al; doc/fix_csph_fracture.rst)
# the reduced version of the test: a 3x3x3 cell crystal (108 atoms), three targets, short runs
QUICK = {"n": 3, "plist": "10 40 70", "neq": 1000, "nhug": 2000, "ngam": 600, "erate": 0.02,
         "res": 20, "tend": 1.6e-6}


def published(entry=PUBLISHED_ENTRY) -> dict:
    """rho0, c0, s, gamma0 of a mie/gruneisen entry of potentials/csph.eos."""
    for line in (POTENTIALS / "csph.eos").read_text().splitlines():
        w = line.split("#")[0].split()
        if w and w[0] == entry and w[1] == "mie/gruneisen":
            return dict(zip(("rho0", "c0", "s", "gamma0"), map(float, w[2:6])))
    raise KeyError(entry)


def potential_path(name: str = POTENTIAL) -> Path:
    """An EAM file in the potentials/ folder of this build's LAMMPS source tree."""
    path = Path(lammps_paths()["LAMMPS_SRC"]) / "potentials" / name
    if not path.is_file():
        sys.exit(f"run_md_to_sph: {path} not found (run cmake/setup.sh)")
    return path


_FLOAT = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def tagged(stdout: str, tag: str) -> list[dict]:
    """The `TAG key value unit key value ...` lines of a run as dicts {key: value}."""
    rows = []
    for ln in stdout.splitlines():
        if ln.startswith(tag + " "):
            w = ln.split()[1:]
            d = {}
            for k, v in zip(w, w[1:]):
                if re.fullmatch(r"[A-Za-z]\w*", k) and _FLOAT.fullmatch(v):
                    d.setdefault(k, float(v))
            rows.append(d)
    return rows


def stage(name, infile, folder: Path, variables: dict, nprocs: int, timeout: float):
    """Run examples/md_to_sph/<infile> in folder; (Result, wall seconds)."""
    if folder.exists():
        shutil.rmtree(folder)
    # a list value (plist "10 25 45") is an index variable of several words: -var plist 10 25 45
    single = {k: v for k, v in variables.items() if len(str(v).split()) == 1}
    multi = [w for k, v in variables.items() if len(str(v).split()) > 1 for w in ["-var", k, *str(v).split()]]
    t0 = time.perf_counter()
    res = run_lammps((HERE / infile).read_text(), nprocs=nprocs, cwd=folder, variables=single,
                     args=multi, timeout=timeout, log=f"log.{name}")
    wall = time.perf_counter() - t0
    if not res.ok:
        print(res.stdout[-3000:] + res.stderr[-2000:])
        sys.exit(f"run_md_to_sph: stage {name} failed (see {folder}/log.{name})")
    return res, wall


def hugoniot_states(stdout: str) -> dict:
    """Reference state, Gamma0 and the Hugoniot states (SI) from the output of in.md_hugoniot."""
    ref = tagged(stdout, "REF")[0]
    gam = tagged(stdout, "GAMMA")[0]
    natoms = int(ref["atoms"])
    m = natoms * MASS * AMU
    v0 = ref["V0"] * 1e-30 / m                          # m^3/kg
    # Gamma0 = V dP/dE at V0: the thermal pressure per thermal energy of the NVT pair
    gamma0 = gam["V0"] * (gam["P2"] - gam["P1"]) / BAR_A3_PER_EV / (gam["E2"] - gam["E1"])
    hug = []
    for h in tagged(stdout, "HUG"):
        p, v = h["P"] * 1e5, h["V"] * 1e-30 / m          # Pa, m^3/kg
        up = np.sqrt(p * (v0 - v))
        us = v0 * np.sqrt(p / (v0 - v))
        hug.append(dict(target=h["target"], P=p, rho=1 / v, T=h["T"], up=up, Us=us))
    return dict(rho0=1 / v0, gamma0=gamma0, natoms=natoms, states=hug)


def fit_us_up(states) -> tuple[float, float, float]:
    """c0, s of Us = c0 + s up (least squares) and the rms residual of Us (m/s)."""
    up = np.array([h["up"] for h in states])
    us = np.array([h["Us"] for h in states])
    s, c0 = np.polyfit(up, us, 1)
    return float(c0), float(s), float(np.sqrt(np.mean((us - (c0 + s * up)) ** 2)))


def cavitation(datfile: Path, rho0: float, window: int = 11) -> dict:
    """rho_cav: the density at the minimum of the pressure (running mean over `window` samples)
    of the expansion run; f = rho0 / rho_cav."""
    d = np.loadtxt(datfile)
    rho, p = d[:, 1], d[:, 2]
    k = min(window, len(p))
    ps = np.convolve(p, np.ones(k) / k, mode="same")
    lo, hi = k // 2, len(p) - k // 2                   # the running mean is complete inside
    i = lo + int(np.argmin(ps[lo:hi]))
    return dict(rho_cav=float(rho[i]), p_min=float(ps[i]), f=float(rho0 / rho[i]))


def write_entries(out: Path, fit: dict, hug: dict, cav: dict, desc: str) -> tuple[Path, Path]:
    """DIR/md.eos and DIR/md.fracture: CSPH material files with one entry each (UNITS: si)."""
    date = datetime.date.today().isoformat()
    head = (f"# DATE: {date} UNITS: si CONTRIBUTOR: examples/md_to_sph/run_md_to_sph.py "
            f"CITATION: fitted to MD with {POTENTIAL} (Mishin et al., Phys. Rev. B 63, 224106 (2001))\n")
    ups = [h["up"] for h in hug["states"]]
    eos = out / "md.eos"
    eos.write_text(
        head +
        f"# provenance: LAMMPS MD ({desc}); fix nphug iso at {len(ups)} target pressures, "
        f"up {min(ups):.0f}-{max(ups):.0f} m/s; Us = c0 + s up by least squares (rms "
        f"{fit['rms']:.1f} m/s); rho0 the NPT mean at T0; Gamma0 = V0 dP/dE at V0 (NVT T0, 3 T0)\n"
        f"# pmin: the tensile strength of the same crystal (the pressure minimum of the uniform "
        f"expansion, md.fracture), the tension cut-off that keeps the Mie-Grueneisen state in its domain\n"
        f"{ENTRY} mie/gruneisen {hug['rho0']:.1f} {fit['c0']:.1f} {fit['s']:.4f} {hug['gamma0']:.3f} "
        f"pmin {cav['p_min'] * 1e9:.4g}   # Cu, EAM Mishin 2001, MD Hugoniot fit [MD]\n")
    frac = out / "md.fracture"
    frac.write_text(
        head.replace("CITATION:", "CITATION: pair fracture rule of fix csph/fracture,") +
        f"# provenance: LAMMPS MD ({desc}); uniform triaxial expansion, rho_cav = "
        f"{cav['rho_cav']:.1f} kg/m^3 at the pressure minimum {cav['p_min']:.2f} GPa, f = rho0/rho_cav\n"
        f"{ENTRY} density {cav['f']:.4f}   # Cu, EAM Mishin 2001, MD cavitation density [MD]\n")
    return eos, frac


def line(name, value, unit, ref, note, fmt=".4g"):
    """An observable line: MD2SPH <name> <value> <unit> reference <ref> <unit> (<note>) difference %."""
    u = f" {unit}" if unit else ""
    return (f"MD2SPH {name} {value:{fmt}}{u} reference {ref:{fmt}}{u} ({note}) "
            f"difference {100 * (value / ref - 1):+.2f} %")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=HERE / "out", help="output folder (default out/)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of every LAMMPS stage")
    ap.add_argument("--quick", action="store_true", help="the reduced version of the test")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="-var NAME VALUE for the MD stages (res, V, tend for the SPH stage)")
    ap.add_argument("--cylinder", type=int, default=0, metavar="NP",
                    help="also the heated-cylinder MD with VD3 balancing (in.md_cylinder) on NP ranks")
    ap.add_argument("--timeout", type=float, default=3600)
    args = ap.parse_args(argv)
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    variables = dict(QUICK) if args.quick else {}
    variables.update(dict(args.var))
    md_vars = {"pot": str(potential_path()), **variables}
    pub = published()
    walls = {}

    res, walls["MD Hugoniot"] = stage("md_hugoniot", "in.md_hugoniot", out / "hugoniot", md_vars,
                                      args.np, args.timeout)
    hug = hugoniot_states(res.stdout)
    res_c, walls["MD cavitation"] = stage("md_cavitation", "in.md_cavitation", out / "cavitation",
                                          md_vars, args.np, args.timeout)

    t0 = time.perf_counter()
    c0, s, rms = fit_us_up(hug["states"])
    fit = dict(c0=c0, s=s, rms=rms)
    cav_rho0 = tagged(res_c.stdout, "CAVREF")[0]["rho0"]
    cav = cavitation(out / "cavitation" / "cavitation.dat", cav_rho0)
    desc = (f"{hug['natoms']} atoms, {POTENTIAL}" +
            (f", -var {' '.join(f'{k} {v}' for k, v in variables.items())}" if variables else ""))
    eos, frac = write_entries(out, fit, hug, cav, desc)
    with open(out / "md_hugoniot.dat", "w") as fh:
        fh.write("# target(GPa) P(GPa) rho(kg/m^3) T(K) up(m/s) Us(m/s)\n")
        for h in hug["states"]:
            fh.write(f"{h['target']:g} {h['P'] / 1e9:.4f} {h['rho']:.2f} {h['T']:.1f} {h['up']:.2f} {h['Us']:.2f}\n")
    walls["fit"] = time.perf_counter() - t0

    sph_vars = {k: v for k, v in variables.items() if k in ("res", "V", "tend")}
    sph_vars.update(eos=str(eos), mat=ENTRY, frule="file", fracfile=str(frac), fmat=ENTRY,
                    rho0=f"{hug['rho0']:.1f}", c0=f"{c0:.1f}", s=f"{s:.4f}")
    res_s, walls["CSPH flyer plate"] = stage("md_to_sph", "in.md_to_sph", out / "sph", sph_vars,
                                             args.np, args.timeout)

    cyl = None
    if args.cylinder:
        # the cylinder is Ni as in the seed (-var elem Cu: the Cu of the Hugoniot stages)
        cyl_vars = {k: v for k, v in md_vars.items() if k in ("R", "nz", "Th", "nsteps", "seed", "elem")}
        cyl_vars["pot"] = str(md_vars["pot"] if cyl_vars.get("elem") == "Cu"
                              else potential_path(CYLINDER_POTENTIAL))
        res_y, walls["MD cylinder (VD3)"] = stage("md_cylinder", "in.md_cylinder", out / "cylinder",
                                                  cyl_vars, args.cylinder, args.timeout)
        cyl = tagged(res_y.stdout, "CYL")[0]

    for h in hug["states"]:
        print(f"MD2SPH Hugoniot state P {h['P'] / 1e9:.2f} GPa rho {h['rho']:.1f} kg/m^3 T {h['T']:.0f} K "
              f"up {h['up']:.1f} m/s Us {h['Us']:.1f} m/s")
    src = "potentials/csph.eos Cu, Steinberg 1996"
    print(line("bulk sound speed", c0, "m/s", pub["c0"], f"c0; {src}", ".1f"))
    print(line("Hugoniot slope", s, "", pub["s"], f"s; {src}; rms of the Us fit {rms:.1f} m/s", ".4f"))
    print(line("Grueneisen parameter", hug["gamma0"], "", pub["gamma0"], f"Gamma0; {src}", ".3f"))
    print(line("reference density", hug["rho0"], "kg/m^3", pub["rho0"], f"rho0 of the MD crystal at T0; {src}", ".1f"))
    print(line("fracture ratio", cav["f"], "", SEED_F,
               f"f = rho0/rho_cav, rho_cav {cav['rho_cav']:.1f} kg/m^3 at P min {cav['p_min']:.2f} GPa; "
               "the seed's f for Al", ".4f"))
    print("\n".join(ln for ln in res_s.stdout.splitlines() if ln.startswith("MD2SPH ")))
    if cyl:
        print(f"MD2SPH cylinder imbalance {cyl['after']:.3f} with vd3/balance after {cyl['moves']:.0f} moves "
              f"(max/mean atoms per rank), {cyl['before']:.3f} on LAMMPS's brick grid before; "
              f"{cyl['atoms']:.0f} {cyl_vars.get('elem', 'Ni')} atoms on {args.cylinder} ranks")
    print(f"MD2SPH entries written: {eos} ({ENTRY}), {frac} ({ENTRY})")
    print("MD2SPH stage wall times " + ", ".join(f"{k} {v:.1f} s" for k, v in walls.items()) +
          f", total {sum(walls.values()):.1f} s on {args.np} rank(s)" +
          (f" (the cylinder on {args.cylinder})" if args.cylinder else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
