#!/usr/bin/env python
"""Material interfaces of the density closures, each case at three or four resolutions:

* copper onto water (the deck of test_solid_into_fluid_impedance_match,
  csph_vd3.cases.solids.plate_into_water): a 4 mm von Mises copper plate at 1 km/s onto water,
  10-row strip, t = 0.4 us; the water pressure in x = 4.3-5.0 mm against the impedance match
  (3.123 GPa, interface 916.2 m/s), and the rows at the interface: the last copper row and the
  first water row (speed, density, pressure) against the four rows behind each, and whether a
  copper particle lies beyond the first water particle; density continuity (the default) and
  riemann at 20 / 40 / 80 particles per mm;
* tin into air (bench/csph_verification's tin_air, csph_vd3.cases.stiff, at the package
  default csph-default): L1 of the air density against the exact shocked air, the interface
  velocity against u* = 1883.6 m/s, the densest air particle and the count of tin and air
  particles on the wrong side of each other, at 50 / 100 / 200 / 400 per mm.

    build/venv/bin/python bench/csph_solids/interface.py               # both (~2 min on 1 core)
    build/venv/bin/python bench/csph_solids/interface.py --cases water

Writes results/interface.md and results/interface.json.
"""
import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))
from csph_vd3.cases import run_case  # noqa: E402
from csph_vd3.cases.measure import loop_stats  # noqa: E402
from csph_vd3.cases.solids import G_CU, WATER, impedance_match, plate_into_water  # noqa: E402
from csph_vd3.runner import run_lammps  # noqa: E402

V, Y = 1000.0, 0.12e9
PER_MM = {"water": (20, 40, 80), "tin_air": (50, 100, 200, 400)}


def rows(part, dx, side, n):
    """the n rows of a material nearest the interface (side -1: the last ones, +1: the first
    ones), each the mean of its particles' (x, vx, p, rho)"""
    keys = np.round(part[:, 2] / dx * 2.0) / 2.0
    levels = np.unique(keys)[::side][:n]
    return [part[keys == k][:, 2:6].mean(axis=0) for k in levels]


def water_case(density, per_mm):
    dx = 1e-3 / per_mm
    u_ref, p_ref = impedance_match(V, Y, WATER)
    text = plate_into_water(V, f"von/mises {G_CU:g} {Y:g}", WATER, dx=dx).replace(
        "fix hub all csph\n", f"fix hub all csph density {density}\n")
    text += ("write_dump all custom final.dump id type x vx c_p d_csph_rho "
             "modify sort id format float %.10g\n")
    with tempfile.TemporaryDirectory() as tmp:
        res = run_lammps(text, nprocs=1, cwd=tmp)
        if not res.ok:
            return {"density": density, "per_mm": per_mm, "failed": res.stdout[-300:]}
        d = np.loadtxt(Path(tmp) / "final.dump", skiprows=9)
    wall, steps = loop_stats(res.stdout)[:2]
    cu, water = d[d[:, 1] == 1], d[d[:, 1] == 2]
    c_rows, w_rows = rows(cu, dx, -1, 5), rows(water, dx, 1, 5)
    return {"density": density, "per_mm": per_mm, "steps": steps, "loop_s": wall,
            "p_water": res.thermo[-1][-1]["v_pwater"], "p_ref": p_ref, "u_ref": u_ref,
            "mixed": int(np.sum(cu[:, 2] > water[:, 2].min())),
            "cu_row": c_rows[0].tolist(), "cu_behind": np.mean(c_rows[1:], axis=0).tolist(),
            "w_row": w_rows[0].tolist(), "w_behind": np.mean(w_rows[1:], axis=0).tolist()}


def tin_air_case(per_mm):
    with tempfile.TemporaryDirectory() as tmp:
        m = run_case("tin_air", "csph-default", per_mm, cwd=tmp)
    e = m.extra
    return {"per_mm": per_mm, "steps": m.steps, "loop_s": m.wall, "l1_rho_air": m.l1["rho_air"],
            "l1_rho_tin": m.l1["rho"], "l1_p": m.l1["p"], "u_if": e["interface_velocity"],
            "u_star": e["u_star_exact"], "air_rho_max": e["air_rho_max"],
            "air_rho_exact": e["air_rho_exact"], "mixed": e["mixed_particles"]}


def tables(out):
    lines = ["# Material interfaces", "",
             "`build/venv/bin/python bench/csph_solids/interface.py` (serial, one run at a time).", ""]
    if out.get("water"):
        lines += ["## Copper onto water (1 km/s)", "",
                  "Water pressure in x = 4.3-5.0 mm against the impedance match; the rows at the "
                  "interface (the last copper row, the first water row) against the four rows "
                  "behind each: speed (m/s) and density (kg/m^3); mixed: copper particles beyond "
                  "the first water particle.", "",
                  "| density | per mm | steps | p water (GPa) | vs match | Cu row u / rho | Cu behind u / rho "
                  "| water row u / rho / p (GPa) | water behind u / rho | mixed |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in out["water"]:
            if "failed" in r:
                lines.append(f"| {r['density']} | {r['per_mm']} | failed | | | | | | | |")
                continue
            c, cb, w, wb = r["cu_row"], r["cu_behind"], r["w_row"], r["w_behind"]
            lines.append(f"| {r['density']} | {r['per_mm']} | {r['steps']} | {r['p_water'] / 1e9:.3f} | "
                         f"{r['p_water'] / r['p_ref'] - 1:+.2%} | {c[1]:.1f} / {c[3]:.0f} | "
                         f"{cb[1]:.1f} / {cb[3]:.0f} | {w[1]:.1f} / {w[3]:.0f} / {w[2] / 1e9:.2f} | "
                         f"{wb[1]:.1f} / {wb[3]:.0f} | {r['mixed']} |")
        r0 = out["water"][0]
        lines += ["", f"Impedance match: {r0['p_ref'] / 1e9:.3f} GPa, interface {r0['u_ref']:.1f} m/s.", ""]
    if out.get("tin_air"):
        lines += ["## Tin into air (csph-default)", "",
                  "| per mm | steps | L1 rho_air | L1 rho tin | L1 p | u interface (m/s) | densest air (kg/m^3) | mixed |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in out["tin_air"]:
            lines.append(f"| {r['per_mm']} | {r['steps']} | {r['l1_rho_air']:.4f} | {r['l1_rho_tin']:.5f} | "
                         f"{r['l1_p']:.5f} | {r['u_if']:.1f} | {r['air_rho_max']:.2f} | {r['mixed']} |")
        r0 = out["tin_air"][0]
        lines += ["", f"Exact: u* = {r0['u_star']:.1f} m/s, shocked air {r0['air_rho_exact']:.2f} kg/m^3.", ""]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=["water", "tin_air"], choices=["water", "tin_air"])
    ap.add_argument("--name", default="interface", help="results/NAME.md and .json")
    args = ap.parse_args()
    out = {}
    if "water" in args.cases:
        out["water"] = [water_case(den, n) for den in ("continuity", "riemann") for n in PER_MM["water"]]
    if "tin_air" in args.cases:
        out["tin_air"] = [tin_air_case(n) for n in PER_MM["tin_air"]]
    res = HERE / "results"
    (res / f"{args.name}.json").write_text(json.dumps(out, indent=1))
    text = tables(out)
    (res / f"{args.name}.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
