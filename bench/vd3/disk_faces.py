"""The cells of the 2-d disk of in.vd3_sparse against its radial flow (sparse.py runs with a
cells file): per snapshot, the cells lying inside the disk (every vertex within 1.3 starting
radii of its centre), the length of the faces within the starting radius R0, and the radial
flux through them, the integral of |u.n| over those faces for the homologous expansion
u = r/R0 (faces along the radius carry none).

    LAMMPS_PLUGIN_PATH=build/plugins build/venv/bin/python bench/vd3/sparse.py --scenes disk \\
        --no-save --args "cells cells.txt" --tag T [--jitter S]
    build/venv/bin/python bench/vd3/disk_faces.py T [T ...] [--steps 0 1500 3000]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from sparse import RUNS    # noqa: E402

A = (2 / (0.8 * 3 ** 0.5)) ** 0.5            # lattice hex 0.8 (2-d): spacing in x
L = np.array([120 * A, 70 * A * 3 ** 0.5])    # region box 0 120 0 70 (lattice units)
C = np.array([60 * A, 35 * A * 3 ** 0.5])     # cylinder 60 35 27.8
R0 = 27.8 * A


def cells(path):
    """{step: [(rank, vertices, faces)]} of a cells file (doc/fix_vd3_balance.rst, cells)"""
    snaps, lines, i = {}, path.read_text().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            snaps[int(lines[i + 1])] = cur = []
            i += 2
        elif lines[i].startswith("cell"):
            t = lines[i].split()
            nv, nf = int(t[6]), int(t[7])
            v = np.array([[float(c) for c in lines[i + 1 + k].split()] for k in range(nv)])
            f = [[int(c) for c in lines[i + 1 + nv + k].split()] for k in range(nf)]
            cur.append((int(t[1]), v, f))
            i += 1 + nv + nf
        else:
            i += 1
    return snaps


def near(p):
    """p moved by whole periods to within half a period of the disk's centre"""
    return p - L * np.round((p - C) / L)


def measure(snap, n=200):
    inside, length, flux = 0, 0.0, 0.0
    for _, v, faces in snap:
        low = v[:, 2] < 0    # the 2-d cells are prisms: their lower vertices
        if np.all(np.linalg.norm(near(v[low, :2]) - C, axis=1) < 1.3 * R0):
            inside += 1
        for f in faces:
            ends = [k for k in f[2:] if low[k]]
            if len(ends) != 2:
                continue
            p, q = v[ends[0], :2], v[ends[1], :2]
            shift = near((p + q) / 2) - (p + q) / 2
            p, q = p + shift, q + shift
            e = (q - p) / np.linalg.norm(q - p)
            pts = p + np.outer((np.arange(n) + 0.5) / n, q - p) - C
            m = np.linalg.norm(pts, axis=1) < R0
            dl = np.linalg.norm(q - p) / n
            length += dl * m.sum()
            flux += dl * np.sum(m * np.abs(pts @ np.array([-e[1], e[0]]))) / R0
    return inside, length / 2, flux / 2    # every face is seen from both cells


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("tags", nargs="+")
    ap.add_argument("--steps", nargs="+", type=int, default=[0, 1500, 3000])
    a = ap.parse_args()
    for tag in a.tags:
        snaps = cells(RUNS / f"sparse_disk_{tag}" / "cells.txt")
        out = []
        for s in a.steps:
            inside, length, flux = measure(snaps[s])
            out.append(f"step {s}: {inside} cells inside, faces {length:.0f}, radial flux {flux:.1f}")
        print(f"{tag}: " + "; ".join(out))


if __name__ == "__main__":
    main()
