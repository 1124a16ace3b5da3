"""fix csph and run styles: rRESPA calls none of the Verlet hooks fix csph relies on (before the
refusal the pair style dereferenced the hub's unset state and the run crashed), so it is refused
with a clear error; Verlet is what LAMMPS's fix harness runs (unittest/force-styles/fix-timestep-csph*.yaml)."""
import pytest

from csph_vd3.paths import REPO

INPUT = REPO / "unittest" / "force-styles" / "in.csph"


def deck(run_style):
    return f"""
include {INPUT}
pair_style csph
pair_coeff * * 1.6
run_style {run_style}
thermo_style custom step dt
variable x0 equal $(x[1]+vx[1]*0.0:%.17g)
run 2
print "X0 ${{x0}} X1 $(x[1]:%.17g)"
"""


@pytest.mark.parametrize("style", ["respa 2 2", "respa 2 1 pair 2"])
def test_respa_refused(run, style):
    res = run(deck(style))
    assert not res.ok
    out = res.stdout + res.stderr
    assert "Fix csph does not support run_style respa: use run_style verlet" in out
    assert "Segmentation fault" not in out


def test_verlet_moves_atoms(run):
    """The same deck with run_style verlet runs and moves atom 1 (the run style is the only change)."""
    res = run(deck("verlet"))
    assert res.ok, res.stdout[-2000:]
    words = res.stdout.split("X0 ")[-1].split()
    x0, x1 = float(words[0]), float(words[2])
    assert res.thermo[-1][-1]["Step"] == 2
    dx = (x1 - x0 + 3.0) % 6.0 - 3.0  # periodic box of length 6
    assert 0.0 < abs(dx) < 0.5
