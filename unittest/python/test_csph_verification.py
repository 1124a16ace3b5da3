"""CSPH against exact solutions, one modest resolution per case (about a second each), through
the same case code as bench/csph_verification.  Tolerances come from the convergence tables in
bench/csph_verification/results/README.md (regenerate: bench/csph_verification/run.py).

Where CSPH does not yet meet the accuracy that the issue asks for, the test states the
requirement and is marked xfail(strict=True) with the measured value: it fails loudly (XPASS)
as soon as the defect is fixed, so the mark has to be removed and the bound tightened then."""
import numpy as np
import pytest

from csph_vd3.cases import RunError, run_case
from csph_vd3.cases.riemann import RIEMANN

DEFECT_RAREFACTION = pytest.mark.xfail(strict=True, reason=(
    "CSPH plugin of 22:12 UTC: rarefactions collapse into a jump (Sod u* = 0.70 instead of "
    "0.927); L1(rho) does not decrease with resolution (0.063/0.062/0.065/0.049 at "
    "50/100/200/400) - reported in /tmp/csph-syntax.md 'Findings'"))
DEFECT_CONTINUITY = pytest.mark.xfail(strict=True, reason=(
    "CSPH continuity density under strong compression: Noh planar plateau 2.8 (exact 4; the "
    "particle number density there is 3.4); with `density summation` it is 4.03"))


def _physical(m, solid=False):
    p = m.profile
    for k in ("rho", "p", "u"):
        assert np.all(np.isfinite(p[k])), k
    assert np.all(p["rho"] > 0)
    if not solid:  # Mie-Grueneisen tin may carry tension (the release from its free ends)
        assert np.all(p["p"] >= 0)


@pytest.mark.parametrize("meth", ["csph-o1-acoustic", "csph-o2-acoustic-minmod"])
@DEFECT_RAREFACTION
def test_sod_beats_lammps_sph(meth, tmp_path):
    """Requirement: at 100 particles per unit length CSPH is at least as accurate as LAMMPS SPH
    there (L1(rho) = 0.0147, test_csph_verification_baseline.py), with its own h = 1.2 dx."""
    m = run_case("sod", meth, 100, cwd=tmp_path)
    _physical(m)
    assert m.l1["rho"] <= 0.0147, m.l1


@pytest.mark.parametrize("case,meth", [
    ("123", "csph-o1-acoustic"), ("blast_left", "csph-o1-acoustic"),
    ("blast_left", "csph-o2-hllc-vanleer"),
    ("collision", "csph-o1-hllc"), ("collision", "csph-o1-acoustic")])
def test_toro_cases_run_to_the_end_physical(case, meth, tmp_path):
    """Stability: Toro's 123 (near vacuum), left blast (p ratio 1e5) and shock collision run
    to their final time with finite, positive density and pressure (LAMMPS SPH blows up on the
    left blast at every resolution: 'Non-numeric atom coords')."""
    m = run_case(case, meth, 100, cwd=tmp_path)
    assert m.t_final >= RIEMANN[case].t_end
    _physical(m)
    # and not wildly off: L1(rho) below the size of the density jumps involved
    scale = {"123": 1.0, "blast_left": 6.0, "collision": 31.0}[case]
    assert m.l1["rho"] < 0.25 * scale, m.l1


@DEFECT_RAREFACTION
def test_123_accuracy(tmp_path):
    """Requirement: LAMMPS SPH reaches L1(rho) = 0.042 at 100/unit on the 123 problem."""
    m = run_case("123", "csph-o1-acoustic", 100, cwd=tmp_path)
    assert m.l1["rho"] <= 0.042, m.l1


@DEFECT_CONTINUITY
def test_noh_planar_plateau(tmp_path):
    """Post-shock plateau rho = 4 (gamma 5/3) within 5 % at 100/unit (first order, HLLC)."""
    m = run_case("noh_planar", "csph-o1-hllc", 100, cwd=tmp_path)
    assert abs(m.extra["plateau"] / 4.0 - 1.0) < 0.05, m.extra


def test_noh_cylindrical_runs_and_compresses(tmp_path):
    """Cylindrical Noh at 30/unit (6400 particles) runs to t = 0.6 with HLLC; the plateau is
    compressed well above the pre-shock density (exact 16; measured 7.9 at this resolution,
    the wall-heating core and the smeared shock cover much of r < 0.2 at 30/unit)."""
    m = run_case("noh_cyl", "csph-o1-hllc", 30, cwd=tmp_path)
    assert m.t_final >= 0.6
    _physical(m)
    assert m.extra["plateau"] > 6.0, m.extra


@pytest.mark.parametrize("case", ["sedov", "sedov_53"])
def test_sedov_shock_radius(case, tmp_path):
    """Shock radius against xi0 (E t^2/rho0)^(1/4) = 0.70 (xi0 = 1.00402 for gamma 1.4,
    1.15379 for 5/3) at 30 particles/unit (3600 particles), first order HLLC (the background
    is cold, p0 = 4e-6: the acoustic solver has no impedance there and stops with rho < 0, as
    on Noh).  Measured: 4.8 % / 1.3 % (at 20/unit 0.04 % / 2.4 %: the half-height radius
    jumps by bins of one spacing = 4.8 % of R at 30/unit).  Tolerance 8 %."""
    m = run_case(case, "csph-o1-hllc", 30, cwd=tmp_path)
    _physical(m)
    assert m.l1["R"] < 0.08, m.extra


@pytest.mark.xfail(strict=True, reason=(
    "Sedov gamma 5/3, second order HLLC/van Leer: 'CSPH non-physical state: specific internal "
    "energy < 0' at step ~6 in the hot spot (the first-order fallback does not catch it)"))
def test_sedov_second_order_runs(tmp_path):
    m = run_case("sedov_53", "csph-o2-hllc-vanleer", 20, cwd=tmp_path)
    assert m.l1["R"] < 0.05


def test_tin_at_rest_stays_at_rest(tmp_path):
    """Mie-Grueneisen tin, uniformly compressed 1 % (p ~ 0.3 GPa) on a periodic lattice,
    10^4 steps: spurious speed <= 1e-6 c0 (issue 3; measured 5e-15 c0: round-off)."""
    m = run_case("tin_rest", "csph-o1-acoustic", 20, cwd=tmp_path)
    assert m.steps == 10000
    assert m.extra["max_speed_over_c0"] <= 1e-6, m.extra
    assert m.extra["max_rel_rho_change"] <= 1e-9, m.extra


@pytest.mark.parametrize("meth", ["csph-o1-acoustic", "csph-o2-acoustic-minmod"])
def test_tin_onto_rigid_wall_930(meth, tmp_path):
    """Tin at 930 m/s onto a rigid wall (mirror-symmetric impact), 100 particles/mm: runs to
    the end; shocked pressure and density against the Hugoniot (27.09 GPa, 9501 kg/m^3).
    Measured at 100/mm: P = 25.7 (o1) / 26.1 (o2) GPa, i.e. 5 % / 3.6 % low (the plateau
    mean includes the wall-heating particles next to x = 0); tolerance 8 %."""
    m = run_case("tin_wall", meth, 100, cwd=tmp_path)
    _physical(m, solid=True)
    assert abs(m.extra["P_plateau"] / m.extra["P_exact"] - 1.0) < 0.08, m.extra
    assert abs(m.extra["rho_plateau"] / m.extra["rho_exact"] - 1.0) < 0.03, m.extra
    assert m.l1["rho"] < 0.03, m.l1  # normalised by rho0; measured 0.015 (o1), 0.0085 (o2)


def test_tin_onto_lammps_wall_reflect_930(tmp_path):
    """The same impact on a real wall: LAMMPS's fix wall/reflect at x = 0 (particles that cross
    it have their normal velocity reversed; no wall particles).  Runs to the end, and the
    shocked state matches the mirror set-up: measured P = 25.8 GPa (mirror 25.7), rho 9316
    (mirror 9341) at 100/mm; same 8 % / 3 % tolerances."""
    m = run_case("tin_wall_reflect", "csph-o1-acoustic", 100, cwd=tmp_path)
    _physical(m, solid=True)
    assert abs(m.extra["P_plateau"] / m.extra["P_exact"] - 1.0) < 0.08, m.extra
    assert abs(m.extra["rho_plateau"] / m.extra["rho_exact"] - 1.0) < 0.03, m.extra
    assert m.profile["x"].max() <= 0.0  # nothing leaked through the wall


def test_tin_air_interface(tmp_path):
    """A 27 GPa shock in tin crosses a tin-air interface (density ratio 6075): the run stays
    physical, the interface moves at the free-surface velocity (~2 up = 1860 m/s, acoustic
    estimate; measured 1867 m/s), and the air ahead is compressed, not penetrated by tin
    beyond one spacing row pair (measured: 8 mixed particles of 1200)."""
    m = run_case("tin_air", "csph-o1-acoustic", 100, cwd=tmp_path)
    assert m.l1["u_fs"] < 0.03, m.extra
    assert m.extra["air_rho_min"] > 0 and m.extra["air_p_max"] > 1e5, m.extra
    assert m.extra["mixed_particles"] <= 16, m.extra


def test_dense_gas_into_vacuum_runs(tmp_path):
    """Ideal gas expanding into vacuum from a free end runs to t = 0.15 with physical states."""
    m = run_case("vacuum", "csph-o1-acoustic", 100, cwd=tmp_path)
    assert m.t_final >= 0.15
    _physical(m)
    assert m.extra["front"] > 0.0  # the gas did expand


@DEFECT_RAREFACTION
def test_dense_gas_into_vacuum_accuracy(tmp_path):
    """Requirement: at least LAMMPS SPH's accuracy on the same expansion (L1(rho) = 0.040 at
    100/unit over the fan, -0.5 < x < 0.4); CSPH o1 measures 0.103 (0.063 at 400/unit)."""
    m = run_case("vacuum", "csph-o1-acoustic", 100, cwd=tmp_path)
    assert m.l1["rho"] <= 0.040, m.l1


def test_nonphysical_state_stops_with_named_error(tmp_path):
    """A step far beyond the CFL limit makes the state non-physical: LAMMPS stops with an
    error naming the atom, the step and the quantity, never writes NaNs."""
    from csph_vd3.cases import methods, riemann
    meth = methods.CSPH()
    text, _ = riemann.input_text(RIEMANN["sod"], meth, 50)
    text = text.replace("fix hub all csph cfl 0.3", "fix hub all csph adaptive no")
    text = text.replace("timestep ", "timestep 100*")  # LAMMPS evaluates nothing: edit the number
    lines = []
    for ln in text.splitlines():
        if ln.startswith("timestep 100*"):
            ln = f"timestep {100 * float(ln.split('*')[1])!r}"
        lines.append(ln)
    with pytest.raises(RunError, match=r"CSPH non-physical state: atom \d+ at step \d+: \w"):
        riemann.run_input("\n".join(lines) + "\n", cwd=tmp_path)
    assert not (tmp_path / "final.dump").exists()
