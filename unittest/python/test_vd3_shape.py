"""fix vd3/balance shape keywords: faces area (a face pulls in proportion to its area) and
lloyd (Lloyd steps at setup); the physics stays that of comm brick."""
import pytest

from csph_vd3.vd3_cellfile import read_cells
from csph_vd3.vd3_static import BUNCHED_2D_8, LJ_WALLS_2D
from vd3_inputs import LJ_2D, THERMO, assert_same_thermo, read_tags, tag_dump

# LJ_2D: sq2 lattice 0.8442, 20 x 20 cells, periodic box of side L
L = 20 * (2 / 0.8442) ** 0.5


def _quadrants(eps):
    """2 x 2 generators at the quadrant centres, the top right one moved by eps along x: the
    four-cell vertex at the box centre splits into two with a face of length ~eps between
    two diagonal cells."""
    q, t = 0.25 * L, 0.75 * L
    return f"{q} {q} 0\n{t} {q} 0\n{q} {t} 0\n{t + eps} {t} 0\n"


def _one_move(run, path, faces):
    path.mkdir()
    (path / "gens.txt").write_text(_quadrants(0.01))
    # walls, matter at rest, heavier to the top: the loads differ only along y; the lattice
    # shifted by a quarter cell, so that no atom sits on a face (no ties)
    base = LJ_2D.replace("dimension 2", "dimension 2\nboundary f f p").replace(
        "lattice sq2 0.8442", "lattice sq2 0.8442 origin 0.25 0.25 0").replace(
        "velocity all create 1.0 87287 loop geom\n", "").replace(
        "create_atoms 1 box", "region mat block 0.1 19.9 0.1 19.9 -0.5 0.5\ncreate_atoms 1 region mat")
    deck = (base + "vd3 init file gens.txt\nvariable w atom 1.0+y/ly\n"
            f"fix b all vd3/balance 10 sigma 1.0 load v_w faces {faces} cells cells.txt\n"
            "thermo_style custom step pe f_b\nthermo 10\nrun 10\n")
    res = run(deck, nprocs=4, cwd=path)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    snaps = read_cells(path / "cells.txt")
    return [(b["g"], a["g"]) for b, a in zip(snaps[0], snaps[10])]


def test_faces_area_tiny_face_does_not_pull(run, tmp_path):
    # the loads differ only along y: the tiny diagonal face must not move a generator along x.
    # With every face pulling equally it does (a step of gain r_c along the diagonal, whatever
    # the face's size): this is what turned the blast's 2 x 4 rectangles hexagonal.
    equal = _one_move(run, tmp_path / "equal", "equal")
    area = _one_move(run, tmp_path / "area", "area")
    dx_equal = max(abs(a[0] - b[0]) for b, a in equal)
    dx_area = max(abs(a[0] - b[0]) for b, a in area)
    dy_area = max(abs(a[1] - b[1]) for b, a in area)
    assert dx_equal > 0.05, equal
    assert dy_area > 0.05 and dx_area < 1e-2 * dy_area, area


@pytest.mark.parametrize("nprocs", [1, 2, 4, 8])
def test_faces_area_lloyd_keep_thermo(run, tmp_path, nprocs):
    # the recommended setting (zone atoms, faces area, lloyd), rebalancing every 20 steps:
    # thermo equals comm brick, every atom once
    steps = THERMO + "thermo 100\nrun 1000\n"
    ref = run(LJ_2D + steps, nprocs=nprocs, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    fix = ("fix b all vd3/balance 20 sigma 0.7 load count scale distance gain 0.5 iterations 5 "
           "initial 50 thresh 1.02 compact 0.15 faces area lloyd 20\n")
    res = run(LJ_2D + "vd3 init random 5 zone atoms\n" + fix + tag_dump(250) + steps,
              nprocs=nprocs, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8,
                       columns=[c for c in res.thermo[-1][0] if c not in ("Step", "Atoms")])
    n = int(ref.thermo[-1][0]["Atoms"])
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, n + 1))


def _setup(run, path, opts):
    path.mkdir()
    (path / "gens.txt").write_text(BUNCHED_2D_8)
    deck = (LJ_WALLS_2D + "vd3 init file gens.txt\n"
            f"fix b all vd3/balance 10 sigma 1.0 load count scale distance initial 50 "
            f"thresh 1.05 {opts}\nthermo_style custom step pe f_b f_b[3] f_b[4] f_b[8]\n"
            "thermo 10\nrun 0\n")
    res = run(deck, nprocs=8, cwd=path)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    return res.thermo[-1][0]


def test_lloyd_setup_compact_and_balanced(run, tmp_path):
    # eight generators bunched in a corner of 2-d matter at rest between walls: the setup
    # moves balance the counts; Lloyd steps then round the cells (fewer ghosts in total and
    # on the worst rank) and the balancing moves after them keep the counts within thresh
    plain = _setup(run, tmp_path / "plain", "")
    lloyd = _setup(run, tmp_path / "lloyd", "lloyd 20")
    assert plain["f_b"] <= 1.05 and lloyd["f_b"] <= 1.05, (plain, lloyd)
    assert lloyd["f_b[4]"] < 0.95 * plain["f_b[4]"], (plain, lloyd)
    assert lloyd["f_b[3]"] < plain["f_b[3]"], (plain, lloyd)


@pytest.mark.parametrize("opt,msg", [("lloyd -1", "lloyd must be >= 0, not -1"),
                                     ("faces round", "faces must be equal or area"),
                                     ("lloyd 5", "lloyd needs initial > 0"),
                                     ("initial 5 lloyd 5 power yes", "lloyd needs initial > 0")])
def test_shape_keywords_refused(run, tmp_path, opt, msg):
    res = run(LJ_2D + f"vd3\nfix b all vd3/balance 10 {opt}\n", nprocs=1, cwd=tmp_path)
    assert not res.ok
    assert msg in res.stdout + res.stderr


def _zone_counts(cut, inset=0.0):
    """Ghosts of one quadrant cell of the shifted LJ_2D lattice (periodic), three zones:
    grown with square corners (brick's box), with one chamfer per corner, with round corners
    (the atoms that are really within the cutoff of the cell)."""
    import numpy as np
    a = (2 / 0.8442) ** 0.5
    pts = [((i + 0.5) * a / 2, (j + 0.5) * a / 2) for i in range(40) for j in range(40)
           if (i + j) % 2 == 0]
    p = np.array(pts)
    h = L / 2
    imgs = np.vstack([p + [sx * L, sy * L] for sx in (-1, 0, 1) for sy in (-1, 0, 1)])
    outside = ((imgs[:, 0] < 0) | (imgs[:, 0] > h) | (imgs[:, 1] < 0) | (imgs[:, 1] > h))
    # distances beyond the square [inset, h - inset] (the cell, or its atoms' extent)
    dx = np.maximum(np.maximum(inset - imgs[:, 0], imgs[:, 0] - h + inset), 0.0)
    dy = np.maximum(np.maximum(inset - imgs[:, 1], imgs[:, 1] - h + inset), 0.0)
    square = outside & (dx <= cut) & (dy <= cut)
    chamfer = square & ((dx + dy) / 2 ** 0.5 <= cut)
    round_ = outside & (dx * dx + dy * dy <= cut * cut)
    return int(square.sum()), int(chamfer.sum()), int(round_.sum()), len(pts)


def _needed(cut):
    """atoms of the other quadrants (periodic images) within cut of an atom of one quadrant"""
    import numpy as np
    a = (2 / 0.8442) ** 0.5
    p = np.array([((i + 0.5) * a / 2, (j + 0.5) * a / 2) for i in range(40) for j in range(40)
                  if (i + j) % 2 == 0])
    h = L / 2
    imgs = np.vstack([p + [sx * L, sy * L] for sx in (-1, 0, 1) for sy in (-1, 0, 1)])
    own = p[(p[:, 0] < h) & (p[:, 1] < h)]
    other = imgs[(imgs[:, 0] < 0) | (imgs[:, 0] > h) | (imgs[:, 1] < 0) | (imgs[:, 1] > h)]
    d2 = ((other[:, None, :] - own[None, :, :]) ** 2).sum(-1).min(1)
    return int((d2 <= cut * cut).sum())


def _ghosts(res):
    line = next(l for l in res.stdout.splitlines() if l.startswith("Nghost:"))
    w = line.split()
    return float(w[1]), float(w[3]), float(w[5])    # ave, max, min


def _quadrant_runs(run, tmp_path, options):
    """The 2-d lattice shifted off the faces, 4 ranks, run 0 + 50 steps: under comm brick on a
    2 x 2 grid, and under vd3 with the quadrant generators and `options`; (ref, res)."""
    base = LJ_2D.replace("lattice sq2 0.8442", "lattice sq2 0.8442 origin 0.25 0.25 0")
    steps = THERMO + "thermo 10\nrun 0\nrun 50\n"
    ref = run("processors 2 2 1\n" + base + steps, nprocs=4, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(_quadrants(0.0))
    res = run(base + f"vd3 init file gens.txt {options}\n" + steps, nprocs=4,
              cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    return ref, res


@pytest.mark.parametrize("chamfer", ["no", "yes"])
def test_chamfered_ghost_zone(run, tmp_path, chamfer):
    # four square cells (quadrants) on 4 ranks, atoms off the faces: brick's square-cornered
    # zone without chamfers, the corners cut with them, never fewer ghosts than the atoms
    # really within the ghost cutoff; the thermo is brick's either way
    square, cut45, round_, n = _zone_counts(2.8)
    assert round_ <= cut45 < square
    ref, res = _quadrant_runs(run, tmp_path, f"chamfer {chamfer}")
    assert _ghosts(ref) == (square, square, square)
    assert _ghosts(res) == ((cut45,) * 3 if chamfer == "yes" else (square,) * 3)
    assert int(res.thermo[0][0]["Atoms"]) == n
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-10)


def test_zone_atoms_ghost_count(run, tmp_path):
    # zone atoms: the zones of the quadrant cells of the test above end at the cutoff from the
    # outermost atoms (a quarter lattice spacing inside every face), not from the faces: at
    # most the atoms of that chamfered zone, never fewer than the atoms really within the
    # cutoff of an owned atom (measured: exactly those, 132), and the thermo of brick
    a = (2 / 0.8442) ** 0.5
    cell, _, _, n = _zone_counts(2.8)
    _, tight, round_, _ = _zone_counts(2.8, inset=0.25 * a)
    assert round_ <= tight < cell
    ref, res = _quadrant_runs(run, tmp_path, "zone atoms")
    ave, mx, mn = _ghosts(res)
    assert ave == mx == mn
    assert _needed(2.8) <= ave <= tight, (ave, tight)
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-10)


def test_zone_atoms_violent_motion_empty_ranks(run, tmp_path):
    # a liquid slab streaming at 40 sigma/tau through vacuum, generators bunched in a corner
    # (cells smaller than the cutoff, ranks without atoms: they ask for no ghosts at all),
    # rebalanced every 50 steps: thermo of brick, every atom once
    from vd3_inputs import LJ_MELT, bunched
    base = LJ_MELT.replace("create_atoms 1 box", "region half block 0 3 EDGE EDGE EDGE EDGE\n"
                           "create_atoms 1 region half")
    base = base.replace("fix 1 all nve", "velocity all set 40.0 3.0 0.0 sum yes\nfix 1 all nve")
    base = base.replace("units lj", "units lj\nprocessors 1 * *")
    steps = THERMO + "thermo 100\nrun 1000\n"
    ref = run(base + steps, nprocs=8, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(bunched(8, lo=0.5, spread=0.4, seed=3))
    res = run(base + "vd3 init file gens.txt zone atoms\n"
              "fix b all vd3/balance 50 sigma 1.0 gain 0.05\n" + tag_dump(100)
              + steps.replace("atoms", "atoms f_b[7]"), nprocs=8, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8)
    assert min(r["f_b[7]"] for r in res.thermo[-1]) == 0    # some rank owned no atom
    n = int(res.thermo[-1][0]["Atoms"])
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, n + 1))


def test_zone_refused(run, tmp_path):
    res = run(LJ_2D + "vd3 zone box\n", nprocs=1, cwd=tmp_path)
    assert not res.ok
    assert "vd3 zone must be cell or atoms" in res.stdout + res.stderr


@pytest.mark.parametrize("install,fix", [
    ("vd3 init random 17 images no zone atoms",
     "fix b all vd3/balance 10 sigma 0.5 scale distance faces area"),
    ("vd3 init random 11 zone atoms chamfer no",
     "fix b all vd3/balance 25 sigma 0.8 load count power yes")])
def test_zone_atoms_3d_walls_power_keep_thermo(run, tmp_path, install, fix):
    # 3-d melt: cells ending at the periodic faces, and power cells, with the ghost zones
    # around the atoms: thermo of brick over 1000 steps, every atom once
    from vd3_inputs import LJ_MELT, assert_rebalanced_like_brick
    assert_rebalanced_like_brick(run, tmp_path, LJ_MELT, install, fix)
