#!/usr/bin/env python
"""The radial expansion speed of the wire example against the energy balance: run after
`lmp -in in.csph_wire` in this folder (reads the log, log.lammps or the one given), prints the
WIRE lines of the speed and the fragments and writes out/wire_speed.png.

    build/venv/bin/python examples/csph_wire/observe.py [log]

The estimate (csph_vd3.cases.wire): the wire at chi rho0 with the deposited energy edep expands
along its Mie-Grueneisen isentrope to the cavitation density rho0 / f of the fracture rule; the
energy e_s(rho0 / f) stays bound in the fragments, the rest is radial kinetic energy, so the
mass-weighted rms radial speed is sqrt(2 (edep - e_s(rho0 / f))). The run's value is
sqrt(2 K_r / M) at its end, K_r the kinetic energy of the radial velocities (v_urms).
"""
import re
import sys
from pathlib import Path

import numpy as np

from csph_vd3 import figures
from csph_vd3.cases.measure import read_dump
from csph_vd3.cases.wire import radial_speed_estimate
from csph_vd3.runner import parse_thermo

HERE = Path.cwd()


def main():
    log = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "log.lammps"
    text = log.read_text()
    m = re.search(r"^WIRE start chi (\S+) edep (\S+) f (\S+) particles (\d+)", text, re.M)
    chi, edep, f = (float(m.group(k)) for k in (1, 2, 3))
    rows = parse_thermo(text)[-1]
    t = np.array([r["Time"] for r in rows])
    urms = np.array([r["v_urms"] for r in rows])
    est, ebound, p0 = radial_speed_estimate(chi, edep, f)
    print(f"WIRE start {chi:g} rho0, {edep / 1e6:g} MJ/kg, P0 {p0 / 1e9:.2f} GPa; bound at "
          f"rho0/{f:g}: {ebound / 1e6:.3f} MJ/kg")
    print(f"WIRE rms radial speed {urms[-1]:.1f} m/s reference {est:.1f} m/s difference "
          f"{100 * (urms[-1] / est - 1):.2f} % (energy balance to rho0/{f:g}, at "
          f"{t[-1] * 1e9:.2f} ns)")
    final = HERE / "dump.wire.final"
    if final.exists():
        d = read_dump(final)
        _, size = np.unique(d["c_cl"], return_counts=True)
        big = np.sort(size[size > 1])[::-1]
        print(f"WIRE fragment sizes {len(big)} fragments of 2 or more particles, largest "
              f"{', '.join(str(k) for k in big[:5])} of {len(d['id'])} particles; "
              f"{int(np.sum(size == 1))} single particles")
    fig, ax = figures.axes((6.5, 4))
    ax.plot(t * 1e9, urms, lw=1.2, label="CSPH, rms radial speed")
    ax.axhline(est, ls="--", c="C1", lw=1, label=f"energy balance to rho0/{f:g}")
    figures.save(fig, ax, "time (ns)", "rms radial speed (m/s)",
                 f"Al wire, {chi:g} rho0, {edep / 1e6:g} MJ/kg", "wire_speed.png", HERE)


if __name__ == "__main__":
    main()
