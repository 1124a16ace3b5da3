#!/usr/bin/env python
"""Maps of the wire example: density and broken pairs per particle at the dump times
(dump.wire.<step>, dump.wire.final) and the fragments of the final state (dump.wire.final, cluster ids of
compute cluster/atom), run after `lmp -in in.csph_wire` in this folder. PNGs go to out/
(ignored by git): out/wire_density.png, out/wire_fragments.png.

    build/venv/bin/python examples/csph_wire/plot_wire.py
"""
from pathlib import Path

import numpy as np

from csph_vd3.cases.measure import read_dump

HERE = Path.cwd()


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = HERE / "out"
    out.mkdir(exist_ok=True)
    frames = sorted(HERE.glob("dump.wire.[0-9]*"), key=lambda p: int(p.suffix[1:]))
    frames += [HERE / "dump.wire.final"] if (HERE / "dump.wire.final").exists() else []
    if frames:
        fig, axes = plt.subplots(2, len(frames), figsize=(3.2 * len(frames), 6.4), squeeze=False)
        for k, p in enumerate(frames):
            d = read_dump(p)
            x, y = d["x"] * 1e6, d["y"] * 1e6
            for row, (col, cmap, label) in enumerate(((d["d_csph_rho"], "viridis", "density (kg/m^3)"),
                                                      (d["d_csph_broken"], "magma", "broken pairs"))):
                ax = axes[row][k]
                sc = ax.scatter(x, y, c=col, s=0.3, cmap=cmap, rasterized=True)
                ax.set_aspect("equal")
                ax.set_title(f"step {d['_step']}", fontsize=8)
                ax.tick_params(labelsize=6)
                fig.colorbar(sc, ax=ax, shrink=0.7).set_label(label, fontsize=6)
        fig.tight_layout()
        fig.savefig(out / "wire_density.png", dpi=110)
        print(f"wrote {out / 'wire_density.png'}")
    final = HERE / "dump.wire.final"
    if final.exists():
        d = read_dump(final)
        ids, inv, size = np.unique(d["c_cl"], return_inverse=True, return_counts=True)
        colour = np.random.default_rng(7).random(len(ids))[inv]
        single = size[inv] == 1
        fig, ax = plt.subplots(figsize=(6, 6))
        ax.scatter(d["x"][~single] * 1e6, d["y"][~single] * 1e6, c=colour[~single], s=0.5,
                   cmap="tab20", rasterized=True)
        ax.scatter(d["x"][single] * 1e6, d["y"][single] * 1e6, c="k", s=0.3, rasterized=True)
        ax.set_aspect("equal")
        ax.set_xlabel("x (um)")
        ax.set_ylabel("y (um)")
        ax.set_title(f"fragments: {int(np.sum(size > 1))} of 2+ particles (colours), "
                     f"{int(np.sum(size == 1))} single (black)", fontsize=9)
        fig.tight_layout()
        fig.savefig(out / "wire_fragments.png", dpi=80)
        print(f"wrote {out / 'wire_fragments.png'}")


if __name__ == "__main__":
    main()
