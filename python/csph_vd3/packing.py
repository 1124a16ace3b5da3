"""Packings of equal disks in a 2-D strip periodic in y, for scenes with a layer of particles.

ballistic_deposition(): random sequential ballistic deposition with sticking on first contact
(off-lattice): each disk falls along -x from a uniformly random y
onto the floor x = 0 and stops where it first touches the floor or a disk already down; it
neither rolls nor moves afterwards. The packing fraction is an outcome of the process (a porous
layer with shadowed voids), not an input.

band_fraction(): the exact area fraction of the disks inside a band x0 <= x <= x1 of the strip
(the disks do not overlap, so the circle-band areas add).

    build/venv/bin/python -m csph_vd3.packing --d 9e-6 --width 7.2e-5 --height 3.6e-5 --seed 1
"""
import argparse
import math

import numpy as np


def _drop_heights(ys, centres, d, width):
    """Centre heights x at which disks falling at the positions ys stop: on the floor (d/2) or on
    the highest disk within a diameter of them in y (periodic images included)."""
    ys = np.atleast_1d(np.asarray(ys, float))
    x = np.full(ys.shape, 0.5 * d)
    if len(centres):
        c = np.asarray(centres)
        dy = np.abs(c[None, :, 1] - ys[:, None])
        dy = np.minimum(dy, width - dy)
        top = np.where(dy < d, c[None, :, 0] + np.sqrt(np.maximum(d * d - dy * dy, 0.0)), -np.inf)
        x = np.maximum(x, top.max(axis=1))
    return x


def ballistic_deposition(d, width, height, seed=1, max_disks=100000):
    """Deposit disks of diameter d in a strip of the given width (periodic in y) until no further
    disk could come to rest with its centre at or below `height` (the stopping height is above it
    at every y of a grid d/40 apart); return the centres (x, y) of the disks whose centre is at or below `height`, in the
    order they were deposited, as an (n, 2) array. The layer is then complete up to `height`."""
    if d <= 0 or width < d or height < 0.5 * d:
        raise ValueError("need d > 0, width >= d and height >= d/2")
    rng = np.random.default_rng(seed)
    # stopping heights on a fine grid of y, raised by each disk that lands (the layer's envelope)
    probe = np.linspace(0.0, width, max(64, int(40 * width / d)), endpoint=False)
    envelope = np.full(probe.shape, 0.5 * d)
    centres = []
    while len(centres) < max_disks:
        y = float(rng.uniform(0.0, width))
        x = float(_drop_heights(y, centres, d, width)[0])
        centres.append((x, y))
        envelope = np.maximum(envelope, _drop_heights(probe, [(x, y)], d, width))
        if envelope.min() > height:
            break
    else:
        raise RuntimeError(f"ballistic deposition: {max_disks} disks did not fill the layer")
    c = np.array(centres)
    return c[c[:, 0] <= height]


def _segment_below(u, r):
    """Area of a circle of radius r on the side x' < u of a chord at distance u from its centre."""
    u = np.clip(u, -r, r)
    return r * r * (0.5 * math.pi + np.arcsin(u / r)) + u * np.sqrt(r * r - u * u)


def band_fraction(centres, d, width, x0, x1):
    """Area fraction of the disks (non-overlapping) in the band x0 <= x <= x1 of the strip."""
    r = 0.5 * d
    c = np.asarray(centres, float).reshape(-1, 2)
    area = np.sum(_segment_below(x1 - c[:, 0], r) - _segment_below(x0 - c[:, 0], r))
    return float(area / (width * (x1 - x0)))


def min_gap(centres, d, width):
    """Smallest centre distance minus d over all pairs (periodic in y): >= 0 when no disks overlap."""
    c = np.asarray(centres, float)
    dx = c[:, None, 0] - c[None, :, 0]
    dy = np.abs(c[:, None, 1] - c[None, :, 1])
    dy = np.minimum(dy, width - dy)
    dist = np.hypot(dx, dy)
    np.fill_diagonal(dist, np.inf)
    return float(dist.min() - d)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d", type=float, required=True, help="disk diameter")
    ap.add_argument("--width", type=float, required=True, help="periodic width in y")
    ap.add_argument("--height", type=float, required=True, help="layer height")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args(argv)
    c = ballistic_deposition(a.d, a.width, a.height, a.seed)
    print(f"{len(c)} disks, packing fraction {band_fraction(c, a.d, a.width, 0.0, a.height):.4f} "
          f"in 0 <= x <= {a.height:g}, smallest gap {min_gap(c, a.d, a.width):.3g}")


if __name__ == "__main__":
    main()
