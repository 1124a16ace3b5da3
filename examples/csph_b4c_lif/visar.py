#!/usr/bin/env python
"""The VISAR record of the B4C/LiF example against its references: run after `lmp -in
in.csph_b4c_lif` in this folder (reads interface.txt and log.lammps or the log given), prints
the HEL step and the plateau of the interface velocity with their references and writes
out/visar.png.

    build/venv/bin/python examples/csph_b4c_lif/visar.py [log]

References (each computed from the models of the run, as the measured traces of Vogler et al.
2004 were not at hand):
* HEL step: the model's own elastic limit in uniaxial strain (strength jh2 of the B4C entry at
  its reference rate: 2 G ln(rho/rho0) = Y(P), normal stress P + 2Y/3 = 15.8 GPa) carried into
  the window: the B4C state moves along its elastic release line sigma = sigma_H - Z (u - u_H),
  Z = rho c_l at the HEL state, to the LiF Hugoniot. The published B4C HELs, 15-20 GPa, give
  the range printed beside it.
* plateau: the impedance match of the target's shocked state (sigma_B, u_B, measured in the
  run 3-6 mm behind the impact plane) with the LiF Hugoniot by the mirror image of the B4C
  chord sigma = (sigma_B/u_B) (2 u_B - u) (Meyers 1994, ch. 4).
The LiF Hugoniot is that of the run's LiF model: Mie-Grueneisen (rho0 2640, c0 5150, s 1.35,
Gamma0 2) with the elastic deviator of G = 49 GPa, sigma_x = P + 4/3 G ln(rho/rho0).
"""
import math
import re
import sys
from pathlib import Path

import numpy as np

from csph_vd3 import figures
from csph_vd3.exact.roots import rising_root

HERE = Path.cwd()

LIF = dict(rho0=2640.0, c0=5150.0, s=1.35, g0=2.0, G=49.0e9)


def lif_stress(u):
    """normal stress of the LiF model on its Hugoniot at particle speed u (bisection on eta)"""
    r0, c0, s, g0, G = (LIF[k] for k in ("rho0", "c0", "s", "g0", "G"))

    def sigma(eta):
        ph = r0 * c0 * c0 * eta / (1.0 - s * eta) ** 2
        dev = 4.0 / 3.0 * G * -math.log(1.0 - eta)
        p = ph + (g0 * eta * dev / 2.0) / (1.0 - g0 * eta / 2.0)
        return p + dev

    # u = Us eta with Us^2 = sigma/(rho0 eta): u^2 = sigma eta / rho0, rising in eta
    return sigma(rising_root(lambda eta: sigma(eta) * eta / r0 - u * u, 0.0, 0.3, 100))


def intersect(line, lo=0.0, hi=3000.0):
    """u where line(u) (falling) meets the LiF Hugoniot (rising)"""
    return rising_root(lambda u: lif_stress(u) - line(u), lo, hi, 100)


def b4c_hel_state(sigma_h):
    """(u, rho c_l) of the B4C elastic precursor of normal stress sigma_h (polynomial EOS of
    the entry + 4/3 G ln(1 + mu))"""
    from csph_vd3.cases.ceramics import jh2_parameters, polynomial_pressure
    p = jh2_parameters("B4C")
    mu = rising_root(lambda m: polynomial_pressure(p, m) + 4.0 / 3.0 * p["g"] * math.log1p(m)
                     - sigma_h, 0.0, 0.2, 100)
    u = math.sqrt(sigma_h * mu / (p["rho0"] * (1.0 + mu)))
    rho = p["rho0"] * (1.0 + mu)
    dp = p["k1"] + 2 * p["k2"] * mu + 3 * p["k3"] * mu * mu
    cl = math.sqrt(dp / p["rho0"] + 4.0 * p["g"] / (3.0 * rho))
    return u, rho * cl


def transmitted(sigma_h):
    u_h, z = b4c_hel_state(sigma_h)
    return intersect(lambda u: sigma_h - z * (u - u_h))


def main():
    log = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "log.lammps"
    if not log.exists():
        log = next(iter(sorted(HERE.glob("log.*"))), log)
    text = log.read_text()
    m = re.search(r"B4C_LIF target stress ([\d.eE+-]+) GPa at particle speed ([\d.eE+-]+) m/s", text)
    sigma_b, u_b = float(m.group(1)) * 1e9, float(m.group(2))
    t, u = np.loadtxt(HERE / "interface.txt", unpack=True)
    arrive = t[np.argmax(u > 50.0)]
    late = t > arrive + 0.75 * (t[-1] - arrive)
    plateau = float(np.median(u[late]))
    # the HEL step: the most frequent velocity below 80 % of the plateau after the arrival
    early = (t > arrive) & (u > 0.2 * plateau) & (u < 0.8 * plateau)
    counts, edges = np.histogram(u[early], bins=np.arange(0.2 * plateau, 0.8 * plateau, 0.02 * plateau))
    k = int(np.argmax(counts))
    step = float(np.median(u[early][(u[early] >= edges[k]) & (u[early] < edges[k + 1])]))

    from csph_vd3.cases.ceramics import jh2_parameters, uniaxial_elastic_limit
    _, _, hel_model = uniaxial_elastic_limit(jh2_parameters("B4C"))
    ref_step = transmitted(hel_model)
    pub = (transmitted(15e9), transmitted(20e9))
    ref_plateau = intersect(lambda v: sigma_b / u_b * (2 * u_b - v))
    print(f"B4C_LIF HEL step {step:.1f} m/s reference {ref_step:.1f} m/s (the model's elastic limit "
          f"{hel_model / 1e9:.2f} GPa into the LiF window; published HEL 15-20 GPa: "
          f"{pub[0]:.0f}-{pub[1]:.0f} m/s) difference {100 * (step / ref_step - 1):.2f} % "
          f"transmitted stress {lif_stress(step) / 1e9:.2f} GPa")
    print(f"B4C_LIF plateau {plateau:.1f} m/s reference {ref_plateau:.1f} m/s (impedance match of the "
          f"target's {sigma_b / 1e9:.2f} GPa at {u_b:.1f} m/s, mirror-image release) difference "
          f"{100 * (plateau / ref_plateau - 1):.2f} %")

    fig, ax = figures.axes()
    ax.plot(t * 1e6, u, "-", lw=1.2, label="CSPH: LiF at the interface")
    ax.axhline(ref_step, ls="--", c="C1", lw=0.8, label="model HEL transmitted")
    ax.axhspan(pub[0], pub[1], color="C1", alpha=0.15, label="published HEL 15-20 GPa")
    ax.axhline(ref_plateau, ls=":", c="C2", lw=1.0, label="impedance match of the shocked target")
    figures.save(fig, ax, "time (us)", "interface velocity (m/s)",
                 "B4C flyer -> B4C target -> LiF window (JH-2)", "visar.png", HERE)


if __name__ == "__main__":
    main()
