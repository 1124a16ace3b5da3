"""VD3: bad input gives clear errors; restart, slab, box deformation."""
import pytest

from csph_vd3.lmp import lammps
from vd3_inputs import LJ_2D, LJ_MELT, THERMO, assert_same_thermo, read_tags, tag_dump

BOX_ONLY = LJ_MELT.split("create_atoms")[0]


def _error(res):
    return "\n".join(l for l in (res.stdout + res.stderr).splitlines() if "ERROR" in l)


@pytest.mark.parametrize("deck, message", [
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 sigma 1.5\n", "sigma must be in [0,1], not 1.5"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 sigma -0.1\n", "sigma must be in [0,1], not -0.1"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 0\n", "interval must be > 0, not 0"),
    (LJ_MELT + "vd3\nfix b all vd3/balance -5\n", "interval must be > 0, not -5"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 load bogus\n",
     "Unknown fix vd3/balance load measure bogus"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 load v_nothere\nrun 0\n",
     "Variable nothere for fix vd3/balance does not exist"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 cap 0.9\n", "cap must be in (0,0.5]"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 flow 1.2\n", "flow must be in [0,1], not 1.2"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 thresh 0.9\n", "thresh must be >= 1, not 0.9"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 initial -1\n", "initial must be >= 0, not -1"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 compact 1.5\n", "compact must be in [0,1], not 1.5"),
    (LJ_MELT + "fix b all vd3/balance 10\n", "needs the vd3 decomposition"),
    ("units lj\nvd3\n", "The vd3 command comes before the simulation box"),
    (BOX_ONLY + "vd3\n", "The vd3 command needs atoms"),
    (LJ_MELT + "vd3 init lattice 3 1 1\n", "does not match 2 MPI ranks"),
    (LJ_MELT + "vd3 init bogus\n", "Unknown vd3 init style bogus"),
    (LJ_MELT + "vd3 frobnicate\n", "Unknown vd3 keyword frobnicate"),
    (LJ_MELT + "vd3 off\n", "the vd3 decomposition is not installed"),
    (LJ_MELT + "vd3\nfix bal all balance 100 1.1 shift x 10 1.1\nrun 0\n",
     "Fix balance cannot be used with vd3"),
    (LJ_MELT.replace("region box block 0 6 0 6 0 6", "region box prism 0 6 0 6 0 6 1 0 0")
     + "vd3\n", "does not support triclinic"),
])
def test_bad_input(run, tmp_path, deck, message):
    res = run(deck, nprocs=2, cwd=tmp_path)
    assert not res.ok
    assert message in _error(res), _error(res) or res.stdout[-1500:]


# the refusals of comm_vd3.cpp, vd3.cpp and fix_vd3_balance.cpp that the decks above do not
# reach, in one serial LAMMPS (Python module, clear between the decks: no process per deck)
FLAT = """units lj
boundary p p f
region box block 0 100 0 100 0 0.0001 units box
create_box 1 box
create_atoms 1 single 1 1 0.00005 units box
create_atoms 1 single 50 50 0.00005 units box
mass 1 1.0
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0
neighbor 0.3 nsq
fix 1 all nve
"""
SERIAL_REFUSALS = [
    (LJ_MELT.replace("neighbor 0.3 bin", "neighbor 0.3 multi") + "comm_modify mode multi\nvd3\n"
     "run 0", "The vd3 decomposition requires comm_modify mode single"),
    ("atom_modify first g\n" + LJ_MELT + "group g type 1\ncomm_modify group g\nvd3\nrun 0",
     "The vd3 decomposition does not support comm_modify group"),
    (LJ_MELT.replace("block 0 6 0 6 0 6", "block 0 1 0 1 0 1") + "vd3\nrun 0",
     "Communication cutoff 2.8 for vd3 exceeds the periodic box length 1.679"),
    ("atom_modify id no\n" + LJ_MELT + "vd3\nrun 0\ncreate_atoms 1 single 0.1 0.1 0.1\nrun 0",
     "Atoms were added under vd3 without atom IDs: cannot find duplicates"),
    (LJ_2D + "vd3 init lattice 1 1 2", "vd3 init lattice needs Nz = 1 in 2d"),
    (LJ_MELT + "vd3 init random 0", "vd3 init random seed must be > 0"),
    (LJ_MELT + "vd3 init file nothere.txt", "Cannot read vd3 generator file nothere.txt"),
    (LJ_MELT + "vd3 slab w", "vd3 slab axis must be x, y or z"),
    (LJ_2D + "vd3 slab x", "vd3 slab is for 3d boxes"),
    (LJ_MELT + "vd3 relay -1", "vd3 relay must be >= 0"),
    (LJ_MELT + "vd3 relay", "Illegal vd3 relay command: missing argument"),
    (LJ_MELT + "vd3\nvd3 off brick now", "Illegal vd3 off command"),
    (LJ_MELT + "vd3\nvd3 off grid", "vd3 off goes back to brick or tiled, not grid"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 gain 0", "fix vd3/balance gain must be > 0, not 0"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 scale box",
     "fix vd3/balance scale must be cutoff or distance"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 speed 2", "Unknown fix vd3/balance keyword speed"),
    (LJ_MELT + "vd3\nfix b all vd3/balance 10 cells nodir/cells.txt",
     "Cannot open fix vd3/balance cells file nodir/cells.txt"),
    (LJ_MELT + "variable v equal 1.0\nvd3\nfix b all vd3/balance 10 load v_v\nrun 0",
     "Variable v for fix vd3/balance is not atom-style"),
    # the lists of the last run are gone after the next init: refused at the second run
    (LJ_MELT + "run 0\npair_style none\nvd3\nfix b all vd3/balance 10 load pairs\nrun 0\nrun 0",
     "Fix vd3/balance load pairs needs a perpetual pair neighbor list"),
    # a flat box of 4096 x 4096 load bins (5 values each) does not fit one message
    (FLAT + "vd3\nfix b all vd3/balance 2 iterations 2 grid 64\nrun 4",
     "Fix vd3/balance grid 64 needs 83886080 values per move for 1 ranks"),
]


@pytest.fixture(scope="module")
def serial_lmp():
    inst = lammps(check=False)
    yield inst
    inst.close()


@pytest.mark.parametrize("deck, message", SERIAL_REFUSALS,
                         ids=[m.split(" for ")[0][:40] for _, m in SERIAL_REFUSALS])
def test_refusal(serial_lmp, deck, message):
    serial_lmp.command("clear")
    with pytest.raises(Exception) as err:
        serial_lmp.commands_string(deck)
    # "ERROR: " or, from error->one, "ERROR on proc 0: "; the Python module cuts the message
    # at 100 characters
    text = str(err.value)
    head = text.split(": ", 1)[0] + ": "
    assert head in ("ERROR: ", "ERROR on proc 0: ") and (text[len(head):].startswith(
        message[:99 - len(head)])), text


def test_kspace_pppm_refused(run, tmp_path):
    deck = """units real
atom_style charge
lattice sc 4.0
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 box
mass * 1.0
set type 1 charge 0.0
pair_style lj/cut/coul/long 6.0
pair_coeff * * 0.1 3.0
kspace_style pppm 1.0e-4
kspace_modify gewald 0.3
vd3
"""
    res = run(deck, nprocs=2, cwd=tmp_path)
    assert not res.ok
    assert "Kspace style pppm needs a brick or RCB decomposition, not vd3" in _error(res)


@pytest.mark.parametrize("content, message", [
    ("1 1 1\n2 2 2\n3 3 3\n", "has 3 points for 4 MPI ranks"),
    ("1 1 1\n2 2 2\n3 3 3\n4 4 4\n5 5 5\n", "has 5 points for 4 MPI ranks"),
    ("1 1 1\n2 2 2\n30 3 3\n4 4 4\n", "point 3 lies outside the box"),
    ("1 1 1\n1 1 1\n3 3 3\n4 4 4\n", "generators of ranks 0 and 1 coincide"),
])
def test_bad_generator_file(run, tmp_path, content, message):
    (tmp_path / "g.txt").write_text(content)
    res = run(LJ_MELT + "vd3 init file g.txt\n", nprocs=4, cwd=tmp_path)
    assert not res.ok
    assert message in _error(res), _error(res)


def _generators(path):
    """Generator lines of the last snapshot of a cells file: {rank: (x, y, z)}."""
    snaps = path.read_text().split("ITEM: TIMESTEP")[1:]
    out = {}
    for line in snaps[-1].splitlines():
        if line.startswith("cell "):
            w = line.split()
            out[int(w[1])] = tuple(float(v) for v in w[2:5])
    return out


def _first_generators(path):
    snaps = path.read_text().split("ITEM: TIMESTEP")[1:]
    return {int(l.split()[1]): tuple(float(v) for v in l.split()[2:5])
            for l in snaps[0].splitlines() if l.startswith("cell ")}


def test_restart_keeps_decomposition(run, tmp_path):
    fix = "fix b all vd3/balance 20 sigma 0.5 cells cells.txt\n"
    out = THERMO + "thermo 50\n"
    full = run(LJ_MELT + "vd3 init random 8\n" + fix + out + "run 300\n", nprocs=4,
               cwd=tmp_path / "full")
    first = run(LJ_MELT + "vd3 init random 8\n" + fix + out + "run 200\nwrite_restart r.bin\n",
                nprocs=4, cwd=tmp_path / "a")
    assert full.ok and first.ok, first.stdout[-2000:]
    rest = ("read_restart ../a/r.bin\nneighbor 0.3 bin\nneigh_modify every 10 delay 0 check no\n"
            "vd3 init random 99\nfix 1 all nve\n" + fix + out + "run 100\n")
    second = run(rest, nprocs=4, cwd=tmp_path / "b")
    assert second.ok, second.stdout[-2000:]
    assert "fix vd3/balance: 4 generators from restart" in second.stdout
    g_end, g_start = _generators(tmp_path / "a" / "cells.txt"), _first_generators(
        tmp_path / "b" / "cells.txt")
    for p in range(4):
        assert g_start[p] == pytest.approx(g_end[p], abs=1e-8)
    assert_same_thermo(second.thermo[-1], full.thermo[-1][4:], 1e-8)

    # another rank count: the stored generators do not fit, the vd3 seeds are kept
    other = run(rest, nprocs=2, cwd=tmp_path / "c")
    assert other.ok, other.stdout[-2000:]
    assert "restart has 4 generators for 2 MPI ranks" in other.stdout
    assert other.thermo[-1][-1]["Atoms"] == 864


def test_restart_continues_the_centroidal_moves(run, tmp_path):
    """The default (centroidal) move after read_restart: no setup moves (they took the
    generators to their atoms' centroids afresh: 919 of 1224 atoms migrated at the read) and
    the trend of each cell's load carried over, so that a hot 2-d slab expanding into vacuum
    (examples/vd3_expansion) read back at step 600 has the generators of the uninterrupted run
    at step 1200, bit for bit in the printed digits."""
    from pathlib import Path
    deck = (Path(__file__).resolve().parents[2] / "examples/vd3_expansion/in.vd3_expansion").read_text()
    deck = "\n".join(l for l in deck.splitlines() if not l.startswith(("dump", "run")))
    full = run(deck + "\nrun 1200\n", nprocs=4, cwd=tmp_path / "full")
    first = run(deck + "\nrun 600\nwrite_restart r.bin\n", nprocs=4, cwd=tmp_path / "a")
    assert full.ok and first.ok, first.stdout[-2000:]
    rest = ("read_restart ../a/r.bin\npair_style lj/cut 2.5\npair_coeff 1 1 1.0 1.0 2.5\n"
            "neighbor 0.3 bin\nneigh_modify every 1 delay 0 check yes\nfix 1 all nve\n"
            "fix 2 all enforce2d\nfix 3 all wall/reflect xlo EDGE xhi EDGE\ntimestep 0.004\n"
            "vd3\nfix bal all vd3/balance 100 cells cells.txt\nrun 600\n")
    second = run(rest, nprocs=4, cwd=tmp_path / "b")
    assert second.ok, second.stdout[-2000:]
    assert "fix vd3/balance: 4 generators from restart" in second.stdout
    g_full, g_rest = _generators(tmp_path / "full" / "cells.txt"), _generators(
        tmp_path / "b" / "cells.txt")
    assert g_full != _first_generators(tmp_path / "b" / "cells.txt")    # the cells moved
    for p in range(4):
        assert g_rest[p] == pytest.approx(g_full[p], abs=1e-8), p


def test_quasi_2d_slab(run, tmp_path):
    base = LJ_MELT.replace("region box block 0 6 0 6 0 6", "region box block 0 8 0 8 0 2")
    steps = THERMO + "thermo 100\nrun 500\n"
    ref = run(base + steps, nprocs=4, cwd=tmp_path / "brick")
    res = run(base + "vd3 init random 21 slab z\nfix b all vd3/balance 25 sigma 0.5 cells c.txt\n"
              + steps, nprocs=4, cwd=tmp_path / "vd3")
    assert ref.ok and res.ok, res.stdout[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8)
    zmid = 0.5 * 2 * 1.6795962
    for g in _generators(tmp_path / "vd3" / "c.txt").values():
        assert g[2] == pytest.approx(zmid, abs=1e-6)    # generators stay in the mid-plane


def test_box_deformation(run, tmp_path):
    base = LJ_MELT.replace("fix 1 all nve", "fix 1 all nve\nfix d all deform 1 x scale 1.1 "
                           "y scale 0.95 remap x")
    steps = THERMO + "thermo 100\nrun 500\n"
    ref = run(base + steps, nprocs=4, cwd=tmp_path / "brick")
    res = run(base + "vd3 init random 2\nfix b all vd3/balance 20 sigma 0.5\n" + tag_dump(250)
              + steps, nprocs=4, cwd=tmp_path / "vd3")
    assert ref.ok and res.ok, res.stdout[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], 1e-8)
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, 865))
