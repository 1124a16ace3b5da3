#!/usr/bin/env python
"""Where the Sedov blast's L1(rho) comes from: the volume-weighted L1 of the final density split
into zones of l = r/R (R the exact shock radius at the final time), the binned density peak
(exact 6), and the same split for the exact profile smoothed by the default's smallest kernel
(Wendland C2 at h = 1.6 dx, the pair_coeff h that hmin 1 keeps at the shock): the error a kernel
of that width makes on the exact shell alone, and its half-height radius (the case's front
measure); for the run also L1(rho) against the exact density moved to the measured front, and
the share of the energy inside r < R/2 (the hot centre) against the exact share.
Usage:
  build/venv/bin/python bench/csph_verification/sedov_zones.py                  # 2-D, 20 30 40 60
  build/venv/bin/python bench/csph_verification/sedov_zones.py --case sedov_3d --res 12 16 20 24
  build/venv/bin/python bench/csph_verification/sedov_zones.py --smoothed-only --res 60 120 240
  build/venv/bin/python bench/csph_verification/sedov_zones.py --res 60 120 --r-dep 0.05
  build/venv/bin/python bench/csph_verification/sedov_zones.py --res 60 --pair "h adaptive 1.6 hmin 1 hmax 4"
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from csph_vd3.cases import run_case  # noqa: E402
from csph_vd3.cases import sedov  # noqa: E402
from csph_vd3.cases.lattice import radial_bins  # noqa: E402
from csph_vd3.cases.methods import CSPHDefaultVariant  # noqa: E402
from csph_vd3.exact import sedov as exact  # noqa: E402

ZONES = ((0.0, 0.5), (0.5, 0.8), (0.8, 0.95), (0.95, 1.05), (1.05, 1.3))


def split(r, dev, R):
    """Sum of dev over each zone of l = r/R."""
    l = r / R
    return [float(np.sum(dev[(l >= a) & (l < b)])) for a, b in ZONES]


def smoothed_exact(case, resolution, n_r=721, n_k=41):
    """(zones, total, peak) of L1(rho) of the exact profile averaged over the kernel of
    h = 1.6 dx (quadrature on an n_k^d grid over its support), over r <= WINDOW."""
    d, g = sedov.CASES[case], sedov.GAMMAS[case]
    t = sedov.t_end(g, d)
    R = exact.shock_radius(t, d=d, gamma=g)
    h = 1.6 / resolution
    q = np.linspace(-2 * h, 2 * h, n_k)
    grid = np.meshgrid(*([q] * d), indexing="ij")
    s = np.sqrt(sum(x * x for x in grid)) / h
    w = np.clip(1 - s / 2, 0, None) ** 4 * (1 + 2 * s)    # Wendland C2, support 2h
    w /= w.sum()
    r0 = np.linspace(0.0, sedov.WINDOW, n_r)
    rs = np.array([np.sum(w * exact.sample(np.sqrt((a + grid[0]) ** 2 + sum(x * x for x in grid[1:])),
                                           t, d=d, gamma=g)[0]) for a in r0])
    rex = exact.sample(r0, t, d=d, gamma=g)[0]
    shell = r0 ** (d - 1)
    norm = np.trapezoid(shell, r0)
    err = np.abs(rs - rex) * shell / norm
    l = r0 / R
    zones = [float(np.trapezoid(np.where((l >= a) & (l < b), err, 0.0), r0)) for a, b in ZONES]
    # the half-height radius (the case's front measure) of the smoothed profile
    k = int(np.argmax(rs))
    half = 0.5 * (rs[k] + 1.0)
    j = k + int(np.argmax(rs[k:] < half))
    r_half = r0[j - 1] + (rs[j - 1] - half) / (rs[j - 1] - rs[j]) * (r0[j] - r0[j - 1])
    return zones, float(np.trapezoid(err, r0)), float(rs.max()), float(r_half / R)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="sedov", choices=sorted(sedov.CASES))
    ap.add_argument("--method", default="csph-default")
    ap.add_argument("--res", nargs="*", type=int, default=[20, 30, 40, 60])
    ap.add_argument("--r-dep", type=float, default=None,
                    help="deposit radius instead of the case's R_DEP (0.1 in 2-D, 0.125 in 3-D)")
    ap.add_argument("--pair", default=None,
                    help="keywords of pair_style csph for a csph-default variant, e.g. 'h adaptive "
                         "1.6 hmin 1 hmax 4' (a diagnostic: the cases' default stays)")
    ap.add_argument("--smoothed-only", action="store_true", help="only the smoothed exact profile")
    a = ap.parse_args()
    d = sedov.CASES[a.case]
    head = " ".join(f"[{lo:g},{hi:g})" for lo, hi in ZONES)
    print(f"{a.case} (deposit radius {a.r_dep or sedov.R_DEP[d]}): volume-weighted L1(rho) by zone of r/R: {head}")
    for res in a.res:
        zs, tot, peak, r_half = smoothed_exact(a.case, res)
        print(f"  res {res:4d} exact smoothed (h = 1.6 dx): L1 {tot:.4f} zones "
              + " ".join(f"{z:.4f}" for z in zs) + f"  peak {peak:.3f}, R_half/R {r_half:.4f}")
        if a.smoothed_only:
            continue
        m = run_case(a.case, CSPHDefaultVariant(a.pair) if a.pair else a.method, res, r_dep=a.r_dep)
        p = m.profile
        r, rho = p["x"], p["rho"]
        vol = (1.0 / res) ** d / rho
        win = r <= sedov.WINDOW
        dev = np.where(win, vol * np.abs(rho - p["rho_ex"]), 0.0) / np.sum(vol[win])
        zs = split(r, dev, m.extra["R_exact"])
        c, rb = radial_bins(r, rho, vol, 1.0 / res, sedov.WINDOW)
        # against the exact density moved to the measured front (rho_ex(r R / R_num))
        s = m.extra["R_exact"] / m.extra["R_num"]
        moved = exact.sample(r * s, m.t_final, d=d, gamma=sedov.GAMMAS[a.case])[0]
        l1_moved = float(np.sum((vol * np.abs(rho - moved))[win]) / np.sum(vol[win]))
        # the share of the blast energy inside r < R/2 (run and exact)
        g, R = sedov.GAMMAS[a.case], m.extra["R_exact"]
        e_tot = (1.0 / res) ** d * (0.5 * rho * p["u"] ** 2 + p["p"] / (g - 1.0)) / rho
        inner = r < 0.5 * R
        rr = np.linspace(0.0, 0.5 * R, 20001)
        er, eu, ep = exact.sample(rr, m.t_final, d=d, gamma=g)
        shell = 2 * np.pi * rr if d == 2 else 4 * np.pi * rr * rr
        e_in_exact = float(np.trapezoid((0.5 * er * eu * eu + ep / (g - 1.0)) * shell, rr)) / sedov.E_BLAST
        print(f"  res {res:4d} {m.method}: L1 {m.l1['rho']:.4f} zones " + " ".join(f"{z:.4f}" for z in zs)
              + f"  binned peak {rb.max():.3f}, R_num/R {1.0 / s:.4f}; L1 against the exact "
              f"profile moved to R_num {l1_moved:.4f}; energy in r < R/2 {e_tot[inner].sum() / e_tot.sum():.4f}"
              f" (exact {e_in_exact:.4f})", flush=True)


if __name__ == "__main__":
    main()
