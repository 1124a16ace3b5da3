"""Which LAMMPS wall fixes behave with CSPH particles: a gas at rest (p = 1, c = 1.18) in a
closed 2-D channel, walls in x, to t = 1 (about one sound crossing).

Measured (h adaptive 1.6, hllc order 1, dx = 0.02): fix wall/reflect is stable, the total
energy is exact (reflection keeps |v|), mass stays inside, and the gas next to the wall acts as
a free surface that bounces off the wall (|vx| <= ~0.35 ~ 0.3 c). The force walls
(wall/harmonic, wall/lj93, wall/region) add energy that is not in the CSPH total (E grows
0.30 -> 0.54 by t = 1), drive |vx| > c, and a stiff wall/harmonic or wall/lj93 ends in a
non-physical state: they are not suitable for CSPH fluids."""
import numpy as np
import pytest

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
    """Documented limitation: a force wall does work that neither CSPH's energy total nor the
    wall's own energy (the fix's scalar) holds, and drives the gas beyond its sound speed.
    Measured: the run reaches t = 1; E + E_wall grows 0.30 -> 0.52, |vx| up to 3.4 = 2.8 c."""
    res = run(WALL_GAS.format(wall="fix w all wall/harmonic xlo EDGE 100.0 0.0 0.01 "
                                   "xhi EDGE 100.0 0.0 0.01").replace("c_tot[1] c_tot[7]",
                                                                      "c_tot[1] c_tot[7] f_w"))
    assert res.ok, res.stdout[-2000:]
    rows = res.thermo[-1]
    assert "Fix halt condition" in res.stdout and rows[-1]["Time"] > 0.9    # reached t = 1
    e = [r["c_tot[7]"] + r["f_w"] for r in rows]
    assert e[-1] > 1.2 * e[0], e
    vmax = max(max(abs(r["c_vmin"]), abs(r["c_vmax"])) for r in rows)
    assert vmax > 1.18, vmax    # supersonic: not a wall a fluid at rest bounces off


def test_csph_mirror_wall_gas_at_rest(run):
    """pair_style csph wall: a resting gas next to rigid mirror walls stays at rest to round-off
    (wall/reflect alone lets the wall layer bounce at ~0.3 c)."""
    text = WALL_GAS.format(wall="fix w all wall/reflect xlo EDGE xhi EDGE").replace(
        "pair_style csph solver hllc order 1 h adaptive 1.6",
        "pair_style csph solver hllc order 1 h adaptive 1.6 wall xlo 0.0 wall xhi 1.0")
    res = run(text)
    assert res.ok, res.stdout[-2000:]
    rows = res.thermo[-1]
    vmax = max(max(abs(r["c_vmin"]), abs(r["c_vmax"])) for r in rows)
    assert vmax < 1e-12, vmax
    e = np.array([r["c_tot[7]"] for r in rows])
    assert np.max(np.abs(e - e[0])) < 1e-13 * e[0]


def test_csph_mirror_wall_reflected_shock(run, tmp_path):
    """Gas (1, -1, 1) hitting a rigid wall at x = 0: the reflected shock leaves u = 0, runs at
    the exact speed S = rho0 |u0|/(rho* - rho0) = 0.928, and the wall region is at the two-shock
    pressure p* = 2.93 within 8 %; total energy exact (the wall does no work). Measured at
    dx = 0.01 and 0.005 alike: p = 2.75 (-6 %), shock at 0.185: the SPH gradient sum on the
    anisotropically compressed lattice (x spacing / 2, y unchanged) is ~6 % short of 1, so the
    momentum flux P * sum is right while P itself is low."""
    from csph_vd3.exact.riemann import State, star_state
    p_star, u_star = star_state(State(1.0, 1.0, 1.0), State(1.0, -1.0, 1.0), 1.4)[:2]
    text = WALL_GAS.format(wall="fix w all wall/reflect xlo EDGE").replace(
        "pair_style csph solver hllc order 1 h adaptive 1.6",
        "pair_style csph solver exact order 2 limiter minmod h adaptive 1.6 wall xlo 0.0").replace(
        "boundary f p p", "boundary fs p p").replace(
        "fix eos all csph/eos 1 ideal/gas 1.4", "fix eos all csph/eos 1 ideal/gas 1.4\nvelocity all set -1.0 0 0 units box").replace(
        "v_t >= 1.0", "v_t >= 0.2").replace("variable dx equal 0.02", "variable dx equal 0.01").replace(
        "run 100000", "run 100000\nrun 0 post no\nwrite_dump all custom wall.txt x vx d_csph_p modify sort id")
    res = run(text, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    e = np.array([r["c_tot[7]"] for r in res.thermo[0]])
    assert np.max(np.abs(e - e[0])) < 1e-12 * e[0]
    d = np.loadtxt(tmp_path / "wall.txt", skiprows=9)
    near = (d[:, 0] > 0.02) & (d[:, 0] < 0.15)     # behind the reflected shock
    assert abs(np.mean(d[near, 1])) < 0.01
    assert np.mean(d[near, 2]) == pytest.approx(p_star, rel=0.08)
    moving = d[d[:, 1] < -0.5, 0]                   # upstream gas, u = -1
    shock = moving.min()
    t = res.thermo[-1][-1]["Time"]
    assert shock == pytest.approx(0.928 * t, abs=0.02)


def test_csph_mirror_wall_survives_restart(run, tmp_path):
    """The walls (and h adaptive) are in the restart file: no pair_style after read_restart."""
    text = WALL_GAS.format(wall="fix w all wall/reflect xlo EDGE xhi EDGE").replace(
        "pair_style csph solver hllc order 1 h adaptive 1.6",
        "pair_style csph solver hllc order 1 h adaptive 1.6 wall xlo 0.0 wall xhi 1.0").replace(
        "v_t >= 1.0", "v_t >= 0.1") + "write_restart w.restart\n"
    res = run(text, cwd=tmp_path)
    assert res.ok, res.stdout[-2000:]
    again = """
units lj
dimension 2
read_restart w.restart
fix hub all csph
fix eos all csph/eos 1 ideal/gas 1.4
neighbor 0.006 bin
neigh_modify every 1 delay 0 check yes
fix w all wall/reflect xlo EDGE xhi EDGE
compute v all property/atom vx
compute vmax all reduce max c_v
compute vmin all reduce min c_v
thermo_style custom step time c_vmin c_vmax
thermo_modify format float %.15g
thermo 20
run 100
"""
    res = run(again, cwd=tmp_path, log="log.again")
    assert res.ok, res.stdout[-2000:]
    vmax = max(max(abs(r["c_vmin"]), abs(r["c_vmax"])) for r in res.thermo[-1])
    assert vmax < 1e-12, vmax
    # control: the same restart with the pair style given anew without walls (wall/reflect
    # alone) sets the wall layers in motion, so the rest above is the walls' doing
    control = again.replace("neighbor 0.006 bin", "pair_style csph solver hllc order 1 h adaptive 1.6\n"
                            "pair_coeff * * 0.05\nneighbor 0.006 bin")
    res = run(control, cwd=tmp_path, log="log.control")
    assert res.ok, res.stdout[-2000:]
    vmax = max(max(abs(r["c_vmin"]), abs(r["c_vmax"])) for r in res.thermo[-1])
    assert vmax > 1e-3, vmax


TIN_CHANNEL = """
units si
dimension 2
atom_style atomic
boundary f p p
variable dx equal 1.0e-5
lattice sq $(v_dx) origin 0.5 0.5 0.0
region box block 0 $(40*v_dx) 0 $(4*v_dx) -5e-6 5e-6 units box
create_box 1 box
create_atoms 1 box
mass 1 $(7290*v_dx^2)
fix hub all csph density {density}
fix eos all csph/eos 1 mie/gruneisen 7290.0 2610.0 1.49 2.3
set type 1 d_csph_rho 7290.0
set type 1 d_csph_e 1.0
pair_style csph solver acoustic order 1 wall xlo 0.0 wall xhi $(40*v_dx)
pair_coeff * * $(1.6*v_dx)
neighbor $(0.8*v_dx) bin
neigh_modify every 1 delay 0 check yes
fix w all wall/reflect xlo EDGE xhi EDGE
compute r all property/atom d_csph_rho vx
compute rmin all reduce min c_r[1]
compute rmax all reduce max c_r[1]
compute vmax all reduce max c_r[2]
compute vmin all reduce min c_r[2]
thermo_style custom step c_rmin c_rmax c_vmin c_vmax
thermo_modify format float %.17g
thermo 100
run 1000
"""


@pytest.mark.parametrize("density", ["summation", "continuity"])
def test_csph_mirror_wall_tin_at_rest(run, density):
    """Mie-Grueneisen tin at rest between two mirror walls (pair csph wall), no free surface:
    the density is uniform to round-off and the tin stays at rest for 1000 steps with either
    density.  With summation the wall images belong to the kernel sum; before they did, the
    wall rows summed to 5360 instead of 7320 kg/m^3 (a 25 GPa tension) and were torn off."""
    res = run(TIN_CHANNEL.format(density=density))
    assert res.ok, res.stdout[-2000:]
    assert "WARNING: Fix csph density summation" not in res.stdout
    rows = res.thermo[-1]
    for r in rows:
        assert r["c_rmax"] - r["c_rmin"] < 1e-10 * r["c_rmax"], r
        assert max(abs(r["c_vmin"]), abs(r["c_vmax"])) < 1e-9 * 2610.0, r


def test_csph_mirror_wall_summation_newton_and_ranks(run):
    """Hot tin (left half, e = 1e5 J/kg, +1.7 GPa) against cold tin in a closed channel
    between mirror walls, summation density (the wall images in the kernel sum), compressed
    1 % through the mass so all pressures stay positive: newton on, newton off and 2 ranks
    give the same thermo to round-off, and the hot side expands into the cold one."""
    text = TIN_CHANNEL.format(density="summation").replace(
        "mass 1 $(7290*v_dx^2)", "mass 1 $(1.01*7290*v_dx^2)").replace(
        "set type 1 d_csph_e 1.0", "set type 1 d_csph_e 1.0\n"
        "region hot block EDGE $(20*v_dx) EDGE EDGE EDGE EDGE units box\n"
        "set region hot d_csph_e 1.0e5").replace("run 1000", "run 200")
    out = []
    for nprocs, newton in ((1, "on"), (1, "off"), (2, "on")):
        res = run(f"newton {newton}\n" + text, nprocs=nprocs)
        assert res.ok, res.stdout[-2000:]
        out.append(np.array([[r[k] for k in ("c_rmin", "c_rmax", "c_vmin", "c_vmax")]
                             for r in res.thermo[-1]]))
    for other in out[1:]:
        assert np.allclose(other, out[0], rtol=1e-9, atol=1e-9 * 2610.0)
    assert out[0][-1][3] > 10.0  # the hot side moves into the cold one


BEYOND_WALL = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
variable dx equal 4e-5
region box block -0.0004 0.0004 0 0.002 -1e-5 1e-5 units box
create_box 1 box
create_atoms 1 single $(-0.2*v_dx) 0.0002 0 units box
mass * $(8930*v_dx^2)
fix hub all csph
fix eos all csph/eos 1 file csph.eos Cu
fix str all csph/strength 1 file csph.strength Cu_vm
set group all d_csph_rho 8930
set group all d_csph_e 0
velocity all set -100 0 0 units box
pair_style csph wall xlo 0.0
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
variable x1 equal x[1]
variable v1 equal vx[1]
variable p1 equal d_csph_p[1]
variable r1 equal d_csph_rho[1]
thermo 5
thermo_style custom step time v_x1 v_v1 v_p1 v_r1
thermo_modify format float %.10g
run 200
"""


def test_csph_mirror_wall_particle_beyond_plane(run):
    """A copper particle driven across a mirror wall (0.2 dx beyond it, moving out at 100
    m/s), no fix wall/reflect: the wall stops it and pushes it back towards the fluid side,
    and it takes no tension from its own image. Before the wall pass treated a particle
    beyond the plane apart, the receding image held it there with a tension of 3.2 GPa
    (its density following the image) and it stayed 0.2 dx beyond the wall at rest."""
    res = run(BEYOND_WALL)
    assert res.ok, res.stdout[-2000:]
    rows = res.thermo[-1]
    assert min(r["v_p1"] for r in rows) >= 0.0          # no tension from the image
    assert all(abs(r["v_r1"] - 8930.0) < 1e-6 for r in rows)    # density left to neighbours
    assert rows[-1]["v_v1"] > 1.0                       # on its way back to the fluid side
    assert min(r["v_x1"] for r in rows) > -0.5 * 4e-5    # stopped within 0.3 dx more


def _reflection(run, tmp_path, nprocs, newton, adaptive, correction="none"):
    """Gas (1, -1, 1) onto a mirror wall at x = 0 with a free end at x = 1, to t = 1 (the shock
    reflected from the wall, the free end expanding into vacuum); the final state ordered by the
    initial positions (create_atoms numbers atoms differently on different rank counts)."""
    folder = tmp_path / f"np{nprocs}_{newton}_{adaptive}_{correction}"
    folder.mkdir()
    text = WALL_GAS.format(wall="fix w all wall/reflect xlo EDGE" +
                           ("" if adaptive else "\ntimestep 0.002")).replace(
        "pair_style csph solver hllc order 1 h adaptive 1.6",
        f"pair_style csph correction {correction} wall xlo 0.0").replace(
        "boundary f p p", "boundary fs p p").replace(
        "fix hub all csph", "fix hub all csph" + ("" if adaptive else " adaptive no")).replace(
        "fix eos all csph/eos 1 ideal/gas 1.4", "fix eos all csph/eos 1 ideal/gas 1.4\n"
        "velocity all set -1.0 0 0 units box\n"
        "write_dump all custom start.txt id x y modify sort id format float %.17g").replace(
        "variable dx equal 0.02", "variable dx equal 0.01").replace(
        "run 100000", "run 100000\nrun 0 post no\nwrite_dump all custom end.txt id x vx d_csph_p "
        "d_csph_rho modify sort id format float %.17g")
    res = run(f"newton {newton}\n" + text, nprocs=nprocs, cwd=folder)
    assert res.ok, res.stdout[-2000:]
    s = np.loadtxt(folder / "start.txt", skiprows=9)
    e = np.loadtxt(folder / "end.txt", skiprows=9)
    return e[np.lexsort((np.round(s[:, 2], 9), np.round(s[:, 1], 9)))]


def test_csph_mirror_wall_rank_dependence_is_round_off(run, tmp_path):
    """A shocked flow with a wall on 1 and 4 ranks differs by ~1e-3 after the reflection: is that
    a defect of the walls or of the decomposition, or round-off growth?  Measured (default pair
    style, dx = 0.01, t = 1): the particles expanding into vacuum at the free end amplify
    round-off to O(10 %) by t = 0.6 (they start from 1e-5 at t = 0.4), and do so just as much
    between newton on and off on ONE rank. With a fixed step the shocked gas at the wall (x < 0.5)
    then agrees to 3e-14 on every rank count and newton setting. With the adaptive step the
    global dt follows the relative speeds of those free-end particles, so the wall region is
    integrated with another step sequence and differs by its time-discretisation error (P:
    2.4e-3 newton off, 8.7e-4 on 4 ranks, 3.9e-4 on 2): round-off growth, not a defect.
    Measured with correction none; the kernel correction (the default) amplifies round-off in
    the shocked gas at rest next to the wall further (the lattice mode of a lattice at rest under
    pressure, doc/pair_csph.rst): with a fixed step 4 ranks differ from 1 by 1.1e-6 there (bound
    1e-4), still far below the time-discretisation error."""
    for adaptive in (False, True):
        ref = _reflection(run, tmp_path, 1, "on", adaptive)
        wall = ref[:, 1] < 0.5
        front = ref[:, 1] > 0.8 * ref[:, 1].max()
        diff = {}
        for nprocs, newton in ((1, "off"), (4, "on")):
            other = _reflection(run, tmp_path, nprocs, newton, adaptive)
            d = np.abs(other[:, 1:] - ref[:, 1:]) / np.abs(ref[:, 1:]).max(axis=0)
            diff[(nprocs, newton)] = (d[wall].max(), d[front].max())
        print(f"adaptive {adaptive}: (wall, free end) relative differences {diff}")
        # the free end amplifies round-off, on one rank (newton off) as on four
        for _, free in diff.values():
            assert free > 1e-6
        if not adaptive:
            for near_wall, _ in diff.values():
                assert near_wall < 1e-12
        else:
            ranks, newton_off = diff[(4, "on")][0], diff[(1, "off")][0]
            assert ranks < 10.0 * newton_off + 1e-12, diff
    ref = _reflection(run, tmp_path, 1, "on", False, "kernel")
    other = _reflection(run, tmp_path, 4, "on", False, "kernel")
    wall = ref[:, 1] < 0.5
    d = np.abs(other[:, 1:] - ref[:, 1:]) / np.abs(ref[:, 1:]).max(axis=0)
    print("correction kernel, fixed step: wall region 4 vs 1 ranks", d[wall].max())
    assert d[wall].max() < 1e-4





MIRROR_AXES = """
units lj
dimension {dim}
atom_style atomic
boundary {boundary}
variable dx equal 0.025
lattice {lattice} $(1.0/v_dx^{dim}) origin 0.5 0.5 {oz}
region box block {box} units box
create_box 1 box
create_atoms 1 box
mass 1 $(v_dx^{dim})
fix hub all csph
set type 1 d_csph_rho 1.0
set type 1 d_csph_e 2.5
fix eos all csph/eos 1 ideal/gas 1.4
variable u atom 2.0*({a}>0.5)-1.0
velocity all set {vel} units box
pair_style csph wall {a}lo 0.0 wall {a}hi 1.0
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
fix w all wall/reflect {a}lo EDGE {a}hi EDGE
write_dump all custom start.txt id x y z modify sort id format float %.17g
thermo_style custom step time dt
thermo_modify format float %.17g
run 40
write_dump all custom end.txt id x y z vx vy vz d_csph_rho d_csph_e d_csph_p modify sort id format float %.17g
"""


def _mirror_run(run, path, dim, axis):
    """gas (rho, e) = (1, 2.5) in [0, 1] along axis, its halves moving apart at u = -1 below 0.5
    and +1 above, onto the walls {axis}lo 0 and {axis}hi 1 (two reflected shocks); the other
    axes periodic, a few spacings wide (2-D: a slab around z = 0)"""
    width = "$(6*v_dx)" if dim == 2 else "$(3*v_dx)"
    box = ["0 1.0" if k == axis else f"0 {width}" for k in "xyz"]
    vel = ["v_u" if k == axis else "0" for k in "xyz"]
    if dim == 2:
        box[2], vel[2] = "-0.5 0.5", "NULL"
    boundary = " ".join("f" if k == axis else "p" for k in "xyz")
    text = MIRROR_AXES.format(dim=dim, boundary=boundary, lattice="sq" if dim == 2 else "sc",
                              box=" ".join(box), vel=" ".join(vel), a=axis,
                              oz="0.0" if dim == 2 else "0.5")
    res = run(text, cwd=path)
    assert res.ok, res.stdout[-2000:]
    return res, np.loadtxt(path / "start.txt", skiprows=9), np.loadtxt(path / "end.txt", skiprows=9)



@pytest.mark.parametrize("dim, axis", [(2, "y"), (3, "z")])
def test_csph_mirror_walls_on_every_axis(run, tmp_path, dim, axis):
    """wall ylo/yhi (2-D) and zlo/zhi (3-D) reflect a gas exactly as wall xlo/xhi does the same gas
    turned onto x: the two runs, matched atom by atom through their initial positions with the
    axes swapped, have the same positions, velocities, density, energy and pressure to round-off
    (the pair sums run in another order), and the same time steps; and the walls did reflect
    (the gas at the walls is at rest at a pressure well above the initial 1)"""
    ref, s0, e0 = _mirror_run(run, tmp_path / "x", dim, "x")
    rot, s1, e1 = _mirror_run(run, tmp_path / axis, dim, axis)
    k = "xyz".index(axis)
    swap = [0, 1, 2]
    swap[0], swap[k] = k, 0                     # column of rot that holds ref's column c
    key = lambda pos: [tuple(np.round(p / 0.0125).astype(int)) for p in pos]
    rows = {p: i for i, p in enumerate(key(s1[:, 1:4][:, swap]))}
    order = [rows[p] for p in key(s0[:, 1:4])]
    assert len(set(order)) == len(order) == len(e0)
    e1 = e1[order]
    assert np.array_equal(e1[:, 0], s1[order, 0])     # (rows of end and start: the same atoms)
    assert [r["Dt"] for r in rot.thermo[-1]] == pytest.approx([r["Dt"] for r in ref.thermo[-1]],
                                                               rel=1e-12)
    np.testing.assert_allclose(e1[:, 1:4][:, swap], e0[:, 1:4], rtol=0, atol=1e-12)
    np.testing.assert_allclose(e1[:, 4:7][:, swap], e0[:, 4:7], rtol=0, atol=1e-11)
    np.testing.assert_allclose(e1[:, 7:10], e0[:, 7:10], rtol=1e-11)
    x = e0[:, 1]
    at_walls = (x < 0.03) | (x > 0.97)
    assert np.abs(e0[at_walls, 4]).max() < 0.2 and e0[at_walls, 9].min() > 2.0
