#!/usr/bin/env python
"""Maps of the suspension example at the end of the run (dump.susp.1.final, and the gas-only
run dump.susp.0.final if present; written with `-var dump 1`): gas and particle density,
velocity in the material frame and material, around the transmitted wave.  Run in this folder
after `lmp -in in.csph_suspension -var dump 1`; writes out/suspension_maps.png (ignored by git).

    build/venv/bin/python examples/csph_suspension/plot_suspension.py [up [p1]]

up: the piston speed of the run (600 m/s): velocities are shown as vx + up; p1 the pressure of
the undisturbed gas (5.6e6 Pa): the window ends a little past where the pressure exceeds 2 p1.
"""
import sys
from pathlib import Path

import numpy as np

from csph_vd3.cases.measure import read_dump

HERE = Path.cwd()


def main():
    up = float(sys.argv[1]) if len(sys.argv) > 1 else 600.0
    p1 = float(sys.argv[2]) if len(sys.argv) > 2 else 5.6e6
    dumps = [p for p in (HERE / "dump.susp.1.final", HERE / "dump.susp.0.final") if p.exists()]
    if not dumps:
        print("no dump.susp.*.final: run with -var dump 1")
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    first = read_dump(dumps[0])
    p = first["c_state[2]"]
    # window: from the wall to a little past the transmitted front
    x_front = first["x"][p > 2.0 * p1].max()
    lo = first["x"].min()
    hi = x_front + 0.25 * (x_front - lo)
    rows = [("c_state[1]", "density (kg/m^3)", "viridis", True), ("vx", "vx + up (m/s)", "coolwarm", False),
            ("c_state[2]", "pressure (MPa)", "magma", False), ("type", "material (1 gas, 2 water)", "coolwarm", False)]
    width_in = 10.0
    height_in = width_in * (first["y"].max() - first["y"].min()) / (hi - lo)
    fig, axes = plt.subplots(len(rows) * len(dumps), 1, squeeze=False,
                             figsize=(width_in + 1.5, len(rows) * len(dumps) * (height_in + 0.45)))
    dx = np.sqrt((first["y"].max() - first["y"].min()) * (first["x"].max() - first["x"].min()) / len(first["x"]))
    size = (0.8 * width_in * 72.0 * dx / (hi - lo)) ** 2        # a marker of one spacing
    for n, path in enumerate(dumps):
        dd = read_dump(path)
        sel = (dd["x"] >= lo) & (dd["x"] <= hi)
        for k, (col, label, cmap, logc) in enumerate(rows):
            ax = axes[n * len(rows) + k][0]
            val = dd[col][sel].astype(float)
            if col == "vx":
                val = val + up
            if col == "c_state[2]":
                val = val / 1e6
            if logc:
                val = np.log10(val)
                label = "log10 " + label
            sc = ax.scatter(dd["x"][sel] * 1e6, dd["y"][sel] * 1e6, c=val, s=size, cmap=cmap,
                            marker="s", linewidths=0, rasterized=True)
            ax.set_aspect("equal")
            ax.set_xlim(lo * 1e6, hi * 1e6)
            ax.tick_params(labelsize=6)
            fig.colorbar(sc, ax=ax, pad=0.01, aspect=8).set_label(label, fontsize=6)
            ax.set_title(f"{'with particles' if '.1.' in path.name else 'gas only'}: {label}",
                         fontsize=7)
    axes[-1][0].set_xlabel("x (um, wall frame)", fontsize=7)
    out = HERE / "out"
    out.mkdir(exist_ok=True)
    fig.tight_layout()
    fig.savefig(out / "suspension_maps.png", dpi=110)
    print(f"wrote {out / 'suspension_maps.png'}")


if __name__ == "__main__":
    main()
