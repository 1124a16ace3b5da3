#!/usr/bin/env python
"""CSPH performance against LAMMPS's SPH package.

1. Cost per particle-step (CSPH with continuity '-cont' or summation density) on a periodic ideal gas at rest (rho 1, e 2.5, gamma 1.4), the same
   particles and the same kernel support (2.4 and 4 initial spacings = LAMMPS SPH's cut-off;
   CSPH h = support/2), fixed time step, serial:  3-D 24^3 = 13824 particles (sc lattice) and
   2-D 118^2 = 13924 particles (sq lattice).  Reports us/particle-step (LAMMPS loop time),
   pair interactions per second (half-list pairs x steps / loop time), the cost ratio to
   LAMMPS SPH, memory per particle (slope of LAMMPS's per-rank memory between 12^3 and 24^3),
   and the 1 -> 2 rank speed-up (3-D, support 4).
2. Shock tube time-to-error: LAMMPS's examples/PACKAGES/sph/shock_tube/shock3d.lmp run as
   shipped (16064 particles, 400 steps), its L1(rho) against the exact solution on [-50, 50] at
   t = 20; then CSPH variants on the same initial data (2-D strip, case 'lammps_tube', support
   6 spacings) at increasing resolution until they reach that error: their run time against
   LAMMPS's.
Writes results/performance.md and results/performance.json.
Usage:  build/venv/bin/python bench/csph_performance/run.py [--steps 100] [--skip-tube]
"""
import argparse
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))

from csph_vd3.cases import RunError, shock_tube  # noqa: E402
from csph_vd3.cases.measure import l1, loop_stats, read_dump  # noqa: E402
from csph_vd3.cases.riemann_problems import RIEMANN  # noqa: E402
from csph_vd3.paths import lammps_paths  # noqa: E402
from csph_vd3.exact.riemann import sample  # noqa: E402
from csph_vd3.runner import run_lammps  # noqa: E402

METHODS = {  # name: (solver, order, limiter, density)
    "lammps-sph": None,
    "csph-o1-acoustic-cont": ("acoustic", 1, None, "continuity"),
    "csph-o1-acoustic": ("acoustic", 1, None, "summation"),
    "csph-o1-hllc-cont": ("hllc", 1, None, "continuity"),
    "csph-o2-acoustic-minmod-cont": ("acoustic", 2, "minmod", "continuity"),
    "csph-o2-hllc-vanleer": ("hllc", 2, "vanleer", "summation"),
    "csph-o2-hllc-vanleer-cont": ("hllc", 2, "vanleer", "continuity"),
    # the same with the kernel correction (the rows above are uncorrected)
    "csph-o2-hllc-vanleer-cont-kgc": ("hllc", 2, "vanleer", "continuity"),
    # the package default as a user gets it: pair_style csph with no keyword (hllc, order 2, van
    # Leer, the correction, h adaptive 1.6 within [1, 2] x the pair_coeff h), the same pair_coeff h
    "csph-default": None,
    # the default with the run's kernel for the number density (ndensity kernel, the default
    # before ndensity compressed): the cost of W_n's sums in the same run
    "csph-default-ndkernel": None,
}


def gas_input(meth, dim, n, support, steps):
    """Periodic gas at rest, n^dim particles, spacing 1 (lj units), fixed dt."""
    lat = "sc" if dim == 3 else "sq"
    zhi = n if dim == 3 else 0.5
    zlo = 0 if dim == 3 else -0.5
    out = [f"units lj\ndimension {dim}\nboundary p p p\n",
           f"atom_style {'sph' if meth == 'lammps-sph' else 'atomic'}\n",
           f"lattice {lat} 1.0 origin 0.5 0.5 {0.5 if dim == 3 else 0.0}\n",
           f"region box block 0 {n} 0 {n} {zlo} {zhi} units box\ncreate_box 1 box\n",
           "create_atoms 1 box\nmass 1 1.0\n",
           # a small random velocity so that the pair work is not degenerate
           "velocity all create 1e-4 4928459 dist gaussian units box\n"]
    if dim == 2:
        out.append("velocity all set NULL NULL 0.0 units box\n")
    if meth == "lammps-sph":
        out += ["set type 1 sph/rho 1.0\nset type 1 sph/e 2.5\n",
                "pair_style hybrid/overlay sph/rhosum 1 sph/idealgas\n",
                f"pair_coeff * * sph/rhosum {support}\npair_coeff * * sph/idealgas 0.75 {support}\n",
                "fix integrate all sph\n"]
    else:
        if meth in ("csph-default", "csph-default-ndkernel"):
            # at rest h_i = max(1.6, support/2) spacings: with support 4 the kernel's support is
            # LAMMPS SPH's, and the neighbour list reaches 2 hmax h = 2 support (8x the pairs in 3-D)
            hub, extra = "", ["neigh_modify one 20000 page 400000\n"]
            style = " ndensity kernel" if meth == "csph-default-ndkernel" else ""
        else:
            solver, order, lim, dens = METHODS[meth]
            hub, extra = f" density {dens}", []
            style = (f" kernel wendland/c2 solver {solver} order {order}"
                     + (f" limiter {lim}" if lim else "")
                     + (" correction " + ("kernel" if meth.endswith("-kgc") else "none")
                        if order == 2 else "")
                     # like for like: the kernel support and the cut-off are LAMMPS SPH's
                     + " h fixed")
        out += [f"fix hub all csph adaptive no{hub}\n", "fix eos all csph/eos 1 ideal/gas 1.4\n",
                "set type 1 d_csph_rho 1.0\nset type 1 d_csph_e 2.5\n",
                f"pair_style csph{style}\n", f"pair_coeff * * {support / 2.0}\n"] + extra
    out += [f"neighbor {0.25 * support} bin\nneigh_modify every 1 delay 0 check yes\n",
            "timestep 0.05\nthermo 1000\n", f"run 5\nrun {steps}\n"]
    return "".join(out)


def neighbours(stdout):
    import re
    hits = re.findall(r"Total # of neighbors = (\d+)", stdout)
    return int(hits[-1]) if hits else 0


def cost(meth, dim, n, support, steps, nprocs=1):
    load = os.getloadavg()[0]
    text = gas_input(meth, dim, n, support, steps)
    folder = Path(tempfile.mkdtemp(prefix="csph-perf-"))
    res = run_lammps(text, nprocs=nprocs, cwd=folder, timeout=1200)
    if not res.ok:
        err = [ln for ln in (res.stdout + res.stderr).splitlines() if "ERROR" in ln]
        raise RunError(f"{meth} {dim}-D n={n}: {err[-1:] or res.stdout[-500:]}")
    import re
    loops = re.findall(r"Loop time of\s+(\S+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms", res.stdout)
    wall, _, nsteps, natoms = float(loops[-1][0]), loops[-1][1], int(loops[-1][2]), int(loops[-1][3])
    # CPU time of the loop (LAMMPS's "% CPU use" of the same run): on a shared machine the
    # wall time also counts the time slices other jobs took
    cpu_use = re.findall(r"^\s*([\d.]+)% CPU use with", res.stdout, re.M)
    cpu = wall * float(cpu_use[-1]) / 100.0 if cpu_use else wall
    mem = loop_stats(res.stdout)[4]
    pairs = neighbours(res.stdout)
    builds = re.findall(r"Neighbor list builds = (\d+)", res.stdout)
    shutil.rmtree(folder, ignore_errors=True)
    return {"method": meth, "dim": dim, "support": support, "particles": natoms, "steps": nsteps,
            "nprocs": nprocs, "wall_s": wall, "us_per_particle_step": 1e6 * wall / (natoms * nsteps),
            "cpu_s": cpu, "us_cpu_per_particle_step": 1e6 * cpu / (natoms * nsteps),
            "pairs": pairs, "pairs_per_s": pairs * nsteps / wall if wall > 0 else 0.0,
            "memory_mb_per_rank": mem, "neighbor_builds": int(builds[-1]) if builds else -1,
            "load_avg": load}


def best(runs):
    """The fastest of repeated runs (the machine is shared), with the spread of all of them."""
    r = dict(min(runs, key=lambda q: q["wall_s"]))
    r["us_all"] = [q["us_per_particle_step"] for q in runs]
    r["us_cpu_best"] = min(q.get("us_cpu_per_particle_step", q["us_per_particle_step"]) for q in runs)
    r["wall_all"] = [q["wall_s"] for q in runs]
    return r


def lammps_example_tube():
    """Run LAMMPS's shock3d.lmp as shipped; L1(rho) on [-50, 50] at t = 20 vs the exact
    solution (1,0,1)|(0.25,0,0.25), x0 = 0.5 (volume weighted, as the cases measure it)."""
    root = Path(lammps_paths()["LAMMPS_SRC"])
    root = root.parent if root.name == "src" else root
    src = root / "examples/PACKAGES/sph/shock_tube/shock3d.lmp"
    folder = Path(tempfile.mkdtemp(prefix="csph-tube3d-"))
    res = run_lammps(src.read_text(), cwd=folder, timeout=1800)
    if not res.ok:
        raise RunError(res.stdout[-800:])
    wall, steps, natoms, _, _ = loop_stats(res.stdout)
    d = read_dump(folder / "dump.3d.last")
    spec = RIEMANN["lammps_tube"]
    rex = sample(d["x"], spec.t_end, spec.left, spec.right, spec.x0)[0]
    mass = np.where(d["type"] == 1, 1.0, 0.25)
    win = (d["x"] >= -50) & (d["x"] <= 50)
    err = l1(d["c_rhoatom"][win], rex[win], (mass / d["c_rhoatom"])[win])
    err_n = float(np.mean(np.abs(d["c_rhoatom"][win] - rex[win])))
    return {"method": "lammps-sph (shock3d.lmp as shipped)", "particles": natoms, "steps": steps,
            "wall_s": wall, "L1_rho": err, "L1_rho_particle_mean": err_n}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--methods", nargs="*", default=list(METHODS))
    ap.add_argument("--repeat", type=int, default=3,
                    help="run each cost point this many times and keep the fastest (shared machine)")
    ap.add_argument("--skip-tube", action="store_true")
    ap.add_argument("--skip-cost", action="store_true")
    ap.add_argument("--speedup-only", action="store_true",
                    help="keep the stored cost/memory/tube results, remeasure 1 and 2 ranks")
    ap.add_argument("--tube-methods", nargs="*",
                    default=["csph-o2-hllc-vanleer", "csph-o2-acoustic-minmod", "csph-o1-acoustic",
                             "csph-o2-hllc-vanleer-hadapt"])
    ap.add_argument("--out", default=str(HERE / "results"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    old = json.loads((out / "performance.json").read_text()) if (out / "performance.json").exists() else {}
    rows, mem_rows, speed = old.get("cost", []), old.get("memory", []), old.get("speedup", [])
    if not a.skip_cost and not a.speedup_only:
        rows, mem_rows, speed = [], [], []
        for dim, n in ((3, 24), (2, 118)):
            for support in (2.4, 4.0):
                # repeats round-robin over the methods, so that all see the same mix of load
                runs = {m: [] for m in a.methods}
                for _ in range(a.repeat):
                    for meth in a.methods:
                        try:
                            runs[meth].append(cost(meth, dim, n, support, a.steps))
                        except RunError as err:
                            print(f"[perf] FAILED {err}", flush=True)
                for meth in a.methods:
                    if not runs[meth]:
                        continue
                    r = best(runs[meth])
                    rows.append(r)
                    print(f"[perf] {dim}-D support {support} {meth:24s} {r['us_per_particle_step']:.3f} "
                          f"us/particle-step (CPU {r['us_cpu_best']:.3f})  {r['pairs_per_s']:.3g} pairs/s",
                          flush=True)
        for meth in a.methods:  # memory per particle: slope between 12^3 and 24^3
            try:
                small = cost(meth, 3, 12, 4.0, 5)
                big = next(r for r in rows if r["method"] == meth and r["dim"] == 3 and r["support"] == 4.0)
            except (RunError, StopIteration):
                continue
            slope = (big["memory_mb_per_rank"] - small["memory_mb_per_rank"]) * 1048576 / (
                big["particles"] - small["particles"])
            mem_rows.append({"method": meth, "bytes_per_particle": slope})
        for meth in ("lammps-sph", "csph-o1-acoustic-cont", "csph-o1-acoustic"):
            try:
                one = next(r for r in rows if r["method"] == meth and r["dim"] == 3 and r["support"] == 4.0)
                two = best([cost(meth, 3, 24, 4.0, a.steps, nprocs=2) for _ in range(a.repeat)])
            except (RunError, StopIteration):
                continue
            speed.append({"method": meth, "wall_1": one["wall_s"], "wall_2": two["wall_s"],
                          "speedup": one["wall_s"] / two["wall_s"], "load_avg": two["load_avg"]})
            print(f"[perf] {meth} 1->2 ranks speed-up {one['wall_s'] / two['wall_s']:.2f}", flush=True)
    if a.speedup_only:
        speed = []
        for meth in ("lammps-sph", "csph-o1-acoustic-cont", "csph-o1-acoustic"):
            one = best([cost(meth, 3, 24, 4.0, a.steps) for _ in range(a.repeat)])
            two = best([cost(meth, 3, 24, 4.0, a.steps, nprocs=2) for _ in range(a.repeat)])
            speed.append({"method": meth, "wall_1": one["wall_s"], "wall_2": two["wall_s"],
                          "speedup": one["wall_s"] / two["wall_s"], "load_avg": two["load_avg"]})
            print(f"[perf] {meth} 1->2 ranks speed-up {one['wall_s'] / two['wall_s']:.2f}", flush=True)
        a.skip_tube = True
    tube = old.get("tube", {})
    if not a.skip_tube:
        ref = lammps_example_tube()
        print(f"[perf] LAMMPS shock3d: {ref}", flush=True)
        tries = []
        for meth in a.tube_methods:
            for res in (1, 2, 3, 4, 6):
                try:
                    m = shock_tube(res, method=meth, case="lammps_tube")
                except RunError as err:
                    tries.append({"method": meth, "resolution": res, "failed": str(err)[-200:]})
                    break
                tries.append({"method": meth, "resolution": res, "particles": m.particles,
                              "steps": m.steps, "wall_s": m.wall, "L1_rho": m.l1["rho"]})
                print(f"[perf] tube {meth} res {res}: L1 {m.l1['rho']:.4g} in {m.wall:.2f} s", flush=True)
                if m.l1["rho"] <= ref["L1_rho"]:
                    break
        # the LAMMPS SPH 2-D strip on the same data, for reference (support 6 and the example's 4)
        for res, sup in ((1, 6.0), (2, 6.0), (1, 4.0), (2, 4.0)):
            m = shock_tube(res, method="lammps-sph", case="lammps_tube", support=sup)
            tries.append({"method": f"lammps-sph (2-D strip, support {sup:g})", "resolution": res,
                          "particles": m.particles, "steps": m.steps, "wall_s": m.wall,
                          "L1_rho": m.l1["rho"]})
        tube = {"reference": ref, "runs": tries}
    (out / "performance.json").write_text(json.dumps(
        {"cost": rows, "memory": mem_rows, "speedup": speed, "tube": tube}, indent=1))
    md = ["# CSPH performance against LAMMPS SPH", "",
          "Regenerate: `build/venv/bin/python bench/csph_performance/run.py` (serial unless noted; "
          "2 cores shared with other jobs: each point is the fastest of `--repeat` runs, taken "
          "round-robin over the methods, the spread "
          "of all of them is given, and the load average at the time of each fastest run).", "",
          "## Cost per particle-step (periodic gas at rest, fixed dt, LAMMPS loop time)", "",
          "Like for like: same particles, same support (CSPH h = support/2, kernel support 2h), "
          "`neighbor 0.25*support bin` and `neigh_modify every 1 delay 0 check yes` for all methods "
          "(the gas is at rest, so no list is rebuilt in the measured steps: the column 'builds'); "
          "LAMMPS SPH and CSPH both use half lists with newton on.", "",
          "Time is given twice: the wall time of the loop (fastest run) and its CPU time (LAMMPS's "
          "'% CPU use' of each run, fastest), which does not count the time slices other jobs take "
          "on this shared machine; the ratios are given for both.", "",
          "| dim | support (spacings) | method | particles | us/particle-step (wall) | spread | ratio to LAMMPS SPH (wall) | us/particle-step (CPU) | ratio (CPU) | pairs/s | builds | load |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        base = next((b for b in rows if b["method"] == "lammps-sph" and b["dim"] == r["dim"]
                     and b["support"] == r["support"]), None)
        ratio = r["us_per_particle_step"] / base["us_per_particle_step"] if base else float("nan")
        allus = r.get("us_all", [r["us_per_particle_step"]])
        cpu = r.get("us_cpu_best", float("nan"))
        rcpu = cpu / base.get("us_cpu_best", float("nan")) if base else float("nan")
        md.append(f"| {r['dim']} | {r['support']} | {r['method']} | {r['particles']} | "
                  f"{r['us_per_particle_step']:.3f} | {min(allus):.3f}-{max(allus):.3f} | {ratio:.2f} | "
                  f"{cpu:.3f} | {rcpu:.2f} | "
                  f"{r['pairs_per_s']:.3g} | {r.get('neighbor_builds', '')} | {r.get('load_avg', float('nan')):.1f} |")
    md += ["", "## Memory per particle (slope of LAMMPS per-rank memory, 12^3 -> 24^3, support 4)", "",
           "| method | bytes/particle |", "|---|---|"]
    md += [f"| {m['method']} | {m['bytes_per_particle']:.0f} |" for m in mem_rows]
    md += ["", "## 1 -> 2 MPI ranks (3-D 24^3, support 4)", "",
           "| method | 1 rank (s) | 2 ranks (s) | speed-up | load average |", "|---|---|---|---|---|"]
    md += [f"| {s['method']} | {s['wall_1']:.3f} | {s['wall_2']:.3f} | {s['speedup']:.2f} | "
           f"{s.get('load_avg', float('nan')):.1f} |" for s in speed]
    if tube:
        ref = tube["reference"]
        md += ["", "## Shock tube time-to-error (examples/PACKAGES/sph/shock_tube data)", "",
               f"LAMMPS SPH shock3d.lmp as shipped: {ref['particles']} particles, {ref['steps']} steps, "
               f"{ref['wall_s']:.2f} s, L1(rho) = {ref['L1_rho']:.4g} (volume-weighted on [-50, 50]; "
               f"plain particle mean {ref['L1_rho_particle_mean']:.4g}).", "",
               "| method | resolution (particles/unit) | particles | steps | wall (s) | L1(rho) | time / LAMMPS SPH time |",
               "|---|---|---|---|---|---|---|"]
        for t in tube["runs"]:
            if "failed" in t:
                md.append(f"| {t['method']} | {t['resolution']} | failed | | | | |")
                continue
            md.append(f"| {t['method']} | {t['resolution']} | {t['particles']} | {t['steps']} | "
                      f"{t['wall_s']:.3f} | {t['L1_rho']:.4g} | {t['wall_s'] / ref['wall_s']:.3f} |")
    (out / "performance.md").write_text("\n".join(md) + "\n")
    print(f"[perf] wrote {out}/performance.md")


if __name__ == "__main__":
    main()
