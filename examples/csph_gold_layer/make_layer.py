#!/usr/bin/env python
"""Write the gold layer of in.csph_gold_layer: disks of diameter d placed by ballistic deposition
(csph_vd3.packing: each disk falls along -x from a random y onto the floor x = 0 and sticks where
it first touches the floor or a disk) in a strip of width W periodic in y, up to the height H,
as a LAMMPS include file: the geometry variables and one `region ... cylinder z` per disk (and
its periodic image where it crosses y = 0 or y = W), relative to the floor at x = v_xa of the
input. The input sets the lattice sites inside these regions to gold.

    build/venv/bin/python make_layer.py                      # the default: layer.lmp (the committed one)
    build/venv/bin/python make_layer.py --width-d 40 --height-d 8 --seed 2 --out layer.w40.lmp
then `lmp -in in.csph_gold_layer -var layer layer.w40.lmp`.
"""
import argparse
import sys

from csph_vd3.packing import ballistic_deposition, band_fraction, min_gap


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d", type=float, default=9.0e-6, help="disk diameter (m), default 9e-6")
    ap.add_argument("--width-d", type=float, default=10.0, help="periodic width W in diameters (10)")
    ap.add_argument("--height-d", type=float, default=4.0, help="layer height H in diameters (4)")
    ap.add_argument("--seed", type=int, default=1, help="random seed (1)")
    ap.add_argument("--radius-factor", type=float, default=1.0,
                    help="gold disks of this fraction of the deposited diameter (1: touching disks; "
                         "< 1 opens a gap of PMMA at every contact)")
    ap.add_argument("--out", default="layer.lmp")
    a = ap.parse_args(argv)
    d, w, h = a.d, a.width_d * a.d, a.height_d * a.d
    c = ballistic_deposition(d, w, h, a.seed)
    phi = band_fraction(c, d, w, 0.0, h) * a.radius_factor ** 2
    lines = [f"# gold layer by ballistic deposition (csph_vd3.packing): {len(c)} disks of d = {d:g} m,",
             f"# width {w:g} m periodic in y, height {h:g} m, seed {a.seed}, drawn at {a.radius_factor:g} of"
             f" the diameter; area fraction {phi:.4f} in",
             "# 0 <= x - xa <= H (geometric). Written by: "
             + " ".join(["make_layer.py"] + (argv if argv is not None else sys.argv[1:])),
             f"variable        d equal {d:.10g}",
             f"variable        W equal {w:.10g}",
             f"variable        H equal {h:.10g}",
             f"variable        ndisks equal {len(c)}",
             f"variable        phigeo equal {phi:.6f}"]
    names = []
    for k, (x, y) in enumerate(c):
        for shift in (0.0, w, -w):
            yy = y + shift
            if shift and not (-0.5 * d < yy < w + 0.5 * d):
                continue
            name = f"au{k + 1}" + {0.0: "", w: "p", -w: "m"}[shift]
            names.append(name)
            lines.append(f"region          {name} cylinder z $(v_xa+{x:.10g}) {yy:.10g} "
                         f"$({0.5 * a.radius_factor:.10g}*v_d) -1.0 1.0 units box")
    lines.append("region          gold union " + str(len(names)) + " " + " ".join(names))
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{a.out}: {len(c)} disks, area fraction {phi:.4f}, smallest gap {min_gap(c, d, w):.2g} m")


if __name__ == "__main__":
    main()
