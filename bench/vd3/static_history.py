"""Static balance test of fix vd3/balance (material at rest, generators bunched in a corner):
imbalance history per rebalance, written to bench/vd3/results/static_history.{md,png}.

    LAMMPS_PLUGIN_PATH=... build/venv/bin/python bench/vd3/static_history.py
"""
from pathlib import Path

from csph_vd3.runner import run_lammps

OUT = Path(__file__).resolve().parent / "results"

SOLID_3D = """units lj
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
vd3 init file gens.txt
fix b all vd3/balance 10 sigma 1.0 load count {opts}
thermo_style custom step pe f_b
thermo 10
run 400
"""
GENS_3D = "1.0 1.0 1.0\n2.0 1.2 1.1\n1.3 2.1 0.9\n1.1 1.0 2.2\n"

WALLS_2D = """units lj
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
vd3 init file gens.txt
fix b all vd3/balance 10 sigma 1.0 load count {opts}
thermo_style custom step pe f_b
thermo 10
run 600
"""
GENS_2D = "".join(f"{2 + 0.4 * i:.3f} {3 + 0.3 * (i % 3):.3f} 0\n" for i in range(8))

CASES = [("3-d fcc LJ, periodic, 4 ranks", SOLID_3D, GENS_3D, 4, ""),
         ("3-d fcc LJ, periodic, 4 ranks, power cells", SOLID_3D, GENS_3D, 4, "power yes"),
         ("2-d LJ, walls, 8 ranks", WALLS_2D, GENS_2D, 8, "scale distance"),
         ("2-d LJ, walls, 8 ranks, power cells", WALLS_2D, GENS_2D, 8, "scale distance power yes")]


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    OUT.mkdir(parents=True, exist_ok=True)
    lines = ["# fix vd3/balance static test: generators bunched in a corner, material at rest", "",
             "Load = atom count; one rebalance every 10 steps; sigma = 1. Imbalance = max/mean "
             "count measured at each rebalance (before the move).", "",
             "| case | start | first rebalance with imbalance <= 1.05 | last 10: max |",
             "|---|---|---|---|"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, deck, gens, nprocs, opts in CASES:
        cwd = Path("/tmp/vd3_static") / name.replace(" ", "_").replace(",", "")
        cwd.mkdir(parents=True, exist_ok=True)
        (cwd / "gens.txt").write_text(gens)
        res = run_lammps(deck.format(opts=opts), nprocs=nprocs, cwd=cwd)
        if not res.ok:
            raise RuntimeError(res.stdout[-2000:])
        hist = [r["f_b"] for r in res.thermo[-1]][1:]      # one value per rebalance
        first = next((i + 1 for i, v in enumerate(hist) if v <= 1.05), None)
        lines.append(f"| {name} | {hist[0]:.3f} | {first} | {max(hist[-10:]):.3f} |")
        ax.semilogy(range(1, len(hist) + 1), [v - 1 for v in hist], label=name)
    ax.axhline(0.05, color="k", ls="--", lw=0.8)
    ax.set_xlabel("rebalance")
    ax.set_ylabel("imbalance - 1")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "static_history.png", dpi=90)
    lines += ["", "![history](static_history.png)", "",
              "Regenerate: `LAMMPS_PLUGIN_PATH=<plugins> build/venv/bin/python "
              "bench/vd3/static_history.py`", ""]
    (OUT / "static_history.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
