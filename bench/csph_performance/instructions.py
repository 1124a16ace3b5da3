#!/usr/bin/env python
"""Executed instructions of the time-step loop (Verlet::run and everything it calls: pair
csph, fix csph, communication, neighbour lists) for two builds of the CSPH plugin, counted by
valgrind's callgrind: a measure of cost that the load of a shared machine does not change,
for restructurings that should leave the work per pair as it was (compare_plugins.py gives
the CPU time on the same cases).

The cases are run.py's periodic gas at rest (support 2.4 spacings unless --support, fixed dt),
small enough for callgrind: 3-D 10^3 and 2-D 32^2 particles, 10 steps.

    build/venv/bin/python bench/csph_performance/instructions.py OLD_DIR NEW_DIR
        [--support 4.0] [--cases default o2-hllc-vanleer-cont ...]
"""
import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "python"))

import run as perf  # noqa: E402
from csph_vd3.paths import run_env  # noqa: E402

LMP = str(HERE.parents[1] / "build" / "lmp")
CASES = {  # name: (run.py method, text replacements)
    "o1-acoustic-cont": ("csph-o1-acoustic-cont", {}),
    "o1-hllc-cont": ("csph-o1-hllc-cont", {}),
    "o2-acoustic-minmod-cont": ("csph-o2-acoustic-minmod-cont", {}),
    "o2-acoustic-minmod-cont-hadapt": ("csph-o2-acoustic-minmod-cont",
                                       {"limiter minmod": "limiter minmod h adaptive 1.2"}),
    "o2-hllc-vanleer-summ": ("csph-o2-hllc-vanleer", {}),
    "o1-acoustic-cont-tait": ("csph-o1-acoustic-cont",
                              {"csph/eos 1 ideal/gas 1.4": "csph/eos 1 tait 1.0 1.3 7.0"}),
    # the order-2 rows of run.py and the package default (pair_style csph with no keyword)
    "o2-hllc-vanleer-cont": ("csph-o2-hllc-vanleer-cont", {}),
    "o2-hllc-vanleer-cont-kgc": ("csph-o2-hllc-vanleer-cont-kgc", {}),
    "default": ("csph-default", {}),
}
# the cases run unless --cases names others (the last three came with the cost work on the
# default, bench/csph_performance/README.md)
DEFAULT_CASES = list(CASES)[:6]


def instructions(plugins, case, dim, steps, support=2.4):
    meth, subs = CASES[case]
    text = perf.gas_input(meth, dim, 10 if dim == 3 else 32, support, steps)
    for a, b in subs.items():
        assert a in text, (case, a)
        text = text.replace(a, b)
    env = run_env()
    env["LAMMPS_PLUGIN_PATH"] = str(Path(plugins).resolve())
    with tempfile.TemporaryDirectory() as d:
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=cg.out",
                            "--toggle-collect=*Verlet::run*", LMP, "-log", "none", "-echo",
                            "none"], input=text, text=True, capture_output=True, env=env, cwd=d)
    m = re.search(r"Collected : (\d+)", r.stderr)
    if r.returncode or not m:
        raise RuntimeError(f"{case} {dim}-D: {r.stdout[-500:]} {r.stderr[-500:]}")
    return int(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--cases", nargs="*", default=DEFAULT_CASES, choices=list(CASES))
    ap.add_argument("--dims", nargs="*", type=int, default=[3, 2])
    ap.add_argument("--support", type=float, default=2.4,
                    help="kernel support in spacings (run.py's 2.4 or 4.0)")
    a = ap.parse_args()
    for dim in a.dims:
        for case in a.cases:
            old = instructions(a.old, case, dim, a.steps, a.support)
            new = instructions(a.new, case, dim, a.steps, a.support)
            print(f"{dim}-D {case:32s} old {old:12d} new {new:12d} new/old {new / old:.4f}",
                  flush=True)


if __name__ == "__main__":
    main()
