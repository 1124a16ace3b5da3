"""The static-balance scenes of fix vd3/balance (material at rest, generators bunched), shared
by the tests (unittest/python/test_vd3_balance.py) and the benchmark (bench/vd3/static_history.py)."""

# 3-d fcc LJ solid at rest, periodic
LJ_SOLID = """units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 8 0 8 0 8
create_box 1 box
create_atoms 1 box
mass 1 1.0
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 10 delay 0 check no
fix 1 all nve
"""
BUNCHED_4 = "1.0 1.0 1.0\n2.0 1.2 1.1\n1.3 2.1 0.9\n1.1 1.0 2.2\n"   # four generators in a corner

# 2-d LJ at rest between fixed walls, material filling part of the box
LJ_WALLS_2D = """units lj
atom_style atomic
dimension 2
boundary f f p
lattice sq2 0.8442
region box block 0 30 0 30 -0.5 0.5
create_box 1 box
region mat block 2 28 2 20 -0.5 0.5
create_atoms 1 region mat
mass 1 1.0
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
neigh_modify every 10 delay 0 check no
fix 1 all nve
fix 2 all enforce2d
"""
BUNCHED_2D_8 = "".join(f"{2 + 0.4 * i:.3f} {3 + 0.3 * (i % 3):.3f} 0\n" for i in range(8))


def balanced_run(base, opts, thermo="f_b", steps=400):
    """`base` with vd3 installed from gens.txt and balanced every 10 steps (sigma 1, count load)."""
    return (base + "vd3 init file gens.txt\n"
            f"fix b all vd3/balance 10 sigma 1.0 load count {opts}\n"
            f"thermo_style custom step pe {thermo}\nthermo 10\nrun {steps}\n")
