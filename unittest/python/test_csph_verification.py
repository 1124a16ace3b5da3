"""CSPH against exact solutions, one modest resolution per case (about a second each), through
the same case code as bench/csph_verification.  Every tolerance is the error measured at that
resolution in the convergence tables (bench/csph_verification/results/README.md, plugin of
23:07 UTC) plus 15 %, which stays below the next coarser level's error (so losing a level of
accuracy fails); where the requirement asks for more than CSPH reaches, the test states the
requirement and is marked xfail(strict=True) with the measured value (it turns into a failure
when fixed, so the mark must then go and the bound tighten).

Set-up (python/csph_vd3/cases): quasi-1-D strips of 4 rows, support 6 initial spacings for
all methods; CSPH names: summation density unless '-cont' (continuity)."""
import numpy as np
import pytest

from csph_vd3.cases import RunError, run_case
from csph_vd3.cases.methods import CSPHDefault
from csph_vd3.cases.riemann_problems import RIEMANN

# (case, method, resolution): (measured L1(rho), next coarser level's L1(rho)); table values
TABLE = {
    ("sod", "csph-o1-acoustic", 100): (0.02715, 0.04089),
    ("sod", "csph-o2-hllc-vanleer", 100): (0.0122, 0.02451),
    # 123 on the staggered strip (cases/riemann_problems.py STAGGER), plugin of this branch
    ("123", "csph-o1-acoustic", 100): (0.0392, 0.070),
    ("123", "csph-o2-hllc-vanleer", 100): (0.024, 0.0532),
    ("blast_left", "csph-o1-acoustic", 100): (0.233, 0.4058),
    ("blast_left", "csph-o2-hllc-vanleer", 100): (0.1809, 0.3261),
    ("collision", "csph-o1-acoustic", 100): (0.9902, 1.988),
    ("collision", "csph-o2-hllc-vanleer", 100): (0.801, 1.494),
    ("noh_planar", "csph-o1-hllc", 100): (0.09467, 0.1874),
    ("noh_planar", "csph-o2-hllc-vanleer", 100): (0.0703, 0.1362),
    ("noh_cyl", "csph-o1-acoustic", 30): (0.6067, 1.184),
}
VACUUM_L1 = 0.03913  # vacuum, csph-o1-acoustic, 100/unit (coarser level: 0.0506; LAMMPS SPH 0.0269)
# LAMMPS SPH on the same data and resolution (test_csph_verification_baseline.py / table)
LAMMPS_SPH = {("sod", 100): 0.01653, ("123", 100): 0.0263, ("collision", 100): 1.538}


def _physical(m, solid=False):
    p = m.profile
    for k in ("rho", "p", "u"):
        assert np.all(np.isfinite(p[k])), k
    assert np.all(p["rho"] > 0)
    if not solid:  # Mie-Grueneisen tin may carry tension (the release from its free ends)
        assert np.all(p["p"] >= 0)


@pytest.mark.parametrize("case,meth,res", list(TABLE))
def test_accuracy_against_convergence_table(case, meth, res, tmp_path):
    """L1(rho) within 15 % of the tabulated value, and below the coarser level's."""
    measured, coarser = TABLE[(case, meth, res)]
    m = run_case(case, meth, res, cwd=tmp_path)
    _physical(m)
    t_end = RIEMANN[case].t_end if case in RIEMANN else 0.6
    assert m.t_final >= t_end
    assert m.l1["rho"] <= min(1.15 * measured, coarser), m.l1


@pytest.mark.parametrize("case", ["sod", "collision"])
def test_second_order_beats_lammps_sph(case, tmp_path):
    """Requirement: CSPH more accurate than LAMMPS SPH on the same particles: o2 HLLC/van Leer
    measures 0.0122 vs 0.0165 (Sod) and 0.80 vs 1.54 (collision) at 100/unit."""
    m = run_case(case, "csph-o2-hllc-vanleer", 100, cwd=tmp_path)
    assert m.l1["rho"] < LAMMPS_SPH[(case, 100)], m.l1


def test_123_beats_lammps_sph(tmp_path):
    """123 near-vacuum problem on the staggered strip: CSPH o2 HLLC/van Leer L1(rho) 0.024 vs
    LAMMPS SPH 0.0263 at 100/unit (0.0107 vs 0.0092 at 400).  On the aligned strip both read the
    column floor 0.25 in the centre and CSPH stalled at 0.035 (LAMMPS SPH 0.012 at 400)."""
    m = run_case("123", "csph-o2-hllc-vanleer", 100, cwd=tmp_path)
    assert m.l1["rho"] < LAMMPS_SPH[("123", 100)], m.l1


def test_left_blast_where_lammps_sph_fails(tmp_path):
    """Stability: Toro's left blast (pressure ratio 1e5) runs to t = 0.012 with physical states
    (LAMMPS SPH stops at every resolution with 'Non-numeric atom coords')."""
    m = run_case("blast_left", "csph-o1-hllc", 100, cwd=tmp_path)
    assert m.t_final >= 0.012
    _physical(m)


def test_noh_plateaus(tmp_path):
    """Post-shock plateaus: planar 4 (measured 4.01 at 100/unit, o1 HLLC) within 3 %."""
    m = run_case("noh_planar", "csph-o1-hllc", 100, cwd=tmp_path)
    assert abs(m.extra["plateau"] / 4.0 - 1.0) < 0.03, m.extra


def _has_density_riemann():
    """Plugins in which `density continuity` uses the pair-mean
    velocity, `density riemann` the Riemann u* (biased under shocks)."""
    from csph_vd3.runner import run_lammps
    import tempfile
    text = ("units lj\natom_style atomic\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
            "fix hub all csph density riemann\n")
    return run_lammps(text, cwd=tempfile.mkdtemp(prefix="csph-probe-")).ok


def test_noh_planar_plateau_continuity(tmp_path):
    """Continuity density (default; one-type pairs integrate the rate of the kernel sum): Noh
    planar plateau 4 within 3 %.  Measured (o1 hllc, cfl 0.3): 3.930 / 3.962 / 3.956 / 3.956 at
    50 / 100 / 200 / 400 per unit; the 1 % left is the time step (cfl 0.15: 3.991, 0.05:
    4.002).  The former neighbour-volume form rho_i m_j/rho_j gave 3.50 at every resolution."""
    if not _has_density_riemann():
        pytest.skip("plugin predates `density riemann`: its continuity rate still uses u* "
                    "(plateau 2.8, see test_noh_planar_plateau_riemann)")
    m = run_case("noh_planar", "csph-o1-hllc-cont", 100, cwd=tmp_path)
    assert abs(m.extra["plateau"] / 4.0 - 1.0) < 0.03, m.extra


def test_noh_planar_plateau_of_the_default_follows_the_positions(tmp_path):
    """Continuity updates rho by the kernel sum's own change over the step (FixCSPH::
    kernel_sum_ratio). With the rate kicked by the trapezoidal rule instead, Noh's planar
    plateau was 1.4 % low at every resolution (3.934 / 3.942 / 3.943 / 3.943 at 100 / 200 / 400
    / 800 per unit, L1(rho) order 0.36), an error of order cfl^2 (cfl 0.1: 3.978 at 100 per
    unit). Then 3.9836 at cfl 0.3 and 3.9833 at cfl 0.1 at 100 per unit, with the positions at
    3.9910: the W_C2 kernel sum of the 4-fold compressed lattice (-0.19 %). With ndensity
    compressed (the default, W_n where compressed), measured: rho 3.9887 / 3.9878 at cfl 0.3 /
    0.1 against the positions' 3.9851 / 3.9833 (within 0.1 %)."""
    from csph_vd3.cases import noh
    from csph_vd3.cases.measure import read_dump, run_input
    from csph_vd3.cases.methods import method as get_method
    meth = get_method("csph-default")
    plateau = {}
    for cfl in (0.3, 0.1):
        text, mats = noh.input_text("noh_planar", meth, 100)
        assert "fix hub all csph cfl 0.3 " in text
        text = text.replace("fix hub all csph cfl 0.3 ", f"fix hub all csph cfl {cfl} ")
        res, folder, _ = run_input(text, cwd=tmp_path / f"cfl{cfl}")
        dump = read_dump(folder / "final.dump")
        st = meth.state(dump, mats)
        core = (np.abs(st["x"]) > 0.05) & (np.abs(st["x"]) < 0.15)
        plateau[cfl] = float(st["rho"][core].mean())
        # the density of the positions: 4 rows dx = 0.01 apart across, so a row's particles
        # at mean spacing s along x are a density of dx / s whatever rho says (the spacing, not
        # the count in the bands: a shift of a fraction of a spacing changes the count by one
        # per row and band, 2.5 %)
        x, y = np.asarray(st["x"]), np.round(np.asarray(dump["y"]), 4)
        spacing = []
        for side in (1.0, -1.0):
            band = (side * x > 0.05) & (side * x < 0.15)
            for row in np.unique(y[band]):
                xr = np.sort(x[band & (y == row)])
                spacing.append((xr[-1] - xr[0]) / (len(xr) - 1))
        assert len(spacing) == 8, spacing
        positions = 0.01 / float(np.mean(spacing))
        print(f"\ncfl {cfl}: rho plateau {plateau[cfl]:.5f}, density of the positions {positions:.5f}")
        assert abs(positions / 4.0 - 1.0) < 0.006, positions
        # rho follows the positions (W_n's lattice error, ndensity compressed)
        assert abs(plateau[cfl] / positions - 1.0) < 0.002, (plateau[cfl], positions)
    assert abs(plateau[0.3] / 4.0 - 1.0) < 0.006, plateau
    assert abs(plateau[0.3] - plateau[0.1]) < 0.002, plateau


def test_noh_planar_converges_under_the_default(tmp_path):
    """L1(rho) of the default on Noh planar: 0.0672 / 0.0347 / 0.0193 / 0.0118 at 100 / 200 /
    400 / 800 per unit (orders 0.95, 0.85, 0.71; with the trapezoidal density kick 0.0771 /
    0.0524 / 0.0407 / 0.0348); here 100 and 200, order >= 0.8"""
    coarse = run_case("noh_planar", "csph-default", 100, cwd=tmp_path / "100")
    fine = run_case("noh_planar", "csph-default", 200, cwd=tmp_path / "200")
    assert fine.l1["rho"] < coarse.l1["rho"] / 2 ** 0.8, (coarse.l1, fine.l1)
    assert fine.l1["rho"] < 0.040, fine.l1


def test_noh_cylindrical_plateau_continuity_converges(tmp_path):
    """Noh cylindrical (exact 16) with continuity density, o1 hllc: the plateau (0.05 <= r <=
    0.15, inside the wall-heating core at coarse resolution) converges at first order,
    9.46 / 11.16 / 12.32 / 13.61 at 20 / 30 / 40 / 60 per unit (16 - plateau ~ 140/resolution;
    former continuity 9.95 at 30, 11.74 at 60; summation 11.32 / 13.80).  At 30/unit: above
    10.7 (the former form's 9.95 fails)."""
    m = run_case("noh_cyl", "csph-o1-hllc-cont", 30, cwd=tmp_path)
    assert 10.7 < m.extra["plateau"] < 16.0, m.extra


@pytest.mark.xfail(strict=True, reason=(
    "continuity rate with the Riemann u* (`density riemann`, formerly `continuity`): the "
    "pressure term of u* decompresses every shocked particle, Noh planar plateau 2.8 (exact 4; "
    "particle number density 3.4); summation gives 4.01"))
def test_noh_planar_plateau_riemann(tmp_path):
    meth = "csph-o1-hllc-riemann" if _has_density_riemann() else "csph-o1-hllc-cont"
    m = run_case("noh_planar", meth, 100, cwd=tmp_path)
    assert abs(m.extra["plateau"] / 4.0 - 1.0) < 0.05, m.extra


def test_sedov_shock_radius(tmp_path):
    """Sedov 2-D (energy in r < 0.1) at the package's default setting (o2 hllc van Leer,
    h adaptive within [1, 2] x 1.6 dx, number-density continuity, ndensity compressed): at
    30/unit the shock radius (half height of the binned density jump) is 2.23 % short and
    L1(rho) 0.271; with ndensity kernel (the default before) 0.85 % and 0.245: W_n's higher
    shell (peak 3.60 against 3.18, exact 6) puts the half height further in, and L1(rho) is
    6-12 % higher at 20-60 per unit (bench/csph_verification/results/README.md). Earlier
    rules: 1.8 % and 0.274; h adaptive without a lower bound and the volume-form density rate:
    0.61 % and 0.38. Bounds: measured + 15 %."""
    m = run_case("sedov", "csph-default", 30, cwd=tmp_path)
    _physical(m)
    assert m.l1["R"] < 0.026, m.extra
    assert m.l1["rho"] < 0.312, m.l1


@pytest.mark.xfail(strict=True, reason=(
    "Sedov 2-D with a fixed h does not converge: a particle cannot expand below the self term "
    "of its kernel sum (0.218 rho0 at h = 1.6 dx) and the hot ones are isolated there, holding "
    "their energy: o1 hllc 3.2 / 5.4 / 6.8 / 7.5 % short at 20 / 30 / 40 / 60 per unit "
    "(continuity 5.3 % at 30); use pair csph h adaptive"))
def test_sedov_shock_radius_fixed_h(tmp_path):
    m = run_case("sedov", "csph-o1-hllc", 30, cwd=tmp_path)
    assert m.l1["R"] < 0.03, m.extra


class _NoWalls(CSPHDefault):
    """csph-default with the case's mirror walls left out (a broken octant: free faces)."""

    def physics(self, dx, support, dim, walls=()):
        return super().physics(dx, support, dim)


def test_sedov_3d_octant_mirror_walls(tmp_path):
    """Sedov 3-D in the octant [0, 1]^3 with pair csph wall xlo/ylo/zlo (E/8 deposited), default
    setting, 12/unit (1728 particles, ~5 s): the front is 2.4 % ahead of the exact radius (the
    periodic cube at 12/unit: 5.0 % ahead; 1.1 % short before the walls had images across their
    edges and corner); with the walls left out the hot gas leaves through the faces and the
    front is 26 % short. Bound 6 %."""
    m = run_case("sedov_3d_octant", "csph-default", 12, cwd=tmp_path)
    _physical(m)
    assert m.l1["R"] < 0.06, m.extra
    broken = run_case("sedov_3d_octant", _NoWalls(), 12, cwd=tmp_path / "nowalls")
    assert broken.l1["R"] > 0.06, broken.extra


@pytest.mark.long
def test_sedov_3d_cube_shock_radius(tmp_path):
    """Sedov 3-D (the bench case sedov_3d: periodic cube [-1, 1]^3, E = 1 in r < 1/6), default
    setting, 12/unit (13 824 particles, ~15 s of one core): the front 8.0 % ahead of the exact
    R = 0.70 (the smeared shell's half height; 3.9 / 1.0 % at 16 / 20), L1(rho) 0.454.  Bounds:
    measured + 15 % (a deposit of E/8 would put the front 34 % short)."""
    m = run_case("sedov_3d", "csph-default", 12, cwd=tmp_path)
    _physical(m)
    assert m.particles == 13824
    assert m.l1["R"] < 0.093, m.extra
    assert m.l1["rho"] < 0.52, m.l1


@pytest.mark.parametrize("case", ["sedov", "sedov_53"])
def test_sedov_runs_physical(case, tmp_path):
    """The blast runs to its end (R = 0.70) with physical states, and the shock is outside 85 %
    of the exact radius (measured 6.4 % / 4.8 % short at 20/unit, o1 acoustic)."""
    m = run_case(case, "csph-o1-acoustic", 20, cwd=tmp_path)
    _physical(m)
    assert m.l1["R"] < 0.15, m.extra


def test_tin_at_rest_stays_at_rest(tmp_path):
    """Mie-Grueneisen tin, uniformly compressed 1 % (p ~ 0.3 GPa) on a periodic lattice,
    10^4 steps: spurious speed <= 1e-6 c0 (measured 5e-15 c0: round-off)."""
    m = run_case("tin_rest", "csph-o1-acoustic-cont", 20, cwd=tmp_path)
    assert m.steps == 10000
    assert m.extra["max_speed_over_c0"] <= 1e-6, m.extra
    assert m.extra["max_rel_rho_change"] <= 1e-9, m.extra


@pytest.mark.parametrize("meth", ["csph-o1-acoustic-cont", "csph-o2-acoustic-minmod-cont",
                                  "csph-o2-hllc-vanleer-cont"])
def test_tin_onto_rigid_wall_930(meth, tmp_path):
    """Tin at 930 m/s onto a rigid wall (mirror-symmetric impact), 100 particles/mm, continuity
    density (summation halves rho at the free ends and leaves the Mie-Grueneisen domain):
    runs to the end; shocked pressure and density against the Hugoniot (27.09 GPa, 9501
    kg/m^3).  Measured at 100/mm with the kernel-sum-rate continuity: P 27.02 (o1) / 27.03 (o2)
    GPa, 0.3 % / 0.2 % low; rho 9468 / 9489, 0.4 % / 0.1 % low (the former neighbour-volume
    form: 26.96 / 26.83 GPa; the u* continuity 5 % / 1.7 % low); o2 hllc van Leer 27.03 GPa,
    9491 kg/m^3, L1(rho) 0.0042.  Tolerances 3 % and 1.5 %."""
    m = run_case("tin_wall", meth, 100, cwd=tmp_path)
    _physical(m, solid=True)
    assert abs(m.extra["P_plateau"] / m.extra["P_exact"] - 1.0) < 0.03, m.extra
    assert abs(m.extra["rho_plateau"] / m.extra["rho_exact"] - 1.0) < 0.015, m.extra
    assert m.l1["rho"] < 0.012, m.l1  # normalised by rho0; measured 0.0078 (o1), 0.0054 (o2)


def test_tin_onto_lammps_wall_reflect_930(tmp_path):
    """The same impact on a real wall: LAMMPS's fix wall/reflect at x = 0 (particles that cross
    it have their normal velocity reversed; no wall particles).  Runs to the end; measured at
    100/mm: P = 26.10 GPa (3.7 % low; mirror 26.96), rho 9361 (1.5 % low): the reflected
    particles next to the wall see a free-surface-like neighbourhood.  Tolerances 8 % / 3 %."""
    m = run_case("tin_wall_reflect", "csph-o1-acoustic-cont", 100, cwd=tmp_path)
    _physical(m, solid=True)
    assert abs(m.extra["P_plateau"] / m.extra["P_exact"] - 1.0) < 0.08, m.extra
    assert abs(m.extra["rho_plateau"] / m.extra["rho_exact"] - 1.0) < 0.03, m.extra
    assert m.profile["x"].max() <= 0.0  # nothing leaked through the wall


# tin-air at 100/mm, measured (21 Dec 2026: the pairs of two materials in the continuity
# closure's sums at the contact velocity, doc/csph_method.rst "Material interface"):
# L1 (rho over the tin / rho0, p / 27.09 GPa), interface velocity against the exact u* =
# 1883.6 m/s, air shock position against the exact 186.7 um (dx = 10 um), mixed particles
TIN_AIR = {  # method: (L1 rho, L1 p, |u_if/u* - 1|, air shock - exact (um), mixed)
    "csph-o1-acoustic-cont": (0.01741, 0.03137, 0.0050, -7.3, 0),
    "csph-o2-acoustic-minmod-cont": (0.00802, 0.01391, 0.0005, -12.0, 12),
    "csph-o2-hllc-vanleer-cont": (0.00732, 0.01291, 0.0002, -7.0, 0),
    "csph-o2-impedance-minmod-cont": (0.00803, 0.01410, 0.0003, -6.2, 0),
}
# the densest air particle against the exact 6.49 kg/m^3: 1.15 with hllc and impedance, 1.24
# (order 1) and 1.27 (order 2) with acoustic, whose impedance rho c of the air is 1/6.6 of the
# air shock's (Mach 5.5): the contact pushes the air with too low a pressure, the air lags the
# contact and is compressed beyond its Hugoniot until its own pressure catches up (1.19 and
# 1.05 while the air's density did not see the tin at all)
AIR_RHO_MAX = {"csph-o1-acoustic-cont": 1.3, "csph-o2-acoustic-minmod-cont": 1.3}
# solvers: acoustic, impedance and hllc take any EOS; exact needs ideal or stiffened gas for
# every type and refuses Mie-Grueneisen tin


@pytest.mark.parametrize("meth", list(TIN_AIR))
def test_tin_air_interface(meth, tmp_path):
    """A 27 GPa shock in tin crosses a tin-air interface (density ratio 6075) and the run
    reaches the end at order 1 and 2 (order 2 stopped with a negative air energy while its
    slopes ran across the interface).  Against the exact solution (exact/tin_air.py): the
    interface moves at u* = 1883.6 m/s (bound 1 %), its position within half a spacing, the
    air shock within 1.2 spacings, the air between them compressed but not beyond 1.2x the
    exact 6.49 kg/m^3 (1.3x with acoustic, AIR_RHO_MAX), tin and air do not interpenetrate beyond a few particles (bound 24 of
    1200), and the tin's L1(rho), L1(p) are within 15 % of the measured values (TIN_AIR;
    order 2 halves both against order 1)."""
    l1_rho, l1_p, _, _, _ = TIN_AIR[meth]
    m = run_case("tin_air", meth, 100, cwd=tmp_path)
    e = m.extra
    assert e["tau"] >= 0.999 * 0.15e-3 / 1860.0, e  # ran to the end
    assert np.all(np.isfinite(m.profile["rho"])) and np.all(m.profile["rho"] > 0)
    assert m.l1["u_fs"] < 0.01, e
    assert abs(e["interface_x"] - e["interface_x_exact"]) < 5e-6, e
    assert abs(e["air_shock_x"] - e["air_shock_x_exact"]) < 12e-6, e
    assert 0.3 * 1.2 < e["air_rho_min"], e
    assert e["air_rho_max"] < AIR_RHO_MAX.get(meth, 1.2) * e["air_rho_exact"], e
    assert e["air_p_max"] > 1e5, e
    assert e["mixed_particles"] <= 24, e
    assert m.l1["rho"] <= 1.15 * l1_rho and m.l1["p"] <= 1.15 * l1_p, m.l1


def test_tin_air_interface_default(tmp_path):
    """tin-air at the package default (csph-default, 100 per mm): the interface stays sharp
    (no tin particle ahead of the first air particle, no air behind the last tin one) and the
    air between the contact and its shock is near its exact state: L1 of the air density
    0.0649 of the exact 6.49 kg/m^3 with ndensity compressed (0.130 / 0.052 / 0.034 at 50 /
    200 / 400 per mm, bench/csph_verification/results/README.md; the tin's L1(rho) 22 % and
    L1(p) 31 % lower than with ndensity kernel at 400, the air's twice as high); with ndensity
    kernel (the default before) 0.041 (0.122 / 0.030 / 0.017 at 50 / 200 / 400); 0.095 and 8
    interpenetrated particles while the pairs of two materials added nothing to the density
    closure. Bound: measured + 15 %."""
    m = run_case("tin_air", "csph-default", 100, cwd=tmp_path)
    e = m.extra
    print(f"\nmixed {e['mixed_particles']}, L1 rho_air {m.l1['rho_air']:.4f}, u_if "
          f"{e['interface_velocity']:.1f} m/s (exact {e['u_star_exact']:.1f})")
    assert e["mixed_particles"] == 0, e
    assert m.l1["rho_air"] < 0.075, m.l1
    assert m.l1["u_fs"] < 0.005, e


def test_tin_wall_summation_names_the_kernel_deficit(tmp_path):
    """Density summation cannot represent a free surface of a solid: the kernel sum of the
    tin strip's end particle is 5360 instead of 7290 kg/m^3 at step 0 (25 GPa of tension), the
    particle is torn off and leaves the Mie-Grueneisen domain at step 3 (50/mm).  Fix csph
    warns at setup, naming the count, the worst atom and the remedy, and the stop names it."""
    with pytest.raises(RunError, match=r"non-physical state: atom \d+ at step \d+: .*kernel-deficient"):
        run_case("tin_wall", "csph-o1-acoustic", 50, cwd=tmp_path)
    log = (tmp_path / "log.lammps").read_text()
    warn = [ln for ln in log.splitlines() if "WARNING: Fix csph density summation" in ln]
    assert len(warn) == 1, warn
    # both free ends, 4 rows, 2 particles deep at 50/mm
    assert "kernel sum of 16 atoms" in warn[0] and "density continuity" in warn[0], warn[0]


def test_summation_does_not_warn_for_gas_or_periodic_solid(tmp_path):
    """The setup check concerns materials with a reference density: an ideal-gas free end
    (vacuum expansion) and periodic tin (kernel sum within 0.6 % of the set density) run with
    summation without the warning."""
    from csph_vd3.cases import stiff
    for case, meth in (("vacuum", "csph-o1-acoustic"), ("tin_rest", "csph-o1-acoustic")):
        text, _, _ = stiff.input_text(case, stiff.get_method(meth), 20)
        text = text.replace("run 10000", "run 10")
        res, _, _ = stiff.run_input(text, cwd=tmp_path)
        assert "density summation" not in res.stdout, case


def test_dense_gas_into_vacuum(tmp_path):
    """Ideal gas expanding into vacuum from a free end runs to t = 0.15 with physical states,
    with an error in the fan within 15 % of the table (VACUUM_L1)."""
    m = run_case("vacuum", "csph-o1-acoustic", 100, cwd=tmp_path)
    assert m.t_final >= 0.15
    _physical(m)
    assert m.l1["rho"] <= 1.15 * VACUUM_L1, m.l1


def test_nonphysical_state_stops_with_named_error(tmp_path):
    """A step far beyond the CFL limit makes the state non-physical: LAMMPS stops with an
    error naming the atom, the step and the quantity, never writes NaNs."""
    from csph_vd3.cases import methods, riemann_problems
    meth = methods.CSPH()
    text, _ = riemann_problems.input_text(RIEMANN["sod"], meth, 50)
    text = text.replace(f"fix hub all csph cfl {meth.cfl!r}", "fix hub all csph adaptive no")
    lines = []
    for ln in text.splitlines():
        if ln.startswith("timestep "):
            ln = f"timestep {100 * float(ln.split()[1])!r}"
        lines.append(ln)
    with pytest.raises(RunError, match=r"CSPH non-physical state: atom \d+ at step \d+: \w"):
        riemann_problems.run_input("\n".join(lines) + "\n", cwd=tmp_path)
    assert not (tmp_path / "final.dump").exists()
