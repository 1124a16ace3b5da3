#!/usr/bin/env python
"""The free-surface record of the spall example against the set spall strength: run after
`lmp -in in.csph_spall` in this folder (reads freesurface.txt), prints the pull-back of the
free-surface velocity and the spall strength it implies, and writes out/spall.png.

    build/venv/bin/python examples/csph_spall/pullback.py [log]

The set spall strength is read from the log (log.lammps, or the log given): the fix csph/damage
line as LAMMPS echoed it.

The plateau is the median over 0.2 us after the surface first reaches 0.9 x 2 u_p (360 m/s),
the pull-back du the plateau less the lowest velocity after it (csph_vd3.cases.solids:
spall_pullback). Implied strengths: the acoustic estimate rho0 c0 du / 2 and the elastic-plastic
form rho0 du c_l c_b / (c_l + c_b) (Romanchenko and Stepanov; Kanel, Int. J. Fract. 163, 173,
2010), which bracket the set value when the plane holds it.
"""
import re
import sys
from pathlib import Path

import numpy as np

from csph_vd3 import figures
from csph_vd3.cases.solids import spall_pullback, spall_strengths

HERE = Path.cwd()


def main():
    log = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "log.lammps"
    m = re.search(r"csph/damage \S+ spall ([0-9.eE+-]+)", log.read_text()) if log.exists() else None
    sigma = float(m.group(1)) if m else 1.5e9
    t, u = np.loadtxt(HERE / "freesurface.txt", unpack=True)
    rows = [{"Time": a, "v_ufs": b} for a, b in zip(t, u)]
    plateau, du, kmin = spall_pullback(rows)
    ac, ep = spall_strengths(du)
    print(f"SPALL pull-back {du:.1f} m/s of the plateau {plateau:.1f} m/s at {t[kmin] * 1e6:.3f} us")
    print(f"SPALL acoustic strength {ac / 1e9:.3f} GPa reference {sigma / 1e9:.3f} GPa difference "
          f"{100 * (ac / sigma - 1):.2f} %")
    print(f"SPALL elastic-plastic strength {ep / 1e9:.3f} GPa reference {sigma / 1e9:.3f} GPa "
          f"difference {100 * (ep / sigma - 1):.2f} %")
    fig, ax = figures.axes()
    ax.plot(t * 1e6, u, lw=1.2, label="CSPH free surface")
    ax.axhline(plateau, ls=":", c="C1", lw=0.8, label="plateau")
    ax.axhline(plateau - 2 * sigma / (8930 * 3940), ls="--", c="C2", lw=0.8,
               label="plateau - 2 sigma_s/(rho0 c0)")
    figures.save(fig, ax, "time (us)", "free-surface velocity (m/s)",
                 "Cu spall, sigma_s = %.2f GPa" % (sigma / 1e9), "spall.png", HERE)


if __name__ == "__main__":
    main()
