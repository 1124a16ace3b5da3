"""Known bug (found 2026-12-15, not fixed): one rank whose single cell is the whole periodic
box, generator off the box centre, loses pair interactions at setup (2-d LJ: E_pair -2.6004
instead of brick's -2.6249). A generator at the box centre is right. Strict xfail: this test
fails as soon as the bug is fixed, so that the mark is removed then."""
import pytest

from vd3_inputs import LJ_2D, THERMO, assert_same_thermo

L = 20 * (2 / 0.8442) ** 0.5


@pytest.mark.xfail(strict=True, reason="single periodic cell with an off-centre generator "
                   "loses ghosts (see module docstring)")
def test_single_cell_off_centre_generator_matches_brick(run, tmp_path):
    steps = THERMO + "thermo 10\nrun 0\n"
    ref = run(LJ_2D + steps, nprocs=1, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    (tmp_path / "vd3").mkdir()
    # the centroid of the lattice's atoms (L/2 - a/4 along x and y): where the setup moves
    # put a lone generator
    (tmp_path / "vd3" / "gens.txt").write_text("15.00710564 15.00710564 0\n")
    res = run(LJ_2D + "vd3 init file gens.txt\n" + steps, nprocs=1, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-10)


def test_single_cell_centred_generator_matches_brick(run, tmp_path):
    steps = THERMO + "thermo 10\nrun 0\n"
    ref = run(LJ_2D + steps, nprocs=1, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(f"{L / 2} {L / 2} 0\n")
    res = run(LJ_2D + "vd3 init file gens.txt\n" + steps, nprocs=1, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-10)
