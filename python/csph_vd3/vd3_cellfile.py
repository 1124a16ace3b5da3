"""Read the cell file of fix vd3/balance (keyword `cells`) and draw cells over particles.

    python -m csph_vd3.vd3_cellfile cells.txt [--dump atoms.dump] [--step N] [-o cells.png]

The cells file holds snapshots: an ITEM line, the timestep, then per rank
`cell rank gx gy gz weight nverts nfaces`, nverts vertex lines and nfaces face lines
`neighbour n v0 .. v(n-1)`. The plot is the x-y projection of the faces between different cells (for 2-d and
slab runs, whose cells are prisms, these are the cell edges), drawn with periodic images so
that cells crossing a periodic face show on both sides. Particles come from
a LAMMPS text dump with columns x y and, if present, the owner rank (f_ID of fix vd3/balance
or c_ID of compute property/atom proc), used for their colour.
"""
import argparse
from pathlib import Path

import numpy as np


def read_cells(path):
    """{timestep: [dict(rank, g, weight, verts (n,3), faces [(nbr, [idx])])]}."""
    snaps, lines = {}, Path(path).read_text().splitlines()
    i, step = 0, None
    while i < len(lines):
        line = lines[i]
        if line.startswith("ITEM:"):
            step = int(lines[i + 1])
            snaps[step] = []
            i += 2
            continue
        if line.startswith("cell "):
            w = line.split()
            nv, nf = int(w[6]), int(w[7])
            verts = np.array([[float(v) for v in lines[i + 1 + k].split()] for k in range(nv)])
            faces = []
            for k in range(nf):
                f = [int(v) for v in lines[i + 1 + nv + k].split()]
                faces.append((f[0], f[2:2 + f[1]]))
            snaps[step].append({"rank": int(w[1]), "g": np.array([float(v) for v in w[2:5]]),
                                "weight": float(w[5]), "verts": verts, "faces": faces})
            i += 1 + nv + nf
            continue
        i += 1
    return snaps


def read_dump(path, step=None):
    """(box lo, box hi, columns dict) of one snapshot of a LAMMPS text dump (last if step None)."""
    lines = Path(path).read_text().splitlines()
    found, i = None, 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            t = int(lines[i + 1])
            n = int(lines[i + 3])
            lo, hi = [], []
            for k in range(3):
                a, b = lines[i + 5 + k].split()[:2]
                lo.append(float(a))
                hi.append(float(b))
            flags = (lines[i + 4].split()[3:6] + ["pp"] * 3)[:3]
            cols = lines[i + 8].split()[2:]
            data = np.array([[float(v) for v in l.split()] for l in lines[i + 9:i + 9 + n]])
            if step is None or t == step:
                found = (np.array(lo), np.array(hi), {c: data[:, j] for j, c in enumerate(cols)})
                # vd3 stores atoms unwrapped in their cell: wrap periodic coordinates back
                for k, c in enumerate("xyz"):
                    if c in found[2] and flags[k] == "pp":
                        found[2][c] = lo[k] + np.mod(found[2][c] - lo[k], hi[k] - lo[k])
            i += 9 + n
        else:
            i += 1
    return found


def hull(points):
    """Convex hull of 2-d points (monotone chain), counter-clockwise."""
    pts = sorted(map(tuple, np.round(points, 12)))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def draw(ax, cells, dump=None, box=None, title=None, size=2):
    """Draw the cells (one colour per rank, generators as +) over the particles of `dump`
    (read_dump(), coloured by owner) on the matplotlib axes `ax`."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    cmap = plt.get_cmap("tab10" if len(cells) <= 10 else "tab20")
    if dump is not None:
        lo, hi, cols = dump
        box = (lo, hi)
        owner = next((cols[c] for c in cols if c.startswith(("f_", "c_"))), None)
        colour = [cmap(int(o) % cmap.N) for o in owner] if owner is not None else "k"
        ax.scatter(cols["x"], cols["y"], s=size, c=colour, linewidths=0)
    if box is None:
        allv = np.vstack([c["verts"] for c in cells if len(c["verts"])])
        box = (allv.min(axis=0), allv.max(axis=0))
    lo, hi = box
    L = hi - lo
    for c in cells:
        if not len(c["verts"]):
            continue
        # faces to other cells only: faces to the cell's own periodic image and walls are
        # not decomposition boundaries
        for sx in (-1, 0, 1):
            for sy in (-1, 0, 1):
                shift = np.array([sx * L[0], sy * L[1]])
                for nbr, idx in c["faces"]:
                    if nbr < 0 or nbr == c["rank"]:
                        continue
                    p = c["verts"][idx][:, :2] + shift
                    ax.add_patch(Polygon(p, closed=True, fill=False, lw=1.2,
                                         ec=cmap(c["rank"] % cmap.N)))
        ax.plot(c["g"][0], c["g"][1], "k+", ms=8)
        ax.annotate(str(c["rank"]), c["g"][:2], textcoords="offset points", xytext=(4, 4))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_title(title or "vd3 cells")


def plot(cells, out, dump=None, box=None, title=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 7))
    draw(ax, cells, dump, box, title)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cells")
    ap.add_argument("--dump")
    ap.add_argument("--step", type=int)
    ap.add_argument("-o", "--output", default="cells.png")
    a = ap.parse_args()
    snaps = read_cells(a.cells)
    step = a.step if a.step is not None else max(snaps)
    dump = read_dump(a.dump, step) if a.dump else None
    Path(a.output).parent.mkdir(parents=True, exist_ok=True)
    plot(snaps[step], a.output, dump, title=f"vd3 cells, step {step}")
    print(f"wrote {a.output} (step {step}, {len(snaps[step])} cells)")


if __name__ == "__main__":
    main()
