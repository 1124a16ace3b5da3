"""CSPH bad input and non-physical runs: each stops with a LAMMPS error that names the
argument (or the atom, step and quantity)."""
import pytest

HEAD = """
units {units}
dimension 2
atom_style atomic
boundary p p p
lattice sq 100.0
region box block 0 6 0 6 -0.5 0.5
create_box 2 box
create_atoms 1 box
mass * 0.01
"""

HUB = "fix hub all csph\nset type 1 d_csph_rho 1.0\nset type 1 d_csph_e 2.5\n"
EOS = "fix eos all csph/eos 1*2 ideal/gas 1.4\n"
PAIR = "pair_style csph\npair_coeff * * 0.15\n"
RUN = "neighbor 0.03 bin\nrun 5\n"


def inp(hub=HUB, eos=EOS, pair=PAIR, run=RUN, units="lj"):
    return HEAD.format(units=units) + hub + eos + pair + run


def fails(run, text, *needles, cwd=None):
    res = run(text, cwd=cwd) if cwd else run(text)
    assert not res.ok, "run should have failed"
    out = res.stdout + res.stderr
    assert "ERROR" in out
    for n in needles:
        assert n in out, f"{n!r} not in:\n{out[-1500:]}"
    return out


def test_good_input_runs(run):
    """The base input of this file is valid: every failure below comes from one change."""
    res = run(inp())
    assert res.ok, res.stdout[-2000:]


@pytest.mark.parametrize("style,needle", [
    ("csph kernel gauss", "Unknown pair csph kernel gauss"),
    ("csph solver roe", "Unknown pair csph solver roe"),
    ("csph order 2 limiter superbee", "Unknown pair csph limiter superbee"),
    ("csph ndensity sharp", "Unknown pair csph ndensity sharp"),
    ("csph smooth_rate follow", "Unknown pair csph smooth_rate follow"),
    ("csph order 3", "order must be 1 or 2"),
    ("csph smoothing 2", "Unknown pair_style csph keyword smoothing"),
    ("csph wall xmid 0.0", "wall face must be xlo, xhi, ylo, yhi, zlo or zhi, not xmid"),
    ("csph h sometimes", "Unknown pair csph h option sometimes"),
    ("csph correction shepard", "Unknown pair csph correction shepard (none, kernel)"),
    ("csph h adaptive 1.6 expansion radial",
     "Pair csph h adaptive expansion must be uniaxial or isotropic, not radial"),
    ("csph h adaptive 1.6 expansion", "Illegal pair_style csph h adaptive expansion command"),
    ("csph h adaptive 1.6 hsoft 1.0", "Pair csph h adaptive hsoft must be >= 0 and < 1, not 1.0"),
    ("csph h adaptive 1.6 hsoft -0.02", "Pair csph h adaptive hsoft must be >= 0 and < 1, not -0.02"),
    ("csph h adaptive 1.6 hsoft", "Illegal pair_style csph h adaptive hsoft command"),
])
def test_bad_pair_keyword(run, style, needle):
    out = fails(run, inp(pair=f"pair_style {style}\npair_coeff * * 0.15\n"), needle)
    assert "Last input line: pair_style" in out


def test_correction_kernel_needs_order_2(run):
    fails(run, inp(pair="pair_style csph order 1 correction kernel\npair_coeff * * 0.15\n"),
          "Pair csph correction kernel needs order 2")


@pytest.mark.parametrize("h", ["0.0", "-0.1"])
def test_bad_smoothing_length(run, h):
    fails(run, inp(pair=f"pair_style csph\npair_coeff * * {h}\n"), "smoothing length h must be > 0")


def test_type_without_eos(run):
    text = inp(eos="fix eos all csph/eos 1 ideal/gas 1.4\n",
               hub=HUB + "set type 1 type/fraction 2 0.5 1234\nset type 2 d_csph_rho 1.0\n")
    fails(run, text, "Atom type 2 has no CSPH equation of state")


def test_two_eos_for_one_type(run):
    text = inp(eos="fix eos all csph/eos 1*2 ideal/gas 1.4\nfix eos2 all csph/eos 2 ideal/gas 1.67\n")
    fails(run, text, "Atom type 2 has two CSPH equations of state", "eos", "eos2")


def test_zero_density(run):
    fails(run, inp(hub="fix hub all csph\nset type 1 d_csph_e 2.5\n"), "has density 0 <= 0")


def test_negative_density(run):
    fails(run, inp(hub=HUB + "set atom 7 d_csph_rho -1.0\n"), "atom 7 has density -1 <= 0")


def test_negative_energy(run):
    fails(run, inp(hub=HUB + "set atom 3 d_csph_e -0.5\n"),
          "atom 3 has a state outside the domain of its equation of state ideal/gas: "
          "density 1 (d_csph_rho), specific internal energy -0.5")


def test_unknown_eos_model(run):
    fails(run, inp(eos="fix eos all csph/eos 1*2 van/der/waals 1.4\n"),
          "unknown equation-of-state model van/der/waals")


def test_eos_missing_parameter(run):
    fails(run, inp(eos="fix eos all csph/eos 1*2 stiffened/gas 4.4\n"), "missing p_inf")


def test_eos_bad_gamma(run):
    fails(run, inp(eos="fix eos all csph/eos 1*2 ideal/gas 0.9\n"), "gamma must be > 1")


@pytest.mark.parametrize("model, needle", [
    ("stiffened/gas 1.0 0.5", "gamma must be > 1"), ("stiffened/gas 4.4 -0.1", "p_inf must be >= 0"),
    ("tait 0.0 1.0 7.0", "rho0 must be > 0"), ("tait 1.0 -1.0 7.0", "c0 must be > 0"),
    ("tait 1.0 1.0 0.0", "gamma must be > 0"), ("tait 1.0 1.0 7.0 p0", "missing p0"),
])
def test_eos_stiffened_gas_and_tait_refusals(run, model, needle):
    out = fails(run, inp(eos=f"fix eos all csph/eos 1*2 {model}\n"), needle)
    assert "Last input line: fix eos" in out


def test_eos_unknown_keyword(run):
    fails(run, inp(eos="fix eos all csph/eos 1*2 ideal/gas 1.4 foo 2\n"),
          "Unknown fix csph/eos keyword: foo")


def write_material_file(path, units="lj"):
    path.write_text(f"# DATE: 2026-12-14 UNITS: {units}\n"
                    "gas ideal/gas 1.4   # test entry\n"
                    "broken ideal/gas    # gamma missing\n"
                    "extra ideal/gas 1.4 7.0\n")


def test_material_file_entry(run, tmp_path):
    write_material_file(tmp_path / "test.eos")
    res = run(inp(eos="fix eos all csph/eos 1*2 file test.eos gas\n"), cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    assert "types 1*2 use EOS ideal/gas (test.eos entry gas)" in res.stdout


def test_material_file_missing_entry(run, tmp_path):
    write_material_file(tmp_path / "test.eos")
    fails(run, inp(eos="fix eos all csph/eos 1*2 file test.eos argon\n"),
          "CSPH material file test.eos has no entry argon", cwd=tmp_path)


@pytest.mark.parametrize("entry,needle", [("broken", "missing gamma"),
                                          ("extra", "unexpected word '7.0'")])
def test_material_file_malformed_entry(run, tmp_path, entry, needle):
    write_material_file(tmp_path / "test.eos")
    fails(run, inp(eos=f"fix eos all csph/eos 1*2 file test.eos {entry}\n"),
          f"malformed entry {entry} in file test.eos", needle, cwd=tmp_path)


def test_material_file_missing(run, tmp_path):
    fails(run, inp(eos="fix eos all csph/eos 1*2 file nothere.eos gas\n"),
          "Cannot open CSPH material file nothere.eos", cwd=tmp_path)


def test_material_file_units_mismatch(run, tmp_path):
    """The package file potentials/csph.eos is in SI: an lj run must refuse it."""
    fails(run, inp(eos="fix eos all csph/eos 1*2 file csph.eos air\n"),
          "CSPH material file csph.eos requires si units but lj units are in use", cwd=tmp_path)


def test_material_file_package_entries(run, tmp_path):
    """Every entry of potentials/csph.eos parses (si run)."""
    names = ["Sn", "Al", "Cu", "Ni", "Au", "Fe", "LiF", "PMMA", "water", "water_tait", "air"]
    text = "units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 11 box\n"
    for k, n in enumerate(names, 1):
        text += f"fix e{k} all csph/eos {k} file csph.eos {n}\n"
    res = run(text, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    for n in names:
        assert f"(csph.eos entry {n})" in res.stdout


@pytest.mark.parametrize("units", ["metal", "real", "electron"])
def test_unsupported_units(run, units):
    out = fails(run, inp(units=units), f"Fix csph does not support units {units}")
    assert "si, cgs, micro, nano, lj" in out


def test_pair_without_hub(run):
    fails(run, inp(hub=""), "Pair style csph requires fix csph")


def test_hub_without_pair(run):
    fails(run, inp(pair="pair_style zero 0.3\npair_coeff * *\n"), "Fix csph requires pair_style csph")


def test_two_hubs(run):
    fails(run, inp(hub=HUB + "fix hub2 all csph\n"), "Only one fix csph may be defined")


def test_exact_solver_needs_gas(run):
    fails(run, inp(eos="fix eos all csph/eos 1*2 tait 1.0 10.0 7.0\n",
                   pair="pair_style csph solver exact\npair_coeff * * 0.15\n"),
          "solver exact requires ideal/gas or stiffened/gas", "type 1 uses tait")


def test_nonphysical_run_names_atom_and_step(run):
    """A far too large fixed step drives the state non-physical: the run stops with the atom
    id, the step and the quantity instead of writing NaN."""
    hub = ("fix hub all csph adaptive no\nset type 1 d_csph_rho 1.0\nset type 1 d_csph_e 2.5\n"
           "variable vx atom 3.0*sin(2*PI*x/0.6)\nvelocity all set v_vx 0 0\ntimestep 0.2\n")
    out = fails(run, inp(hub=hub, run="neighbor 0.03 bin\nrun 50\n"), "CSPH non-physical state: atom ",
                " at step ")
    assert any(q in out for q in ("density", "specific internal energy", "pressure", "domain"))


def test_dt_collapse(run):
    out = fails(run, inp(hub=HUB.replace("fix hub all csph", "fix hub all csph dtmin 1.0")),
                "time step collapsed", "limited by atom")
    assert "at step 0" in out


@pytest.mark.parametrize("keywords", ["dtmin 1.0e-6 adaptive no", "adaptive no dtmin 1.0e-6"])
def test_dtmin_needs_adaptive_step(run, keywords):
    """dtmin bounds the adaptive step only: with a fixed step it would be ignored, so it is
    refused, whichever keyword comes first."""
    fails(run, inp(hub=HUB.replace("fix hub all csph", f"fix hub all csph {keywords}")),
          "Fix csph dtmin needs adaptive yes")
