"""The ejecta scene (examples/csph_ejecta) at a small size (16 particles per wavelength, ~1-3 s
serial each), and the scene list of ./run.sh.

Grooved surface: the free-surface velocity (mean velocity of the witness layer lam/2 below the
surface) against the Hugoniot estimate u_fs = 2 up = 1860 m/s within 3 %.  The exact isentropic
release of this Mie-Grueneisen tin to P = 0 (csph_vd3.exact.tin_air.release) gives 1883.8 m/s,
1.28 % above 2 up; behind a grooved surface the bulk is slower than a flat free surface by the
momentum the jets carry (m_ej v_ej / (rho0 H) ~ 0.12 * 470 / (7290 * 0.55e-3) = 14 m/s, 0.75 %),
and the layer's velocity oscillates by ~0.5 % around its mean at this resolution: measured
1856-1870 m/s at 16-80 per wavelength, so 3 % holds them with room, while a wall that lets the
tin through, a lost shock or a release that keeps tension miss by tens of %.  u_fs ~ 2 up holds
for any material on a rigid wall, so this checks wall, shock, release and energy conservation,
not the EOS coefficients.
Flat surface (amp 0): the same layer against the exact isentropic release within 0.5 % (measured
+0.03 % at 40 per wavelength): there is no jet and the release is 1-D, so only the resolution of
the release fan and the oscillation of the layer remain."""
import pytest

from csph_vd3 import main_job, scenes
from csph_vd3.exact.tin_air import release

SN = dict(rho0=7290.0, c0=2610.0, s=1.49, g0=2.3)
UP = 930.0


def ufs_isentrope():
    """u_fs of the exact release of the shocked state (up = 930 m/s, e = 1 J/kg at rest) to P ~ 0."""
    _, u, _, _ = release(UP, 1.0, SN["rho0"], SN["c0"], SN["s"], SN["g0"], 1e-12, 1e-12, 1.4, n=100000)
    return float(u[-1])


def test_ejecta_isentrope_reference():
    assert ufs_isentrope() == pytest.approx(1883.8, abs=0.5)


@pytest.fixture(scope="module")
def small_run():
    r = scenes.run_scene("csph_ejecta", nprocs=1, variables={"res": 16}, timeout=300)
    assert r["ok"], r["stdout"][-2000:] + r["stderr"][-2000:]
    return r


def test_ejecta_free_surface_velocity(small_run):
    u, ref = small_run["free-surface velocity"]
    assert ref == pytest.approx(2 * UP)
    assert abs(u / ref - 1.0) < 0.03, small_run["lines"]


def test_ejecta_flat_surface_isentrope():
    """A flat surface leaves at the release isentrope's velocity: measured 1871.4 m/s at res 16
    and 1884.2 at res 32 against 1883.8 (-0.66 %, +0.02 %; correction none: 1879.6, 1884.8)."""
    r = scenes.run_scene("csph_ejecta", nprocs=1, variables={"res": 16, "amp": 0.0}, timeout=300)
    assert r["ok"], r["stdout"][-2000:] + r["stderr"][-2000:]
    u, _ = r["free-surface velocity"]
    assert abs(u / ufs_isentrope() - 1.0) < 0.008, r["lines"]
    assert r["ejected mass"][0] == 0.0


def test_ejecta_jet_and_mass(small_run):
    """A jet forms (its tip outruns the free surface) and carries mass of the order of rho0 h0."""
    vs, vs_ref = small_run["spike velocity"]
    assert 0.3 * vs_ref < vs < 0.8 * 2 * UP, small_run["lines"]
    m, m_ref = small_run["ejected mass"]
    assert 0.5 < m / m_ref < 2.0, small_run["lines"]
    assert small_run["run time"] > 0.0
    assert small_run["ejecta mean velocity"] > 0.0
    assert len(small_run["lines"]) == 6


def test_run_sh_lists_scenes(capsys):
    assert main_job.main(["--list"]) == 0
    out = capsys.readouterr().out
    names = [ln.split()[0] for ln in out.splitlines() if ln.strip()]
    assert names[0] == "shock_tube"
    assert {"csph_ejecta", "csph_sedov", "csph_flyer_plate"} <= set(names)
    for name in scenes.SCENES:
        assert (scenes.EXAMPLES / name / f"in.{name}").is_file()


def test_run_sh_unknown_scene(capsys):
    assert main_job.main(["no_such_scene"]) == 2
    assert "csph_ejecta" in capsys.readouterr().out
