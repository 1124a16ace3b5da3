"""VD3 cell file and plot: owners are the nearest generators; the plot script draws it."""
import numpy as np

from csph_vd3 import vd3_cellfile
from vd3_inputs import LJ_2D


def test_owner_is_nearest_generator_and_plot(run, tmp_path):
    deck = LJ_2D.replace("neigh_modify every 10 delay 0 check no",
                         "neigh_modify every 1 delay 0 check no")
    deck += ("vd3 init random 31\nfix b all vd3/balance 20 sigma 0.5 cells cells.txt\n"
             "dump d all custom 20 atoms.dump id x y f_b\ndump_modify d sort id\nrun 100\n")
    res = run(deck, nprocs=4, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    snaps = vd3_cellfile.read_cells(tmp_path / "cells.txt")
    assert sorted(snaps) == [0, 20, 40, 60, 80, 100]
    for step in (40, 100):
        cells = snaps[step]
        assert sorted(c["rank"] for c in cells) == [0, 1, 2, 3]
        lo, hi, cols = vd3_cellfile.read_dump(tmp_path / "atoms.dump", step)
        L = (hi - lo)[:2]
        g = np.array([c["g"][:2] for c in sorted(cells, key=lambda c: c["rank"])])
        x = np.stack([cols["x"], cols["y"]], axis=1)
        d = x[:, None, :] - g[None, :, :]
        d -= L * np.round(d / L)                       # nearest periodic image
        nearest = np.argmin((d ** 2).sum(axis=2), axis=1)
        assert np.array_equal(nearest, cols["f_b"].astype(int))
        for c in cells:                                # 2-d cells are prisms through the slab
            assert np.allclose(c["g"][2], 0.0)
    out = tmp_path / "cells.png"
    vd3_cellfile.plot(snaps[100], out, vd3_cellfile.read_dump(tmp_path / "atoms.dump", 100))
    assert out.stat().st_size > 10000
