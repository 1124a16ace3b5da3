"""CSPH's default setting on Riemann problems as 2-D strips of 10 aligned rows (issue 13;
python/csph_vd3/cases/strips.py; the full tables: bench/csph_verification/strips.py).

Measured with the plugin of this commit (bounds are the measured value + 15 %, below the next
coarser level's error, so that losing a level of accuracy fails):

* Toro's left blast wave (a 6-fold compression in the shocked shell), L1(rho) particle-weighted
  0.385 / 0.208 / 0.138 at 100 / 200 / 400 per unit, volume-weighted 0.118 / 0.068 / 0.049 —
  before the fix (h shrinking with (m/rho)^(1/d), volume-form density rate) 0.62 / 0.75 at
  100 / 200: the error grew with resolution;
* Sod, L1(rho) particle-weighted 0.0169 / 0.0120 / 0.0092 at 100 / 200 / 400 per unit (LAMMPS
  SPH with its cut-off of 4 spacings on the same particles: 0.0129 / 0.0103 / 0.0094);
  on the hexagonal lattice 0.0081 at 200."""
import pytest

from csph_vd3.cases import strips


def test_blast_left_converges(tmp_path):
    coarse = strips.run("blast_left", "csph", 100, cwd=tmp_path / "100")
    fine = strips.run("blast_left", "csph", 200, cwd=tmp_path / "200")
    # the shocked shell reaches the Rankine-Hugoniot density (5.99) at both resolutions
    assert fine.extra["rho_max"] > 5.7, fine.extra
    assert fine.l1["rho_part"] < 0.24 and coarse.l1["rho_part"] < 0.45, (coarse.l1, fine.l1)
    # observed order >= 0.8 between 100 and 200 per unit, both L1 definitions
    assert fine.l1["rho_part"] < coarse.l1["rho_part"] / 2 ** 0.8, (coarse.l1, fine.l1)
    assert fine.l1["rho"] < coarse.l1["rho"] / 2 ** 0.7, (coarse.l1, fine.l1)


def test_sod_default_and_hex(tmp_path):
    sq = strips.run("sod", "csph", 200, cwd=tmp_path / "sq")
    hexa = strips.run("sod", "csph", 200, lattice="hex", cwd=tmp_path / "hex")
    assert sq.l1["rho_part"] < 0.0138, sq.l1
    assert hexa.l1["rho_part"] < 0.0095, hexa.l1


@pytest.mark.xfail(strict=True, reason=(
    "Sod at 200 per unit, 10-row square strip: CSPH default L1(rho) particle-weighted 0.0120 "
    "against LAMMPS SPH's 0.0103 on the same particles (at 400: 0.0092 against 0.0094)"))
def test_sod_below_lammps_sph_at_200(tmp_path):
    ours = strips.run("sod", "csph", 200, cwd=tmp_path / "csph")
    theirs = strips.run("sod", "lammps-sph", 200, cwd=tmp_path / "lammps")
    assert ours.l1["rho_part"] <= theirs.l1["rho_part"], (ours.l1, theirs.l1)


# The kernel correction (pair_style csph correction kernel, opt-in): the same strips with the
# corrected pair force and slopes. Measured with the plugin of this commit: Sod L1(rho)
# particle-weighted 0.0134 / 0.0080 / 0.0053 at 100 / 200 / 400 per unit (the default above
# 0.0170 / 0.0124 / 0.0096), left blast wave 0.361 / 0.190 / 0.117 (0.401 / 0.226 / 0.168).
KGC = "correction kernel"


def _star_states(m):
    """mean P and u of the left (0.58-0.64) and right (0.72-0.78) star states of Sod at t = 0.2"""
    x, p, u = m.profile["x"], m.profile["p"], m.profile["u"]
    out = []
    for a, b in ((0.58, 0.64), (0.72, 0.78)):
        w = (x >= a) & (x < b)
        out.append((float(p[w].mean()), float(u[w].mean())))
    return out


def test_sod_contact_holds_one_pressure_with_the_correction(tmp_path):
    """The two sides of the contact sample the kernel differently (the lattice stretched 2.35-fold
    along x on the left, compressed 2.1-fold on the right): without the kernel correction the
    contact keeps a pressure jump of 9 % and a velocity 1.8 % low at every resolution (the error
    floor of the strips), with it the star states agree with the exact 0.3031 / 0.9275.  And the
    corrected strip is below LAMMPS SPH on the same particles in both L1 definitions."""
    run = strips.run("sod", "csph", 200, options=KGC, cwd=tmp_path / "kernel")
    (pl, ul), (pr, ur) = _star_states(run)
    assert abs(pl / pr - 1.0) < 0.04, (pl, pr)
    assert abs(pr / 0.30313 - 1.0) < 0.01 and abs(ur / 0.92745 - 1.0) < 0.003, (pr, ur)
    (ql, _), (qr, vr) = _star_states(strips.run("sod", "csph", 200, cwd=tmp_path / "none"))
    assert ql / qr - 1.0 > 0.07 and vr / 0.92745 - 1.0 < -0.01, (ql, qr, vr)
    assert run.l1["rho_part"] < 0.0092, run.l1
    theirs = strips.run("sod", "lammps-sph", 200, cwd=tmp_path / "lammps")
    assert run.l1["rho_part"] < theirs.l1["rho_part"] and run.l1["rho"] < theirs.l1["rho"], (
        run.l1, theirs.l1)


def test_blast_left_converges_faster_with_the_correction(tmp_path):
    coarse = strips.run("blast_left", "csph", 100, options=KGC, cwd=tmp_path / "100")
    fine = strips.run("blast_left", "csph", 200, options=KGC, cwd=tmp_path / "200")
    assert fine.extra["rho_max"] > 5.7, fine.extra
    assert fine.l1["rho_part"] < 0.22 and coarse.l1["rho_part"] < 0.42, (coarse.l1, fine.l1)
    assert fine.l1["rho_part"] < coarse.l1["rho_part"] / 2 ** 0.8, (coarse.l1, fine.l1)
