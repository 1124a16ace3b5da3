"""VD3 dynamic benchmark: brick vs tiled+rcb vs VD3 (flow only, balanced) on two 2-d problems.

    LAMMPS_PLUGIN_PATH=... build/venv/bin/python bench/vd3/run_bench.py [--quick]

8 ranks (oversubscribed on this 2-core machine) for the decomposition metrics; wall time on
2 ranks. Writes the tables bench/vd3/results/{results.md,results.json} and the figures into
bench/out/vd3/ (ignored by git): vd3_bench.png (imbalance, ghosts, migration) and
cells_<problem>.png. The repository keeps results/vd3_bench.png (shown by bench/vd3/README.md):
copy the new one over it only when the results change materially. `--report-only` rewrites
results.md and the figures from results.json without running.
"""
import argparse
import json
import re
import time
from pathlib import Path

import numpy as np

from csph_vd3.paths import BENCH_OUT, BUILD
from csph_vd3.run_stats import LOOP, STAT    # (variants.py reads them as rb.STAT, rb.LOOP)
from csph_vd3.runner import run_lammps

SCRATCH = BUILD / "bench-runs" / "vd3"  # run folders of the vd3 bench scripts (ignored build/)

HERE = Path(__file__).resolve().parent
OUT = HERE / "results"
FIGURES = BENCH_OUT / "vd3"
METHODS = ["brick", "rcb", "rcbtime", "vd3flow", "vd3bal", "vd3flowwall", "vd3balwall", "vd3iter",
           "vd3tol", "vd3compact", "vd3compactwall", "vd3shapecell", "vd3shape", "vd3grid"]
LABEL = {"brick": "brick (static)", "rcb": "tiled + balance rcb (neigh)",
         "rcbtime": "tiled + balance rcb (time)", "vd3flow": "VD3 sigma=0 (flow only)",
         "vd3bal": "VD3 sigma=0.7 (count)", "vd3flowwall": "VD3 images no, sigma=0",
         "vd3balwall": "VD3 images no, sigma=0.7 (count)",
         "vd3iter": "VD3 sigma=0.7 (count), 5 iterations",
         "vd3tol": "VD3 sigma=0.7 (count), 5 iterations, initial 50, thresh 1.03",
         "vd3compact": "VD3 as above + compact 0.15",
         "vd3compactwall": "VD3 images no, as above + compact 0.15",
         "vd3shapecell": "VD3 compact + faces area + lloyd 20 (zone cell)",
         "vd3shape": "VD3 compact + faces area + lloyd 20, vd3 zone atoms (trial loads from atoms)",
         "vd3grid": "VD3 recommended: as above, trial loads from a load grid (grid 16)"}
TARGET = "vd3grid"    # the one setting checked against rcb (neigh) in both problems
STEADY = 6    # 'after the start': intervals of 100 steps from step 600 on
PROBLEMS = ["expand", "blast"]

SECTION = re.compile(r"^(Pair|Neigh|Comm|Modify)\s+\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)", re.M)


def owners(path):
    """proc of every atom (sorted by id) per dump snapshot."""
    snaps, lines = [], path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
            i += 2
            while not lines[i].startswith("ITEM: ATOMS"):
                i += 1
            a = np.array([[int(float(v)) for v in l.split()] for l in lines[i + 1:i + 1 + n]])
            snaps.append(a)
            i += 1 + n
        else:
            i += 1
    return snaps


def moved(snaps):
    """atoms whose owner changed between consecutive snapshots (same ids in both)."""
    out = []
    for a, b in zip(snaps[:-1], snaps[1:]):
        common, ia, ib = np.intersect1d(a[:, 0], b[:, 0], return_indices=True)
        out.append(int(np.sum(a[ia, 1] != b[ib, 1])))
    return out


def one(problem, method, nprocs, nchunk, chunk, dump, tmp):
    cwd = tmp / f"{problem}_{method}_{nprocs}"
    deck = (HERE / "in.vd3_bench").read_text()
    vd3 = method.startswith("vd3")
    if vd3:    # the fix's own counters: migrated at the last move, moves, their wall time,
        # the wait for the slowest rank at their start (the steps' imbalance, not move work)
        deck = deck.replace("thermo_style custom step temp pe atoms f_bal",
                            "thermo_style custom step temp pe atoms f_bal f_bal[2] f_bal[5] f_bal[6] "
                            "f_bal[9]")
    t0 = time.time()
    res = run_lammps(deck, nprocs=nprocs, cwd=cwd,
                     variables={"problem": problem, "method": method, "nchunk": nchunk,
                                "chunk": chunk, "dumpevery": 100 if dump else 0})
    wall = time.time() - t0
    if not res.ok:
        raise RuntimeError(f"{problem} {method}: {res.stdout[-1500:]} {res.stderr[-1500:]}")
    text = res.stdout
    stats = STAT.findall(text)
    nloc = [tuple(map(float, s[1:])) for s in stats if s[0] == "Nlocal"]
    ngh = [tuple(map(float, s[1:])) for s in stats if s[0] == "Nghost"]
    loops = [float(m[0]) for m in LOOP.findall(text)]
    sec = {}
    for name, lo, avg, hi in SECTION.findall(text):
        sec.setdefault(name, []).append(float(avg))
    rec = {"imbalance": [hi / ave if ave else 1.0 for ave, hi, lo in nloc],
           "ghost_max": [g[1] for g in ngh], "ghost_ave": [g[0] for g in ngh],
           "loop": loops, "loop_total": sum(loops), "wall": wall,
           "modify": sum(sec.get("Modify", [])), "comm": sum(sec.get("Comm", []))}
    if vd3:
        # a step that ends one run and starts the next appears twice: keep the end-of-run row
        # (the move at that step), not the setup row of the next run
        rows = {}
        for block in res.thermo:
            for r in block:
                rows.setdefault(int(r["Step"]), r)
        steps = sorted(rows)
        rec["migrated_per_rebalance"] = [rows[s]["f_bal[2]"] for s in steps if s % 100 == 0 and s > 0]
        rec["migrated_setup"] = rows[0]["f_bal[2]"]
        rec["rebalances"] = res.thermo[-1][-1]["f_bal[5]"]
        rec["rebalance_time"] = res.thermo[-1][-1]["f_bal[6]"]
        rec["rebalance_wait"] = res.thermo[-1][-1]["f_bal[9]"]
        # the setup row of the first run: balancing at setup (initial) and the first cells,
        # outside the loop time like fix balance's balancing at setup
        rec["rebalance_setup"] = rows[0]["f_bal[6]"]
    if dump:
        rec["moved_per_100"] = moved(owners(cwd / "owners.dump"))
    return rec


PLOT = ["brick", "rcb", "vd3flow", "vd3compact", "vd3shape", "vd3grid"]
PICTURE_STEPS = [0, 1000, 2000, 3000]


def pictures(problem, tmp):
    """Cells of the recommended setting over the atoms (owner colours) at several steps, from a
    separate run with the cell file and an x y dump (outputs that would add gathers to the
    timed runs)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon
    from csph_vd3.vd3_cellfile import read_cells, read_dump
    cwd = tmp / f"{problem}_{TARGET}_cells"
    deck = (HERE / "in.vd3_bench").read_text()
    deck = deck.replace('"dump d all custom ${dumpevery} owners.dump id c_p"',
                        '"dump d all custom ${dumpevery} owners.dump id x y c_p"')
    deck = deck.replace("lloyd 20 grid ${grid}\"\nif \"${method} == brick\"",
                        "lloyd 20 grid ${grid} cells cells.txt\"\n"
                        "if \"${method} == brick\"")
    assert "cells cells.txt" in deck
    res = run_lammps(deck, nprocs=8, cwd=cwd, variables={"problem": problem, "method": TARGET,
                     "nchunk": 10, "chunk": 300, "dumpevery": 1000})
    if not res.ok:
        raise RuntimeError(res.stdout[-1500:])
    cells = read_cells(cwd / "cells.txt")
    # the expansion fills a quarter to a half of its box: show the matter, not the vacuum
    xmax = max(read_dump(cwd / "owners.dump", s)[2]["x"].max() for s in PICTURE_STEPS)
    lo0, hi0, _ = read_dump(cwd / "owners.dump", 0)
    xhi = min(hi0[0], xmax + 0.15 * (hi0[1] - lo0[1]))
    aspect = (hi0[1] - lo0[1]) / (xhi - lo0[0])
    fig, axes = plt.subplots(1, len(PICTURE_STEPS),
                             figsize=(4.2 * len(PICTURE_STEPS), 4.2 * aspect + 0.6))
    cmap = plt.get_cmap("tab10")
    for ax, step in zip(axes, PICTURE_STEPS):
        lo, hi, cols = read_dump(cwd / "owners.dump", step)
        ax.scatter(cols["x"], cols["y"], s=1.5, c=[cmap(int(o) % 10) for o in cols["c_p"]],
                   linewidths=0)
        L = hi - lo
        for c in cells[step]:
            for nbr, idx in c["faces"]:
                if nbr < 0 or nbr == c["rank"]:
                    continue
                for sx in (-1, 0, 1):
                    for sy in (-1, 0, 1):
                        p = c["verts"][idx][:, :2] + [sx * L[0], sy * L[1]]
                        ax.add_patch(Polygon(p, closed=True, fill=False, lw=0.8, ec="k"))
            ax.plot(*c["g"][:2], "k+", ms=6)
        ax.set_xlim(lo[0], xhi)
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title(f"{problem}, step {step}", fontsize=9)
    fig.suptitle(LABEL[TARGET], fontsize=9)
    fig.tight_layout()
    fig.savefig(FIGURES / f"cells_{problem}.png", dpi=80)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--methods", nargs="+", choices=METHODS, default=METHODS,
                    help="rerun only these; the others are kept from results.json")
    ap.add_argument("--report-only", action="store_true",
                    help="no runs: results.md and the figures from results.json")
    args = ap.parse_args()
    FIGURES.mkdir(parents=True, exist_ok=True)
    if args.report_only:
        report(json.loads((OUT / "results.json").read_text()))
        return
    nchunk, chunk = (3, 200) if args.quick else (10, 300)
    tmp = SCRATCH
    OUT.mkdir(parents=True, exist_ok=True)
    data = {"nchunk": nchunk, "chunk": chunk, "runs": {}}
    if args.methods != METHODS:
        old = json.loads((OUT / "results.json").read_text())
        assert (old["nchunk"], old["chunk"]) == (nchunk, chunk), "kept runs have other lengths"
        data = old
    for problem in PROBLEMS:
        for method in args.methods:
            key = f"{problem}/{method}"
            rec = one(problem, method, 8, nchunk, chunk, True, tmp)
            rec2 = one(problem, method, 2, nchunk, chunk, False, tmp)
            rec["loop_2ranks"] = rec2["loop_total"]
            rec["rebalance_time_2ranks"] = rec2.get("rebalance_time")
            rec["rebalance_setup_2ranks"] = rec2.get("rebalance_setup")
            rec["rebalance_wait_2ranks"] = rec2.get("rebalance_wait")
            data["runs"][key] = rec
            print(key, f"imb_final={rec['imbalance'][-1]:.3f}",
                  f"loop8={rec['loop_total']:.2f}s loop2={rec['loop_2ranks']:.2f}s", flush=True)
            (OUT / "results.json").write_text(json.dumps(data, indent=1))
    if TARGET in args.methods and not args.quick:
        for problem in PROBLEMS:
            pictures(problem, tmp)
    report(data)


def wait(rec, key, loop):
    """a wait time as % of the loop ('-' for records of a plugin that did not report it)."""
    return f"{100 * rec[key] / rec[loop]:.1f}" if rec.get(key) is not None else "-"


def report(data):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    steps = [data["chunk"] * (i + 1) for i in range(data["nchunk"])]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    for row, problem in enumerate(PROBLEMS):
        for method in PLOT:
            if f"{problem}/{method}" not in data["runs"]:
                continue
            r = data["runs"][f"{problem}/{method}"]
            axes[row][0].plot(steps, r["imbalance"], "o-", label=LABEL[method])
            axes[row][1].plot(steps, r["ghost_max"], "o-", label=LABEL[method])
            mv = r.get("moved_per_100", [])
            axes[row][2].plot([100 * (i + 1) for i in range(len(mv))], mv, "-", label=LABEL[method])
        axes[row][0].set_ylabel(f"{problem}\nimbalance (max/mean atoms)")
        axes[row][1].set_ylabel("ghost atoms, max over ranks")
        axes[row][2].set_ylabel("atoms changing owner per 100 steps")
        for ax in axes[row]:
            ax.set_xlabel("step")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    # dpi 60 keeps the copy in results/ small (about 100 KB)
    fig.savefig(FIGURES / "vd3_bench.png", dpi=60)
    plt.close(fig)

    lines = ["# VD3 dynamic benchmark (2-d LJ, 8 ranks oversubscribed on 2 cores)", "",
             f"{data['nchunk']} chunks (separate `run` commands) of {data['chunk']} steps; "
             "rebalancing every 100 steps. Imbalance = max/mean owned atoms at chunk ends; "
             "ghosts from the LAMMPS summary. Loop times on 8 oversubscribed ranks are not "
             "performance numbers; the 2-rank columns are on 2 real cores.", "",
             "Migration, like with like: *moved per 100 steps* is the same measure for every "
             "method, atoms whose owner rank changed between dumps 100 steps apart (rebalancing "
             "and ordinary exchange together; rcb rebalances only when its imbalance exceeds "
             "1.05, so its mean is a few large repartitions plus the exchange in between). "
             "*VD3 migrated per rebalance* is the fix's own count (atoms sent by the exchange "
             "right after a move), which rcb does not report: compare rcb with VD3 in the "
             "'moved per 100 steps' columns only. Neither counts the balancing at setup "
             "(fix balance balances at setup; VD3 with *initial* too, its setup migration is "
             "the last column). 'From step 600' leaves out the start, where VD3 without "
             "*initial* walks its generators from the brick centres into the matter.", "",
             "Regenerate: `LAMMPS_PLUGIN_PATH=<plugins> build/venv/bin/python "
             "bench/vd3/run_bench.py` (`--methods vd3flow vd3bal` reruns only those). "
             "What was tried and measured: bench/vd3/README.md.", ""]
    for problem in PROBLEMS:
        lines += [f"## {problem}", "",
                  "| method | imbalance mean / final | ghost max / mean over ranks (mean over run) "
                  "| moved per 100 "
                  "steps (mean) | moved per 100 steps from step 600 | VD3 migrated per rebalance "
                  "(mean) | rebalance time 8 ranks s (% of loop; in the run only) | loop 8 ranks s "
                  "| loop 2 ranks s "
                  "| rebalance % of loop, 2 ranks (in the run only) | VD3 migrated at setup |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for method in METHODS:
            key = f"{problem}/{method}"
            if key not in data["runs"]:
                continue
            r = data["runs"][key]
            mv = r.get("moved_per_100", [0])
            mig = r.get("migrated_per_rebalance")
            cost, cost2 = r.get("rebalance_time"), r.get("rebalance_time_2ranks")
            run8 = (f"; {100 * (cost - r['rebalance_setup']) / r['loop_total']:.1f} %"
                    if cost is not None and r.get("rebalance_setup") is not None else "")
            run2 = (f" ({100 * (cost2 - r['rebalance_setup_2ranks']) / r['loop_2ranks']:.1f} %)"
                    if cost2 is not None and r.get("rebalance_setup_2ranks") is not None else "")
            cells = [LABEL[method], f"{np.mean(r['imbalance']):.3f} / {r['imbalance'][-1]:.3f}",
                     f"{np.mean(r['ghost_max']):.0f} / {np.mean(r['ghost_ave']):.0f}",
                     f"{np.mean(mv):.1f}",
                     f"{np.mean(mv[STEADY:]):.1f}", f"{np.mean(mig):.1f}" if mig else "-",
                     f"{cost:.3f} ({100 * cost / r['loop_total']:.1f} %{run8})" if cost is not None else "-",
                     f"{r['loop_total']:.2f}", f"{r['loop_2ranks']:.2f}",
                     f"{100 * cost2 / r['loop_2ranks']:.1f} %{run2}" if cost2 is not None else "-",
                     f"{r['migrated_setup']:.0f}" if "migrated_setup" in r else "-"]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Targets: " + LABEL[TARGET] + " vs rcb (neigh)", "",
              "| problem | imbalance mean (rcb) | moved per 100 steps (rcb; ratio, target <= 0.2) "
              "| ghost max (rcb) | ghost mean (rcb) | rebalance % of loop, 8 / 2 ranks (in the "
              "run only; target <= 5) | wait for the slowest rank at the moves' start, % of "
              "loop, 8 / 2 ranks (not in the rebalance time) |", "|---|---|---|---|---|---|---|"]
    for problem in PROBLEMS:
        v, r = data["runs"].get(f"{problem}/{TARGET}"), data["runs"].get(f"{problem}/rcb")
        if not v or not r:
            continue
        mv, mr = np.mean(v["moved_per_100"]), np.mean(r["moved_per_100"])
        c8 = 100 * v["rebalance_time"] / v["loop_total"]
        c8r = 100 * (v["rebalance_time"] - v["rebalance_setup"]) / v["loop_total"]
        c2 = 100 * v["rebalance_time_2ranks"] / v["loop_2ranks"]
        c2r = 100 * (v["rebalance_time_2ranks"] - v["rebalance_setup_2ranks"]) / v["loop_2ranks"]
        lines.append(f"| {problem} | {np.mean(v['imbalance']):.3f} ({np.mean(r['imbalance']):.3f}) "
                     f"| {mv:.1f} ({mr:.1f}; {mv / mr:.2f}) "
                     f"| {np.mean(v['ghost_max']):.1f} ({np.mean(r['ghost_max']):.1f}) "
                     f"| {np.mean(v['ghost_ave']):.1f} ({np.mean(r['ghost_ave']):.1f}) "
                     f"| {c8:.1f} ({c8r:.1f}) / {c2:.1f} ({c2r:.1f}) "
                     f"| {wait(v, 'rebalance_wait', 'loop_total')} / "
                     f"{wait(v, 'rebalance_wait_2ranks', 'loop_2ranks')} |")
    lines += ["", "![imbalance, ghosts, migration](vd3_bench.png)", "",
              "Cells of the recommended setting (" + ", ".join(f"cells_{p}.png" for p in PROBLEMS)
              + f"; steps {', '.join(map(str, PICTURE_STEPS))}) are written to bench/out/vd3/ "
              "by a full run (not kept in git).", ""]
    (OUT / "results.md").write_text("\n".join(lines))


if __name__ == "__main__":
    main()
