"""fix vd3/balance: balance reached from a bad start; rebalancing never changes the physics."""
import json

import pytest

from csph_vd3.vd3_static import BUNCHED_2D_8, LJ_SOLID, LJ_WALLS_2D, balanced_run
from vd3_inputs import (BUNCHED_4, LJ_2D, LJ_MELT, SPH_THERMO, SPH_TUBE, THERMO,
                        assert_bunched_2d_walls_8ranks_balance, assert_rebalanced_like_brick, assert_same_thermo, bunched, eam_input,
                        read_tags, tag_dump)

def _history(res):
    return [(int(r["Step"]), r["f_b"]) for r in res.thermo[-1]]


def test_static_bunched_start_reaches_balance(run, tmp_path):
    # material at rest, four generators bunched in a corner: count-balanced within 15 rebalances
    (tmp_path / "gens.txt").write_text(BUNCHED_4)
    res = run(balanced_run(LJ_SOLID, "", thermo="f_b f_b[2] f_b[3] f_b[5]"), nprocs=4, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:]
    hist = _history(res)
    (tmp_path / "imbalance_history.json").write_text(json.dumps(hist))
    assert hist[0][1] > 1.2                               # a bad start
    first = next(i for i, (_, imb) in enumerate(hist) if imb <= 1.05)
    assert first <= 15, hist
    assert all(imb <= 1.05 for _, imb in hist[-10:]), hist  # and it ends balanced
    assert res.thermo[-1][-1]["PotEng"] == pytest.approx(res.thermo[-1][0]["PotEng"], abs=1e-12)


def test_static_bunched_2d_walls_8ranks(run, tmp_path):
    # 2-d, fixed walls, material in part of the box, eight generators bunched: <= 1.05
    assert_bunched_2d_walls_8ranks_balance(run, tmp_path, "scale distance", steps=600)


CASES = {
    "lj_melt": (LJ_MELT, "vd3 init random 4821",
                "fix b all vd3/balance 20 sigma 0.5 load count", THERMO, 1e-8),
    "lj_melt_flow": (LJ_MELT, "vd3 init random 17",
                     "fix b all vd3/balance 10 sigma 0.0", THERMO, 1e-8),
    "lj_melt_walls": (LJ_MELT, "vd3 init random 17 images no",
                      "fix b all vd3/balance 10 sigma 0.5 scale distance", THERMO, 1e-8),
    "eam_pairs": (None, "vd3 init random 77",
                  "fix b all vd3/balance 10 sigma 0.7 load pairs", THERMO, 1e-8),
    "lj_2d_variable": (LJ_2D, "vd3 init random 5\nvariable w atom 1.0+x/lx",
                       "fix b all vd3/balance 25 sigma 1.0 load v_w", THERMO, 1e-8),
    "lj_melt_thresh_initial": (LJ_MELT, "vd3 init random 17",
                               "fix b all vd3/balance 10 sigma 0.5 flow 1.0 thresh 1.02 "
                               "iterations 3 initial 20", THERMO, 1e-8),
    "lj_2d_compact": (LJ_2D, "vd3 init random 5",
                      "fix b all vd3/balance 10 sigma 0.7 scale distance gain 0.5 iterations 5 "
                      "thresh 1.02 compact 0.3", THERMO, 1e-8),
}


@pytest.mark.parametrize("name", list(CASES))
def test_rebalancing_keeps_thermo(run, tmp_path, name):
    base, install, fix, thermo, rtol = CASES[name]
    assert_rebalanced_like_brick(run, tmp_path, base or eam_input(), install, fix, thermo, rtol)


@pytest.mark.parametrize("nprocs", [4, 8])
def test_violent_motion_tiny_and_empty_cells(run, tmp_path, nprocs):
    # the whole melt streams at 40 sigma/tau: 4 sigma per reneighbour interval, more than the
    # tiny cells of generators bunched in a corner (smaller than the ghost cutoff, some empty).
    # A uniform stream changes no force, so brick (one rank along x) is the reference.
    # a liquid slab filling half of the box streams through vacuum: cells empty and refill
    base = LJ_MELT.replace("create_atoms 1 box", "region half block 0 3 EDGE EDGE EDGE EDGE\n"
                           "create_atoms 1 region half")
    base = base.replace("fix 1 all nve", "velocity all set 40.0 3.0 0.0 sum yes\nfix 1 all nve")
    base = base.replace("units lj", "units lj\nprocessors 1 * *")
    steps = THERMO + "thermo 100\nrun 1000\n"
    ref = run(base + steps, nprocs=nprocs, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(bunched(nprocs, lo=0.5, spread=0.4, seed=3))
    res = run(base + "vd3 init file gens.txt\nfix b all vd3/balance 50 sigma 1.0 gain 0.05\n"
              + tag_dump(100) + steps.replace("atoms", "atoms f_b[2] f_b[7]"), nprocs=nprocs,
              cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8)
    rows = res.thermo[-1]
    n = int(rows[0]["Atoms"])
    if nprocs == 8:
        assert min(r["f_b[7]"] for r in rows) == 0    # some rank owned no atom
    assert max(r["f_b[2]"] for r in rows) > 0         # atoms migrated at rebalances
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, n + 1))


def test_reverse_comm_compute(run, tmp_path):
    # compute stress/atom sums per-atom virials of ghosts back to owners (reverse comm)
    base = eam_input() + "compute s all stress/atom NULL\ncompute ss all reduce sum c_s[1] c_s[2] c_s[6]\n"
    thermo = THERMO.replace("atoms", "c_ss[1] c_ss[2] c_ss[3] atoms") + "thermo 50\nrun 300\n"
    ref = run(base + thermo, nprocs=4, cwd=tmp_path / "brick")
    res = run(base + "vd3 init random 12\nfix b all vd3/balance 20 sigma 0.5\n" + thermo,
              nprocs=4, cwd=tmp_path / "vd3")
    assert ref.ok and res.ok, res.stdout[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8,
                       columns=["Temp", "E_pair", "Press", "c_ss[1]", "c_ss[2]", "c_ss[3]"])


SPH_WATER = """atom_style sph
boundary p p p
region box block 0 10 0 10 0 10 units box
create_box 1 box
lattice sc 1.0
create_atoms 1 box
mass 1 1
set type 1 sph/rho 1000.0
set type 1 sph/e 1.0
velocity all create 0.05 4928 dist gaussian
pair_style sph/taitwater
pair_coeff * * 1000.0 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 5 delay 0 check no
fix integration_fix all sph
compute ie all sph/e/atom
compute esph all reduce sum c_ie
timestep 0.01
thermo_style custom step ke c_esph press atoms
thermo_modify format float %20.15g norm no
thermo 50
"""


def test_sph_package_within_brick_layout_spread(run, tmp_path):
    # LAMMPS's SPH styles are not layout-invariant: brick 4x1x1 and 1x2x2 differ well above
    # round-off (about 5e-6 relative in KinEng after 50 steps, measured). VD3 must stay
    # within that spread of brick, lose no atom, and keep the run stable.
    steps = "run 400\n"
    a = run("processors 4 1 1\n" + SPH_WATER + steps, nprocs=4, cwd=tmp_path / "b411")
    b = run("processors 1 2 2\n" + SPH_WATER + steps, nprocs=4, cwd=tmp_path / "b122")
    v = run(SPH_WATER + "vd3 init random 3\nfix b all vd3/balance 20 sigma 0.5\n"
            + tag_dump(200) + steps, nprocs=4, cwd=tmp_path / "vd3")
    assert a.ok and b.ok and v.ok, v.stdout[-2000:]
    for col in ("KinEng", "c_esph"):
        spread = max(abs(x[col] - y[col]) for x, y in zip(a.thermo[-1], b.thermo[-1]))
        diff = max(abs(x[col] - y[col]) for x, y in zip(v.thermo[-1], a.thermo[-1]))
        assert spread > 0.0
        assert diff <= 3.0 * spread, (col, diff, spread)
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, 1001))


def test_power_cells_keep_thermo(run, tmp_path):
    # additively weighted cells: the weights change, the physics does not
    steps = THERMO + "thermo 100\nrun 600\n"
    ref = run(LJ_MELT + steps, nprocs=4, cwd=tmp_path / "brick")
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(BUNCHED_4)
    res = run(LJ_MELT + "vd3 init file gens.txt\n"
              "fix b all vd3/balance 20 sigma 1.0 power yes cells cells.txt\n"
              + tag_dump(300) + steps.replace("atoms", "atoms f_b"), nprocs=4,
              cwd=tmp_path / "vd3")
    assert ref.ok and res.ok, res.stdout[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8)
    weights = [float(l.split()[5]) for l in (tmp_path / "vd3" / "cells.txt").read_text()
               .splitlines() if l.startswith("cell ")]
    assert max(weights) > 0.0                           # the balancing acted on the weights
    rows = res.thermo[-1]
    assert rows[-1]["f_b"] < rows[0]["f_b"]             # and reduced the imbalance
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, 865))


def test_time_load_runs(run, tmp_path):
    # measured time is not reproducible: only check that it drives a valid run
    res = run(LJ_MELT + "vd3 init random 6\nfix b all vd3/balance 50 sigma 0.5 load time\n"
              + THERMO.replace("atoms", "atoms f_b[5]") + "thermo 100\nrun 300\n", nprocs=2,
              cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    assert res.thermo[-1][-1]["f_b[5]"] == 6
    assert res.thermo[-1][-1]["Atoms"] == 864


def test_iterations_balance_faster_with_less_migration(run, tmp_path):
    # several generator moves per rebalance on estimated loads: the imbalance settles below
    # 1.05 (single moves keep oscillating), fewer atoms migrate, the physics is unchanged
    hist = {}
    for n in (1, 5):
        (tmp_path / str(n)).mkdir()
        (tmp_path / str(n) / "gens.txt").write_text(BUNCHED_4)
        res = run(LJ_SOLID + "vd3 init file gens.txt\n"
                  f"fix b all vd3/balance 10 sigma 1.0 load count iterations {n}\n"
                  "thermo_style custom step pe f_b f_b[2]\nthermo 10\nrun 200\n",
                  nprocs=4, cwd=tmp_path / str(n))
        assert res.ok, res.stdout[-3000:]
        rows = res.thermo[-1]
        assert rows[-1]["PotEng"] == pytest.approx(rows[0]["PotEng"], abs=1e-12)
        hist[n] = [(r["f_b"], r["f_b[2]"]) for r in rows]
    late = {n: max(imb for imb, _ in h[-8:]) for n, h in hist.items()}
    assert late[5] <= 1.05 and late[5] < late[1], hist
    assert sum(m for _, m in hist[5][-8:]) < 0.5 * sum(m for _, m in hist[1][-8:]), hist


def test_iterations_refused_below_one(run, tmp_path):
    res = run(LJ_SOLID + "vd3\nfix b all vd3/balance 10 iterations 0\n", nprocs=2, cwd=tmp_path)
    assert not res.ok
    assert "iterations must be >= 1, not 0" in res.stdout + res.stderr


def test_initial_and_thresh_static_solid(run, tmp_path):
    # bunched start balanced at setup (initial), then no balancing move inside thresh: the
    # material is at rest, so after the setup nothing migrates at all; a second run does not
    # redo the setup balancing
    (tmp_path / "gens.txt").write_text(BUNCHED_4)
    res = run(LJ_SOLID + "vd3 init file gens.txt\n"
              "fix b all vd3/balance 10 sigma 1.0 load count iterations 5 initial 50 "
              "thresh 1.05\nthermo_style custom step pe f_b f_b[2] f_b[5]\nthermo 10\n"
              "run 200\nrun 100\n", nprocs=4, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:]
    first, second = res.thermo[-2], res.thermo[-1]
    assert first[0]["f_b"] <= 1.05, first[0]                # balanced before step 1
    assert first[0]["f_b[2]"] > 100 and first[0]["f_b[5]"] == 1   # by the setup move
    rows = first[1:] + second[1:]
    assert all(r["f_b"] <= 1.05 for r in rows), rows
    assert all(r["f_b[2]"] == 0 for r in rows), rows        # inside thresh: no migration
    assert second[-1]["f_b[5]"] == 1 + 20 + 10
    assert second[-1]["PotEng"] == pytest.approx(first[0]["PotEng"], abs=1e-12)


def test_power_cells_leave_a_bunched_2d_start(run, tmp_path):
    # power cells: face shifts scale with the cell size, not with the (small) distance between
    # bunched generators; before, the imbalance stayed at 6.4 after 60 moves (measured)
    (tmp_path / "gens.txt").write_text(BUNCHED_2D_8)
    res = run(balanced_run(LJ_WALLS_2D, "scale distance power yes", steps=600), nprocs=8,
              cwd=tmp_path)
    assert res.ok, res.stdout[-3000:]
    hist = [r["f_b"] for r in res.thermo[-1]][1:]
    assert hist[0] > 6.0
    assert max(hist[-5:]) < 2.0, hist                      # measured 1.50 at move 60
    assert all(b <= a * 1.05 for a, b in zip(hist[::10], hist[10::10])), hist


def test_generators_pushed_into_one_wall_point(run, tmp_path):
    # brick start 4x1 along x, matter at the x-low wall: the setup moves push three generators
    # through the wall onto the same clamped point (same y). Cells of no volume crashed the
    # neighbor build; now the generators are moved apart and the run goes on, atoms intact.
    deck = """units lj
atom_style atomic
dimension 2
boundary f p p
lattice hex 0.8
region box block 0 100 0 24 -0.5 0.5
create_box 1 box
region slab block 0 25 0 24 -0.5 0.5
create_atoms 1 region slab
mass 1 1.0
velocity all create 1.5 87287 loop geom
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve
fix 2 all enforce2d
fix 3 all wall/reflect xlo EDGE xhi EDGE
timestep 0.004
vd3 init centres
fix bal all vd3/balance 100 sigma 0.7 load count scale distance gain 0.5 iterations 5 initial 50
""" + tag_dump(100) + "thermo_style custom step pe f_bal f_bal[7]\nthermo 100\nrun 1000\n"
    res = run("processors 4 1 1\n" + deck, nprocs=4, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    rows = res.thermo[-1]
    assert rows[-1]["f_bal"] < 1.2, rows                   # measured 1.06 at step 1000
    n = len(read_tags(tmp_path / "tags.dump")[0])
    for snap in read_tags(tmp_path / "tags.dump"):
        assert snap == list(range(1, n + 1))


# free particles (no forces) drifting at a constant velocity through a box that follows them
# (shrink-wrapped in x) or stands (fixed, wide enough): the matter of every cell moves by v t
DRIFT = """units lj
atom_style atomic
dimension 2
boundary BOUNDS p p
lattice sq 0.8
region box block XLO XHI 0 10 -0.5 0.5
create_box 1 box
region slab block 0 20 0 10 -0.5 0.5
create_atoms 1 region slab
mass 1 1.0
pair_style zero 2.5
pair_coeff * *
neighbor 0.3 bin
neigh_modify every 1 delay 0 check no
velocity all set 1.0 0.0 0.0 units box
fix 1 all nve
fix 2 all enforce2d
timestep 0.005
vd3
fix b all vd3/balance 100 sigma 0 cells cells.txt
run 400
"""


@pytest.mark.parametrize("bounds", ["s", "f"])
def test_sigma0_generators_follow_the_matter_when_the_box_moves(run, tmp_path, bounds):
    # sigma 0 (flow 1): the generators move by the drift of their matter. The generators are
    # stored in box fractions, so a shrink-wrapped box that moves with the slab moves them too;
    # that motion was added to the drift (generators at 2 v t after time t), now it is taken off.
    # A move sees the box of the previous reneighbouring (here one step old): the cells written
    # after it, in the new box, are ahead by the box's motion over that step, v dt (not summed
    # over the moves)
    from csph_vd3.vd3_cellfile import read_cells
    xlo, xhi = ("0", "20") if bounds == "s" else ("-1", "40")
    deck = DRIFT.replace("BOUNDS", bounds).replace("XLO", xlo).replace("XHI", xhi)
    res = run(deck, nprocs=2, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    snaps = read_cells(tmp_path / "cells.txt")
    first, last = min(snaps), max(snaps)
    assert last == 400
    vdt = 1.0 * 0.005
    vt, lag = vdt * (last - first), (vdt if bounds == "s" else 0.0)
    for a, b in zip(snaps[first], snaps[last]):
        assert b["g"][0] - a["g"][0] == pytest.approx(vt + lag, abs=1e-9), (bounds, a["g"], b["g"])
        assert b["g"][1] == pytest.approx(a["g"][1], abs=1e-9)
