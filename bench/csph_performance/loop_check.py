#!/usr/bin/env python
"""Bit-for-bit check of the CSPH pair loops across a change (for optimisation work).

Runs a small periodic two-type gas with a random velocity field (Mach ~0.25, so limiters and
the Riemann solvers all act) for every variant: 2-D/3-D x order/solver/limiter x density
closure x (default, h adaptive, newton off, cubic, wendland/c4, wall, correction kernel at
order 2), the package default (pair_style csph with no keyword) per closure and on one gas
(continuity: the number density from W_n where compressed), 30 steps, and keeps the
thermo of compute csph/totals printed with 17 digits.  Save with the old plugins, compare with
the new:

    LAMMPS_PLUGIN_PATH=old build/venv/bin/python bench/csph_performance/loop_check.py save ref.json
    LAMMPS_PLUGIN_PATH=new build/venv/bin/python bench/csph_performance/loop_check.py compare ref.json

A restructuring that keeps the arithmetic prints "0 differ" and exits 0; otherwise it shows
which variants moved and by how much and exits 1. `--quick` runs only QUICK (a subset of 12 that
covers every solver, limiter, density closure, kernel and option once); its reference is
committed as unittest/reference/loop_check_quick.json and unittest/python/test_csph_bit_identity.py
compares the plugins against it.
"""
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from csph_vd3.paths import run_env  # noqa: E402

LMP = str(Path(__file__).resolve().parents[2] / "build" / "lmp")


def variants():
    for dim in (2, 3):
        for order, lim, solver in ((1, None, "acoustic"), (1, None, "hllc"), (1, None, "impedance"),
                                   (1, None, "exact"), (2, "minmod", "acoustic"),
                                   (2, "vanleer", "hllc"), (2, "minmod", "impedance")):
            for dens in ("continuity", "summation", "riemann"):
                for extra in ("", "hadapt", "newtonoff", "cubic", "c4", "wall", "kgc"):
                    if extra == "hadapt" and dens == "summation":
                        continue
                    if extra == "kgc" and order == 1:
                        continue    # the kernel correction needs order 2
                    yield dim, order, lim, solver, dens, extra
        # the package default: pair_style csph with no keyword (hllc, order 2, van Leer, the
        # kernel correction, h adaptive), once per density closure
        for dens in ("continuity", "summation", "riemann"):
            yield dim, 2, "vanleer", "hllc", dens, "default"
        # the default on one gas (type 1 only): no particle at a material interface, so the
        # number density comes from W_n where compressed (ndensity compressed, continuity only)
        yield dim, 2, "vanleer", "hllc", "continuity", "default1"


# (dim, order, limiter, solver, density, extra): each solver, limiter, closure, kernel and option
QUICK = [
    (2, 1, None, "acoustic", "continuity", ""),
    (2, 1, None, "hllc", "summation", "cubic"),
    (2, 1, None, "impedance", "riemann", "newtonoff"),
    (2, 1, None, "exact", "continuity", "wall"),
    (2, 2, "minmod", "acoustic", "riemann", "hadapt"),
    (2, 2, "vanleer", "hllc", "continuity", "c4"),
    (2, 2, "minmod", "impedance", "summation", "wall"),
    (3, 1, None, "hllc", "continuity", "hadapt"),
    (3, 2, "vanleer", "hllc", "summation", ""),
    (3, 2, "minmod", "acoustic", "continuity", "newtonoff"),
    (2, 2, "vanleer", "hllc", "continuity", "kgc"),
    (3, 2, "minmod", "impedance", "riemann", "kgc"),
    (2, 2, "vanleer", "hllc", "continuity", "default1"),
]


def deck(dim, order, lim, solver, dens, extra):
    n = 10 if dim == 3 else 24
    ker = {"cubic": "cubic", "c4": "wendland/c4"}.get(extra, "wendland/c2")
    z = f"0 {n}" if dim == 3 else "-0.5 0.5"
    # the wall variant: a reflecting face at x = 0 (fix wall/reflect keeps atoms in) and the
    # pair's mirror terms
    bx = "f" if extra == "wall" else "p"
    lines = [
        "units lj", f"dimension {dim}", f"boundary {bx} p p",
        "newton off" if extra == "newtonoff" else "",
        "atom_style atomic",
        f"lattice {'sc' if dim == 3 else 'sq'} 1.0 origin 0.5 0.5 {0.5 if dim == 3 else 0.0}",
        f"region box block 0 {n} 0 {n} {z} units box", "create_box 2 box", "create_atoms 1 box",
        "" if extra == "default1" else "set group all type/fraction 2 0.3 1234", "mass 1 1.0", "mass 2 2.0",
        "velocity all create 0.3 4928459 dist gaussian units box",
        "velocity all set NULL NULL 0.0 units box" if dim == 2 else "",
        f"fix hub all csph density {dens}", "fix eos all csph/eos 1*2 ideal/gas 1.4",
        "set type 1 d_csph_rho 1.0", "set type 2 d_csph_rho 2.0",
        "set type 1 d_csph_e 2.5", "set type 2 d_csph_e 1.0",
        "pair_style csph" if extra in ("default", "default1") else
        f"pair_style csph kernel {ker} solver {solver} order {order}"
        + (f" limiter {lim}" if lim else "") + (" h adaptive 1.3" if extra == "hadapt" else "")
        + (f" wall xlo 0.0 wall xhi {n}.0" if extra == "wall" else "")
        # every variant names its correction (the default at order 2 is kernel): the reference
        # keeps the uncorrected loops apart from the corrected ones
        + (" correction kernel" if extra == "kgc" else " correction none" if order == 2 else ""),
        "fix refl all wall/reflect xlo EDGE xhi EDGE" if extra == "wall" else "",
        # default1: h at rest = the adaptive h of rho = m = 1 (1.6 spacings), so a compressed
        # particle is at or below it
        "pair_coeff * * 1.6" if extra == "default1" else
        "pair_coeff 1 1 1.2\npair_coeff 2 2 1.0\npair_coeff 1 2 1.1",
        "neighbor 0.4 bin", "compute tot all csph/totals", "thermo_style custom step c_tot[*]",
        "thermo_modify format float %.17g", "thermo 10", "run 30"]
    return "\n".join(ln for ln in lines if ln) + "\n"


def is_row(line):
    """a thermo row: numbers only (not a line such as '0 settings made for ...')"""
    try:
        [float(x) for x in line.split()]
    except ValueError:
        return False
    return True


def run_all(selection=None):
    """{str(variant): the thermo rows (17 digits) or 'ERR <first error line>'}"""
    out = {}
    for v in (selection if selection is not None else variants()):
        r = subprocess.run([LMP, "-log", "none", "-echo", "none"], input=deck(*v), text=True,
                           capture_output=True, env=run_env())
        err = [ln for ln in (r.stdout + r.stderr).splitlines() if "ERROR" in ln]
        rows = [ln for ln in r.stdout.splitlines()
                if ln.split() and ln.split()[0] in ("0", "10", "20", "30") and is_row(ln)]
        out[str(v)] = ("ERR " + err[0]) if err else "\n".join(rows)
    return out


def differences(ref, out):
    """lines describing every variant of out whose thermo differs from ref (or is missing there)"""
    lines = []
    for k, v in out.items():
        if v == ref.get(k):
            continue
        lines.append(f"differs: {k}" + ("" if k in ref else " (not in the reference)"))
        old, new = ref.get(k, ""), v
        if old.startswith("ERR") or new.startswith("ERR") or not old:
            lines.append(f"   reference: {old[:100]!r} / now: {new[:100]!r}")
            continue
        for a, b in zip(old.splitlines(), new.splitlines()):
            rel = [abs(float(x) - float(y)) / max(abs(float(x)), 1e-300)
                   for x, y in zip(a.split(), b.split()) if x != y]
            if rel:
                lines.append(f"   step {a.split()[0]}: {len(rel)} columns differ, max relative "
                             f"{max(rel):.2e}")
    return lines


def main():
    args = [a for a in sys.argv[1:] if a != "--quick"]
    if len(args) != 2 or args[0] not in ("save", "compare"):
        sys.exit(__doc__)
    out = run_all(QUICK if "--quick" in sys.argv else None)
    if args[0] == "save":
        Path(args[1]).write_text(json.dumps(out, indent=0) + "\n")
        print(f"{len(out)} variants saved, {sum(v.startswith('ERR') for v in out.values())} end in an error")
        return 0
    ref = json.loads(Path(args[1]).read_text())
    diff = differences(ref, out)
    print("\n".join(diff))
    nd = sum(ln.startswith("differs") for ln in diff)
    print(f"{len(out)} variants, {nd} differ")
    return 1 if nd else 0


if __name__ == "__main__":
    sys.exit(main())
