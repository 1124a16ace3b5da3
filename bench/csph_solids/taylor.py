#!/usr/bin/env python
"""Taylor bar, CSPH against LAMMPS's MACHDYN on the same bar and particles (examples/
csph_taylor_bar: 42CrMo4, L0 32.4 mm, R0 3.2 mm, 287 m/s, 80 us, Johnson-Cook): final length and
largest diameter against the code-to-code reference (Abaqus 26.56 mm, 11.16 mm), with the loop
time of each, at three spacings.

    build/venv/bin/python bench/csph_solids/taylor.py                 # 0.8, 0.57, 0.4 mm (~25 min)
    build/venv/bin/python bench/csph_solids/taylor.py --dx 0.8e-3 --codes csph    # replaces that row
    build/venv/bin/python bench/csph_solids/taylor.py --replot
    build/venv/bin/python bench/csph_solids/taylor.py --friction 0 0.1 1e6 --dx 0.8e-3 0.57e-3 0.4e-3
                                            # wall friction: results/taylor_friction.md (~1 h)

Writes results/taylor.md and results/taylor.json; the figure (error against loop time, both
codes) goes to bench/out/csph_solids/taylor.png (not tracked).
"""
import argparse
import json
import re
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))
from csph_vd3.cases.measure import loop_stats  # noqa: E402
from csph_vd3.paths import BENCH_OUT, EXAMPLES  # noqa: E402
from csph_vd3.runner import run_lammps  # noqa: E402

L_REF, D_REF = 26.56, 11.16
_LINE = re.compile(r"TAYLOR (\w+) final length ([0-9.]+) mm .* diameter ([0-9.]+) mm .* steps (\d+) "
                   r"particles (\d+)")


PAIR_LINE = "pair_style      csph wall xlo 0.0\n"


def run(code, dx, mu=None):
    """mu: the CSPH bar onto a wall with Coulomb friction mu (pair_style csph wall xlo 0.0
    friction mu) instead of the example's frictionless wall"""
    text = (EXAMPLES / "csph_taylor_bar" / f"in.{code}_taylor_bar").read_text()
    if mu is not None:
        assert PAIR_LINE in text
        text = text.replace(PAIR_LINE, PAIR_LINE[:-1] + f" friction {mu:g}\n")
    res = run_lammps(text, cwd=Path(tempfile.mkdtemp(prefix="taylor-")), variables={"dx": dx},
                     timeout=7200)
    if not res.ok:
        err = [ln for ln in (res.stdout + res.stderr).splitlines() if "ERROR" in ln]
        return dict(code=code, dx_mm=dx * 1e3, failed=err[-1] if err else "LAMMPS failed")
    m = _LINE.search(res.stdout)
    wall, steps, natoms, _, _ = loop_stats(res.stdout)
    L, D = float(m.group(2)), float(m.group(3))
    return dict(code=code, dx_mm=dx * 1e3, particles=natoms, steps=steps, wall=wall, L=L, D=D,
                err_L=L / L_REF - 1.0, err_D=D / D_REF - 1.0, **({} if mu is None else {"mu": mu}))


def table_rows(rows, head, lead):
    """the markdown table of the runs; head, lead(r): the first two cells of the header and rows"""
    md = [f"| {head} | particles | steps | loop s | length (mm) | error | diameter (mm) | error |",
          "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "failed" in r:
            md.append(f"| {lead(r)} | | | | stopped: {r['failed']} | | | |")
            continue
        md.append(f"| {lead(r)} | {r['particles']} | {r['steps']} | "
                  f"{r['wall']:.1f} | {r['L']:.2f} | {100 * r['err_L']:+.1f} % | {r['D']:.2f} | "
                  f"{100 * r['err_D']:+.1f} % |")
    return md


def friction(dxs, mus, out):
    """the CSPH bar at each dx and wall friction mu: results/taylor_friction.{json,md} (rows
    merged with the file as each run ends: two of these may run at once)"""
    path = out / "taylor_friction.json"
    for dx in dxs:
        for mu in mus:
            r = run("csph", dx, mu)
            r["mu"] = mu
            rows = json.loads(path.read_text()) if path.exists() else []
            rows = [o for o in rows if (round(o["dx_mm"], 3), o["mu"]) != (round(dx * 1e3, 3), mu)]
            rows.append(r)
            rows.sort(key=lambda o: (-o["dx_mm"], o["mu"]))
            path.write_text(json.dumps(rows, indent=1))
            print(r, flush=True)
    rows = json.loads(path.read_text())
    md = ["# Taylor bar (CSPH) onto a wall with Coulomb friction", "",
          "`build/venv/bin/python bench/csph_solids/taylor.py --friction 0 0.1 1e6 --dx 0.8e-3 "
          "0.57e-3 0.4e-3` (examples/csph_taylor_bar with `pair_style csph wall xlo 0.0 friction mu`; "
          "serial, loop time of LAMMPS, on a machine shared with other jobs). The reference, "
          f"Abaqus {L_REF} mm and {D_REF} mm, is for a "
          "frictionless wall (DynELA's Samples-Impacts), the example's default; mu = 1e6 is the "
          "sticking limit. Length and diameter as in taylor.md.", ""]
    md += table_rows(rows, "dx (mm) | mu", lambda r: f"{r['dx_mm']:.2f} | {r['mu']:g}")
    (out / "taylor_friction.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dx", nargs="+", type=float, default=[0.8e-3, 0.57e-3, 0.4e-3])
    ap.add_argument("--codes", nargs="+", default=["csph", "machdyn"])
    ap.add_argument("--replot", action="store_true", help="tables and figure from taylor.json")
    ap.add_argument("--friction", nargs="+", type=float, metavar="MU",
                    help="the CSPH bar onto a wall with these friction coefficients "
                         "(results/taylor_friction.md)")
    args = ap.parse_args()
    out = HERE / "results"
    if args.friction:
        friction(args.dx, args.friction, out)
        return
    rows = json.loads((out / "taylor.json").read_text()) if (out / "taylor.json").exists() else []
    for dx in ([] if args.replot else args.dx):
        for code in args.codes:
            r = run(code, dx)
            rows = [o for o in rows if (o["code"], round(o["dx_mm"], 3)) != (code, round(dx * 1e3, 3))]
            rows.append(r)
            rows.sort(key=lambda o: (-o["dx_mm"], o["code"]))
            (out / "taylor.json").write_text(json.dumps(rows, indent=1))
            print(r, flush=True)
    md = ["# Taylor bar: CSPH and MACHDYN", "",
          "`build/venv/bin/python bench/csph_solids/taylor.py` (serial, loop time of LAMMPS; "
          f"reference: Abaqus final length {L_REF} mm, diameter {D_REF} mm). Length = span of the "
          "particle centres + dx, diameter = twice the largest distance from the axis + dx.", ""]
    md += table_rows(rows, "code | dx (mm)", lambda r: f"{r['code']} | {r['dx_mm']:.2f}")
    (out / "taylor.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for code in args.codes:
            rs = [r for r in rows if r["code"] == code and "failed" not in r]
            for k, key in enumerate(("err_L", "err_D")):
                ax[k].loglog([r["wall"] for r in rs], [max(abs(r[key]), 1e-4) for r in rs], "o-",
                             label=code)
        for k, what in enumerate(("final length", "diameter")):
            ax[k].set_xlabel("loop time (s)")
            ax[k].set_ylabel(f"|relative error| of the {what}")
            ax[k].legend()
            ax[k].grid(True, which="both", alpha=0.3)
        dest = BENCH_OUT / "csph_solids"
        dest.mkdir(parents=True, exist_ok=True)
        fig.savefig(dest / "taylor.png", dpi=100, bbox_inches="tight")
    except ImportError:
        pass


if __name__ == "__main__":
    main()
