"""Input decks and checks shared by the VD3 tests (test_vd3_*.py)."""
from pathlib import Path

from csph_vd3.paths import lammps_paths
from csph_vd3.vd3_static import BUNCHED_4  # noqa: F401  (re-exported for the tests)

THERMO = """thermo_style custom step temp epair etotal press atoms
thermo_modify format float %20.15g
"""

LJ_MELT = """units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create 1.0 87287 loop geom
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 10 delay 0 check no
fix 1 all nve
"""

LJ_2D = """units lj
atom_style atomic
dimension 2
lattice sq2 0.8442
region box block 0 20 0 20 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create 1.0 87287 loop geom
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 10 delay 0 check no
fix 1 all nve
fix 2 all enforce2d
"""

def eam_input():
    """Cu EAM melt; the potential file comes from the pinned LAMMPS source of this checkout."""
    pot = Path(lammps_paths()["LAMMPS_SRC"]) / "potentials" / "Cu_u3.eam"
    return f"""units metal
atom_style atomic
lattice fcc 3.615
region box block 0 5 0 5 0 5
create_box 1 box
create_atoms 1 box
pair_style eam
pair_coeff 1 1 {pot}
velocity all create 1600.0 376847 loop geom
neighbor 1.0 bin
neigh_modify every 5 delay 0 check no
timestep 0.002
fix 1 all nve
"""


def tag_dump(nsteps_every):
    return f"dump tags all custom {nsteps_every} tags.dump id\ndump_modify tags sort id\n"


def read_tags(path):
    """Atom ids of every snapshot in a 'custom id' dump: list of lists."""
    snaps, lines = [], Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
            i += 2
            while not lines[i].startswith("ITEM: ATOMS"):
                i += 1
            snaps.append([int(v) for v in lines[i + 1:i + 1 + n]])
            i += 1 + n
        else:
            i += 1
    return snaps


def assert_same_thermo(a, b, rtol, columns=("Temp", "E_pair", "TotEng", "Press")):
    """Same steps, every column equal to rtol (relative to the column's scale)."""
    assert [r["Step"] for r in a] == [r["Step"] for r in b]
    for col in columns:
        scale = max(1.0, max(abs(r[col]) for r in b))
        worst = max(abs(x[col] - y[col]) for x, y in zip(a, b)) / scale
        assert worst <= rtol, f"{col}: relative difference {worst:.3g} > {rtol}"

SPH_TUBE = """atom_style sph
boundary s p p
region box block -40 60 -4 4 -4 4 units box
create_box 2 box
lattice sc 1.0
create_atoms 1 box
region right block 1 EDGE EDGE EDGE EDGE EDGE units box
set region right type 2
mass 1 1
mass 2 0.25
set type 1 sph/e 2.5
set type 2 sph/e 0.625
set type 1 sph/rho 1.0
set type 2 sph/rho 0.25
pair_style hybrid/overlay sph/rhosum 1 sph/idealgas
pair_coeff * * sph/rhosum 4.0
pair_coeff * * sph/idealgas 0.75 4.0
compute ie all sph/e/atom
compute esph all reduce sum c_ie
neighbor 0.5 bin
neigh_modify every 5 delay 0 check yes
fix integration_fix all sph
fix 1 all setforce NULL 0.0 0.0
timestep 0.05
"""

SPH_THERMO = """thermo_style custom step ke c_esph pe press atoms
thermo_modify format float %20.15g norm no
"""

# four generators bunched in one corner of the box (cells far from balanced)


def assert_rebalanced_like_brick(run, tmp_path, base, install, fix, thermo=THERMO, rtol=1e-8,
                                 nprocs=4):
    """`base` for 1000 steps under comm brick and under `install` + `fix` (vd3 with
    rebalancing) on nprocs ranks: every thermo column but Step and Atoms agrees to rtol, and
    every atom is owned exactly once at each tag dump."""
    steps = thermo + "thermo 100\nrun 1000\n"
    ref = run(base + steps, nprocs=nprocs, cwd=tmp_path / "brick")
    assert ref.ok, ref.stdout[-2000:]
    res = run(base + install + "\n" + fix + "\n" + tag_dump(250) + steps, nprocs=nprocs,
              cwd=tmp_path / "vd3")
    assert res.ok, res.stdout[-2000:] + res.stderr[-2000:]
    assert_same_thermo(res.thermo[-1], ref.thermo[-1], rtol,
                       columns=[c for c in res.thermo[-1][0] if c not in ("Step", "Atoms")])
    n = int(ref.thermo[-1][0]["Atoms"])
    for snap in read_tags(tmp_path / "vd3" / "tags.dump"):
        assert snap == list(range(1, n + 1))


def assert_bunched_2d_walls_8ranks_balance(run, tmp_path, options, steps):
    """2-d, fixed walls, material in part of the box, eight generators bunched (imbalance > 2
    at the start), fix vd3/balance with `options`: <= 1.05 within 40 rebalances; of the last
    20, the median <= 1.05 and the worst <= 1.10. The history is kept in imbalance_history.json."""
    import json
    from csph_vd3.vd3_static import BUNCHED_2D_8, LJ_WALLS_2D, balanced_run
    deck = balanced_run(LJ_WALLS_2D, options, thermo="f_b f_b[7] f_b[8]", steps=steps)
    (tmp_path / "gens.txt").write_text(BUNCHED_2D_8)
    res = run(deck, nprocs=8, cwd=tmp_path)
    assert res.ok, res.stdout[-3000:]
    hist = [(int(r["Step"]), r["f_b"]) for r in res.thermo[-1]]
    (tmp_path / "imbalance_history.json").write_text(json.dumps(hist))
    assert hist[0][1] > 2.0
    first = next(i for i, (_, imb) in enumerate(hist) if imb <= 1.05)
    assert first <= 40, hist
    tail = sorted(imb for _, imb in hist[-20:])
    assert tail[10] <= 1.05 and tail[-1] <= 1.10, hist    # median and worst of the last 20


def bunched(n, lo=0.5, spread=1.5, seed=1):
    """n generator lines in [lo, lo+spread]^3 (deterministic)."""
    import random
    rng = random.Random(seed)
    return "".join(f"{lo + spread * rng.random():.6f} {lo + spread * rng.random():.6f} "
                   f"{lo + spread * rng.random():.6f}\n" for _ in range(n))
