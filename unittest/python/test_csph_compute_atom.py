"""compute csph/atom: per-atom rho, e, p, c, h, rates and specific total energy.

Scene: unittest/force-styles/in.csph (216 particles of an ideal gas, type 1, and a stiffened
gas, type 2, in a periodic box).  Values are checked against the hub's per-atom properties
(d_csph_*) and against the equations of state evaluated here, in dumps, on 1 and 2 ranks."""
import math

import numpy as np
import pytest

from csph_vd3.paths import REPO

INPUT = REPO / "unittest" / "force-styles" / "in.csph"
GAMMA1 = 1.4                 # type 1: ideal/gas 1.4
GAMMA2, PINF2 = 1.6, 0.5     # type 2: stiffened/gas 1.6 0.5
COLS = ["rho", "e", "p", "c", "h", "drho", "de", "etotal"]


def deck(pair="csph h fixed", coeff="* * 1.6", extra="", steps=10):
    return f"""
include {INPUT}
pair_style {pair}
pair_coeff {coeff}
compute a all csph/atom {' '.join(COLS)}
thermo 5
dump d all custom 5 dump.csph id type vx vy vz c_a[*] d_csph_rho d_csph_e d_csph_p d_csph_c d_csph_drho d_csph_de
dump_modify d sort id format float %.17g
{extra}
run {steps}
"""


def read_dump(path):
    """{step: (column names, array sorted by id)} of a LAMMPS text dump."""
    frames, lines = {}, path.read_text().splitlines()
    i = 0
    while i < len(lines):
        step = int(lines[i + 1])
        n = int(lines[i + 3])
        names = lines[i + 8].split()[2:]
        rows = np.array([[float(w) for w in ln.split()] for ln in lines[i + 9:i + 9 + n]])
        frames[step] = (names, rows[np.argsort(rows[:, 0])])
        i += 9 + n
    return frames


def col(frame, name):
    names, rows = frame
    return rows[:, names.index(name)]


def eos(typ, rho, e):
    """Pressure and sound speed of the two materials of in.csph."""
    p = np.where(typ == 1, (GAMMA1 - 1) * rho * e, (GAMMA2 - 1) * rho * e - GAMMA2 * PINF2)
    c2 = np.where(typ == 1, GAMMA1 * p / rho, GAMMA2 * (p + PINF2) / rho)
    return p, np.sqrt(c2)


def test_values_equal_state_and_eos(run, tmp_path):
    res = run(deck(), cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    frames = read_dump(tmp_path / "dump.csph")
    assert sorted(frames) == [0, 5, 10]
    for step, fr in frames.items():
        typ = col(fr, "type")
        assert set(typ) == {1.0, 2.0}
        # the hub's own properties: identical doubles (dump steps are output steps of fix csph,
        # where it evaluates P and c of the final state too)
        for q in ("rho", "e", "p", "c", "drho", "de"):
            assert np.array_equal(col(fr, f"c_a[{COLS.index(q) + 1}]"), col(fr, f"d_csph_{q}")), (step, q)
        rho, e = col(fr, "c_a[1]"), col(fr, "c_a[2]")
        p, c = eos(typ, rho, e)
        np.testing.assert_allclose(col(fr, "c_a[3]"), p, rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(col(fr, "c_a[4]"), c, rtol=1e-13)
        assert np.all(col(fr, "c_a[5]") == 1.6)        # fixed h = pair_coeff h
        v2 = col(fr, "vx") ** 2 + col(fr, "vy") ** 2 + col(fr, "vz") ** 2
        np.testing.assert_allclose(col(fr, "c_a[8]"), e + 0.5 * v2, rtol=1e-15)
    # the state evolves (the comparisons above are not of a frozen initial state)
    assert not np.array_equal(col(frames[0], "c_a[1]"), col(frames[10], "c_a[1]"))
    assert np.abs(col(frames[10], "c_a[6]")).max() > 1e-3


def test_pressure_of_the_step_between_outputs(run, tmp_path):
    """At a step that is no output step of fix csph, d_csph_p holds the pressure of the
    predicted mid-step state; compute csph/atom gives that of the step's final (rho, e)."""
    extra = ("variable php atom d_csph_p\n"
             "fix snap all store/state 7 c_a[1] c_a[2] c_a[3] v_php\n"
             "dump s all custom 10 dump.snap id type f_snap[*]\n"
             "dump_modify s sort id format float %.17g\n")
    res = run(deck(extra=extra), cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    fr = read_dump(tmp_path / "dump.snap")[10]           # values sampled at step 7
    typ, rho, e = col(fr, "type"), col(fr, "f_snap[1]"), col(fr, "f_snap[2]")
    p, _ = eos(typ, rho, e)
    np.testing.assert_allclose(col(fr, "f_snap[3]"), p, rtol=1e-13, atol=1e-14)
    diff = np.abs(col(fr, "f_snap[4]") - col(fr, "f_snap[3]"))
    assert diff.max() > 1e-6 * np.abs(p).max()          # the hub's value is another state


def test_smoothing_length_adaptive(run, tmp_path):
    """h adaptive eta hmin a hmax b: h_i = eta (m_i/rho_i)^(1/3) kept within [a, b] times the
    pair_coeff h of the type, the lower bound smooth (hsoft w, default 0.02: below h_lo = a h,
    h_lo (1 + w expm1((h_v/h_lo - 1)/w)))."""
    res = run(deck(pair="csph h adaptive 1.3 hmin 0.9 hmax 1.0", coeff="* * 1.25", steps=5),
              cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    fr = read_dump(tmp_path / "dump.csph")[5]
    m = np.where(col(fr, "type") == 1, 1.0, 0.7)
    hv, lo, w = 1.3 * np.cbrt(m / col(fr, "c_a[1]")), 0.9 * 1.25, 0.02
    h = np.where(hv < lo, lo * (1.0 + w * np.expm1((hv / lo - 1.0) / w)), np.minimum(hv, 1.25))
    np.testing.assert_allclose(col(fr, "c_a[5]"), h, rtol=1e-14)
    # all three branches occur: below the lower bound, the rule, the upper bound
    assert (hv < lo).any() and ((hv > lo) & (hv < 1.25)).any() and (h == 1.25).any()
    assert np.all(h > (1.0 - w) * lo) and np.all(h[hv < lo] < lo)


def test_one_keyword_is_a_vector_and_group(run, tmp_path):
    """One keyword gives a per-atom vector (usable by compute reduce); atoms outside the
    compute's group get 0."""
    extra = ("group light type 2\n"
             "compute pl light csph/atom p\n"
             "compute sp all reduce sum c_pl\n"
             "variable pl atom (type==2)*d_csph_p\n"
             "compute sd all reduce sum v_pl\n"
             "thermo_style custom step c_sp c_sd\n"
             "thermo_modify format float %.17g\n"
             "dump v all custom 10 dump.vec id type c_pl\n"
             "dump_modify v sort id format float %.17g\n")
    res = run(deck(extra=extra), cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    last = res.thermo[-1][-1]
    assert last["Step"] == 10
    assert last["c_sp"] == pytest.approx(last["c_sd"], rel=1e-13)
    fr = read_dump(tmp_path / "dump.vec")[10]
    typ, pl = col(fr, "type"), col(fr, "c_pl")
    assert np.all(pl[typ == 1] == 0.0) and np.all(pl[typ == 2] != 0.0)


def test_two_ranks_match_one(run, tmp_path):
    out = {}
    for n in (1, 2):
        res = run(deck(), nprocs=n, cwd=tmp_path / f"np{n}")
        assert res.ok, res.stdout[-2000:]
        out[n] = read_dump(tmp_path / f"np{n}" / "dump.csph")
    for step in (0, 5, 10):
        a, b = out[1][step][1], out[2][step][1]
        assert a.shape == b.shape == (216, 19)
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-13)


def test_bad_keyword_names_the_argument(run):
    res = run(deck(extra="compute bad all csph/atom rho pressure c\n"))
    assert not res.ok
    out = res.stdout + res.stderr
    assert "Unknown compute csph/atom keyword pressure" in out
    lines = out.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("Last input line: compute bad"))
    assert lines[k + 1].index("^") == lines[k].index("pressure")   # LAMMPS marks the word


def test_missing_keyword(run):
    res = run(deck(extra="compute bad all csph/atom\n"))
    assert not res.ok
    assert "compute csph/atom" in res.stdout and "missing argument" in res.stdout


def test_requires_hub(run):
    text = f"""
units lj
atom_style atomic
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 random 10 4821 box
mass 1 1.0
pair_style zero 1.0
pair_coeff * *
compute a all csph/atom rho
run 0
"""
    res = run(text)
    assert not res.ok
    assert "Compute csph/atom requires fix csph" in res.stdout
