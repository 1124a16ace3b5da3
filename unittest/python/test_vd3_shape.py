"""fix vd3/balance shape keywords: faces area (a face pulls in proportion to its area) and
lloyd (Lloyd steps at setup); the physics stays that of comm brick."""
import pytest

from csph_vd3.vd3_cells import read_cells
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
    # the recommended line, rebalancing every 20 steps: thermo equals comm brick, every atom
    # once
    steps = THERMO + "thermo 100\nrun 1000\n"
    ref = run(LJ_2D + steps, nprocs=nprocs, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    fix = ("fix b all vd3/balance 20 sigma 0.7 load count scale distance gain 0.5 iterations 5 "
           "initial 50 thresh 1.02 compact 0.15 faces area lloyd 20\n")
    res = run(LJ_2D + "vd3 init random 5\n" + fix + tag_dump(250) + steps, nprocs=nprocs,
              cwd=tmp_path / "vd3")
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
                                     ("faces round", "faces must be equal or area")])
def test_shape_keywords_refused(run, tmp_path, opt, msg):
    res = run(LJ_2D + f"vd3\nfix b all vd3/balance 10 {opt}\n", nprocs=1, cwd=tmp_path)
    assert not res.ok
    assert msg in res.stdout + res.stderr
