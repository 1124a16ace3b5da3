"""Which LAMMPS wall fixes behave with CSPH particles: a gas at rest (p = 1, c = 1.18) in a
closed 2-D channel, walls in x, to t = 1 (about one sound crossing).

Measured (h adaptive 1.6, hllc order 1, dx = 0.02): fix wall/reflect is stable, the total
energy is exact (reflection keeps |v|), mass stays inside, and the gas next to the wall acts as
a free surface that bounces off the wall (|vx| <= ~0.35 ~ 0.3 c). The force walls
(wall/harmonic, wall/lj93, wall/region) add energy that is not in the CSPH total (E grows
0.30 -> 0.54 by t = 1), drive |vx| > c, and a stiff wall/harmonic or wall/lj93 ends in a
non-physical state: they are not suitable for CSPH fluids."""
import numpy as np

WALL_GAS = """
units lj
dimension 2
atom_style atomic
boundary f p p
variable dx equal 0.02
lattice sq $(1.0/v_dx^2) origin 0.5 0.5 0.0
region box block 0 1 0 $(6*v_dx) -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass 1 $(v_dx^2)
fix hub all csph
set type 1 d_csph_rho 1.0
set type 1 d_csph_e 2.5
fix eos all csph/eos 1 ideal/gas 1.4
pair_style csph solver hllc order 1 h adaptive 1.6
pair_coeff * * $(2.5*v_dx)
neighbor $(0.3*v_dx) bin
neigh_modify every 1 delay 0 check yes
{wall}
compute tot all csph/totals
compute x all property/atom x vx
compute xmin all reduce min c_x[1]
compute xmax all reduce max c_x[1]
compute vmax all reduce max c_x[2]
compute vmin all reduce min c_x[2]
variable t equal time
fix stop all halt 1 v_t >= 1.0 error continue
thermo_style custom step time c_xmin c_xmax c_vmin c_vmax c_tot[1] c_tot[7]
thermo_modify norm no format float %.15g
thermo 20
run 100000
"""


def test_wall_reflect_closed_gas(run):
    res = run(WALL_GAS.format(wall="fix w all wall/reflect xlo EDGE xhi EDGE"))
    assert res.ok, res.stdout[-2000:]
    rows = res.thermo[-1]
    assert "Fix halt condition" in res.stdout and rows[-1]["Time"] > 0.9    # reached t = 1
    e = np.array([r["c_tot[7]"] for r in rows])
    assert np.max(np.abs(e - e[0])) < 1e-13 * e[0]
    assert min(r["c_xmin"] for r in rows) >= 0.0 and max(r["c_xmax"] for r in rows) <= 1.0
    vmax = max(max(abs(r["c_vmin"]), abs(r["c_vmax"])) for r in rows)
    assert vmax < 0.5 * 1.18, vmax    # disturbed near the walls, but subsonic


def test_wall_harmonic_is_not_energy_consistent(run):
    """Documented limitation: a force wall does work that CSPH's energy total does not hold."""
    res = run(WALL_GAS.format(wall="fix w all wall/harmonic xlo EDGE 100.0 0.0 0.01 "
                                   "xhi EDGE 100.0 0.0 0.01"))
    rows = res.thermo[-1] if res.thermo else []
    grew = rows and (rows[-1]["c_tot[7]"] > 1.2 * rows[0]["c_tot[7]"])
    assert (not res.ok) or grew
