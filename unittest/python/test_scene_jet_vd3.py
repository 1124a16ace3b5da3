"""The jet scene (examples/csph_jet_vd3) at the input's own short default (1 706 particles, 160
steps to 20 ns after breakout, a few seconds) on 4 ranks, static (comm brick) and VD3 balanced:
the decomposition must not change the physics (thermo equal to brick to the printed 10 digits:
measured identical), no particle is lost, and balancing lowers the work imbalance (step-weighted
max/mean neighbour pairs per rank; measured 1.174 static, 1.126 balanced, 1.139 Lagrangian)."""
import sys

import pytest

from csph_vd3 import main_job
from csph_vd3.paths import EXAMPLES

sys.path.insert(0, str(EXAMPLES / "csph_jet_vd3"))
import run_jet_vd3  # noqa: E402


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("jet")
    return {d: run_jet_vd3.run(d, 4, {}, tmp / d, dump=False) for d in ("static", "balanced")}


def test_jet_vd3_balanced_like_brick(runs):
    static, balanced = runs["static"]["thermo"], runs["balanced"]["thermo"]
    assert len(static) == len(balanced) >= 4
    n = runs["static"]["particles"]
    for a, b in zip(static, balanced):
        assert a["Step"] == b["Step"] and a["Atoms"] == b["Atoms"] == n
        for col in ("Time", "Dt", "c_tot[1]", "c_tot[2]", "c_tot[5]", "c_tot[6]", "c_tot[7]"):
            assert b[col] == pytest.approx(a[col], rel=1e-8, abs=1e-12 * abs(static[0]["c_tot[7]"])), (col, a, b)
    assert static[-1]["Time"] > 1.2e-7      # the shock has run through most of the slab


def test_jet_vd3_balance_lowers_the_work_imbalance(runs):
    s, b = runs["static"], runs["balanced"]
    assert s["nsteps"] == b["nsteps"] and len(s["pairs_max"]) >= 3
    assert s["imbalance_pairs"] > 1.1                       # the fixed grid is uneven
    assert b["imbalance_pairs"] < s["imbalance_pairs"] - 0.03, (s["imbalance_pairs"], b["imbalance_pairs"])


def test_run_sh_lists_the_jet_scene(capsys):
    assert main_job.main(["--list"]) == 0
    assert "csph_jet_vd3" in capsys.readouterr().out
