#!/usr/bin/env python
"""The observables of the suspension example against the dusty-gas estimates: run after
`lmp -in in.csph_suspension` in this folder (reads the log, log.lammps or the one given, and the
per-phase profiles prof.<case>.gas / prof.<case>.solid the run wrote), prints the SUSP lines
and writes out/suspension_profiles.png (per-phase velocity and gas pressure along x at the end,
with the steady relaxation zone of the estimate; the gas-only run for comparison).

    build/venv/bin/python examples/csph_suspension/observe.py [log]

Frame: the material's (x + up t, vx + up); the piston (the wall) is at up t.  The estimates
(csph_vd3.exact.dusty_gas): the incident gas shock of the piston; the reflection from the
suspension treated as a mixture in velocity equilibrium (Riemann problem gas | covolume mixture)
-> reflected pressure p3, contact velocity u3, transmitted equilibrium shock speed U_eq; the
steady relaxation zone behind a frozen gas shock of the measured front speed with a
quadratic drag law of drag coefficient CD; u_rel tau_v.
"""
import re
import sys
from math import e as EULER, sqrt
from pathlib import Path

import numpy as np

from csph_vd3.exact import dusty_gas as dg
from csph_vd3.cases.measure import read_dump
from csph_vd3.runner import parse_thermo, read_ave_chunk

HERE = Path.cwd()
# drag coefficient of a rigid circular cylinder in cross-flow at subcritical Reynolds numbers,
# the textbook value (e.g. F. M. White, Fluid Mechanics, ch. 7); the frozen relative flow here is
# near Mach 1 and the disks are liquid (README): the run's own C_d is fitted and printed
CD = 1.2


def setup(text):
    cases = [int(m.group(1)) for m in re.finditer(r"^SUSP case (\d) particles", text, re.M)]
    m = re.search(r"^SUSP material rho_g (\S+) p_g (\S+) gamma (\S+) rho_p (\S+) up (\S+) d (\S+)",
                  text, re.M)
    mat = dict(zip(("rho_g", "p_g", "gamma", "rho_p", "up", "d"), (float(v) for v in m.groups())))
    m = re.search(r"^SUSP case 1 particles \d+ res \S+ dx (\S+) m .*? phi (\S+) eta \S+ cell (\S+) m "
                  r"front (\S+) m .*? width (\S+) m", text, re.M)
    if m:
        mat.update(dx=float(m.group(1)), phi=float(m.group(2)), cell=float(m.group(3)),
                   x0=float(m.group(4)), width=float(m.group(5)))
    else:
        m = re.search(r"^SUSP case 0 particles \d+ res \S+ dx (\S+) m .*? cell (\S+) m front (\S+) m",
                      text, re.M)
        mat.update(dx=float(m.group(1)), phi=0.0, cell=float(m.group(2)), x0=float(m.group(3)))
    return cases, mat


class Run:
    """The profiles of one case in the material frame: per output time the bin coordinates X,
    and per phase count, u, p (gas also rho)."""

    def __init__(self, case, rows, up):
        times = {int(r["Step"]): r["Time"] for r in rows}
        # the profiles of the thermo steps (also the step fix halt stops on when it is one)
        self.gas = [fr for fr in read_ave_chunk(HERE / f"prof.{case}.gas") if fr[0] in times]
        solid = HERE / f"prof.{case}.solid"
        self.solid = [fr for fr in read_ave_chunk(solid) if fr[0] in times] if solid.exists() else None
        self.t = np.array([times[s] for s, _ in self.gas])
        self.up = up

    def frame(self, k):
        t = self.t[k]
        g = self.gas[k][1]
        out = dict(t=t, X=g[:, 1] + self.up * t, ng=g[:, 2], ug=g[:, 3] + self.up, pg=g[:, 4])
        if self.solid is not None:
            s = self.solid[k][1]
            out.update(ns=s[:, 2], us=s[:, 3] + self.up)
        return out


def front(f, p_half):
    """the foremost bin of gas pressure above p_half"""
    idx = np.nonzero((f["ng"] > 0) & (f["pg"] > p_half))[0]
    return f["X"][idx.max()] if len(idx) else np.nan


def coarse(f, x_lo, width, n):
    """mass-weighted per-phase velocity and the gas pressure in n bins of `width` from x_lo"""
    out = np.full((n, 4), np.nan)
    for k in range(n):
        sel = (f["X"] >= x_lo + k * width) & (f["X"] < x_lo + (k + 1) * width)
        ng = f["ng"][sel].sum()
        if ng > 0:
            out[k, 0] = (f["ng"][sel] * f["ug"][sel]).sum() / ng
            out[k, 2] = (f["ng"][sel] * f["pg"][sel]).sum() / ng
        if "ns" in f:
            ns = f["ns"][sel].sum()
            if ns > 0:
                out[k, 1] = (f["ns"][sel] * f["us"][sel]).sum() / ns
        out[k, 3] = x_lo + (k + 0.5) * width
    return out


def disks(x, y, width, dx):
    """labels of the disks of the initial water sites: connected within 1.5 dx (periodic in y)"""
    lab = -np.ones(len(x), int)
    n = 0
    for k in range(len(x)):
        if lab[k] >= 0:
            continue
        lab[k], stack = n, [k]
        while stack:
            q = stack.pop()
            near = np.hypot(x - x[q], (y - y[q] + 0.5 * width) % width - 0.5 * width) < 1.5 * dx
            for r in np.nonzero(near & (lab < 0))[0]:
                lab[r] = n
                stack.append(r)
        n += 1
    return lab, n


def end_state(mat, p_front):
    """From dump.susp.1.initial and .final (-var dump 1): per band of one diameter behind the
    front, the particles' volume sum(m/rho) over the band's area (1 where they fill the space
    they are in); per disk, the radius of gyration of its SPH particles over the initial one.
    None without the dumps."""
    fi, ff = HERE / "dump.susp.1.initial", HERE / "dump.susp.1.final"
    if not (fi.exists() and ff.exists()):
        return None
    a, b = read_dump(fi), read_dump(ff)
    oa, ob = np.argsort(a["id"]), np.argsort(b["id"])
    a, b = ({k: v[o] for k, v in s.items() if k != "_step"} for s, o in ((a, oa), (b, ob)))
    d, dx, width = mat["d"], mat["dx"], mat["width"]
    water = a["type"] == 2
    gas = b["type"] == 1
    xf = b["x"][gas & (b["c_state[2]"] > p_front)].max()
    mass = np.where(b["type"] == 1, mat["rho_g"], mat["rho_p"]) * dx * dx
    fill = []
    for k in range(int((xf - b["x"][b["type"] == 2].min()) / d)):
        sel = (b["x"] >= xf - (k + 1) * d) & (b["x"] < xf - k * d)
        fill.append((mass[sel] / b["c_state[1]"][sel]).sum() / (d * width))
    lab, n = disks(a["x"][water], a["y"][water], width, dx)

    def gyration(x, y):
        y = y[0] + (y - y[0] + 0.5 * width) % width - 0.5 * width
        return np.sqrt(((x - x.mean()) ** 2 + (y - y.mean()) ** 2).mean())

    xw, yw = b["x"][water], b["y"][water]
    x0, y0 = a["x"][water], a["y"][water]
    shape = np.array([((xf - xw[lab == k].mean()) / d,
                       gyration(xw[lab == k], yw[lab == k]) / gyration(x0[lab == k], y0[lab == k]))
                      for k in range(n)])
    return np.array(fill), shape


def fit_speed(t, x):
    ok = np.isfinite(x)
    return np.polyfit(t[ok], x[ok], 1)[0] if ok.sum() >= 2 else np.nan


def main():
    log = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "log.lammps"
    text = log.read_text()
    cases, mat = setup(text)
    blocks = parse_thermo(text)
    g, up, d, x0 = mat["gamma"], mat["up"], mat["d"], mat["x0"]
    gas1 = dg.Suspension(mat["rho_g"], mat["p_g"], g)
    inc = dg.shock_from_piston(gas1, up)
    t_a = x0 / inc["U"]
    runs = {c: Run(c, blocks[k], up) for k, c in enumerate(cases) if k < len(blocks)}
    res = {}
    if 0 in runs:
        r0 = runs[0]
        late = r0.t >= r0.t[0] + 0.5 * (r0.t[-1] - r0.t[0])
        xs = np.array([front(r0.frame(k), 0.5 * (gas1.p + inc["p"])) for k in range(len(r0.t))])
        us0 = fit_speed(r0.t[late], xs[late])
        f = r0.frame(len(r0.t) - 1)
        behind = (f["X"] > up * f["t"] + 0.2 * (xs[-1] - up * f["t"])) & \
                 (f["X"] < up * f["t"] + 0.8 * (xs[-1] - up * f["t"]))
        p2m = f["pg"][behind].mean()
        res["gas"] = xs
        print(f"SUSP gas-only shock speed {us0:.1f} m/s reference {inc['U']:.1f} (piston {up:g} m/s, "
              f"Ms {inc['U'] / gas1.c_frozen:.3f}) difference {100 * (us0 / inc['U'] - 1):.2f} %")
        print(f"SUSP gas-only shock pressure {p2m / 1e6:.3f} MPa reference {inc['p'] / 1e6:.3f} "
              f"difference {100 * (p2m / inc['p'] - 1):.2f} %")
    if 1 not in runs:
        return
    r1 = runs[1]
    mix = dg.Suspension(mat["rho_g"], mat["p_g"], g, mat["phi"], mat["rho_p"])
    gas2 = dg.Suspension(inc["rho_g"], inc["p"], g, u=inc["u"])
    p3, u3 = dg.reflection(gas2, mix)
    tr = dg.shock(mix, p3)
    print(f"SUSP suspension phi {mix.phi:.4f} eta {mix.eta:.4f} mixture density "
          f"{mix.rho_m:.2f} kg/m^3 sound speed frozen {mix.c_frozen:.1f} equilibrium "
          f"{dg.c_equilibrium(mix):.1f} m/s (gamma_e = gamma: no heat exchange)")

    # the reflected wave: gas pressure 1-4 d in front of the suspension's face, in the window
    # before the wave the piston re-reflects comes back (its estimate: gas relations)
    wr = gas2.u - gas2.c_frozen * sqrt(1.0 + (g + 1.0) / (2.0 * g) * (p3 / gas2.p - 1.0))
    t_w = (x0 - wr * t_a) / (up - wr)
    rho3 = gas2.rho_g * ((g + 1.0) * p3 + (g - 1.0) * gas2.p) / ((g - 1.0) * p3 + (g + 1.0) * gas2.p)
    rr = dg.shock_from_piston(dg.Suspension(rho3, p3, g, u=u3), up)
    t_ret = (x0 - u3 * t_a - up * t_w + rr["U"] * t_w) / (rr["U"] - u3) - 4.0 * d / rr["U"]
    face, pface = [], []
    for k in range(len(r1.t)):
        f = r1.frame(k)
        xf = f["X"][f["ns"] > 0].min()
        sel = (f["X"] > xf - 4.0 * d) & (f["X"] < xf - 1.0 * d) & (f["ng"] > 0)
        face.append(xf)
        pface.append((f["ng"][sel] * f["pg"][sel]).sum() / max(f["ng"][sel].sum(), 1.0))
    face, pface = np.array(face), np.array(pface)
    t_end_w = min(t_ret, r1.t[-1])
    # the middle of the window: after the relaxation time (the rise from the frozen value takes
    # ~100 ns), before the piston's wave (in the runs it raises the pressure from ~950 ns on at
    # the default, before the estimated 1047 ns: README)
    win = (r1.t >= t_a + 0.3 * (t_end_w - t_a)) & (r1.t <= t_a + 0.7 * (t_end_w - t_a))
    early = (r1.t >= t_a) & (r1.t <= t_a + 0.15 * (t_end_w - t_a))
    p_refl = pface[win].mean()
    p_early = pface[early].max() if early.any() else np.nan
    print(f"SUSP reflected pressure {p_refl / 1e6:.3f} MPa reference {p3 / 1e6:.3f} (equilibrium "
          f"mixture; frozen {inc['p'] / 1e6:.3f}: incident) difference {100 * (p_refl / p3 - 1):.2f} % "
          f"(1-4 d before the face, {1e9 * r1.t[win][0]:.0f}-{1e9 * r1.t[win][-1]:.0f} ns; "
          f"first {1e9 * 0.15 * (t_end_w - t_a):.0f} ns after arrival: {p_early / 1e6:.3f})")

    # the transmitted front: the foot of the frozen shock.  Its speed before the piston's
    # re-reflection reaches the face (driven by the contact of the reflection: the equilibrium
    # shock of u3), and over the last 30 % of the run (the gap between the piston and the face
    # has closed: the equilibrium shock the piston drives into the suspension)
    fronts = []
    for k in range(len(r1.t)):
        f = r1.frame(k)
        fronts.append(front(f, mix.p + 0.25 * (inc["p"] - mix.p)))
    fronts = np.array(fronts)
    early = (r1.t >= t_a + 0.2 * (t_end_w - t_a)) & (r1.t <= t_end_w)
    um = fit_speed(r1.t[early], fronts[early])
    print(f"SUSP transmitted front speed {um:.1f} m/s reference {tr['U']:.1f} (equilibrium shock of "
          f"the reflection's contact, u3 {u3:.1f} m/s; frozen at arrival: the incident "
          f"{inc['U']:.1f}) difference {100 * (um / tr['U'] - 1):.2f} % (over "
          f"{1e9 * r1.t[early][0]:.0f}-{1e9 * r1.t[early][-1]:.0f} ns)")
    late = r1.t >= r1.t[-1] - 0.3 * (r1.t[-1] - t_a)
    piston = dg.shock_from_piston(mix, up)
    if late.sum() >= 2 and r1.t[late][0] > t_end_w:
        ul = fit_speed(r1.t[late], fronts[late])
        print(f"SUSP late front speed {ul:.1f} m/s reference {piston['U']:.1f} (equilibrium shock "
              f"of the piston, {up:g} m/s, into the suspension: {piston['p'] / 1e6:.2f} MPa) "
              f"difference {100 * (ul / piston['U'] - 1):.2f} % (over "
              f"{1e9 * r1.t[late][0]:.0f}-{1e9 * r1.t[-1]:.0f} ns)")

    # the relaxation zone behind the front at the analysis time (the last profile before the
    # piston's re-reflection reaches the face), per bin of one diameter
    k_an = int(np.nonzero(r1.t <= t_end_w)[0].max())
    f = r1.frame(k_an)
    xf = fronts[k_an]
    n = int((xf - face[k_an]) / d)
    prof = coarse(f, xf - n * d, d, n)[::-1]             # from the front backwards
    xi = xf - prof[:, 3]
    rel = prof[:, 0] - prof[:, 1]
    zone = dg.relaxation_zone(mix, um, d, CD)
    zx, zrel = np.array(zone["x"]), np.array(zone["u_g"]) - np.array(zone["u_p"])
    l_ode = dg.efold_length(zone["x"], list(zrel))
    l_tau = dg.relaxation_length_estimate(mix.rho_p, zone["frozen"]["rho_g"], d, CD)
    du0 = zone["frozen"]["u_g"] - zone["frozen"]["u_p"]
    ok = np.isfinite(rel)
    below = np.nonzero(ok & (rel < du0 / EULER))[0]
    lm = np.nan
    if len(below):
        k = below[0]
        okp = np.nonzero(ok[:k])[0]
        if len(okp):
            j = okp[-1]
            lm = xi[j] + (rel[j] - du0 / EULER) / (rel[j] - rel[k]) * (xi[k] - xi[j])
        else:       # the first bin holding particles: from the frozen jump at the front to it
            lm = xi[k] * (du0 - du0 / EULER) / (du0 - rel[k])
    # the drag coefficient whose steady zone fits the whole measured u_g - u_p profile (least
    # squares; the zone's length scales as 1/C_d)
    grid = CD * np.exp(np.linspace(np.log(0.1), np.log(30.0), 400))
    sse = [np.nansum((rel[ok] - np.interp(xi[ok] * c / CD, zx, zrel, right=0.0)) ** 2) for c in grid]
    cd_fit = grid[int(np.argmin(sse))]
    print(f"SUSP relaxation length {lm / d:.2f} d reference {l_ode / d:.2f} d (steady zone, quadratic "
          f"drag C_d {CD:g}: e-folding of u_g - u_p from the frozen {du0:.1f} m/s; u_rel tau_v "
          f"{l_tau / d:.2f} d) difference {100 * (lm / l_ode - 1):.1f} % (at {1e9 * r1.t[k_an]:.0f} ns, "
          f"zone {(xf - face[k_an]) / d:.1f} d long; frozen relative Mach "
          f"{du0 / sqrt(g * zone['frozen']['p'] / zone['frozen']['rho_g']):.2f})")
    print(f"SUSP drag coefficient {cd_fit:.2f} reference {CD:g} (the C_d of the steady zone that fits "
          f"the measured u_g - u_p over the zone; its e-folding length {l_ode * CD / cd_fit / d:.2f} d)")
    sel = (f["X"] > xf - 1.5 * d) & (f["X"] < xf - 0.5 * d) & (f["ng"] > 0)
    pfr = (f["ng"][sel] * f["pg"][sel]).sum() / max(f["ng"][sel].sum(), 1.0)
    print(f"SUSP frozen front pressure {pfr / 1e6:.3f} MPa reference {zone['frozen']['p'] / 1e6:.3f} "
          f"(gas shock at the front speed, Mach {zone['frozen']['mach']:.3f}) difference "
          f"{100 * (pfr / zone['frozen']['p'] - 1):.2f} % (gas 0.5-1.5 d behind the front)")
    # the same gas against the steady zone that fits u_g - u_p (C_d fitted, the same front
    # speed): 0.5-1.5 d behind the front is inside a zone that short, above the frozen jump
    zfit = dg.relaxation_zone(mix, um, d, cd_fit)
    xs = np.linspace(0.5 * d, 1.5 * d, 201)
    pz = np.interp(xs, zfit["x"], zfit["p"], right=zfit["p"][-1]).mean()
    print(f"SUSP front pressure in the fitted zone {pfr / 1e6:.3f} MPa reference {pz / 1e6:.3f} "
          f"(steady zone of C_d {cd_fit:.2f} at the front speed, its gas 0.5-1.5 d behind the "
          f"front) difference {100 * (pfr / pz - 1):.2f} %")
    sel = (f["X"] > face[k_an]) & (f["X"] < face[k_an] + 2.0 * d) & (f["ng"] > 0)
    pback = (f["ng"][sel] * f["pg"][sel]).sum() / max(f["ng"][sel].sum(), 1.0)
    uback = (f["ng"][sel] * f["ug"][sel]).sum() / max(f["ng"][sel].sum(), 1.0)
    print(f"SUSP pressure behind the zone {pback / 1e6:.3f} MPa reference {p3 / 1e6:.3f} (the "
          f"contact of the equilibrium estimate; steady zone of the front speed ends at "
          f"{zone['equilibrium']['p'] / 1e6:.3f}) difference {100 * (pback / p3 - 1):.2f} % (gas in the "
          f"first 2 d of the suspension; its velocity {uback:.1f} m/s, u3 {u3:.1f})")
    # the front against the equilibrium shock of the pressure the run has behind its zone (what
    # drives it in this run) rather than of the estimate's p3
    ub = dg.shock(mix, pback)["U"]
    print(f"SUSP front speed against the zone's pressure {um:.1f} m/s reference {ub:.1f} (the "
          f"equilibrium shock of {pback / 1e6:.2f} MPa, the pressure behind the zone, into the "
          f"suspension) difference {100 * (um / ub - 1):.2f} %")
    state = end_state(mat, mix.p + 0.25 * (inc["p"] - mix.p))
    if state is not None:
        fill, shape = state
        print(f"SUSP volume filling {fill.mean():.3f} reference 1 (sum of m/rho of the particles "
              f"over the area, bands of 1 d from the front to the face at the end; "
              f"{fill.min():.3f}-{fill.max():.3f})")
        zones = [(lo, lo + 5.0) for lo in (0.0, 5.0, 10.0)]
        rg = [shape[(shape[:, 0] >= lo) & (shape[:, 0] < hi), 1] for lo, hi in zones]
        rg = [np.median(v) if len(v) else np.nan for v in rg]     # nan: no disk that far back
        print(f"SUSP disk radius of gyration " + " ".join(f"{v:.2f}" for v in rg) + " (its SPH "
              f"particles', over the initial one, the median of the disks 0-5, 5-10, 10-15 d "
              f"behind the front at the end; 1: the disk kept its shape)")
    if "gas" in res:
        xs0 = res["gas"]
        xg = np.interp(r1.t[k_an], runs[0].t, xs0)
        print(f"SUSP profile change front position {1e6 * (xf - x0):.1f} um past the face's start "
              f"reference {1e6 * (xg - x0):.1f} (gas only, same time) difference "
              f"{1e6 * (xf - xg):.1f} um; pressure behind: {pback / 1e6:.2f} MPa "
              f"vs {inc['p'] / 1e6:.2f} MPa")
    figure(r1, k_an, runs.get(0), prof, xi, zone, mat, inc, p3, t_a, pface, cd_fit)


def figure(r1, k_an, r0, prof, xi, zone, mat, inc, p3, t_a, pface, cd_fit):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d, x0 = mat["d"], mat["x0"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    ax = axes[0]
    ax.plot(xi / d, prof[:, 0], "o-", ms=3, label="gas (SPH, per cell)")
    ax.plot(xi / d, prof[:, 1], "s-", ms=3, label="particles (SPH, per cell)")
    zx = np.array(zone["x"]) / d
    ax.plot(zx, zone["u_g"], "--", c="C0", lw=1, label=f"gas, steady zone C_d {CD:g}")
    ax.plot(zx, zone["u_p"], "--", c="C1", lw=1, label="particles, steady zone")
    ax.plot(zx * CD / cd_fit, zone["u_p"], ":", c="C1", lw=1, label=f"particles, C_d {cd_fit:.1f} (fit)")
    ax.set_xlim(0, xi.max() / d + 1)
    ax.set_xlabel("distance behind the front (d)")
    ax.set_ylabel("velocity (m/s)")
    ax.set_title(f"velocities at {1e9 * r1.t[k_an]:.0f} ns")
    ax.legend(fontsize=7)
    ax = axes[1]
    f = r1.frame(k_an)
    ok = f["ng"] > 0
    ax.plot((f["X"][ok] - x0) / d, f["pg"][ok] / 1e6, lw=1, label="with particles")
    if r0 is not None:
        g0 = r0.frame(int(np.argmin(abs(r0.t - r1.t[k_an]))))      # the nearest output time
        ok0 = g0["ng"] > 0
        ax.plot((g0["X"][ok0] - x0) / d, g0["pg"][ok0] / 1e6, lw=1, label="gas only")
    ax.axhline(p3 / 1e6, ls=":", c="k", lw=0.8, label="equilibrium reflection p3")
    ax.set_xlabel("x - x_face,0 (d, material frame)")
    ax.set_ylabel("gas pressure (MPa)")
    ax.set_title("transmitted profile")
    ax.legend(fontsize=7)
    ax = axes[2]
    after = r1.t >= t_a
    ax.plot(1e9 * r1.t[after], pface[after] / 1e6, label="gas 1-4 d before the face")
    ax.axhline(p3 / 1e6, ls="--", c="C1", lw=1, label="equilibrium mixture")
    ax.axhline(inc["p"] / 1e6, ls=":", c="k", lw=1, label="frozen (incident)")
    ax.set_xlabel("time (ns)")
    ax.set_ylabel("pressure (MPa)")
    ax.set_title("reflected wave")
    ax.legend(fontsize=7)
    out = HERE / "out"
    out.mkdir(exist_ok=True)
    fig.tight_layout()
    fig.savefig(out / "suspension_profiles.png", dpi=110)


if __name__ == "__main__":
    main()
