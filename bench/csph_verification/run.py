#!/usr/bin/env python
"""Exact-solution verification benchmark: error against run time.

For every case and method, runs the case at each resolution (serial, one at a time), and writes
  results/README.md   tables: method, resolution, particles, steps, wall time, L1 errors
  results/all.json    every measurement (for regeneration of figures without rerunning)
and the figures, into bench/out/csph_verification/ (ignored by git; --figures DIR elsewhere):
  <case>.png           log-log work-precision plot: L1 error vs wall time, one curve per method
  <case>_profiles.png  final profiles at the finest resolution against the exact solution
The repository keeps one figure, results/sod.png (shown by the READMEs): copy the new
bench/out/csph_verification/sod.png over it only when the results change materially.
Usage:
  build/venv/bin/python bench/csph_verification/run.py                      # all but the 3-D Sedov cases
  build/venv/bin/python bench/csph_verification/run.py --cases sod 123 --methods lammps-sph
  build/venv/bin/python bench/csph_verification/run.py --replot             # figures from all.json
  build/venv/bin/python bench/csph_verification/run.py --cases sedov_3d --methods csph-default lammps-sph --merge --budget 3600
  build/venv/bin/python bench/csph_verification/run.py --cases sedov_3d_octant --methods csph-default --res 16 24 32 --merge
(the 3-D Sedov cases run only when named, ~20 min for the cube; --res: other resolutions)
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))

from csph_vd3.cases import RunError, run_case  # noqa: E402
from csph_vd3.paths import BENCH_OUT  # noqa: E402

SHOWN_FIGURE = "sod"    # the one case whose work-precision figure is kept in results/

# resolutions: particles per unit length (Riemann, Noh planar) or per unit length of the
# square (Noh cylindrical, Sedov); chosen so that the whole suite fits in ~15 min on one core
RESOLUTIONS = {
    "sod": (50, 100, 200, 400),
    "123": (50, 100, 200, 400),
    "blast_left": (50, 100, 200, 400),
    "collision": (50, 100, 200, 400),
    "noh_planar": (50, 100, 200, 400),
    "noh_cyl": (20, 30, 40, 60),
    "sedov": (20, 30, 40, 60),
    "sedov_53": (20, 30, 40, 60),
    "sedov_3d": (12, 16, 20, 24),          # the periodic cube [-1, 1]^3: 13 824 to 110 592 particles
    "sedov_3d_octant": (16, 24, 32, 40),   # its octant with mirror walls: 4 096 to 64 000
    "tin_wall": (50, 100, 200, 400),
    "tin_air": (50, 100, 200, 400),
    "vacuum": (50, 100, 200, 400),
}
# run only when named (--cases): the 3-D blasts take ~20 min (cube) and ~15 min (octant)
NAMED_ONLY = {"sedov_3d", "sedov_3d_octant"}
# the quantity on the work-precision plot (default rho)
ERROR_KEY = {"sedov": "R", "sedov_53": "R", "sedov_3d": "R", "sedov_3d_octant": "R"}
# CSPH names: summation density unless -cont (continuity) or -hadapt (continuity + per-particle h)
DEFAULT_METHODS = ["lammps-sph", "csph-o1-acoustic", "csph-o1-hllc", "csph-o2-acoustic-minmod",
                   "csph-o2-hllc-vanleer", "csph-o1-acoustic-cont", "csph-o2-hllc-vanleer-hadapt",
                   "csph-o1-impedance", "csph-o2-impedance-minmod", "csph-o1-exact",
                   "csph-o2-exact-vanleer"]
# Noh: gamma = 5/3 but LAMMPS sph/idealgas has gamma = 1.4 fixed; tin: no Mie-Grueneisen EOS
# sedov_3d_octant: the mirror walls are pair csph's
CSPH_ONLY = {"noh_planar", "noh_cyl", "tin_wall", "tin_air", "sedov_53", "sedov_3d_octant"}
# the exact solver is for ideal and stiffened gases: pair csph refuses it with Mie-Grueneisen
IDEAL_GAS_ONLY = {"tin_wall", "tin_air"}


def measure(cases, methods, out, budget, resolutions=None):
    rows = []
    t_start = time.time()
    profiles = {}
    for case in cases:
        for meth in methods:
            if meth == "lammps-sph" and case in CSPH_ONLY:
                continue
            if "-exact" in meth and case in IDEAL_GAS_ONLY:
                continue
            for res in resolutions or RESOLUTIONS[case]:
                if time.time() - t_start > budget:
                    print(f"[bench] time budget {budget:.0f} s spent; stopping", flush=True)
                    return rows, profiles
                try:
                    m = run_case(case, meth, res)
                except (RunError, ValueError) as err:
                    print(f"[bench] {case} {meth} {res}: FAILED {str(err).splitlines()[-1]}",
                          flush=True)
                    rows.append({"case": case, "method": meth, "resolution": res,
                                 "failed": str(err)[-300:]})
                    break  # finer resolutions of a failing method are not tried
                r = m.row()
                rows.append(r)
                profiles[(case, meth)] = m.profile
                errs = " ".join(f"{k}={v:.4g}" for k, v in m.l1.items())
                print(f"[bench] {case:11s} {meth:26s} res {res:4d} N {m.particles:6d} "
                      f"steps {m.steps:6d} wall {m.wall:8.3f} s  L1 {errs}", flush=True)
                (out / "all.json").write_text(json.dumps(rows, indent=1))
    return rows, profiles


def table(rows, case):
    rs = [r for r in rows if r["case"] == case]
    if not rs:
        return ""
    found = {k for r in rs for k in r if k.startswith("L1_")}
    first = [k for k in ("L1_R", "L1_rho", "L1_u", "L1_p", "L1_rho_part", "L1_u_part", "L1_p_part")
             if k in found]
    keys = first + sorted(found - set(first))
    head = "| method | resolution | particles | steps | wall (s) | " + " | ".join(keys) + " |"
    lines = [f"### {case}", "", head, "|" + "---|" * (5 + len(keys))]
    for r in rs:
        if "failed" in r:
            lines.append(f"| {r['method']} | {r['resolution']} | failed: "
                         f"{r['failed'].splitlines()[-1][:80]} |")
            continue
        errs = " | ".join(f"{r[k]:.4g}" if k in r else "" for k in keys)
        lines.append(f"| {r['method']} | {r['resolution']} | {r['particles']} | {r['steps']} | "
                     f"{r['wall_s']:.3f} | {errs} |")
    # observed convergence order of L1 between the two finest resolutions, per method
    lines.append("")
    for meth in dict.fromkeys(r["method"] for r in rs):
        ok = [r for r in rs if r["method"] == meth and "failed" not in r]
        if len(ok) >= 2:
            a, b = ok[-2], ok[-1]
            for key in dict.fromkeys(["L1_" + ERROR_KEY.get(case, "rho"), "L1_rho", "L1_rho_part"]):
                if a.get(key, 0) > 0 and b.get(key, 0) > 0:
                    order = np.log(a[key] / b[key]) / np.log(b["resolution"] / a["resolution"])
                    lines.append(f"- {meth}: observed order of {key} between resolutions "
                                 f"{a['resolution']} and {b['resolution']}: {order:.2f}")
    return "\n".join(lines) + "\n"


def plot(rows, case, out, profiles=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    key = "L1_" + ERROR_KEY.get(case, "rho")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    drawn = False
    for meth in dict.fromkeys(r["method"] for r in rows if r["case"] == case):
        ok = [r for r in rows if r["case"] == case and r["method"] == meth and key in r]
        if not ok:
            continue
        ax.loglog([r["wall_s"] for r in ok], [r[key] for r in ok], "o-", label=meth)
        drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.set_xlabel("wall time of the run loop (s, 1 core)")
    ax.set_ylabel(key.replace("_", "(") + ")")
    ax.set_title(f"{case}: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / f"{case}.png", dpi=110)
    plt.close(fig)
    if profiles:
        have = [(m, p) for (c, m), p in profiles.items() if c == case and "x" in p]
        if have:
            fig, axs = plt.subplots(3, 1, figsize=(6, 8), sharex=True)
            for i, k in enumerate(("rho", "u", "p")):
                for m, p in have:
                    axs[i].plot(p["x"], p[k], ".", ms=2, label=m)
                m, p = have[0]
                axs[i].plot(p["x"], p[k + "_ex"], "k-", lw=1, label="exact")
                axs[i].set_ylabel(k)
            axs[0].legend(fontsize=6)
            axs[0].set_title(f"{case}: finest resolution")
            axs[-1].set_xlabel("x (or r)")
            fig.tight_layout()
            fig.savefig(out / f"{case}_profiles.png", dpi=110)
            plt.close(fig)


def provenance():
    """Which plugin was measured: its file (relative to the checkout when it is the checkout's own
    build, else only its name: a scratch path means nothing to a reader), modification time and
    the last commit touching src/CSPH."""
    import datetime
    import os
    import subprocess
    from csph_vd3.paths import REPO, plugin_dir
    so = plugin_dir() / "csphplugin.so"
    when = datetime.datetime.utcfromtimestamp(os.path.getmtime(so)).strftime("%Y-%m-%d %H:%M UTC") \
        if so.exists() else "missing"
    commit = subprocess.run(["git", "-C", str(REPO), "log", "-1", "--format=%h", "--", "src/CSPH"],
                            capture_output=True, text=True).stdout.strip()
    shown = so.relative_to(REPO) if so.is_relative_to(REPO) else so.name
    return f"CSPH plugin measured: {shown} (built {when}); src/CSPH last commit: {commit or '?'}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="*", default=[c for c in RESOLUTIONS if c not in NAMED_ONLY],
                    help="default: all but " + ", ".join(sorted(NAMED_ONLY)))
    ap.add_argument("--methods", nargs="*", default=DEFAULT_METHODS)
    ap.add_argument("--out", default=str(HERE / "results"), help="tables and all.json")
    ap.add_argument("--figures", default=str(BENCH_OUT / "csph_verification"),
                    help="where the PNGs go (default: ignored by git)")
    ap.add_argument("--budget", type=float, default=1200.0, help="stop after this many seconds")
    ap.add_argument("--replot", action="store_true")
    ap.add_argument("--merge", action="store_true", help="add to an existing all.json")
    ap.add_argument("--res", nargs="*", type=int,
                    help="these resolutions (per unit) instead of each case's own list")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    figures = Path(a.figures)
    figures.mkdir(parents=True, exist_ok=True)
    old = json.loads((out / "all.json").read_text()) if (out / "all.json").exists() else []
    profiles = {}
    if a.replot:
        rows = old
    else:
        rows, profiles = measure(a.cases, a.methods, out, a.budget, a.res)
        if a.merge:
            done = {(r["case"], r["method"]) for r in rows}
            rows = [r for r in old if (r["case"], r["method"]) not in done] + rows
        (out / "all.json").write_text(json.dumps(rows, indent=1))
    md = ["# CSPH verification: L1 error against run time", "",
          "Regenerate: `build/venv/bin/python bench/csph_verification/run.py` "
          "(serial runs, wall = LAMMPS loop time; 2 shared cores, times carry 10-50 % noise).",
          "", provenance(), "",
          "Cases and measures: python/csph_vd3/cases/ (riemann_problems.py, noh.py, sedov.py, stiff.py). "
          "L1 = volume-weighted mean |f - f_exact| over the case's window (columns '_part': the "
          "particle-weighted mean, the plain mean over the particles); Sedov 'L1_R' is the "
          "relative shock-radius error (sedov_3d: the periodic cube, sedov_3d_octant: its octant "
          "with mirror walls); tin_wall errors are normalised by rho0, 930 m/s, 27.09 GPa; "
          "tin_air: rho over the tin / rho0, u / u* (1883.6 m/s), p / 27.09 GPa over -0.8..0.4 mm, "
          "rho_air over the air by mass / 6.49 kg/m^3, u_fs = |u_interface / u* - 1|. "
          "A 'failed' row ends that method's series (finer resolutions not tried).", "",
          "Figures: `run.py` (or `run.py --replot`, from all.json) writes `<case>.png` "
          "(work-precision) and `<case>_profiles.png` of every case into "
          "`bench/out/csph_verification/` (not in git); the repository keeps "
          f"`{SHOWN_FIGURE}.png` only.", ""]
    for case in dict.fromkeys(r["case"] for r in rows):
        md.append(table(rows, case))
        if case == SHOWN_FIGURE:
            md.append(f"![{case}]({case}.png)\n")
        plot(rows, case, figures, profiles)
    (out / "README.md").write_text("\n".join(md))
    print(f"[bench] wrote {out}/README.md, figures in {figures}")


if __name__ == "__main__":
    main()
