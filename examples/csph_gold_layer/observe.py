#!/usr/bin/env python
"""Shock speeds and pressures of the gold-layer scene against the mixture-Hugoniot estimate: run
after `lmp -in in.csph_gold_layer` in this folder (reads the log, log.lammps or the one given,
and profile.gold.txt), prints the GOLD lines and writes out/gold_profiles.png.

    build/venv/bin/python examples/csph_gold_layer/observe.py [log]

Measured from the y-averaged pressure profiles (bins of dx along x, every `every` steps), in
the frame of the sample (X = x + u0 t is a particle's initial position ahead of the shock):
* the front of a wave is the foremost bin above half of the estimated pressure of that wave;
* incident shock: Us from a line fit of the front through the PMMA ahead of the layer
  (X from 3 d to xa - d), its pressure the mean over 0.5 d to 1.5 d behind the front there;
* layer: the shock's mean speed through it, H / (t(xb) - t(xa)), the times at which the front
  crosses the floor xa and the exit face xb (linear interpolation between records), and its
  speed over each diameter of depth;
* transmitted shock: Us from a line fit of the front through the PMMA behind the layer (X from
  xb + 2 d, where the averaging window behind it has left the layer, to the end of the run),
  its pressure the mean over 0.5 d to 1.5 d behind the front over those records (the first
  plateau: the reverberations in the layer raise the pressure further behind).
The estimate (csph_vd3.exact.mixture.layer_match): the layer as a homogeneous gold-PMMA
mixture at the packing fraction of the lattice (gold particles / particles in xa <= x <= xb),
additive volumes at equal pressure, 1-D impedance match in and out of the layer.
"""
import re
import sys
from pathlib import Path

import numpy as np

from csph_vd3 import figures
from csph_vd3.exact.mixture import MieGruneisen, Mixture, layer_match
from csph_vd3.runner import parse_thermo, read_ave_chunk

HERE = Path.cwd()
# the entries PMMA and Au of potentials/csph.eos (the input's fix csph/eos lines)
PMMA = MieGruneisen(1185.0, 2572.0, 1.536, 0.97)
AU = MieGruneisen(19240.0, 3060.0, 1.57, 3.1)


def read_profiles(path):
    """{step: (bin centre x, count, mean pressure)} of the fix ave/chunk file."""
    return {s: (r[:, 1], r[:, 2], r[:, 3]) for s, r in read_ave_chunk(path)}


def front(X, p, thr):
    """Foremost position where the profile p(X) is above thr (linear between bins), or nan."""
    above = np.nonzero(p >= thr)[0]
    if len(above) == 0:
        return np.nan
    k = above[-1]
    if k + 1 >= len(p):
        return X[k]
    return X[k] + (X[k + 1] - X[k]) * (p[k] - thr) / (p[k] - p[k + 1])


def behind(X, p, xf, d):
    """Mean pressure over 0.5 d .. 1.5 d behind the front xf (bins with particles)."""
    sel = (X > xf - 1.5 * d) & (X < xf - 0.5 * d)
    return float(np.mean(p[sel])) if sel.any() else np.nan


def crossing(t, xf, x):
    """Time at which the front xf(t) (increasing) first reaches x, or nan."""
    k = np.nonzero(xf >= x)[0]
    if len(k) == 0 or k[0] == 0:
        return np.nan
    i = k[0]
    return t[i - 1] + (t[i] - t[i - 1]) * (x - xf[i - 1]) / (xf[i] - xf[i - 1])


def fit_speed(t, xf, lo, hi):
    sel = np.isfinite(xf) & (xf >= lo) & (xf <= hi)
    if sel.sum() < 3:
        return np.nan, sel
    return float(np.polyfit(t[sel], xf[sel], 1)[0]), sel


def main():
    log = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "log.lammps"
    text = log.read_text()
    m = re.search(r"^GOLD_SETUP particles (\d+) gold (\d+) disks (\d+) res (\S+) dx (\S+) phi (\S+) "
                  r"phigeo (\S+) xa (\S+) xb (\S+) Lx (\S+) W (\S+) u0 (\S+)", text, re.M)
    npart, ngold, ndisks = (int(m.group(k)) for k in (1, 2, 3))
    res, dx, phi, phigeo, xa, xb, lx, w, u0 = (float(m.group(k)) for k in range(4, 13))
    d = res * dx
    rows = [r for block in parse_thermo(text) for r in block]
    time_of = {int(r["Step"]): r["Time"] for r in rows}
    prof = read_profiles(HERE / "profile.gold.txt")
    steps = sorted(s for s in prof if s in time_of)
    t = np.array([time_of[s] for s in steps])

    est = layer_match(PMMA, Mixture((AU, PMMA), (phi, 1.0 - phi)), u0)
    est_geo = layer_match(PMMA, Mixture((AU, PMMA), (phigeo, 1.0 - phigeo)), u0)
    thr = {"inc": 0.5 * est["P1"], "lay": 0.5 * est["P1"], "tr": 0.5 * est["P3"]}
    fr = {k: np.full(len(t), np.nan) for k in thr}
    pb = {k: np.full(len(t), np.nan) for k in thr}
    for i, s in enumerate(steps):
        x, n, p = prof[s]
        X = x + u0 * t[i]
        for k, v in thr.items():
            fr[k][i] = front(X, np.where(n > 0, p, 0.0), v)
            pb[k][i] = behind(X[n > 0], p[n > 0], fr[k][i], d)

    us1, sel1 = fit_speed(t, fr["inc"], 3 * d, xa - d)
    p1 = float(np.mean(pb["inc"][sel1])) if sel1.any() else np.nan
    ta, tb = crossing(t, fr["lay"], xa), crossing(t, fr["lay"], xb)
    us2 = (xb - xa) / (tb - ta)
    # the front's speed over each diameter of depth into the layer
    depth = np.arange(0.0, (xb - xa) / d + 1e-9, 1.0)
    tk = [crossing(t, fr["lay"], xa + k * d) for k in depth]
    us2k = [d / (b - a) for a, b in zip(tk[:-1], tk[1:])]
    us3, sel3 = fit_speed(t, fr["tr"], xb + 2 * d, lx)
    p3 = float(np.mean(pb["tr"][sel3])) if sel3.any() else np.nan
    # the transmitted front over the two halves of its window: the reverberations in the layer
    # catch up with it and speed it up
    mid = 0.5 * (xb + 2 * d + np.nanmax(fr["tr"]))
    us3a, _ = fit_speed(t, fr["tr"], xb + 2 * d, mid)
    us3b, _ = fit_speed(t, fr["tr"], mid, lx)

    def line(name, val, ref, unit, note, scale=1.0):
        print(f"GOLD {name} {val / scale:.4g} {unit} reference {ref / scale:.4g} {unit} ({note}) "
              f"difference {(val - ref) / scale:+.4g} {unit} ({100 * (val / ref - 1):+.1f} %)")

    print(f"GOLD packing fraction {phi:.4f} of the lattice in the layer (geometric {phigeo:.4f}; "
          f"{ndisks} disks of {d * 1e6:g} um, ballistic deposition), mixture density "
          f"{est['rho_mix']:.0f} kg/m^3, {res:g} particles per diameter, {npart} particles")
    line("incident shock speed", us1, est["Us1"], "m/s", "PMMA Hugoniot at up = u0")
    line("incident pressure", p1, est["P1"], "GPa", "rho0 Us up", 1e9)
    line("layer shock speed", us2, est["Us2"], "m/s",
         f"mixture Hugoniot at the matched {est['P2'] / 1e9:.2f} GPa, up {est['u2']:.0f} m/s")
    print("GOLD layer front speed by depth " + " ".join(f"{v:.0f}" for v in us2k)
          + " m/s (over each diameter from the floor)")
    line("transmitted shock speed", us3, est["Us3"], "m/s",
         f"PMMA Hugoniot at the released mixture's up {est['u3']:.0f} m/s")
    line("transmitted pressure", p3, est["P3"], "GPa", "impedance match out of the mixture", 1e9)
    print(f"GOLD transmitted front speed {us3a:.0f} m/s over X = {(xb + 2 * d) * 1e6:.0f}-{mid * 1e6:.0f} um, "
          f"{us3b:.0f} m/s over {mid * 1e6:.0f}-{np.nanmax(fr['tr']) * 1e6:.0f} um")
    print(f"GOLD estimate at the geometric packing fraction: layer shock speed {est_geo['Us2']:.1f} m/s, "
          f"transmitted {est_geo['Us3']:.1f} m/s, {est_geo['P3'] / 1e9:.3f} GPa")
    rt = re.search(r"^GOLD_END time (\S+) steps (\d+) particles \d+ run time (\S+) s", text, re.M)
    if rt:
        nsteps, wall = int(rt.group(2)), float(rt.group(3))
        print(f"GOLD run time {wall:.2f} s ({nsteps} steps, {1e6 * wall / (nsteps * npart):.2f} us "
              f"of wall time per particle-step; times the rank count for core time)")

    fig, ax = figures.axes((7.5, 4.2))
    for i in range(0, len(steps), max(1, len(steps) // 8)):
        x, n, p = prof[steps[i]]
        ax.plot((x + u0 * t[i])[n > 0] * 1e6, p[n > 0] / 1e9, lw=0.9, label=f"{t[i] * 1e9:.1f} ns")
    for v in (xa, xb):
        ax.axvline(v * 1e6, c="k", lw=0.6, ls=":")
    for k, ls in (("P1", "--"), ("P2", "-."), ("P3", ":")):
        ax.axhline(est[k] / 1e9, c="gray", lw=0.8, ls=ls)
    figures.save(fig, ax, "initial position X = x + u0 t (um)", "y-averaged pressure (GPa)",
                 f"shock through the gold layer (dotted: xa, xb; gray: estimates P1, P2, P3)",
                 "gold_profiles.png", HERE)


if __name__ == "__main__":
    main()
