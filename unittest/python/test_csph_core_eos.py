"""CSPH equations of state through the plugin: values against closed forms (Hugoniot points,
ideal and stiffened gas, Tait), sound speed against a finite difference along an isentrope,
and the stiff case: Mie-Grueneisen tin at rest stays at rest."""
import math

import numpy as np
import pytest

SN = dict(rho0=7290.0, c0=2610.0, s=1.49, g0=2.3)   # potentials/csph.eos entry Sn


def eos_probe(run, eos, states, units="si", cwd=None):
    """P and c computed by fix csph for atoms with the given (rho, e): one atom per state."""
    n = len(states)
    text = f"""
units {units}
dimension 3
atom_style atomic
boundary f f f
region box block 0 {n + 1} 0 1 0 1 units box
create_box 1 box
mass 1 1.0
fix hub all csph adaptive no
fix eos all csph/eos 1 {eos}
pair_style csph
pair_coeff * * 0.01
"""
    for k, (rho, e) in enumerate(states):
        text += f"create_atoms 1 single {k + 0.5} 0.5 0.5 units box\n"
        text += f"set atom {k + 1} d_csph_rho {rho!r}\nset atom {k + 1} d_csph_e {e!r}\n"
    text += "run 0\nwrite_dump all custom probe.txt id d_csph_rho d_csph_e d_csph_p d_csph_c modify sort id format line \"%d %.17g %.17g %.17g %.17g\"\n"
    res = run(text, cwd=cwd) if cwd else run(text)
    assert res.ok, res.stdout[-2000:]
    return res


def read_probe(path):
    d = np.atleast_2d(np.loadtxt(path, skiprows=9))
    return d[:, 3], d[:, 4]


def test_mie_gruneisen_hugoniot_points(run, tmp_path):
    """On the Hugoniot (rho = rho0 Us/(Us-up), e = up^2/2) P = rho0 Us up: Sn at up = 500 m/s is
    rho0 (c0 + s up) up = 7290 x 3355 x 500 = 12.23 GPa."""
    ups = [100.0, 500.0, 1000.0]
    states = []
    for up in ups:
        us = SN["c0"] + SN["s"] * up
        states.append((SN["rho0"] * us / (us - up), 0.5 * up * up))
    eos_probe(run, "file csph.eos Sn", states, cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    for up, pk in zip(ups, p):
        us = SN["c0"] + SN["s"] * up
        assert pk == pytest.approx(SN["rho0"] * us * up, rel=1e-12)
    assert p[1] == pytest.approx(12.23e9, rel=1e-3)


def test_mie_gruneisen_quadratic_hugoniot(run, tmp_path):
    s2 = 0.3
    up = 800.0
    us = SN["c0"] + SN["s"] * up + s2 * up * up / SN["c0"]
    st = [(SN["rho0"] * us / (us - up), 0.5 * up * up)]
    eos_probe(run, f"mie/gruneisen 7290 2610 1.49 2.3 s2 {s2}", st, cwd=tmp_path)
    p, _ = read_probe(tmp_path / "probe.txt")
    assert p[0] == pytest.approx(SN["rho0"] * us * up, rel=1e-10)


def mg_pressure(rho, e, rho0, c0, s, g0):
    eta = 1.0 - rho0 / rho
    ph = rho0 * c0 * c0 * eta / (1.0 - s * eta) ** 2 if eta > 0 else rho0 * c0 * c0 * eta
    return ph + g0 * rho0 * (e - 0.5 * ph * eta / rho0)


@pytest.mark.parametrize("rho_ratio", [0.95, 1.0, 1.2])
def test_mie_gruneisen_sound_speed(run, tmp_path, rho_ratio):
    """c^2 = dP/drho along an isentrope (de = P/rho^2 drho), by a central difference of the
    closed form, in expansion, at the reference point and in compression."""
    rho, e = SN["rho0"] * rho_ratio, 2.0e4
    eos_probe(run, "file csph.eos Sn", [(rho, e)], cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    args = (SN["rho0"], SN["c0"], SN["s"], SN["g0"])
    p0 = mg_pressure(rho, e, *args)
    assert p[0] == pytest.approx(p0, rel=1e-12, abs=1e-3)
    d = rho * 1e-6
    pp = mg_pressure(rho + d, e + p0 / rho**2 * d, *args)
    pm = mg_pressure(rho - d, e - p0 / rho**2 * d, *args)
    assert c[0] ** 2 == pytest.approx((pp - pm) / (2 * d), rel=1e-5)


def test_mie_gruneisen_tension_cutoff(run, tmp_path):
    eos_probe(run, "mie/gruneisen 7290 2610 1.49 2.3 pmin -1.0e9", [(0.8 * 7290, 0.0)], cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    assert p[0] == -1.0e9
    assert c[0] > 0


def test_gases_and_tait(run, tmp_path):
    eos_probe(run, "ideal/gas 1.4", [(1.2, 2.5e5)], cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    assert p[0] == pytest.approx(0.4 * 1.2 * 2.5e5, rel=1e-14)
    assert c[0] == pytest.approx(math.sqrt(1.4 * p[0] / 1.2), rel=1e-14)
    eos_probe(run, "stiffened/gas 4.4 6.0e8", [(1000.0, 1.0e6)], cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    ps = 3.4 * 1000.0 * 1.0e6 - 4.4 * 6.0e8
    assert p[0] == pytest.approx(ps, rel=1e-14)
    assert c[0] == pytest.approx(math.sqrt(4.4 * (ps + 6.0e8) / 1000.0), rel=1e-14)
    eos_probe(run, "file csph.eos water_tait", [(1010.0, 0.0)], cwd=tmp_path)
    p, c = read_probe(tmp_path / "probe.txt")
    assert p[0] == pytest.approx(1000 * 1480**2 / 7.15 * ((1.01) ** 7.15 - 1), rel=1e-12)
    assert c[0] == pytest.approx(1480 * 1.01 ** 3.075, rel=1e-12)


def tin_block(pair, steps, compress=1.05, lattice="sq"):
    """Periodic 2-D block of Sn (SI), compressed and cold, on a square lattice (8 x 8) or a
    hexagonal one (8 x 4 cells of 2 atoms, spacing dx)."""
    if lattice == "sq":
        lat = ("lattice sq ${dx} origin 0.5 0.5 0.0\n"
               "region box block 0 $(8*v_dx) 0 $(8*v_dx) -5e-5 5e-5 units box")
        area = "v_dx^2"
    else:
        lat = "lattice hex ${dx}\nregion box block 0 8 0 4 -0.5 0.5"
        area = "v_dx^2*sqrt(3)/2"
    return f"""
units si
dimension 2
atom_style atomic
boundary p p p
variable dx equal 1.0e-4
{lat}
create_box 1 box
create_atoms 1 box
mass 1 $(7290*{compress}*{area})
fix hub all csph cfl 0.3
set type 1 d_csph_rho $(7290*{compress})
set type 1 d_csph_e 0.0
fix eos all csph/eos 1 file csph.eos Sn
pair_style csph {pair}
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
compute tot all csph/totals
compute v all property/atom vx vy
compute vmax all reduce max c_v[1] c_v[2]
compute vmin all reduce min c_v[1] c_v[2]
compute pa all property/atom d_csph_p
compute pmax all reduce max c_pa
thermo 1000
thermo_style custom step time dt c_vmax[1] c_vmax[2] c_vmin[1] c_vmin[2] c_pmax c_tot[7]
thermo_modify format float %.10g
run {steps}
"""


def _spurious_speed(run, tmp_path, pair, lattice="sq"):
    res = run(tin_block(pair, 10000, lattice=lattice), cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    rows = res.thermo[-1]
    assert rows[-1]["Step"] == 10000
    assert rows[-1]["c_pmax"] > 2.0e9     # really under pressure (2.6 GPa)
    vmax = max(max(abs(r[k]) for k in ("c_vmax[1]", "c_vmax[2]", "c_vmin[1]", "c_vmin[2]")) for r in rows)
    print(pair, lattice, "max spurious speed", vmax, "m/s")
    return vmax, rows


@pytest.mark.parametrize("pair", [
    "solver acoustic order 1", "solver impedance order 2 limiter vanleer correction none",
    "correction none"])
def test_tin_at_rest_stays_at_rest(run, tmp_path, pair):
    """Compressed (P = 2.6 GPa) Mie-Grueneisen tin on a periodic square lattice, 10^4 adaptive
    steps, without the kernel correction: spurious speed <= 1e-6 c0 (2e-12 m/s with hllc)."""
    vmax, _ = _spurious_speed(run, tmp_path, pair)
    assert vmax <= 1e-6 * SN["c0"], vmax


def test_tin_at_rest_with_the_correction(run, tmp_path):
    """The default (kernel correction) on the same block. A square lattice at rest under
    pressure is not a stable arrangement of SPH particles: the pressure force of a sheared
    lattice has a negative stiffness against its shear modes, which the Riemann solver's
    dissipation holds without the correction; the corrected force, whose matrices B_j change
    with the shear, adds to it (a linear analysis of the 8 x 8 block: -0.014 P/(rho dx^2)
    against -0.008 in omega^2 of its longest diagonal mode). Round-off then grows by e every
    ~300 steps until the lattice has rearranged: the speed saturates (0.53 m/s = 2e-4 c0 at step
    10^4 here, 0.9 m/s on 32 x 32) and the pressure stays within 0.5 %. A gas lattice at rest
    does the same without the correction (1e-3 c). The hexagonal lattice, the densest packing,
    stays at round-off with the correction."""
    vmax, rows = _spurious_speed(run, tmp_path / "sq", "")
    assert vmax <= 1e-3 * SN["c0"], vmax
    assert all(abs(r["c_pmax"] / rows[0]["c_pmax"] - 1.0) < 0.005 for r in rows)
    vhex, _ = _spurious_speed(run, tmp_path / "hex", "", lattice="hex")
    assert vhex <= 1e-9 * SN["c0"], vhex


MATERIALS_DECK = """
units lj
dimension 2
atom_style atomic
boundary p p p
lattice sq 1.0 origin 0.5 0.5 0.0
region box block 0 16 0 16 -0.5 0.5 units box
create_box 2 box
create_atoms 1 box
set group all type/fraction 2 0.3 1234
mass 1 1.0
mass 2 2.0
velocity all create 0.3 4928459 dist gaussian units box
velocity all set NULL NULL 0.0 units box
fix hub all csph
{eos}
set type 1 d_csph_rho 1.0
set type 2 d_csph_rho 2.0
set type 1 d_csph_e 2.5
set type 2 d_csph_e 1.0
pair_style csph solver hllc order 2 limiter vanleer
pair_coeff * * 1.2
neighbor 0.4 bin
compute tot all csph/totals
thermo_style custom step c_tot[*]
thermo_modify format float %.17g
thermo 10
run 30
"""


def test_order2_slopes_per_material(run):
    """Order-2 slopes sum over the particle's own material (the tin-air interface test in
    test_csph_verification.py shows why).  Types with one EOS model and its coefficients are
    one material whether one fix or two give it: the two decks run bit-identically.  Two
    materials (gamma 1.4 and 5/3) mixed on a lattice: mass, momentum and total energy
    conserved to round-off and newton on / off equal to round-off with the per-material
    slopes."""
    one = run(MATERIALS_DECK.format(eos="fix eos all csph/eos 1*2 ideal/gas 1.4"))
    two = run(MATERIALS_DECK.format(eos="fix e1 all csph/eos 1 ideal/gas 1.4\n"
                                        "fix e2 all csph/eos 2 ideal/gas 1.4"))
    mixed = MATERIALS_DECK.format(eos="fix e1 all csph/eos 1 ideal/gas 1.4\n"
                                      "fix e2 all csph/eos 2 ideal/gas 1.6666666666666667")
    on, off = run(mixed), run("newton off\n" + mixed)
    rows = []
    for res in (one, two, on, off):
        assert res.ok, res.stdout[-2000:]
        assert "2 materials" in res.stdout or res is one or res is two
        rows.append(np.array([[v for k, v in r.items() if k != "Step"] for r in res.thermo[-1]]))
    assert np.array_equal(rows[0], rows[1])
    keep = [0, 1, 2, 3, 6]  # csph/totals: mass, momentum, total energy
    first, last = rows[2][0], rows[2][-1]
    assert np.allclose(last[keep], first[keep], rtol=1e-12, atol=1e-14), (first, last)
    assert np.allclose(rows[3], rows[2], rtol=1e-10, atol=1e-14)


def pair_probe(run, tmp_path, models, rho, e, u):
    """One pair of particles per EOS model (type k: models[k-1]), far apart from the others,
    colliding head-on at +-u, solver impedance order 1: for a symmetric collision u* = 0 and
    P* = P + rho (c + s u) u, and the pair force is 2 G V_i V_j P* along the axis, the same G and
    V for every pair. Returns per pair (P, c, |fx| of its left particle)."""
    n = len(models)
    text = f"""
units lj
atom_style atomic
boundary f f f
region box block 0 {n} 0 1 0 1 units box
create_box {n} box
mass * 1.0e-3
fix hub all csph adaptive no
pair_style csph solver impedance order 1 h fixed
pair_coeff * * 0.1
"""
    for k, model in enumerate(models, start=1):
        text += (f"fix eos{k} all csph/eos {k} {model}\n"
                 f"create_atoms {k} single {k - 0.55} 0.5 0.5 units box\n"
                 f"create_atoms {k} single {k - 0.45} 0.5 0.5 units box\n")
    text += f"""set group all d_csph_rho {rho!r}
set group all d_csph_e {e!r}
variable u atom {u!r}*(1-2*(x-floor(x)>0.5))
velocity all set v_u 0 0 units box
run 0
write_dump all custom pairs.txt id d_csph_p d_csph_c fx modify sort id format float %.17g
"""
    res = run(text, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    d = np.loadtxt(tmp_path / "pairs.txt", skiprows=9)
    assert np.allclose(d[0::2, 3], -d[1::2, 3], rtol=1e-14, atol=0)     # equal and opposite
    return d[0::2, 1], d[0::2, 2], np.abs(d[0::2, 3])


def test_stiffened_gas_and_tait_keywords(run, tmp_path):
    """s (the Us-up slope of the impedance solver) raises the contact pressure of a collision by
    rho s u^2; p0 (Tait) shifts the pressure; explicit Tait arguments give the closed form."""
    rho, e, u, s, p0 = 1.05, 1.0, 0.5, 1.5, 0.3
    P, c, f = pair_probe(run, tmp_path, [
        "stiffened/gas 4.4 0.6", "stiffened/gas 4.4 0.6 s 1.5",
        "tait 1.0 2.0 7.0", "tait 1.0 2.0 7.0 s 1.5", "tait 1.0 2.0 7.0 p0 0.3",
        "tait 1.0 2.0 7.0 s 1.5 p0 0.3"], rho, e, u)
    ps = 3.4 * rho * e - 4.4 * 0.6
    pt = 1.0 * 2.0**2 / 7.0 * (rho**7.0 - 1.0)
    np.testing.assert_allclose(P, [ps, ps, pt, pt, pt + p0, pt + p0], rtol=1e-13)
    np.testing.assert_allclose(c, [math.sqrt(4.4 * (ps + 0.6) / rho)] * 2
                               + [2.0 * rho**3.0] * 4, rtol=1e-13)
    pstar = [Pk + rho * (ck + sk * u) * u for Pk, ck, sk in zip(P, c, [0, s, 0, s, 0, s])]
    np.testing.assert_allclose(f / f[0], np.array(pstar) / pstar[0], rtol=1e-12)
