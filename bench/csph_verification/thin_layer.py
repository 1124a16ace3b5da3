#!/usr/bin/env python
"""The shocked air of the tin-air case (python/csph_vd3/cases/stiff.py, case tin_air) under
variants of the default: where its density error sits. For each variant (keywords added to
`pair_style csph`, '' for the default) and resolution (particles per mm): L1 of the air's
density by mass over the exact 6.49 kg/m^3 (the case's rho_air), the air's peak density, the
mean and rms of rho / rho_exact - 1 over the core of the layer (the middle 70 % between the tin
surface and the air shock), the particle-to-particle scatter there (rms of the difference from
the running mean of 9 particles in x, both for rho and for p), and the density of the air in
1-um bins from the tin surface (--bins).
Usage:
  build/venv/bin/python bench/csph_verification/thin_layer.py --res 200 400 \\
      --pair "" "ndensity kernel" "kernel wendland/c4"
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from csph_vd3.cases import stiff  # noqa: E402
from csph_vd3.cases.methods import CSPHDefaultVariant  # noqa: E402


def scatter(v, k=9):
    """rms of v less its running mean over k neighbours (ends left out)."""
    s = np.convolve(v, np.ones(k) / k, mode="same")
    return float(np.sqrt(np.mean((v - s)[k:-k] ** 2)))


def layer(m, bins=False):
    """The air layer's measures of one run (see the module doc)."""
    p, e = m.profile, m.extra
    air = p["rho"] < 100.0    # tin is at > 7000 kg/m^3
    x, rho, pr = p["x"][air], p["rho"][air], p["p"][air]
    xi, xs = e["interface_x"], e["air_shock_x"]
    core = (x > xi + 0.15 * (xs - xi)) & (x < xs - 0.15 * (xs - xi))
    o = np.argsort(x[core], kind="stable")
    d = rho[core][o] / e["air_rho_exact"] - 1.0
    dp = pr[core][o] / e["air_p_exact"] - 1.0
    out = {"L1_rho_air": m.l1["rho_air"], "L1_rho_tin": m.l1["rho"], "rho_max": e["air_rho_max"],
           "core_mean": float(d.mean()), "core_rms": float(np.sqrt(np.mean(d * d))),
           "rho_scatter": scatter(d), "p_scatter": scatter(dp)}
    if bins:
        b = np.floor((x - xi) / 1e-6).astype(int)
        keep = x < xs + 3e-6
        out["bins"] = " ".join(f"{k}:{rho[keep & (b == k)].mean():.2f}"
                               for k in range(b[keep].min(), b[keep].max() + 1) if np.any(keep & (b == k)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--res", nargs="+", type=int, default=[200, 400])
    ap.add_argument("--pair", nargs="+", default=["", "ndensity kernel", "kernel wendland/c4"])
    ap.add_argument("--bins", action="store_true", help="print the air density in 1-um bins")
    a = ap.parse_args()
    print("| pair_style csph ... | per mm | L1 rho_air | L1 rho tin | air rho max (exact 6.49) | "
          "core mean | core rms | rho scatter | p scatter |")
    print("|---|---|---|---|---|---|---|---|---|")
    for res in a.res:
        for extra in a.pair:
            r = layer(stiff.run("tin_air", CSPHDefaultVariant(extra), res), a.bins)
            print(f"| {extra or '(default)'} | {res} | {r['L1_rho_air']:.4f} | {r['L1_rho_tin']:.5f} | "
                  f"{r['rho_max']:.3f} | {r['core_mean']:+.4f} | {r['core_rms']:.4f} | "
                  f"{r['rho_scatter']:.4f} | {r['p_scatter']:.4f} |", flush=True)
            if a.bins:
                print(f"    bins (um from the tin surface: rho): {r['bins']}")


if __name__ == "__main__":
    main()
