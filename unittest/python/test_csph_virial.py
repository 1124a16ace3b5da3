"""pair csph virial: the pressure is the same with newton on (f.r), newton off and
pair_modify nofdotr (per-pair tally), on 1 and 2 ranks, and the per-atom virial of compute
stress/atom sums to -P V dim (virial parts only, no kinetic term).  With walls the virial is
always tallied per interaction (f.r of wall forces depends on the origin)."""
import numpy as np
import pytest

from csph_decks import SMOOTH_STATE

TOL = 1e-12


def gas(pair, newton="on", extra="", walls=False):
    boundary = "f p p" if walls else "p p p"
    wall = " wall xlo 0.0 wall xhi $(v_L)" if walls else ""
    return f"""
units lj
dimension 2
atom_style atomic
boundary {boundary}
newton {newton}
variable dx equal 0.1
variable L equal 12*v_dx
lattice sq $(1.0/v_dx^2) origin 0.5 0.5 0.0
region box block 0 $(v_L) 0 $(v_L) -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
displace_atoms all random 0.01 0.01 0.0 4871 units box
mass 1 $(v_dx^2)
fix hub all csph
fix eos all csph/eos 1 ideal/gas 1.4
{SMOOTH_STATE}pair_style csph {pair}{wall}
pair_coeff * * $(1.6*v_dx)
{extra}
neighbor $(0.3*v_dx) bin
neigh_modify every 1 delay 0 check yes
compute p all pressure NULL virial
compute s all stress/atom NULL virial
compute ssum all reduce sum c_s[1] c_s[2] c_s[3] c_s[4]
variable trace equal -(c_ssum[1]+c_ssum[2])/(2*vol)
thermo 10
thermo_style custom step c_p c_p[1] c_p[2] c_p[4] c_ssum[1] c_ssum[2] c_ssum[4] v_trace vol
thermo_modify norm no format float %.17g
run 20
"""


def table(res):
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    rows = [r for block in res.thermo for r in block]
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


PAIRS = ["solver acoustic order 1", "solver hllc order 2 limiter vanleer",
         "solver hllc order 1 h adaptive 1.3"]


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("walls", [False, True], ids=["periodic", "walls"])
@pytest.mark.parametrize("pair", PAIRS)
def test_pressure_newton_fdotr_and_stress_atom(run, tmp_path, pair, walls, nprocs):
    ref = table(run(gas(pair, walls=walls), nprocs=nprocs, cwd=tmp_path / "on"))
    p = ref["c_p"]
    assert np.all(p > 0.1)    # a gas at P ~ 1: the pair virial is the pressure
    for name, text in [("off", gas(pair, newton="off", walls=walls)),
                       ("nofdotr", gas(pair, extra="pair_modify nofdotr", walls=walls))]:
        got = table(run(text, nprocs=nprocs, cwd=tmp_path / name))
        for k in ("c_p", "c_p[1]", "c_p[2]", "c_p[4]", "c_ssum[1]", "c_ssum[2]", "c_ssum[4]"):
            scale = np.max(np.abs(ref["c_p"])) * (ref["Volume"][0] if "ssum" in k else 1.0)
            err = np.max(np.abs(got[k] - ref[k])) / scale
            print(f"\n[{pair} | walls {walls} | np {nprocs}] {name} {k}: {err:.1e}")
            assert err <= TOL, (name, k, err)
    # per-atom virial sums to the global one: sum_i (s_xx + s_yy) = -P V dim
    err = np.max(np.abs(ref["v_trace"] - p)) / np.max(p)
    print(f"[{pair} | walls {walls} | np {nprocs}] stress/atom vs pressure: {err:.1e}")
    assert err <= TOL
    assert np.max(np.abs(ref["c_ssum[1]"] + ref["c_p[1]"] * ref["Volume"])) <= TOL * np.max(p) * ref["Volume"][0]


def test_ranks_equal(run, tmp_path):
    one = table(run(gas(PAIRS[1], newton="off"), nprocs=1, cwd=tmp_path / "1"))
    two = table(run(gas(PAIRS[1], newton="off"), nprocs=2, cwd=tmp_path / "2"))
    np.testing.assert_allclose(two["c_p"], one["c_p"], rtol=TOL)
