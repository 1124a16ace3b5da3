"""The MD-to-SPH workflow (examples/md_to_sph) in its reduced version (run_md_to_sph.QUICK: a
108-atom Cu crystal with the EAM of Mishin et al. 2001, three fix nphug targets 10/40/70 GPa,
an expansion at 2e10/s, a 20-per-mm CSPH flyer plate; ~10 s serial), through ./run.sh's scene
runner.

Tolerances of the fit against Steinberg's Cu (potentials/csph.eos: c0 3940 m/s, s 1.489, Gamma0
2.02): EAM copper potentials are fitted to copper's lattice constant and elastic constants, and
Mishin's also to ab initio energies of compressed lattices, so the hydrostatic Hugoniot of the
EAM crystal is expected close to the measured one (an expectation: the measured agreement is
what the test checks). At the default size (500 atoms) the fit is c0 -2.0 %, s +0.1 %, Gamma0
-2.3 %; the reduced run's noise (108 atoms, 1 ps averages, three targets) moves the split between
c0 and s: with three velocity seeds it gave c0 -0.5 to -1.7 %, s -2.7 to +0.3 %, Gamma0 -2.7 to
-4.5 % (from 10 K: c0 -2.4 %, s +3 %). So c0 within 4 %, s within 6 %, Gamma0 within 10 %: a
wrong unit conversion, a missing reference energy in nphug (the states leave the Hugoniot) or a
fit of P(V) in place of Us(up) miss by far more. The cavitation ratio of a perfect crystal under homogeneous expansion (measured
1.29-1.32) is only bounded (1.1 < f < 1.5): the pressure minimum is flat, the density at it is
the least sharp number of the workflow. The SPH run must take the written entries (its log names
the files) and shock to the fitted Hugoniot within 2 % (the flyer plate's offset at this h is
~-1 %). The optional heated cylinder: its brick imbalance and VD3's after two moves."""
import re
import sys

import pytest

from csph_vd3 import scenes
from csph_vd3.paths import EXAMPLES

sys.path.insert(0, str(EXAMPLES / "md_to_sph"))
import run_md_to_sph  # noqa: E402


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("md2sph") / "md_to_sph"
    r = scenes.run_scene("md_to_sph", variables=dict(run_md_to_sph.QUICK), out=out, timeout=300)
    assert r["ok"], r["stdout"][-3000:] + r["stderr"][-3000:]
    return r


def test_md_to_sph_fit_vs_published(quick):
    for name, tol in (("bulk sound speed", 0.04), ("Hugoniot slope", 0.06), ("Grueneisen parameter", 0.10)):
        value, ref = quick[name]
        assert abs(value / ref - 1) < tol, (name, quick["lines"])
    assert quick["bulk sound speed"][1] == 3940.0 and quick["Hugoniot slope"][1] == 1.489
    f, seed_f = quick["fracture ratio"]
    assert seed_f == 1.1 and 1.1 < f < 1.5, quick["lines"]


def test_md_to_sph_entries_written_and_used(quick):
    out = quick["folder"] / "out"
    eos = (out / "md.eos").read_text().splitlines()
    frac = (out / "md.fracture").read_text().splitlines()
    for lines in (eos, frac):
        assert re.match(r"# DATE: \d{4}-\d\d-\d\d UNITS: si ", lines[0])
        assert "Cu_mishin1.eam.alloy" in lines[0] and lines[1].startswith("# provenance:")
    w = eos[3].split("#")[0].split()
    assert w[:2] == ["Cu_md", "mie/gruneisen"] and float(w[3]) == pytest.approx(quick["bulk sound speed"][0], abs=0.1)
    assert w[6] == "pmin" and -30e9 < float(w[7]) < -5e9     # the MD tensile strength
    w = frac[2].split("#")[0].split()
    assert w[:2] == ["Cu_md", "density"] and float(w[2]) == pytest.approx(quick["fracture ratio"][0], abs=1e-4)
    log = (out / "sph" / "log.md_to_sph").read_text()
    assert f"use EOS mie/gruneisen ({out / 'md.eos'} entry Cu_md)" in log
    assert f"use fracture rule density ({out / 'md.fracture'} entry Cu_md)" in log


def test_md_to_sph_sph_on_fitted_hugoniot(quick):
    stress, ref = quick["normal stress"]
    assert abs(stress / ref - 1) < 0.02, quick["lines"]
    assert quick["published normal stress"][1] == pytest.approx(20.9963)
    assert any(ln.startswith("MD2SPH stage wall times MD Hugoniot") for ln in quick["lines"])
    assert len([ln for ln in quick["lines"] if ln.startswith("MD2SPH Hugoniot state")]) == 3


def test_md_cylinder_vd3_balances(tmp_path):
    """The optional heated cylinder (in.md_cylinder, Ni, 3 798 atoms, 200 steps on 6 ranks): LAMMPS's
    brick grid (2 x 3 x 1) puts most of the cylinder on the middle row of bricks (max/mean atoms
    2.64); VD3 with fix vd3/balance brings it near 1 at its first moves (1.02 at step 200)."""
    from csph_vd3.runner import run_lammps
    pot = run_md_to_sph.potential_path(run_md_to_sph.CYLINDER_POTENTIAL)
    res = run_lammps((EXAMPLES / "md_to_sph" / "in.md_cylinder").read_text(), nprocs=6, cwd=tmp_path,
                     variables={"pot": pot, "nsteps": 200}, timeout=300)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    cyl = run_md_to_sph.tagged(res.stdout, "CYL")[0]
    assert cyl["before"] > 2.0 and cyl["after"] < 1.1 and cyl["moves"] == 2, cyl
    assert cyl["atoms"] == 3798
