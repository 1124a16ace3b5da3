"""Figures of the jet comparison (run_jet_vd3.py): the decomposition over time on the work ranks
(particles coloured by owner rank; for the VD3 runs the cells of the cells file drawn over them,
generators as +) at four steps, and the work imbalance (max/mean pairs per rank) and the time
per step of the three decompositions over the run.
Run after run_jet_vd3.py, in the folder it ran in:
    build/venv/bin/python plot_jet_vd3.py [out/jet_vd3.json]
Writes out/jet_vd3_cells.png and out/jet_vd3_work.png (out/ is ignored by git; the tracked
jet_vd3.png is the figure the README shows)."""
import argparse
import json
from pathlib import Path

import numpy as np

from csph_vd3.vd3_cellfile import draw, read_cells, read_dump


def dump_steps(path: Path) -> list[int]:
    lines = path.read_text().splitlines()
    return [int(lines[i + 1]) for i, ln in enumerate(lines) if ln.startswith("ITEM: TIMESTEP")]


def snapshots(steps: list[int], n: int = 4) -> list[int]:
    """n steps spread over the run, the first and the last included."""
    idx = np.linspace(0, len(steps) - 1, min(n, len(steps))).round().astype(int)
    return [steps[i] for i in idx]


def cells_figure(data: dict, png: Path):
    import matplotlib.pyplot as plt
    runs = data["work"]
    steps = snapshots(dump_steps(Path(next(iter(runs.values()))["folder"]) / "atoms.dump"))
    fig, axes = plt.subplots(len(runs), len(steps), figsize=(3.2 * len(steps), 3.4 * len(runs)),
                             squeeze=False)
    for row, (decomp, run) in zip(axes, runs.items()):
        folder = Path(run["folder"])
        cells = read_cells(folder / "cells.txt") if (folder / "cells.txt").exists() else {}
        for ax, step in zip(row, steps):
            dump = read_dump(folder / "atoms.dump", step)
            draw(ax, cells.get(step, []), dump, title=f"{decomp}, step {step}", size=0.6)
            ax.set_xlabel("x (m)")
            ax.tick_params(labelsize=6)
            ax.locator_params(nbins=4)
    fig.tight_layout()
    fig.savefig(png, dpi=70)
    plt.close(fig)
    # a palette of 64 colours (ten ranks' and the lines'): a quarter of the bytes
    from PIL import Image
    Image.open(png).convert("RGB").quantize(64).save(png, optimize=True)


def work_figure(data: dict, png: Path):
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    cost = data["cost_pair_step"]
    for decomp, w in data["work"].items():
        # the chunks of a full length (the last, cut by the end time, may be a few steps)
        keep = np.array(w["steps"]) == int(data["variables"]["chunk"])
        s = np.array(w["step"])[keep]
        ax[0].plot(s, (np.array(w["pairs_max"]) / np.array(w["pairs_mean"]))[keep], "o-", label=decomp)
        ax[1].plot(s, 1e3 * cost * np.array(w["pairs_max"])[keep], "o-", label=decomp)
        t = data["timed"][decomp]
        ax[2].plot(s, 1e3 * (np.array(t["loop"]) / np.array(t["steps"]))[keep], "o-", label=decomp)
    ax[0].set_ylabel(f"pairs per rank, max/mean ({data['work_np']} ranks)")
    ax[1].set_ylabel(f"estimated time per step (ms, {data['work_np']} ranks)")
    ax[2].set_ylabel(f"measured time per step (ms, {data['np']} ranks)")
    for a in ax:
        a.set_xlabel("step (end of chunk)")
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", nargs="?", default="out/jet_vd3.json")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    data = json.loads(Path(args.json).read_text())
    out = Path(args.json).parent
    cells_figure(data, out / "jet_vd3_cells.png")
    work_figure(data, out / "jet_vd3_work.png")
    print(f"wrote {out / 'jet_vd3_cells.png'} and {out / 'jet_vd3_work.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
