"""Baseline: LAMMPS's own SPH package (pair sph/rhosum + sph/idealgas, fix sph) on the Sod shock
tube against the exact Riemann solution, through the same case/measurement code the benchmark
(bench/csph_verification) uses.  One modest resolution, about a second."""
import numpy as np
import pytest

from csph_vd3.cases import RunError, run_case, shock_tube
from csph_vd3.cases.riemann_problems import RIEMANN, input_text
from csph_vd3.cases.methods import method
from csph_vd3.exact.riemann import wave_speeds


@pytest.fixture(scope="module")
def sod100(tmp_path_factory):
    return shock_tube(100, cwd=tmp_path_factory.mktemp("sod100"))


def test_lammps_sph_sod_error_within_measured(sod100):
    """Convergence table of LAMMPS SPH on this set-up (bench/csph_verification/results/README.md,
    support 6 spacings, alpha 0.75, Courant 0.3): L1(rho) = 0.0315 / 0.0165 / 0.0087 / 0.0048 at
    50 / 100 / 200 / 400 particles per unit length (first order).  At 100 we accept up to 0.019
    (measured 0.01653 plus 15 %), well below the coarser level's 0.0315, so losing a level of
    accuracy fails the test; and at least 0.012, since an error near the finer level's 0.0087
    would mean that the exact solution or the measurement changed, not LAMMPS.  (With the
    example's support of 4 spacings the error stalls at 0.013: the 1-D expansion stretches the
    x-spacing 2.35x; see python/csph_vd3/cases/riemann_problems.py SUPPORT.)"""
    m = sod100
    assert m.particles % 4 == 0 and m.particles > 400  # 4 rows, window plus padding
    assert abs(m.t_final - 0.2) < 1e-12
    assert 0.012 < m.l1["rho"] < 0.019, m.l1
    assert m.l1["u"] < 0.046 and m.l1["p"] < 0.0194, m.l1  # measured 0.0400, 0.0169 (+15 %)


def test_lammps_sph_sod_waves_where_exact(sod100):
    """Shock and contact are where the exact solution puts them, within 2 supports (8 dx)."""
    p = sod100.profile
    w = wave_speeds(RIEMANN["sod"].left, RIEMANN["sod"].right)
    x_shock = 0.5 + 0.2 * w["right"][0]
    x_contact = 0.5 + 0.2 * w["contact"]
    x, rho = p["x"], p["rho"]
    # shock: last particle (right to left) with rho above the mid value of the jump
    mid_s = 0.5 * (0.26557 + 0.125)
    right = (x > 0.75) & (x < 1.0)
    xs = x[right][np.nonzero(rho[right] > mid_s)[0].max()]
    mid_c = 0.5 * (0.42632 + 0.26557)
    band = (x > 0.55) & (x < 0.8)
    xc = x[band][np.nonzero(rho[band] > mid_c)[0].max()]
    assert abs(xs - x_shock) < 0.08 and abs(xc - x_contact) < 0.08, (xs, x_shock, xc, x_contact)
    # untouched states ahead of the waves are exact (the kernel-wide shock precursor of LAMMPS
    # SPH reaches ~0.12 = 12 dx ahead of the shock at 0.85: 0.12562 at 0.94, 0.12505 at 0.98)
    far = (x > 0.98) & (x < 1.1)
    np.testing.assert_allclose(rho[far], 0.125, rtol=1e-3)


def test_exact_profile_in_measurement_is_the_exact_solution(sod100):
    from csph_vd3.exact.riemann import sample
    p = sod100.profile
    s = RIEMANN["sod"]
    rex, uex, pex = sample(p["x"], 0.2, s.left, s.right, 0.5)
    np.testing.assert_array_equal(p["rho_ex"], rex)
    assert np.all(np.diff(p["x"]) >= 0)


def test_lammps_sph_refuses_non_14_gamma():
    from csph_vd3.cases.methods import Material
    with pytest.raises(ValueError, match="gamma"):
        method("lammps-sph").materials({1: Material(1.0, 5.0 / 3.0)})


def test_unknown_case_and_method():
    with pytest.raises(KeyError):
        run_case("nonexistent")
    with pytest.raises(ValueError):
        method("csph-o3-acoustic")


def test_input_places_particles_symmetric_about_interface():
    text, mats = input_text(RIEMANN["sod"], method("lammps-sph"), 100)
    assert "lattice sq 10000.0 origin 0.5 0.5 0.0" in text  # spacing 0.01, x0 + (k+1/2) dx
    assert mats[1].mass / mats[2].mass == pytest.approx(8.0)


def test_measurement_under_mpi_matches_serial(sod100, tmp_path):
    """The case runner gathers the final state through write_dump, so a 2-rank run is measured
    like a serial one.  LAMMPS SPH is not bitwise reproducible across summation orders: in
    serial, switching off atom sorting alone (atom_modify sort 0 0) moved single particle
    densities by up to 0.024 at the contact (support 4), and 2 ranks moved L1(rho) by 0.16 %
    there (0.014657 vs 0.014634; at support 6: 0.016529 vs 0.016532).  Tolerance 2 %: far
    below the factor 2 between resolution levels."""
    m2 = shock_tube(100, nprocs=2, cwd=tmp_path)
    assert m2.nprocs == 2 and m2.particles == sod100.particles and m2.steps == sod100.steps
    for k in ("rho", "u", "p"):
        assert m2.l1[k] == pytest.approx(sod100.l1[k], rel=0.02)
