"""pair_style csph walls that meet: the images across an edge (two walls on different axes) and
a corner (three), so that a corner is the mirror-symmetric continuation of the scene.

The scene: a gas (or copper, elastic) in the quadrant [0, L]^2 / octant [0, L]^3 with walls
at 0 on two / three axes, free far faces, a hot blob at the corner and a velocity field that
is mirror-symmetric (v_x odd in x and even in the others, ...) with shear; the reference: the
same scene mirrored into [-L, L]^2 / ^3 without walls. At order 1 (the walls' images are first
order) every particle of the corner scene has the state of its twin in the mirrored scene to
round-off, over 30 steps, with each density closure (continuity, riemann, summation).
Before the edge and corner images (each wall with its single images only) the particles at
the corner lacked their diagonal twins: after 30 steps (continuity) the quadrant's particles
were up to 1.9 dx from their twins and rho, e, p off by up to 1.8 of their largest values, the
octant's 4.5 dx and 1.1 (each closure fails, all 9 cases). A solid's wall images carry no
tangential contact stress (free slip), so a solid is not its mirrored scene exactly: its test
is energy conservation, which needs the image's stress mirrored right.
"""
import numpy as np
import pytest

from csph_vd3.cases.solids import CU_EOS, G_CU, RHO_CU

N = 6    # lattice cells per side of the corner scene

# lattice: its argument (lj: the number density; si: the spacing); mass per particle
GAS = dict(units="lj", dx=0.05, lattice="$(1.0/v_dx^{dim})", mass="$(v_dx^{dim})",
           material="fix eos all csph/eos 1 ideal/gas 1.4", rho=1.0, e=2.5, ehot=25.0, speed=0.3)
COPPER = dict(units="si", dx=1e-4, lattice="$(v_dx)", mass=f"$({RHO_CU:g}*v_dx^{{dim}})",
              material=f"fix eos all csph/eos 1 {CU_EOS}\n"
                       f"fix str all csph/strength 1 elastic {G_CU:g}",
              rho=RHO_CU, e=0.0, ehot=2.0e5, speed=40.0)

SCENE = """units {units}
dimension {dim}
atom_style atomic
atom_modify map array
boundary {boundary}
{newton}
variable dx equal {dx}
variable L equal {L}
lattice {kind} {lattice} origin 0.5 0.5 {oz}
region box block {box} units box
create_box 1 box
create_atoms 1 box
mass 1 {mass}
fix hub all csph{hub}
{material}
set type 1 d_csph_rho {rho}
set type 1 d_csph_e {e}
region hot sphere 0 0 0 $(0.45*v_L) units box
set region hot d_csph_e {ehot}
variable vx atom -{speed}*x/v_L*(1+4*(y/v_L)^2)
variable vy atom -{speed}*y/v_L*(1+4*(x/v_L)^2+4*(z/v_L)^2)
variable vz atom -{speed}*z/v_L*(1+4*(x/v_L)^2)+{drift}
velocity all set v_vx v_vy {vz} units box
pair_style csph order 1 {pair}
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
neigh_modify every 1 delay 0 check yes
compute tot all csph/totals
write_dump all custom start.txt id x y z modify sort id format float %.17g
thermo_style custom step time dt c_tot[2] c_tot[3] c_tot[4] c_tot[7]
thermo_modify format float %.17g
thermo 5
run {steps}
write_dump all custom end.txt id x y z vx vy vz d_csph_rho d_csph_e d_csph_p modify sort id &
  format float %.17g
"""


def scene(run, path, dim, mirrored, material=GAS, hub="", pair="", walls=None, steps=30,
          nprocs=1, newton="on", drift=0.0, friction=""):
    """the corner scene, [0, L] along the axes of walls (a string: "xy" gives walls xlo 0 and
    ylo 0; default all axes) and [-L, L] along the others, or, mirrored, the scene reflected
    into [-L, L]^dim without walls; drift: a uniform v_z, in units of the scene's speed;
    friction: the axes whose walls have friction 0.3; returns (run, start rows, end rows)"""
    path.mkdir(parents=True, exist_ok=True)
    walls = "xyz"[:dim] if walls is None else walls
    L = N * material["dx"]
    box = [f"{0.0 if a in walls and not mirrored else -L:.10g} {L:.10g}" for a in "xyz"[:dim]]
    if dim == 2:
        box.append(f"{-0.5 * material['dx']:.10g} {0.5 * material['dx']:.10g}")
    boundary = " ".join(["s"] * dim + (["p"] if dim == 2 else []))    # free far faces
    walls = "" if mirrored else " ".join(
        f"wall {a}lo 0.0" + (" friction 0.3" if a in friction else "") for a in walls)
    mat = {k: v.format(dim=dim) if k in ("lattice", "mass") else v for k, v in material.items()}
    text = SCENE.format(dim=dim, boundary=boundary, L=f"{L:.10g}", box=" ".join(box),
                        kind="sq" if dim == 2 else "sc", oz="0.0" if dim == 2 else "0.5",
                        vz="0" if dim == 2 else "v_vz", pair=f"{pair} {walls}", steps=steps,
                        newton=f"newton {newton}", drift=f"{drift * material['speed']:g}",
                        hub=hub, **mat)
    res = run(text, cwd=path, nprocs=nprocs)
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    return res, np.loadtxt(path / "start.txt", skiprows=9), np.loadtxt(path / "end.txt", skiprows=9)


def twins(s_corner, s_full, dx):
    """rows of the full scene's atoms that start where the corner scene's atoms start"""
    key = lambda pos: [tuple(k) for k in np.round(pos / (0.5 * dx)).astype(int)]
    rows = {p: i for i, p in enumerate(key(s_full[:, 1:4]))}
    return [rows[p] for p in key(s_corner[:, 1:4])]


def mirror_difference(run, tmp_path, dim, material=GAS, hub="", pair="", walls=None):
    """largest difference of the corner scene from its twins in the mirrored scene, relative to
    each field's scale: positions / dx, velocities / the largest speed, rho, e, p relative"""
    walls = "xyz"[:dim] if walls is None else walls
    res_c, s_c, e_c = scene(run, tmp_path / "corner", dim, False, material, hub, pair, walls)
    res_f, s_f, e_f = scene(run, tmp_path / "full", dim, True, material, hub, pair, walls)
    assert len(s_f) == 2**len(walls) * len(s_c)
    e_f = e_f[twins(s_c, s_f, material["dx"])]
    dt_c = [r["Dt"] for r in res_c.thermo[-1]]
    dt_f = [r["Dt"] for r in res_f.thermo[-1]]
    diff = {
        "x": np.abs(e_c[:, 1:4] - e_f[:, 1:4]).max() / material["dx"],
        "v": np.abs(e_c[:, 4:7] - e_f[:, 4:7]).max() / np.abs(e_f[:, 4:7]).max(),
        "rho e p": (np.abs(e_c[:, 7:10] - e_f[:, 7:10]) / np.abs(e_f[:, 7:10]).max(axis=0)).max(),
        "dt": np.abs(np.array(dt_c) / np.array(dt_f) - 1.0).max(),
    }
    # the scene moved: the corner is compressed and the blob expands
    assert np.abs(e_f[:, 4:7]).max() > 0.5 * material["speed"]
    return diff


CLOSURES = {"continuity": ("", ""), "riemann": (" density riemann", ""),
            "summation": (" density summation", "h fixed")}


@pytest.mark.parametrize("dim, walls, closure", [
    (2, "xy", "continuity"), (3, "xy", "continuity"), (3, "xyz", "continuity"),
    (2, "xy", "riemann"), (3, "xyz", "riemann"), (2, "xy", "summation"), (3, "xyz", "summation")])
def test_corner_is_the_mirrored_scene(run, tmp_path, dim, walls, closure):
    hub, pair = CLOSURES[closure]
    diff = mirror_difference(run, tmp_path, dim, GAS, hub, pair, walls)
    print(dim, walls, closure, diff)
    assert max(diff.values()) < 1e-10, diff


@pytest.mark.parametrize("dim, walls, material, friction", [
    (2, "xy", "gas", ""), (3, "xy", "gas", ""), (3, "xyz", "gas", ""),
    (2, "xy", "copper", ""), (3, "xyz", "copper", ""), (3, "xyz", "copper", "x"),
    (2, "xy", "copper", "xy")])
def test_corner_energy_and_momentum(run, tmp_path, dim, walls, material, friction):
    """a rigid wall does no work: the total energy of the corner scene (order 2) is constant to
    round-off with two and three walls meeting, gas and elastic copper. For a solid this is
    the test of the image's stress, mirrored in both / all three planes (M S M: the shear
    components with one reflected index change sign): a pair's two problems (a, M b) and
    (b, M a) cancel in energy only if both see the same normal stresses. (Their state is not
    the mirrored scene's: the images carry no tangential contact stress, free slip, while the
    pairs across a symmetry plane of the mirrored scene do.) The walls take only normal
    momentum: with walls xlo ylo and a uniform drift along z the z momentum of the 3-D scene
    stays. With friction on the x wall the edge and corner images take it (the image across
    it of the particle mirrored in the others), with friction on x and y the xy edge is free
    slip: the friction's heat is the kinetic energy lost, the total stays."""
    mat = GAS if material == "gas" else COPPER
    res, _, _ = scene(run, tmp_path, dim, False, mat, pair="order 2", walls=walls, steps=60,
                      drift=0.5 if walls == "xy" and dim == 3 else 0.0, friction=friction)
    rows = res.thermo[-1]
    e = np.array([r["c_tot[7]"] for r in rows])
    assert np.max(np.abs(e - e[0])) < 1e-12 * e[0], e - e[0]
    if walls == "xy" and dim == 3 and not friction:
        pz = np.array([r["c_tot[4]"] for r in rows])
        px = np.array([r["c_tot[2]"] for r in rows])
        assert np.abs(px - px[0]).max() > 0.1 * abs(px[0])    # the walls take x momentum ...
        assert np.abs(pz - pz[0]).max() < 1e-12 * abs(pz[0]), pz    # ... but none along them


def test_corner_ranks(run, tmp_path):
    """the 3-D corner at the default order 2 on 2 ranks, and with newton off, equals 1 rank to
    round-off. (Before pair csph's comm sizes covered the 3-D default's 24 gradient values per
    atom, 2 ranks of this scene overflowed LAMMPS's comm buffers: a non-physical state or heap
    corruption at step 15, with or without walls.)"""
    _, s1, ref = scene(run, tmp_path / "np1", 3, False, pair="order 2")
    for nprocs, newton in ((2, "on"), (1, "off")):
        _, s, e = scene(run, tmp_path / f"np{nprocs}{newton}", 3, False, pair="order 2",
                        nprocs=nprocs, newton=newton)
        e = e[twins(s1, s, GAS["dx"])]
        np.testing.assert_allclose(e[:, 1:4], ref[:, 1:4], rtol=0, atol=1e-12)
        np.testing.assert_allclose(e[:, 4:10], ref[:, 4:10], rtol=1e-10, atol=1e-12)
