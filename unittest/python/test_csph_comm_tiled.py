"""CSPH under LAMMPS's own load balancing: comm_style tiled with fix balance rcb (issue 15).

The Sod strip of cases/strips.py (100 per unit, 1 920 particles, free ends) on 4 ranks, once
with the brick decomposition and once with comm_style tiled + fix balance 10 1.0 rcb.
Measured: comm_style tiled without balancing gives the brick result bit for bit (the same
sub-domains); with rcb the sub-domains change every 10 steps (imbalance 1.06 before the last
rebalance, 1.00 after) and the result equals brick to round-off (x, rho, e, P within 1e-14,
vx 6.5e-13 relative with ndensity kernel; with ndensity compressed, the default since, 1.6e-12 in
x and 1.05e-10 in vx, both at the rightmost free-end particle, 1.1e-13 in rho). Against 1 rank
both differ by 1.2e-9 in vx at the leftmost free-end particle only (the vacuum front amplifies
round-off; test_csph_core_walls.py)."""
import numpy as np

from csph_vd3.cases import strips
from csph_vd3.runner import run_lammps


def _run(tmp_path, name, tiled):
    text = strips.input_text("sod", "csph", 100).replace(
        "create_atoms 1 box\n",
        "create_atoms 1 box\nwrite_dump all custom start.dump id x y modify sort id format float %.17g\n")
    if tiled:
        text = "comm_style tiled\n" + text.replace(
            "fix quasi1d all setforce NULL 0.0 0.0\n",
            "fix quasi1d all setforce NULL 0.0 0.0\nfix bal all balance 10 1.0 rcb\n").replace(
            "write_dump all custom final.dump",
            "print \"BALANCE $(f_bal:%.6f) $(f_bal[3]:%.6f)\"\nwrite_dump all custom final.dump")
    folder = tmp_path / name
    folder.mkdir()
    res = run_lammps(text, nprocs=4, cwd=folder)
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    s = np.loadtxt(folder / "start.dump", skiprows=9)
    e = np.loadtxt(folder / "final.dump", skiprows=9)
    # create_atoms numbers atoms by sub-domain: compare by the initial position
    return res, e[np.lexsort((np.round(s[:, 2], 9), np.round(s[:, 1], 9)))]


def test_csph_under_comm_tiled_and_fix_balance(tmp_path):
    _, brick = _run(tmp_path, "brick", False)
    res, tiled = _run(tmp_path, "tiled", True)
    after, before = (float(v) for v in
                     [ln for ln in res.stdout.splitlines() if ln.startswith("BALANCE")][-1].split()[1:])
    # rcb had work to do, and did it: to within one column of the strip's 10 rows
    assert before > 1.02 and after < before and after <= 1.0 + 10 / 480 + 1e-6, (before, after)
    # final.dump: id type mass x y z vx vy vz rho e p
    rel = np.abs(tiled[:, 3:] - brick[:, 3:]).max(axis=0) / np.maximum(
        np.abs(brick[:, 3:]).max(axis=0), 1e-300)
    x, vx, rho, e, p = rel[0], rel[3], rel[6], rel[7], rel[8]
    assert max(x, rho, e, p) < 1e-11 and vx < 1e-9, rel
    assert len(tiled) == len(brick) == 1920
