"""The README's main job: the shock tube of LAMMPS's SPH package (examples/PACKAGES/sph/shock_tube,
shock3d.lmp, run unmodified from the pinned LAMMPS source) and CSPH on the same initial data
(csph_vd3.cases 'lammps_tube': same domain, states and time, a 2-D strip since the problem is 1-D),
each with its L1 errors against the exact ideal-gas Riemann solution computed here and its wall
time, side by side, and a PNG of the profiles.

    build/venv/bin/python -m csph_vd3.main_job [--out DIR] [--csph METHOD] [--resolution R] [--no-csph]

With a scene name it runs that example scene at its default size instead and prints its
observables against their references and its run time (csph_vd3.scenes); --list lists them:

    build/venv/bin/python -m csph_vd3.main_job --list
    build/venv/bin/python -m csph_vd3.main_job SCENE [--np N] [--var NAME VALUE] [--out DIR]

(the scene runs in a copy of its example folder, DIR/SCENE, default build/main_job/SCENE, and its
plot script writes the figures into DIR/SCENE/out/).
"""
import argparse
import os
import re
from pathlib import Path

import numpy as np

from csph_vd3.exact import riemann as rx
from csph_vd3.errors import l1_profile
from csph_vd3.lmp import lammps
from csph_vd3.paths import BUILD, lammps_paths

GAMMA = 1.4      # pair sph/idealgas hard-codes gamma = 1.4 (p = 0.4 rho e)
T_END = 20.0     # the example runs 400 steps of 0.05
X0 = 0.5         # the interface lies between the lattice planes x = 0 and x = 1
WINDOW = (-50.0, 50.0)  # the range of the example's own exact_solution.dat; all waves stay inside
LEFT, RIGHT = rx.State(1.0, 0.0, 1.0), rx.State(0.25, 0.0, 0.25)
# the package's default setting (pair_style csph with no keywords), at the example's own resolution
DEFAULT_CSPH = "csph-default"
DEFAULT_RESOLUTION = 1


def exact(x, t=T_END):
    return rx.sample(x, t, LEFT, RIGHT, x0=X0, gamma=GAMMA)


EXAMPLE_DIR = "examples/PACKAGES/sph/shock_tube"


def run_lammps_sph(workdir: Path, example="shock3d.lmp", screen=True) -> dict:
    """Run LAMMPS's shock-tube example (shock3d.lmp, 16 064 particles, or shock2d.lmp, 2 008) in
    workdir through the Python module; return the final state and the wall time of the run."""
    example = Path(lammps_paths()["LAMMPS_SRC"]) / EXAMPLE_DIR / example
    workdir.mkdir(parents=True, exist_ok=True)
    lmp = lammps(screen=screen, args=["-log", str(workdir / "log.lammps")])  # before chdir: a relative
    #                                                     LAMMPS_PLUGIN_PATH stays valid
    cwd = os.getcwd()
    os.chdir(workdir)  # the example writes its dumps and log into the current folder
    try:
        lmp.file(str(example))
        n = lmp.extract_setting("nlocal")  # serial: every atom is local
        x = lmp.numpy.extract_atom("x")[:n, 0].copy()
        vx = lmp.numpy.extract_atom("v")[:n, 0].copy()
        rho = lmp.numpy.extract_atom("rho")[:n].copy()
        esph = lmp.numpy.extract_atom("esph")[:n].copy()
        mass = lmp.numpy.extract_atom("mass")[lmp.numpy.extract_atom("type")[:n]].copy()
        steps = lmp.get_thermo("step")
        lmp.close()
    finally:
        os.chdir(cwd)
    # the time of the 400-step run loop, as CSPH's is measured (csph_vd3.cases.measure)
    # (the example switches its log to log.3d / log.2d itself)
    logs = "".join(f.read_text() for f in workdir.glob("log.*"))
    wall = max(float(t) for t in re.findall(r"^Loop time of ([0-9.eE+-]+) on", logs, re.M))
    p = (GAMMA - 1.0) * rho * esph / mass  # LAMMPS SPH's esph is the internal energy of the particle
    return {"method": "LAMMPS SPH (sph/rhosum + sph/idealgas, fix sph)", "x": x, "rho": rho, "u": vx,
            "p": p, "volume": mass / rho, "wall": wall, "natoms": n, "steps": int(steps)}


def run_strip(method: str, resolution: int, workdir: Path, support=None) -> dict:
    """`method` (a csph_vd3.cases method: CSPH variant or lammps-sph) on the example's initial
    data as a 2-D strip; resolution = particles per unit length (1 = the example's lattice);
    support = kernel support in spacings (None: the cases' default)."""
    from csph_vd3.cases import shock_tube
    m = shock_tube(resolution=resolution, method=method, case="lammps_tube", cwd=workdir, support=support)
    pr = m.profile
    name = "CSPH " + method[5:] if method.startswith("csph-") else "LAMMPS SPH"
    return {"method": f"{name}, 2-D strip, {resolution}/unit", "x": pr["x"], "rho": pr["rho"], "u": pr["u"],
            "p": pr["p"], "volume": pr.get("volume"), "wall": m.wall, "natoms": m.particles,
            "steps": m.steps, "l1": m.l1}


def plot(results, png: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xe = np.linspace(*WINDOW, 2001)
    ex = exact(xe)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, key, k in zip(axes, ("rho", "u", "p"), range(3)):
        ax.plot(xe, ex[k], "k-", lw=1.2, label="exact")
        for r in results:
            ax.plot(r["x"], r[key], ".", ms=1.5, alpha=0.5, label=r["method"])
        ax.set_xlim(*WINDOW)
        lo, hi = ex[k].min(), ex[k].max()
        ax.set_ylim(lo - 0.15 * (hi - lo + 0.1), hi + 0.15 * (hi - lo + 0.1))
        ax.set_xlabel("x")
        ax.set_title({"rho": "density", "u": "velocity", "p": "pressure"}[key])
    axes[0].legend(fontsize=7, markerscale=5)
    fig.suptitle(f"Shock tube (ρ,u,p) = (1,0,1) | (0.25,0,0.25), γ = {GAMMA}, t = {T_END}")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def run_named_scene(name, nprocs=1, variables=None, out=None) -> int:
    """./run.sh SCENE: the scene's run at its default size (variables override), its observable
    lines (observable, reference, difference, run time); exit status 0 if the run succeeded."""
    from csph_vd3 import scenes
    if name not in scenes.SCENES:
        print(f"unknown scene {name!r}; scenes: {', '.join(n for n, _ in scenes.listing())}")
        return 2
    print(f"--- scene {name} on {nprocs} rank(s){' with ' + str(variables) if variables else ''} ---",
          flush=True)
    r = scenes.run_scene(name, nprocs=nprocs, variables=variables, out=out)
    if not r["ok"]:
        print(r["stdout"][-3000:] + r["stderr"][-2000:])
        print(f"scene {name}: the run failed")
        return 1
    print("\n".join(r["lines"]))
    if r["folder"]:
        print("\n".join(scenes.plot(name, r["folder"])))
    print(f"{name}: LAMMPS process wall time {r['wall']:.1f} s" + (f"; output in {r['folder']}" if r["folder"] else ""))
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", nargs="?", help="run this scene at its default size instead (see --list)")
    ap.add_argument("--list", action="store_true", help="list the scenes and exit")
    ap.add_argument("--np", type=int, help="MPI ranks of a scene run (default: the scene's, 1 for most)")
    ap.add_argument("--var", nargs=2, action="append", metavar=("NAME", "VALUE"), default=[],
                    help="-var NAME VALUE for a scene run (e.g. --var res 80)")
    ap.add_argument("--out", type=Path, default=BUILD / "main_job", help="output folder (default build/main_job)")
    ap.add_argument("--csph", default=DEFAULT_CSPH, help=f"CSPH variant (default {DEFAULT_CSPH})")
    ap.add_argument("--resolution", type=int, default=DEFAULT_RESOLUTION,
                    help=f"CSPH particles per unit length (default {DEFAULT_RESOLUTION})")
    ap.add_argument("--no-csph", action="store_true", help="run only LAMMPS SPH's shock3d.lmp")
    args = ap.parse_args(argv)
    if args.list:
        from csph_vd3.scenes import listing
        for name, what in listing():
            print(f"{name:14s} {what}")
        return 0
    if args.scene:
        if args.scene != "shock_tube":
            from csph_vd3.scenes import SCENES
            nprocs = args.np or (SCENES[args.scene].nprocs if args.scene in SCENES else 1)
            return run_named_scene(args.scene, nprocs, dict(args.var) or None, args.out / args.scene)
    results = [run_lammps_sph(args.out / "lammps_sph")]
    results[0]["l1"] = l1_profile(results[0]["x"], results[0]["rho"], results[0]["u"], results[0]["p"],
                                  exact, WINDOW, results[0]["volume"])
    if not args.no_csph:
        # LAMMPS SPH on the very strip CSPH runs on, so that the comparison is like for like
        # with the shipped example's support of 4 spacings, its most accurate setting there
        results.append(run_strip("lammps-sph", 1, args.out / "lammps_sph_strip", support=4.0))
        print(f"\n--- CSPH ({args.csph}, {args.resolution} particles per unit length) ---", flush=True)
        results.append(run_strip(args.csph, args.resolution, args.out / "csph"))
    png = args.out / "shock_tube.png"
    plot(results, png)
    print("\n=== Shock tube against the exact Riemann solution ===")
    print(f"{'method':50s} {'particles':>9s} {'steps':>6s} {'L1(rho)':>9s} {'L1(u)':>9s} {'L1(p)':>9s} {'wall s':>8s}")
    for res in results:
        err = res["l1"]
        print(f"{res['method']:50s} {res['natoms']:9d} {res['steps']:6d} {err['rho']:9.4f} {err['u']:9.4f} "
              f"{err['p']:9.4f} {res['wall']:8.2f}")
    if len(results) == 3:
        # like for like only: the same particles on the same strip (the shipped shock3d.lmp is a
        # 3-D block of 16 064 particles, listed for its error, not for a time ratio)
        print(f"CSPH against LAMMPS SPH on the same strip (same particles): L1(rho) "
              f"{results[2]['l1']['rho'] / results[1]['l1']['rho']:.2f}x, "
              f"wall time {results[2]['wall'] / results[1]['wall']:.3f}x")
    print(f"wall = time of the run loop; L1 = volume-weighted mean |f - f_exact| of the particles in "
          f"[{WINDOW[0]}, {WINDOW[1]}]"
          f" at t = {T_END}")
    print(f"figure: {png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
