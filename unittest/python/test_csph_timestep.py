"""fix csph time step keywords (cfl, fcfl, vcfl, dtmax, dtmin) against the documented rule,
dt = min over the group of C h/(c+w), F sqrt(h/|a|), V c/|a|, capped by dtmax, evaluated in
Python from the dumped state: a gas at rest (w = 0) with a smooth density and energy field, so
every particle has a pressure force; h fixed, so h is the pair_coeff value."""
import re

import numpy as np
import pytest

from csph_decks import PERIODIC_SQUARE_2D, SMOOTH_STATE
from csph_vd3.lmp import lammps

H = 0.16
DECK = PERIODIC_SQUARE_2D + """lattice sq $(1.0/v_dx^2) origin 0.5 0.5 0.0
create_atoms 1 box
mass 1 $(v_dx^2)
fix hub all csph {kw}
fix eos all csph/eos 1 ideal/gas 1.4
""" + SMOOTH_STATE + """velocity all set 0.0 0.0 0.0
pair_style csph h fixed
pair_coeff * * {h}
neighbor 0.03 bin
run 0
write_dump all custom {dump} id mass fx fy fz d_csph_c modify sort id format float %.17g
"""


@pytest.fixture(scope="module")
def lmp_module():
    inst = lammps(check=False)
    yield inst
    inst.close()


def first_step(lmp, tmp_path, kw):
    """dt chosen at the setup of run 0 with fix csph keywords kw, and the dumped state"""
    dump = tmp_path / "state.txt"
    lmp.command("clear")
    lmp.commands_string(DECK.format(kw=kw, h=H, dump=dump))
    return lmp.extract_global("dt"), np.loadtxt(dump, skiprows=9)


def criteria(d, cfl=0.3, fcfl=0.25, vcfl=0.5):
    """per particle: the three limits of the rule (w = 0: the gas is at rest)"""
    m, c = d[:, 1], d[:, 5]
    a = np.linalg.norm(d[:, 2:5], axis=1) / m
    assert a.min() > 0.0
    return cfl * H / c, fcfl * np.sqrt(H / a), vcfl * c / a


@pytest.mark.parametrize("kw, which", [
    ("", None),                                   # the defaults: 0.3, 0.25, 0.5
    ("cfl 1.0 fcfl 0.01", 1),                     # the force criterion binds
    ("cfl 1.0 fcfl 10 vcfl 0.01", 2),             # the velocity-change criterion binds
    ("cfl 0.05", 0),                              # the Courant criterion binds
])
def test_dt_is_the_documented_minimum(lmp_module, tmp_path, kw, which):
    opts = dict(zip(kw.split()[::2], map(float, kw.split()[1::2])))
    dt, d = first_step(lmp_module, tmp_path, kw)
    crit = criteria(d, **opts)
    expect = min(cr.min() for cr in crit)
    assert dt == pytest.approx(expect, rel=1e-12)
    if which is not None:     # the chosen criterion is the one that binds, by a margin
        others = [cr.min() for k, cr in enumerate(crit) if k != which]
        assert crit[which].min() < 0.9 * min(others)


@pytest.mark.parametrize("kw", ["cfl 1.0 fcfl {}", "cfl 1.0 fcfl 10 vcfl {}", "cfl {}"])
def test_halving_the_binding_coefficient_halves_dt(lmp_module, tmp_path, kw):
    dt1, _ = first_step(lmp_module, tmp_path, kw.format(0.02))
    dt2, _ = first_step(lmp_module, tmp_path, kw.format(0.01))
    assert dt2 == pytest.approx(0.5 * dt1, rel=1e-14)


def test_dtmax_caps_the_step(lmp_module, tmp_path):
    dt0, _ = first_step(lmp_module, tmp_path, "")
    dt, _ = first_step(lmp_module, tmp_path, f"dtmax {0.5 * dt0!r}")
    assert dt == 0.5 * dt0
    dt, _ = first_step(lmp_module, tmp_path, f"dtmax {2.0 * dt0!r}")    # above: no effect
    assert dt == dt0


def test_dtmin_stops_at_the_chosen_step_naming_the_limiting_atom(lmp_module, run, tmp_path):
    dt0, d = first_step(lmp_module, tmp_path, "")
    limiting = int(d[np.argmin(np.minimum.reduce(criteria(d))), 0])
    dt, _ = first_step(lmp_module, tmp_path, f"dtmin {0.99 * dt0!r}")     # just below: runs
    assert dt == dt0
    # (the Python module cuts error messages at 100 characters: the whole one from build/lmp)
    res = run(DECK.format(kw=f"dtmin {1.01 * dt0!r}", h=H, dump="state.txt"))
    assert not res.ok
    assert re.search(rf"time step collapsed to {dt0!r} \(< .*\) at step 0, limited by atom "
                     rf"{limiting}\b", res.stdout + res.stderr), res.stdout[-1500:]


@pytest.mark.parametrize("kw, message", [
    ("fcfl 0", "Fix csph fcfl must be > 0"), ("vcfl -1", "Fix csph vcfl must be > 0"),
    ("dtmax 0", "Fix csph dtmax must be > 0"), ("dtmin 0", "Fix csph dtmin must be > 0"),
    ("cfl 1.5", "Fix csph cfl must be in (0,1]")])
def test_bad_timestep_keyword(lmp_module, tmp_path, kw, message):
    with pytest.raises(Exception, match=message.replace("(", r"\(").replace(")", r"\)")
                       .replace("[", r"\[").replace("]", r"\]")):
        first_step(lmp_module, tmp_path, kw)
