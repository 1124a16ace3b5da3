"""fix vd3/balance: what a move costs. The statistics of a move (output vector 2-4, 7, 8) are
reduced when output asks for them, not by every move; they must still be the values after the
last move, however many moves went unreported."""
from pathlib import Path

from vd3_inputs import LJ_2D

STATS = "f_b[2] f_b[4] f_b[7] f_b[8]"


def _deck(every, thermo_every, steps=100):
    return (LJ_2D + "vd3 init random 5\n"
            f"fix b all vd3/balance {every} sigma 0.7 scale distance gain 0.5\n"
            "compute p all property/atom proc\n"
            f"dump d all custom {every} owners.dump id c_p\ndump_modify d sort id\n"
            f"thermo_style custom step pe {STATS}\nthermo {thermo_every}\nrun {steps}\n")


def _owner_counts(path, nprocs):
    """{step: atoms owned by each rank} from a 'custom id c_p' dump."""
    out, lines, i = {}, Path(path).read_text().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            while not lines[i].startswith("ITEM: ATOMS"):
                i += 1
            counts = [0] * nprocs
            for line in lines[i + 1:i + 1 + n]:
                counts[int(line.split()[1])] += 1
            out[step] = counts
            i += 1 + n
        else:
            i += 1
    return out


def test_move_statistics_reduced_on_request(run, tmp_path):
    # moves every 10 steps (reneighboring every 10 with check no: no exchange between moves).
    # Reported at every move, the fewest/most owned atoms are those of the dump of that step;
    # reported only at the end, every value is the one of the last move.
    rows = {}
    for thermo_every in (10, 100):
        cwd = tmp_path / f"thermo{thermo_every}"
        cwd.mkdir()
        res = run(_deck(10, thermo_every), nprocs=4, cwd=cwd)
        assert res.ok, res.stdout[-3000:]
        rows[thermo_every] = res.thermo[-1]
        if thermo_every == 10:
            counts = _owner_counts(cwd / "owners.dump", 4)
            assert len(rows[10]) == 11 and sorted(counts) == [r["Step"] for r in rows[10]]
            for r in rows[10]:
                c = counts[r["Step"]]
                assert (r["f_b[7]"], r["f_b[8]"]) == (min(c), max(c)), (r, c)
                assert sum(c) == 800
            # the generators did move atoms between ranks, and ghosts exist
            assert sum(r["f_b[2]"] for r in rows[10][1:]) > 0
            assert all(r["f_b[4]"] > 0 for r in rows[10])
    assert [r["Step"] for r in rows[100]] == [0, 100]
    for col in STATS.split():
        assert rows[100][0][col] == rows[10][0][col], col
        assert rows[100][-1][col] == rows[10][-1][col], col


def test_move_time_and_wait_accumulate(run, tmp_path):
    # value 5 counts the moves, 6 sums their time, 9 the wait at their starting barrier (both
    # summed per rank, max over ranks): a move every 10 steps adds one to 5, and 6 and 9 never
    # decrease (no bound on their size: wall time)
    deck = _deck(10, 10).replace(f"thermo_style custom step pe {STATS}",
                                 "thermo_style custom step pe f_b[5] f_b[6] f_b[9]")
    res = run(deck, nprocs=4, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:]
    rows = res.thermo[-1]
    assert len(rows) == 11
    moves = [r["f_b[5]"] for r in rows]
    assert moves == [moves[0] + k for k in range(11)], moves
    for col in ("f_b[6]", "f_b[9]"):
        vals = [r[col] for r in rows]
        assert vals[0] >= 0.0 and all(b >= a for a, b in zip(vals, vals[1:])), (col, vals)
