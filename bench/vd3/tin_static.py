"""The static balancing test, scaled down (bench/vd3/in.vd3_tin_static): a CSPH tin slab at rest,
periodic, 48 x 48 x 4 particles, decomposed in x-y (vd3 slab z), on 8, 16, 32 and 64 ranks
(oversubscribed on the cores there are). The generators start bunched in 0.1-0.4 of the box
along x and y; fix vd3/balance (defaults, every 10 steps) balances them. Per rank, before and
after: pair interactions (LAMMPS's Neighs line: the work of pair csph), owned and ghost atoms
(the forward communication of every step moves the ghosts), forward messages (vd3 stats);
next to comm brick's uniform grid on the same ranks. Ranks share cores here, so work and
messages are reported, not wall times.

    build/venv/bin/python bench/vd3/tin_static.py [--ranks 8 16] [--nx 48] [--steps 50]

Table to bench/vd3/results/tin_static.md and .json; figure to bench/out/vd3/tin_static.png.
"""
import argparse
import json
import random
import re
from pathlib import Path

from csph_vd3.paths import BENCH_OUT, BUILD
from csph_vd3.run_stats import STAT
from csph_vd3.runner import run_lammps

DECK = (Path(__file__).resolve().parent / "in.vd3_tin_static").read_text()
OUT = Path(__file__).resolve().parent / "results"
FIGURES = BENCH_OUT / "vd3"
DX = 1.0e-3

FWD = re.compile(r"vd3 stats: forward comm messages per rank (\S+) mean (\d+) max")


def bunched(nprocs, nx, seed=3):
    """nprocs generators in [0.1, 0.4] of the box along x and y, mid-plane in z"""
    rng = random.Random(seed)
    L = nx * DX
    return "".join(f"{(0.1 + 0.3 * rng.random()) * L:.9g} {(0.1 + 0.3 * rng.random()) * L:.9g} "
                   f"{2 * DX:.9g}\n" for _ in range(nprocs))


def measure(text):
    """the last Nlocal/Nghost/Neighs lines of text and the forward messages after it"""
    out = {}
    for name, ave, most, least in STAT.findall(text):
        out[name] = (float(ave), float(most), float(least))
    fwd = FWD.findall(text)
    row = {"work_mean": out["Neighs"][0], "work_max": out["Neighs"][1],
           "work_min": out["Neighs"][2], "owned_max": out["Nlocal"][1],
           "owned_min": out["Nlocal"][2], "ghost_mean": out["Nghost"][0],
           "ghost_max": out["Nghost"][1]}
    row["work_imbalance"] = row["work_max"] / row["work_mean"]
    if fwd:
        row["fwd_msg_mean"], row["fwd_msg_max"] = float(fwd[-1][0]), float(fwd[-1][1])
    return row


def run_case(nprocs, nx, steps):
    cwd = BUILD / "bench-runs" / "vd3_tin_static" / f"p{nprocs}"
    cwd.mkdir(parents=True, exist_ok=True)
    (cwd / "gens.txt").write_text(bunched(nprocs, nx))
    res = run_lammps(DECK, nprocs=nprocs, cwd=cwd,
                     variables={"method": "vd3", "nx": nx, "nsteps": steps})
    if not res.ok:
        raise RuntimeError(res.stdout[-3000:] + res.stderr[-2000:])
    head, tail = res.stdout.split("MEASURED before")
    mid, after = tail.split("MEASURED after")
    before = measure(head + mid[:mid.find("Loop time")])    # the stats printed after it
    row = {"ranks": nprocs, "before": before, "after": measure(tail)}
    ref = run_lammps(DECK, nprocs=nprocs, cwd=cwd / "brick", variables={"method": "brick", "nx": nx})
    if not ref.ok:
        raise RuntimeError(ref.stdout[-3000:])
    row["brick"] = measure(ref.stdout)
    return row


def table(rows, nx, steps):
    lines = [
        "# Static balancing of a CSPH tin slab at rest (the seed's test, scaled down)", "",
        f"{nx} x {nx} x 4 particles of 1 mm (beta-tin, Mie-Grueneisen `Sn` of potentials/csph.eos, "
        "pair csph h fixed 1.6 mm), periodic, decomposed in x-y (`vd3 slab z`). Start: the "
        "generators bunched in 0.1-0.4 of the box along x and y. Then `fix b all vd3/balance 10` "
        f"(defaults) for {steps} steps. Work = pair interactions per rank (LAMMPS's Neighs), "
        "exchange volume = ghost atoms per rank (each step's forward communication carries them) "
        "and forward messages per rank (`vd3 stats`); brick = `comm_style brick`, uniform "
        "P x Q x 1 grid on the same ranks. Ranks oversubscribed on 2 cores: no wall times.", "",
        "| ranks | work max/mean before | after | brick | min/mean before | after | "
        "ghosts/rank mean (max) before | after | brick | fwd messages/rank mean (max) before | after |",
        "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        b, a, k = r["before"], r["after"], r["brick"]
        lines.append(
            f"| {r['ranks']} | {b['work_imbalance']:.3f} | {a['work_imbalance']:.3f} | "
            f"{k['work_imbalance']:.3f} | {b['work_min'] / b['work_mean']:.3f} | "
            f"{a['work_min'] / a['work_mean']:.3f} | {b['ghost_mean']:.0f} ({b['ghost_max']:.0f}) | "
            f"{a['ghost_mean']:.0f} ({a['ghost_max']:.0f}) | {k['ghost_mean']:.0f} "
            f"({k['ghost_max']:.0f}) | {b['fwd_msg_mean']:.2f} ({b['fwd_msg_max']:.0f}) | "
            f"{a['fwd_msg_mean']:.2f} ({a['fwd_msg_max']:.0f}) |")
    lines += [
        "", "Pair interactions per rank, mean over ranks: " + ", ".join(
            f"{r['ranks']} ranks {r['after']['work_mean']:.0f}" for r in rows) + ".",
        "The seed measured wall-time shares on 128 real ranks (SPH 52.6 % -> 87.3 %, exchange "
        "44.2 % -> 11.6 % of a step before -> after balancing); on shared cores the comparable "
        "figures are the work imbalance (max/mean: the share of a step the slowest rank adds) "
        "and the ghost and message counts above.", "",
        "Figure: bench/out/vd3/tin_static.png (ignored by git).", "",
        "Regenerate: `build/venv/bin/python bench/vd3/tin_static.py` "
        "(a few minutes on 2 cores).", ""]
    return "\n".join(lines)


def figure(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    FIGURES.mkdir(parents=True, exist_ok=True)
    P = [r["ranks"] for r in rows]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for key, label, st in (("before", "vd3 before", "o--"), ("after", "vd3 after", "o-"),
                           ("brick", "brick", "s:")):
        ax[0].semilogx(P, [r[key]["work_imbalance"] for r in rows], st, label=label, base=2)
        ax[1].semilogx(P, [r[key]["ghost_max"] for r in rows], st, label=label, base=2)
    ax[0].set_ylabel("pair interactions per rank, max/mean")
    ax[1].set_ylabel("ghost atoms per rank, max")
    for a in ax:
        a.set_xlabel("ranks")
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(FIGURES / "tin_static.png", dpi=90)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ranks", type=int, nargs="+", default=[8, 16, 32, 64])
    ap.add_argument("--nx", type=int, default=48)
    ap.add_argument("--steps", type=int, default=50)
    args = ap.parse_args()
    rows = [run_case(p, args.nx, args.steps) for p in args.ranks]
    OUT.mkdir(parents=True, exist_ok=True)
    text = table(rows, args.nx, args.steps)
    (OUT / "tin_static.md").write_text(text)
    (OUT / "tin_static.json").write_text(json.dumps(
        {"nx": args.nx, "steps": args.steps, "rows": rows}, indent=1) + "\n")
    figure(rows)
    print(text)


if __name__ == "__main__":
    main()
