"""pair_style csph wall ... friction mu: Coulomb friction of a solid on a rigid wall.

The scene: a 2-D copper slab (elastic, 10 x 20 particles, periodic in x) between two walls
(y = 0 and y = H = 2 mm), pre-compressed to 1.01 rho0 (P = 1.40 GPa on the walls), sliding
along them at U = 100 m/s. While the wall layers slide, each wall takes the tangential traction
mu P: the slab decelerates at dU/dt = -2 mu P / (rho H) (two walls, mass rho H per area).
Measured (mu = 0.1, 400 steps, 4 us): the slope of the mean velocity over each 40 steps
against 2 mu P / (rho H) with the mean pressure of the interval, within 0.4 % (3-D, 4 x 20 x 4
particles, 200 steps: within 0.04 %); U 100 -> 36 m/s;
total energy constant to round-off, the kinetic energy lost (78 of 90 J/m) is in the internal
energy. mu = 0 is the frictionless wall of before, to the bit; mu = 1e3 and 1e6 give the same
bits (the cap is never reached: sticking), the wall layer stops within 40 steps.
"""
import numpy as np
import pytest

from csph_vd3.cases.solids import CU_EOS, G_CU, RHO_CU, box

COMP, U, NX, NY, DX = 1.01, 100.0, 10, 20, 1e-4
H = NY * DX
RHO = COMP * RHO_CU
OUTPUT = """compute tot all csph/totals
compute vlow low reduce ave vx
compute vcm all reduce ave vx vy
variable pp atom d_csph_p
compute pav all reduce ave v_pp
thermo 20
thermo_style custom step time c_vcm[1] c_vcm[2] c_vlow c_pav c_tot[2] c_tot[5] c_tot[6] c_tot[7]
thermo_modify format float %.17g
"""
MATERIAL = f"""fix hub all csph
fix eos all csph/eos 1*2 {CU_EOS}
fix str all csph/strength 1*2 elastic {G_CU:g}
"""


def walls(mu=None):
    fr = "" if mu is None else f" friction {mu}"
    return f"wall ylo 0{fr} wall yhi {H:g}{fr}"


def slab(pair, nsteps=400, after="", output=OUTPUT, dim=2):
    """3-D: 4 x 20 x 4 particles, periodic in x and z"""
    head = box(2, NX, NY, 1, boundary="p f p") if dim == 2 else box(3, 4, NY, 4, boundary="p f p")
    return (head + "create_atoms 1 box\n" +
            f"mass * $({RHO:g}*v_dx^{dim})\n" + MATERIAL + f"""set group all d_csph_rho {RHO:g}
set group all d_csph_e 0.0
velocity all set {U:g} 0 0 units box
pair_style csph {pair}
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
region low block INF INF INF $(v_dx) INF INF units box
group low region low
{output}run {nsteps}
{after}""")


def rows_of(res):
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    return res.thermo[-1]


@pytest.mark.parametrize("dim", [2, 3])
def test_coulomb_deceleration_and_energy(run, dim):
    rows = rows_of(run(slab(walls(0.1), nsteps=400 if dim == 2 else 200, dim=dim)))
    t = np.array([r["Time"] for r in rows])
    v = np.array([r["c_vcm[1]"] for r in rows])
    p = np.array([r["c_pav"] for r in rows])
    vlow = np.array([r["c_vlow"] for r in rows])
    # from step 40 on (the shear waves from the walls have crossed the wall layers), in steps of
    # 40: the deceleration against Coulomb's 2 mu P / (rho H)
    for a in range(2, len(rows) - 2, 2):
        b = a + 2
        slope = -(v[b] - v[a]) / (t[b] - t[a])
        coulomb = 2.0 * 0.1 * 0.5 * (p[a] + p[b]) / (RHO * H)
        assert abs(slope / coulomb - 1.0) < 0.02, (rows[a]["Step"], slope, coulomb)
    assert v[-1] < (0.5 if dim == 2 else 0.75) * U and vlow[-1] > 0.0    # the wall layer slides
    # energy: the wall does no work, the friction's heat is the kinetic energy lost
    e = np.array([r["c_tot[7]"] for r in rows])
    assert np.max(np.abs(e - e[0])) < 1e-12 * e[0]
    ke, ie = rows[-1]["c_tot[5]"], rows[-1]["c_tot[6]"]
    assert rows[0]["c_tot[5]"] - ke > (0.8 if dim == 2 else 0.4) * rows[0]["c_tot[5]"]
    assert abs(ie - rows[0]["c_tot[6]"] - (rows[0]["c_tot[5]"] - ke)) < 1e-10 * e[0]
    # the walls take no y momentum
    assert max(abs(r["c_vcm[2]"]) for r in rows) < 1e-9 * U


def test_zero_friction_is_free_slip(run, tmp_path):
    ref = rows_of(run(slab(walls(), nsteps=100), cwd=tmp_path / "a"))
    got = rows_of(run(slab(walls(0), nsteps=100), cwd=tmp_path / "b"))
    assert ref == got    # the same bits
    assert max(abs(r["c_vcm[1]"] - U) for r in ref) < 1e-12 * U    # no tangential force


def test_sticking_limit(run, tmp_path):
    """a large mu never reaches its cap: mu 1e3 and 1e6 are the same run, the rigid no-slip
    wall; the wall layer stops at once (mu = 0.1 slides it on), and the shear waves from the two
    walls meet in the middle and come back: the slab's mean velocity reverses, at its most
    negative at t = H / c_s (elastic: -U, a triangle wave). Measured: -0.39 U at 1.05 H / c_s
    (40 layers: -0.45 U at 1.04 H / c_s); the loss is the first-order shear problem's
    dissipation of the velocity step"""
    out = OUTPUT.replace("thermo 20", "thermo 4")
    stick = rows_of(run(slab(walls(1e3), nsteps=120, output=out), cwd=tmp_path / "a"))
    assert stick == rows_of(run(slab(walls(1e6), nsteps=120, output=out), cwd=tmp_path / "b"))
    slide = rows_of(run(slab(walls(0.1), nsteps=120, output=out), cwd=tmp_path / "c"))
    assert abs(stick[10]["c_vlow"]) < 0.15 * U < 0.9 * U < slide[10]["c_vlow"]    # step 40
    e = np.array([r["c_tot[7]"] for r in stick])
    assert np.max(np.abs(e - e[0])) < 1e-12 * e[0]
    v = np.array([r["c_vcm[1]"] for r in stick])
    k = int(np.argmin(v))
    t_cs = H / np.sqrt(G_CU / RHO)
    assert v[k] < -0.3 * U and abs(stick[k]["Time"] / t_cs - 1.0) < 0.1, (v[k], stick[k]["Time"])


def test_restart_keeps_friction(run, tmp_path):
    """run 100 = run 50, write_restart, read_restart (walls and friction from the file), run 50"""
    full = rows_of(run(slab(walls(0.1), nsteps=100), cwd=tmp_path / "full"))
    res = run(slab(walls(0.1), nsteps=50, after="write_restart state.restart\n"),
              cwd=tmp_path / "rs")
    assert res.ok, res.stdout[-3000:]
    second = ("read_restart state.restart\nvariable dx equal 1e-4\n" + MATERIAL +
              "neighbor $(0.3*v_dx) bin\n" + OUTPUT + "run 50\n")
    last, ref = rows_of(run(second, cwd=tmp_path / "rs"))[-1], full[-1]
    assert last["Step"] == ref["Step"] == 100
    assert ref["c_vcm[1]"] < 0.99 * U    # friction acted
    for k in ("c_vcm[1]", "c_vlow", "c_tot[5]", "c_tot[7]"):
        assert abs(last[k] - ref[k]) <= 1e-12 * abs(ref[k]), (k, last[k], ref[k])


@pytest.mark.parametrize("pair,msg", [
    (f"wall ylo 0 friction -0.1 wall yhi {H:g}", "wall friction mu must be >= 0, not -0.1"),
    (f"wall ylo 0 wall yhi {H:g} friction", "missing argument"),
    (f"friction 0.1 wall ylo 0 wall yhi {H:g}", "friction is an option of a wall"),
    (f"wall ylo 0 friction abc wall yhi {H:g}", "abc"),
])
def test_bad_input(run, pair, msg):
    res = run(slab(pair, nsteps=0))
    assert not res.ok and msg in res.stdout + res.stderr, (res.stdout + res.stderr)[-1500:]


def test_fluid_run_warns(run):
    """friction acts on solids only: a run without strength says so"""
    text = slab(walls(0.1), nsteps=0).replace(
        f"fix str all csph/strength 1*2 elastic {G_CU:g}\n", "")
    res = run(text)
    assert res.ok and "wall friction acts on solid particles" in res.stdout, res.stdout[-1500:]


def test_ranks_equal(run, tmp_path):
    """the friction of ghost images (the walls loop's pairs across ranks): 2 ranks = 1 rank"""
    ref = rows_of(run(slab(walls(0.1), nsteps=100), cwd=tmp_path / "1"))
    got = rows_of(run(slab(walls(0.1), nsteps=100), nprocs=2, cwd=tmp_path / "2"))
    for a, b in zip(ref, got):
        for k in ("c_vcm[1]", "c_vlow", "c_tot[5]", "c_tot[6]"):
            assert abs(a[k] - b[k]) <= 1e-10 * max(abs(r[k]) for r in ref), (k, a[k], b[k])


def test_restart_without_friction_keeps_format(run, tmp_path):
    """a run without friction writes the restart format of before friction (no record: the
    file is 2 x 8 bytes, the two walls' mu, shorter than with friction) and reads as free slip"""
    sizes = {}
    for mu in (None, 0.1):
        res = run(slab(walls(mu), nsteps=10, after="write_restart state.restart\n"),
                  cwd=tmp_path / str(mu))
        assert res.ok, res.stdout[-3000:]
        sizes[mu] = (tmp_path / str(mu) / "state.restart").stat().st_size
    assert sizes[0.1] - sizes[None] == 16
    second = ("read_restart state.restart\nvariable dx equal 1e-4\n" + MATERIAL +
              "neighbor $(0.3*v_dx) bin\n" + OUTPUT + "run 50\n")
    rows = rows_of(run(second, cwd=tmp_path / "None"))
    assert max(abs(r["c_vcm[1]"] - U) for r in rows) < 1e-12 * U    # free slip
