"""Shared input pieces: a box filled with a square (2-D) lattice of spacing dx whose points
sit at (i + 1/2) dx from the origin (so that the origin is a cell corner, symmetric for blasts
and implosions), one particle type of density rho0."""
import numpy as np

from csph_vd3.cases.methods import Material


def box_lattice(meth, lo, hi, dx, boundary, rho0, gamma, zw=None, eos=None):
    """Input lines creating the box [lo, hi] (2 tuples of 2-D extents) filled with the
    lattice, type 1, mass rho0 dx^2; returns (text, mats)."""
    mats = {1: Material(rho0 * dx * dx, gamma, eos)}
    out = [meth.preamble(2),
           f"boundary {boundary}\n",
           f"region box block {float(lo[0])!r} {float(hi[0])!r} {float(lo[1])!r} {float(hi[1])!r} {float(-0.5 * dx)!r} {float(0.5 * dx)!r} units box\n",
           "create_box 1 box\n",
           f"lattice sq {float(dx ** -2)!r} origin 0.5 0.5 0.0\n",
           "create_atoms 1 box\n",
           meth.materials(mats)]
    return "".join(out), mats


def lattice_points(lo, hi, dx):
    """The lattice points box_lattice creates (for counting particles in a region)."""
    xs = (np.arange(np.ceil(lo[0] / dx - 0.5), np.floor(hi[0] / dx - 0.5) + 1) + 0.5) * dx
    ys = (np.arange(np.ceil(lo[1] / dx - 0.5), np.floor(hi[1] / dx - 0.5) + 1) + 0.5) * dx
    xs = xs[(xs >= lo[0]) & (xs < hi[0])]
    ys = ys[(ys >= lo[1]) & (ys < hi[1])]
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return X.ravel(), Y.ravel()


def radial_bins(r, f, weights, dr, rmax):
    """Weighted mean of f in radial shells of width dr: (centres, means); empty shells dropped."""
    edges = np.arange(0.0, rmax + dr, dr)
    k = np.digitize(r, edges) - 1
    ok = (k >= 0) & (k < len(edges) - 1)
    s = np.bincount(k[ok], weights=(weights * f)[ok], minlength=len(edges) - 1)
    w = np.bincount(k[ok], weights=weights[ok], minlength=len(edges) - 1)
    c = 0.5 * (edges[1:] + edges[:-1])
    m = w > 0
    return c[m], s[m] / w[m]
