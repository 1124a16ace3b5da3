"""Figures of the gold-layer scene (in.csph_gold_layer): the material map and the pressure map of
a dump, in the frame of the sample, run after the input in the folder it ran in:
    build/venv/bin/python plot_gold_layer.py [dump.gold.final] [out/gold_layer.png]
(`-var dump 1` writes a dump at every record for maps at earlier times). The figure goes to out/
(ignored by git; the tracked gold_layer.png is the one the README shows)."""
import argparse
from pathlib import Path

import numpy as np

from csph_vd3.cases.measure import read_dump


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump", nargs="?", default="dump.gold.final")
    ap.add_argument("png", nargs="?", default="out/gold_layer.png")
    ap.add_argument("--pmax", type=float, default=20.0, help="top of the pressure scale (GPa)")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    d = read_dump(args.dump)
    x, y = d["x"] * 1e6, d["y"] * 1e6
    p = d["c_state[1]"] * 1e-9
    gold = d["type"] == 2
    png = Path(args.png)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(1, 2, figsize=(12, 3.9), sharey=True)
    spacing = np.sqrt(np.ptp(x) * np.ptp(y) / len(x))          # the lattice spacing (um)
    size = (1.4 * 72.0 * 4.6 * spacing / np.ptp(x)) ** 2        # markers of ~1.4 spacings on a 4.6 in panel: no gaps
    ax[0].scatter(x, y, c=gold.astype(float), s=size, lw=0,
                  cmap=ListedColormap(["#9ecae1", "#d4a017"]), vmin=0, vmax=1)
    ax[0].set_title(f"material: PMMA (blue), gold; {len(x)} particles, {int(gold.sum())} gold", fontsize=10)
    sc = ax[1].scatter(x, y, c=p, s=size, lw=0, cmap="inferno", vmin=0.0, vmax=args.pmax)
    ax[1].set_title(f"pressure at t = {d['_step']} steps", fontsize=10)
    fig.colorbar(sc, ax=ax, label="pressure (GPa)", shrink=0.8)
    for a in ax:
        a.set_aspect("equal")
        a.set_xlabel("x (um, rigid wall at 0)")
    ax[0].set_ylabel("y (um)")
    fig.savefig(png, dpi=72, bbox_inches="tight")
    plt.close(fig)
    print(f"figure: {png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
