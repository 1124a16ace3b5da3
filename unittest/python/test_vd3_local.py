"""VD3's local paths: owners found from the ring of neighbour cells (a wider search only for an
atom that went further), exchange with the neighbour ranks only (Irregular only when an atom
goes beyond them), on up to 32 ranks; and VD3 and CSPH driven through the Python module on
1 and 2 ranks, equal to build/lmp."""
import re
import subprocess

import numpy as np
import pytest

from csph_vd3.paths import VENV_PYTHON, run_env
from csph_vd3.runner import mpirun_prefix, parse_thermo
from test_vd3_csph import deck as csph_deck
from vd3_inputs import LJ_2D, LJ_MELT, THERMO, assert_same_thermo, read_tags, tag_dump

STATS = re.compile(
    r"vd3 stats: owners (\d+) from the ring, (\d+) by a wider search\n"
    r"vd3 stats: exchanges (\d+) with neighbours only, (\d+) through Irregular\n"
    r"vd3 stats: exchange neighbours per rank (\S+) mean (\d+) max; per neighbour exchange "
    r"(\S+) messages and (\S+) bytes sent per rank \(mean\)\n"
    r"vd3 stats: forward comm messages per rank (\S+) mean (\d+) max")


def stats(text):
    """The numbers of the last `vd3 stats` output, by name."""
    found = STATS.findall(text)
    assert found, text[-3000:]
    names = ("ring", "wide", "local", "irregular", "nbr_mean", "nbr_max", "msg", "bytes",
             "fwd_mean", "fwd_max")
    return {k: float(v) for k, v in zip(names, found[-1])}


# ---------------------------------------------------------------------------------------
# the Python module

DRIVER = """import sys
from csph_vd3.lmp import lammps
lmp = lammps(screen=True)
lmp.file(sys.argv[1])
lmp.close()
lmp.finalize()
"""


def run_python(tmp_path, text, nprocs):
    """The input run by the venv's python through csph_vd3.lmp (under mpirun for nprocs > 1)."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "in.py").write_text(text)
    (tmp_path / "driver.py").write_text(DRIVER)
    out = subprocess.run(mpirun_prefix(nprocs) + [str(VENV_PYTHON), "driver.py", "in.py"],
                         cwd=tmp_path, capture_output=True, text=True, env=run_env(), timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return out.stdout


LJ_BALANCED = LJ_MELT + "vd3\nfix b all vd3/balance 50\n" + THERMO + "thermo 50\nrun 100\n"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_python_module_lj_vd3_balance(run, tmp_path, nprocs):
    # this deck crashed in CommVD3::exchange -> Atom::map_clear under python (Comm::map_style
    # read before any Comm::init()): now the same thermo as build/lmp, to the last digit
    text = LJ_BALANCED + "vd3 stats\n"
    ref = run(text, nprocs=nprocs, cwd=tmp_path / "lmp")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    out = run_python(tmp_path / "py", text, nprocs)
    got = parse_thermo(out)
    assert len(got) == 1 and len(got[0]) == 3
    assert_same_thermo(got[0], ref.thermo[0], 0.0)
    assert got[0][-1]["Atoms"] == 864
    assert stats(out) == stats(ref.stdout)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_python_module_csph_vd3(run, tmp_path, nprocs):
    # the MD-to-SPH workflow: CSPH particles rebalanced by VD3, through the Python module
    text = (csph_deck("adaptive") + "vd3 init random 7\nfix b all vd3/balance 20\n"
            "thermo_style custom step dt c_tot[2] c_tot[3] c_tot[7] atoms\n"
            "thermo_modify norm no format float %20.15g\nthermo 50\nrun 200\n")
    ref = run(text, nprocs=nprocs, cwd=tmp_path / "lmp")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    got = parse_thermo(run_python(tmp_path / "py", text, nprocs))
    assert len(got) == 1 and len(got[0]) == 5
    assert_same_thermo(got[0], ref.thermo[0], 0.0, columns=("Dt", "c_tot[2]", "c_tot[3]",
                                                             "c_tot[7]"))
    assert got[0][-1]["Atoms"] == 576


# ---------------------------------------------------------------------------------------
# owner search and exchange

# 16 generators on a line along x (slab cells): the ring of a cell (its neighbours and
# theirs) holds 5 of the 16, so an atom moved by half the box is beyond it
SLABS = 16


# shifted off the lattice planes, so that no atom of the initial lattice sits on a face
SLAB_X = (np.arange(SLABS) + 0.5 + 0.137)


def slab_file(path):
    lines = [f"{x * L2D / SLABS:.12g} {L2D / 2:.12g}" for x in SLAB_X]
    path.write_text("\n".join(lines) + "\n")


L2D = 20 * (2 / 0.8442) ** 0.5    # LJ_2D: sq2 lattice, 20 cells


def test_atom_beyond_the_ring(run, tmp_path):
    # atom 1 is put half a box away between runs: its rank finds its owner by the wider
    # search, the exchange goes through Irregular, and every atom sits on the rank of its
    # nearest generator (checked from the dump) with none lost, the energy as with brick
    jump = ("run 20\nvariable xj equal x[1]+0.5*lx\nvariable yj equal y[1]+0.37*ly\n"
            "set atom 1 x ${xj} y ${yj}\ncompute p all property/atom proc\nrun 0\n")
    dump = ("write_dump all custom final.dump id x y c_p "
            "modify sort id format float %.17g\nvd3 stats\n")
    # atoms mapped (x[1] in a variable needs it): the exchanges clear and set the map too
    base = LJ_2D.replace("atom_style atomic\n", "atom_style atomic\natom_modify map array\n")
    # (brick on 1 rank: on several, brick's exchange loses an atom that skips a sub-box)
    ref = run(base + THERMO + "thermo 10\n" + jump, nprocs=1, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    (tmp_path / "vd3").mkdir()
    slab_file(tmp_path / "vd3" / "gens.txt")
    before = base + "vd3 init file gens.txt\n" + THERMO + "thermo 10\nrun 20\nvd3 stats\n"
    res = run(before + jump.replace("run 20\n", "") + dump, nprocs=SLABS, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    blocks = [stats(m.group(0)) for m in STATS.finditer(res.stdout)]
    assert len(blocks) == 2
    s0, s1 = blocks
    # wider searches: at the install (atoms still on their brick ranks, far from the new
    # cells), then none in 20 steps of the melt, and one for atom 1 after its jump
    assert s0["wide"] <= 800 and s0["ring"] >= 2400
    assert 1 <= s1["wide"] - s0["wide"] <= 3
    assert s1["ring"] - s0["ring"] >= 795
    assert s0["irregular"] == 1                  # the install only
    assert s0["local"] >= 2                      # the run's setup and reneighbourings
    assert s1["irregular"] == 2                  # the jump
    for b in (0, 1):
        assert_same_thermo(res.thermo[b], ref.thermo[b], 1e-9)
    state = np.loadtxt(tmp_path / "vd3" / "final.dump", skiprows=9)
    assert list(state[:, 0].astype(int)) == list(range(1, 801))
    gx = SLAB_X * L2D / SLABS
    d = state[:, 1][:, None] - gx[None, :]
    d -= L2D * np.round(d / L2D)
    dy = state[:, 2] - L2D / 2
    dy -= L2D * np.round(dy / L2D)
    dist = d ** 2 + dy[:, None] ** 2
    assert np.array_equal(state[:, 3].astype(int), np.argmin(dist, axis=1))


MELT_4000 = LJ_MELT.replace("0 6 0 6 0 6", "0 10 0 10 0 10")
LJ_2D_3200 = LJ_2D.replace("0 20 0 20", "0 40 0 40")


@pytest.mark.parametrize("deck,natoms,nprocs", [(MELT_4000, 4000, 16), (MELT_4000, 4000, 32),
                                                (LJ_2D_3200, 3200, 32)])
def test_many_ranks_equal_brick(run, tmp_path, deck, natoms, nprocs):
    # small LJ systems on 16 and 32 ranks (oversubscribed), cells rebalanced: the thermo of
    # brick, no atom lost, owners from the ring and exchanges with neighbour ranks only
    steps = THERMO + "thermo 50\nrun 200\n"
    ref = run(deck + steps, nprocs=nprocs, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    res = run(deck + "vd3 init random 4821\nvd3 stats\nfix b all vd3/balance 50\n"
              + tag_dump(100) + steps + "vd3 stats\n", nprocs=nprocs, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-9)
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, natoms + 1))
    s0, s1 = [stats(m.group(0)) for m in STATS.finditer(res.stdout)]
    # the install searches widely (atoms still on their brick ranks); in the run only the first
    # reneighbouring after a balancing move does, for the few atoms whose new cell is beyond the
    # ring of their old one (the default centroidal move carries a generator up to 0.3 of the
    # way to its atoms' centroid: measured 7 / 31 of 4000 atoms over the run on 16 / 32 ranks)
    assert s0["ring"] + s0["wide"] == natoms
    assert s1["wide"] - s0["wide"] <= 0.02 * natoms
    assert (s1["ring"] + s1["wide"]) - (s0["ring"] + s0["wide"]) == 21 * natoms    # setup + 20
    # 3 rebalancings: each may send atoms beyond the neighbours (Irregular), the rest not
    assert s1["local"] >= 18 and s1["local"] + s1["irregular"] == 22
    # one count message per exchange neighbour, and one of atoms to those that get some;
    # the exchange neighbours are the ghosts' ranks
    assert s1["nbr_mean"] <= s1["msg"] <= 2 * s1["nbr_mean"]
    assert s1["fwd_max"] <= s1["nbr_max"]
    if deck is LJ_2D_3200:
        assert s1["nbr_max"] <= nprocs // 2    # 2-d cells of ~7 sigma, cutoff 2.8


@pytest.mark.parametrize("deck, message", [
    (LJ_MELT + "vd3 stats\n", "vd3 stats: the vd3 decomposition is not installed"),
    (LJ_MELT + "vd3\nvd3 stats now\n", "vd3 stats takes no arguments"),
])
def test_stats_bad_input(run, tmp_path, deck, message):
    res = run(deck, nprocs=2, cwd=tmp_path)
    assert not res.ok
    errors = [l for l in (res.stdout + res.stderr).splitlines() if "ERROR" in l]
    assert errors and message in errors[0], errors


# ---------------------------------------------------------------------------------------
# cells: each rank builds its own and those that can come within the ghost cutoff of it

CELLS = re.compile(r"vd3 stats: cells built per rank (\S+) mean (\d+) max of (\d+), (\d+) ranks "
                   r"from a whole-box container")

STRIP_2D = LJ_2D.replace("0 20 0 20", "0 100 0 8").replace(
    "dimension 2\n", "dimension 2\nboundary p s p\n")
STRIP_3D = LJ_MELT.replace("0 6 0 6 0 6", "0 40 0 4 0 4")


@pytest.mark.parametrize("deck,zone", [(STRIP_2D, "cell"), (STRIP_2D, "atoms"), (STRIP_3D, "atoms")])
def test_local_cells_equal_brick(run, tmp_path, deck, zone):
    # long boxes on 16 ranks: every rank builds a few cells (its own and those within reach,
    # none from a container of all 16), shrink-wrapped (the cells rebuilt at every
    # reneighbouring) or periodic with the ghost zones moved to the atoms; the thermo of
    # brick, no atom lost
    steps = THERMO + "thermo 50\nrun 200\n"
    ref = run(deck + steps, nprocs=16, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    res = run(deck + f"vd3 init random 4821 zone {zone}\nfix b all vd3/balance 50\n"
              + tag_dump(100) + steps + "vd3 stats\nprint 'move followed $(f_b[10])'\n",
              nprocs=16, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-9)
    natoms = int(ref.thermo[-1][0]["Atoms"])
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, natoms + 1))
    mean, most, nprocs, whole = CELLS.findall(res.stdout)[-1]
    assert int(nprocs) == 16 and int(whole) == 0
    assert 2 <= float(mean) and int(most) <= 10
    # the centroidal move's steps: sums to the generators of a rank's neighbourhood (its cell's
    # face neighbours and theirs) only, not to all 15 other ranks
    followed = float(re.findall(r"move followed (\S+)", res.stdout)[-1])
    assert 2 <= followed <= 10


# 16 generators of a 2-d LJ box (LJ_2D: 30.78 sigma, ghost cutoff 2.8): 12 in the central
# 0.4 of the box, 4 around it, whose cells are several times larger. The near cells of a rank
# are found within its own cell's radius (VD3::near_cells); here some small cells can link
# with a large cell whose generator lies beyond that reach, and are told by its rank
# (VD3::must_tell): without the tells 136 forward messages instead of the 138 that the reach
# of the largest radius (main before this) gives, as the links are
TOLD_GENERATORS = """9.371992 12.183476
19.288640 14.435756
18.668059 14.184244
20.642844 11.039367
14.193507 19.310862
13.579489 15.171775
9.897734 12.525639
17.565473 12.936798
14.655892 15.773482
15.559696 17.529162
13.331079 12.614636
17.363538 12.708539
3.503512 20.479882
14.753983 19.971613
21.146625 1.013989
6.969780 17.544772
"""
FORWARD = re.compile(r"vd3 stats: forward comm messages per rank (\S+) mean")


def test_cells_told_by_a_larger_one(run, tmp_path):
    steps = THERMO + "thermo 50\nrun 200\n"
    ref = run(LJ_2D + steps, nprocs=16, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    (tmp_path / "vd3").mkdir()
    (tmp_path / "vd3" / "gens.txt").write_text(TOLD_GENERATORS)
    res = run(LJ_2D + "vd3 init file gens.txt\n" + steps + "vd3 stats\n", nprocs=16,
              cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-9)
    told = int(re.findall(r"(\d+) cells added as told by a larger one", res.stdout)[-1])
    assert told >= 1
    assert float(FORWARD.findall(res.stdout)[-1]) * 16 == 138


# ---------------------------------------------------------------------------------------
# held generators: each rank holds those of its neighbourhood (within the held radius of its
# own, vd3_genset.h), updated after a move by messages between held ranks

HELD = re.compile(r"vd3 stats: generators held per rank (\S+) mean (\d+) max of (\d+); gathers of "
                  r"all generators (\d+), held-set updates by round 2 (\d+), owners beyond the "
                  r"held set (\d+)")

# a strip of 16 cells along x, each ~19 x 4.6 sigma (shrink-wrapped in y: cells rebuilt at
# every reneighbouring): the held radius (1.25 times what the cells need) spans ~3-4 cells each way
STRIP_HELD = LJ_2D.replace("0 20 0 20", "0 200 0 3").replace(
    "dimension 2\n", "dimension 2\nboundary p s p\n")
# the same with vacuum beyond x = 140 lattice units: cells without atoms are split off their
# donors (generators that jump), their cells grow, and the held sets follow by round 2 or a
# gather
STRIP_GAP = STRIP_HELD.replace("create_atoms 1 box",
                               "region fill block 0 140 0 3 -0.5 0.5\ncreate_atoms 1 region fill")


@pytest.mark.parametrize("deck,init", [(STRIP_HELD, "lattice 16 1 1"), (STRIP_GAP, "lattice 16 1 1")])
def test_held_generators_bounded(run, tmp_path, deck, init):
    steps = THERMO + "thermo 50\nrun 300\n"
    ref = run(deck + steps, nprocs=16, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    res = run(deck + f"vd3 init {init}\nfix b all vd3/balance 50\n" + tag_dump(100) + steps
              + "vd3 stats\nprint 'held $(f_b[11])'\n", nprocs=16, cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-9)
    natoms = int(ref.thermo[-1][0]["Atoms"])
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, natoms + 1))
    mean, most, nprocs, gathers, round2, far = HELD.findall(res.stdout)[-1]
    held = float(re.findall(r"held (\S+)", res.stdout)[-1])
    assert int(nprocs) == 16 and held == int(most)
    if deck is STRIP_HELD:
        # no rank holds all 16; no gather after the install (the moves: round 1)
        assert int(most) <= 7 and int(gathers) == 0
    else:
        # the split cells reach across the strip: the sets grow by round 2 or a gather
        assert int(gathers) + int(round2) >= 1


def test_atom_beyond_held_set(run, tmp_path):
    # an atom put 150 sigma away along the strip (3 sigma above it, clear of the others): the
    # rank that has it holds 5 of the 16 generators, none near the atom, so its owner is found
    # among all generators after one gather, at that exchange only; brick moves it by
    # displace_atoms (its exchange would lose it), vd3 by set (the exchange must find it)
    deck = STRIP_HELD.replace("create_atoms 1 box\n", "create_atoms 1 box\nregion pick block "
                              "100.4 100.6 2.4 2.6 -0.5 0.5\ngroup jumper region pick\n")
    steps = THERMO + "thermo 50\nrun 100\n"
    ref = run(deck + steps + "displace_atoms jumper move 150 3.0 0 units box\nrun 100\n",
              nprocs=16, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:] + ref.stderr[-2000:]
    res = run(deck + "vd3 init lattice 16 1 1\nfix b all vd3/balance 50\n" + steps
              + "variable xn equal xcm(jumper,x)+150\nvariable yn equal xcm(jumper,y)+3.0\n"
              "set group jumper x ${xn} y ${yn}\nrun 100\nvd3 stats\n", nprocs=16,
              cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-9)
    assert int(res.thermo[-1][-1]["Atoms"]) == 1400
    mean, most, nprocs, gathers, round2, far = HELD.findall(res.stdout)[-1]
    assert int(most) <= 7 and int(far) == 1 and int(gathers) == 1


# ---------------------------------------------------------------------------------------
# round 1 of the held-set update through the relay (VD3::Relay, vd3 relay N): the same owners
# and positions as sending every new generator directly to the ranks that hold it

ROUND1 = re.compile(r"vd3 stats: round 1 after (\d+) moves \((\d+) sent directly, (\d+) refused "
                    r"by the relay\): per rank and move (\S+) messages mean (\S+) max, (\S+) bytes "
                    r"mean; directly to every held rank (\S+) messages mean (\S+) max")


@pytest.mark.parametrize("deck,init", [(STRIP_HELD, "lattice 16 1 1"),
                                       (STRIP_GAP, "lattice 16 1 1"),
                                       (MELT_4000, "random 4821")])
def test_relay_equals_direct(run, tmp_path, deck, init):
    # 16 ranks: held sets of 5 of 16 (the strip), sets that grow by round 2 or a gather (the
    # strip with vacuum), all 16 held (the 3-d melt); relay 0 sends every round 1 through the
    # relay, the default (relay 128) directly at this size: identical dumps of owners and
    # positions at every 50 steps
    steps = THERMO + "thermo 50\nrun 300\n"
    dump = ("dump own all custom 50 own.dump id proc x y z\ndump_modify own sort id format "
            "float %.17g\n")
    runs = {}
    for relay in ("relay 0", ""):
        cwd = tmp_path / (relay.replace(" ", "") or "direct")
        res = run(deck + f"vd3 init {init} {relay}\nfix b all vd3/balance 50\n" + dump + steps
                  + "vd3 stats\n", nprocs=16, cwd=cwd)
        assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
        moves, direct, refused = (int(v) for v in ROUND1.findall(res.stdout)[-1][:3])
        assert moves >= 5 and refused == 0
        assert direct == (0 if relay else moves)
        runs[relay] = (cwd / "own.dump").read_text()
    assert runs["relay 0"] == runs[""]


def test_restart_written_without_a_gather(run, tmp_path):
    # write_restart on 16 ranks holding 5 generators each: the generators go to rank 0 only
    # (no gather of all to every rank: vd3 stats counts none), and the run read back on 16
    # ranks goes on as the uninterrupted one (the strip made periodic in y: shrink-wrapped, the
    # pressure after read_restart differed by 3.5e-5 relative, temperature and energies equal:
    # LAMMPS's shrink-wrap margin taken from the box in the restart file, comm brick alike, see
    # test_vd3_restart.py::test_shrink_wrapped_restart_like_brick)
    deck = STRIP_HELD.replace("boundary p s p", "boundary p p p")
    fix = "fix b all vd3/balance 50\n"
    out = THERMO + "thermo 50\n"
    full = run(deck + "vd3 init lattice 16 1 1\n" + fix + out + "run 300\n", nprocs=16,
               cwd=tmp_path / "full")
    first = run(deck + "vd3 init lattice 16 1 1\n" + fix + out + "run 200\n"
                "write_restart r.bin\nvd3 stats\n", nprocs=16, cwd=tmp_path / "a")
    assert full.ok and first.ok, first.stdout[-2000:] + first.stderr[-2000:]
    mean, most, nprocs, gathers, round2, far = HELD.findall(first.stdout)[-1]
    assert int(most) <= 7 and int(gathers) == 0
    keep = "\n".join(l for l in deck.splitlines()
                     if l.split()[:1] in (["neighbor"], ["neigh_modify"], ["fix"])) + "\n"
    second = run("read_restart ../a/r.bin\ncompute_modify thermo_temp extra/dof 2\n" + keep
                 + "vd3 init lattice 16 1 1\n" + fix + out + "run 100\n", nprocs=16,
                 cwd=tmp_path / "b")
    assert second.ok, second.stdout[-2000:] + second.stderr[-2000:]
    assert "16 generators from restart" in second.stdout
    assert_same_thermo(second.thermo[-1], full.thermo[-1][4:], 1e-9)
