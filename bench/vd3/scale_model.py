"""Scale model of VD3's per-rank geometry: one process plays one rank among P (64 ... 65 536) on
random generators in a periodic box, 2-d and 3-d, N/P atoms in its cell moved a little (as
between reneighbourings). It times the owner search of main (all P generators) against the
ring search of src/VD3/vd3_cells.cpp (home cell + face neighbours, bins when uncertain), the
ring's build; the cell and link build of before (all P cells, the link test against all P ranks
both ways), of main (the rank's own cell and the cells within the largest cell radius of all P
of it) and now (within the rank's own cell radius, plus the cells that tell it), time and
memory per rank, with the links checked to be the same; and one trial step
of fix vd3/balance's centroidal move (the trial owner of every atom among P moved, weighted
generators) over all P as before against the generator bins (VD3::nearest_binned) as now;
and the rank holding only its neighbourhood's generators (vd3_genset.h): their bins, cells,
links and owners from them alone (checked equal to all P's), and the update of the held set at
the end of a move (round 1, round 2) against main's gather of all generators; round 1 sent to
every held rank against the relay through the face neighbours (VD3::Relay: messages and bytes
per rank, counted).
The driver scale_model.cpp is compiled against src/VD3/vd3_cells.cpp and voro++ into
build/bench.

    build/venv/bin/python bench/vd3/scale_model.py [--P 64 1024 16384 65536] [--dims 2 3]
        [--atoms 5000] [--repeat 2] [--out build/bench/scale_model.json]
        [--figure bench/out/vd3/scale_trial.png] [--md bench/vd3/results/scale_move.md]
        [--relay-md bench/vd3/results/scale_relay.md]

Prints markdown tables (seconds per rank for one reneighbouring's owner search, per rebuild
and per trial step; one step of the centroidal move, as it was and now, with the bytes per rank);
every row also checks that both searches of each pair give the same
owners and both cell builds the same links. The figure (trial step before and now against P) goes to bench/out (ignored by git).
"""
import argparse
import json
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
EXE = REPO / "build" / "bench" / "scale_model"


def build():
    EXE.parent.mkdir(parents=True, exist_ok=True)
    src = [REPO / "bench" / "vd3" / "scale_model.cpp", REPO / "src" / "VD3" / "vd3_cells.cpp",
           REPO / "src" / "VD3" / "vd3_centroidal.cpp", REPO / "src" / "VD3" / "vd3_genset.cpp"]
    if EXE.exists() and all(EXE.stat().st_mtime > s.stat().st_mtime for s in src):
        return
    subprocess.run(["g++", "-O2", "-std=c++17", f"-I{REPO / 'src' / 'VD3'}",
                    "-I/usr/include/voro++", *map(str, src), "-lvoro++", "-o", str(EXE)],
                   check=True)


def run(dim, P, atoms, repeat):
    """Best of `repeat` runs (the machine is shared: the minimum is the least disturbed)."""
    best = None
    for r in range(repeat):
        out = subprocess.run([str(EXE), str(dim), str(P), str(atoms), "1", str(1000 + r)],
                             capture_output=True, text=True)
        if out.returncode not in (0, 2):
            raise RuntimeError(out.stderr)
        row = json.loads(out.stdout)
        if row["differ"]:
            raise RuntimeError(f"owners or links differ: {row}")
        if best is None:
            best = row
        else:
            for k in ("owner_all_s", "owner_ring_s", "ring_build_s", "cells_all_s",
                      "trial_all_s", "trial_bins_s", "trial_bins_build_s", "links_all_s",
                      "cells_near_s", "links_near_s", "bins_s", "move_all_s", "move_local_s",
                      "held_bins_s", "held_cells_s", "held_owner_s", "round1_s", "round2_s",
                      "install_s", "cells_loc_s", "links_loc_s"):
                best[k] = min(best[k], row[k])
    return best


def cells_table(rows):
    """The cells and links of a rebuild: all P (before ea7d147), the near cells within the
    largest cell radius of all P (main), within the rank's own radius plus the cells that tell
    it (now); time, cells and memory per rank (means over 16 ranks but for all P: one rank)."""
    out = ["| dim | P | all P: cells + links (s) | largest radius: cells + links (s) | own radius "
           "+ told: cells + links (s) | cells built: largest radius | own + told | of them told "
           "| tells sent | reach: largest radius | own radius (mean) | memory, all P (KiB) | "
           "largest radius (KiB) | own + told (KiB) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['dim']} | {r['P']} | {r['cells_all_s'] + r['links_all_s']:.3g} | "
                   f"{r['cells_near_s'] + r['links_near_s']:.3g} | "
                   f"{r['cells_loc_s'] + r['links_loc_s']:.3g} | {r['near']:.1f} | "
                   f"{r['loc']:.1f} | {r['told']:.2f} | {r['tell']:.2f} | {r['rhomax']:.3g} | "
                   f"{r['reach']:.3g} | {r['mem_before_bytes'] / 1024:.0f} | "
                   f"{r['mem_now_bytes'] / 1024:.0f} | {r['mem_loc_bytes'] / 1024:.0f} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--P", type=int, nargs="+", default=[64, 1024, 16384, 65536])
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3])
    ap.add_argument("--atoms", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--out", default=str(REPO / "build" / "bench" / "scale_model.json"))
    ap.add_argument("--figure", default=str(REPO / "bench" / "out" / "vd3" / "scale_trial.png"))
    ap.add_argument("--md", help="also write the table of the move step to this markdown file")
    ap.add_argument("--relay-md", help="also write the table of round 1 (direct, relay) to this "
                    "markdown file")
    args = ap.parse_args()
    build()
    rows = [run(d, P, args.atoms, args.repeat) for d in args.dims for P in args.P]
    Path(args.out).write_text(json.dumps(rows, indent=1))
    print("| dim | P | owners, main: all P (s) | owners, ring (s) | wider searches | ring size "
          "| ring build (s) | all P cells (s) | atoms left the cell |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['dim']} | {r['P']} | {r['owner_all_s']:.3g} | {r['owner_ring_s']:.3g} | "
              f"{r['wide']} | {r['ring']} | {r['ring_build_s']:.2g} | {r['cells_all_s']:.3g} | "
              f"{r['moved_away']} of {r['compared']} |")
    print()
    print(cells_table(rows))
    print()
    print("| dim | P | centroidal trial step, before: all P (s) | now: bins (s) | of it the "
          "bins' build (s) |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['dim']} | {r['P']} | {r['trial_all_s']:.3g} | {r['trial_bins_s']:.3g} | "
              f"{r['trial_bins_build_s']:.2g} |")
    print()
    print(move_table(rows))
    print()
    print(held_table(rows))
    print()
    print(relay_table(rows))
    print()
    print(install_table(rows))
    if args.md:
        Path(args.md).write_text(
            "# Scale model: one step of the centroidal move per rank (`scale_model.py`)\n\n"
            f"    build/venv/bin/python bench/vd3/scale_model.py --repeat {args.repeat} "
            f"--md bench/vd3/results/scale_move.md\n\n"
            f"{args.atoms} atoms per rank, best of {args.repeat} on a shared machine; bytes "
            "counted, not timed (see bench/vd3/README.md).\n\n" + move_table(rows) + "\n\n"
            "## The generators a rank holds: main (all P) and now (its neighbourhood)\n\n"
            + held_table(rows) + "\n\n"
            "## Round 1 of the held-set update: to every held rank (main) and through the relay\n\n"
            + relay_table(rows) + "\n")
    if args.relay_md:
        Path(args.relay_md).write_text(
            "# Scale model: round 1 of the held-set update per rank, direct and through the "
            "relay (`scale_model.py`)\n\n"
            f"    build/venv/bin/python bench/vd3/scale_model.py --repeat {args.repeat} "
            "--figure \"\" --relay-md bench/vd3/results/scale_relay.md\n\n"
            "Random generators in a periodic box (seed 1000), one unit of volume per rank; "
            "messages and bytes counted (mean of 16 ranks), not timed (see bench/vd3/README.md)."
            "\n\n" + relay_table(rows) + "\n\n## The install (vd3 command and first rebuild), "
            "O(P) once per rank\n\n" + install_table(rows) + "\n")
    if args.figure:
        figure(rows, Path(args.figure))


def move_table(rows):
    """one step of the centroidal move per rank: time and messages, as it was and now.

    Bytes per rank and step: as it was, an allreduce of 6 P doubles (a reduce-scatter and an
    allgather move about twice its size through every rank); now, 6 doubles of sums to every
    generator followed and 4 back from each, plus two allreduces of 4 and 2 doubles. Once per
    move, on main: the allgather of the new generators (4 doubles per rank), received by every
    rank (the comm held all P; this branch: round 1 of the held sets instead, see
    held_table)."""
    out = ["| dim | P | move step, as it was: all P (s) | now: own step (s) | generators "
           "followed | trial owners beyond them | bytes per rank and step, as it was | now | "
           "main, once per move: the gather of the generators |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        before = 2 * 6 * r["P"] * 8
        now = (r["follow"] - 1) * (6 + 4) * 8 + 6 * 8
        out.append(f"| {r['dim']} | {r['P']} | {r['move_all_s']:.3g} | {r['move_local_s']:.3g} "
                   f"| {r['follow']} | {r['local_differ']} of {r['compared']} | {before:,} | "
                   f"{now:,} | {4 * 8 * r['P']:,} |")
    return "\n".join(out)


def held_table(rows):
    """per rank, main (every rank holds all P generators) against this branch (the held set
    within R of its own, vd3_genset.h): generators held; the generator bins and the cell
    build (own cell, near cells, geometry, links; 16 ranks' mean); the owner search of N/P
    atoms; at the end of a move main's allgather of 4 doubles per rank against round 1 (a
    record of 5 doubles to and from each held rank) and, when the set would shrink below what
    the cells need, round 2 (this rank's messages as a sender). Every row checks links and
    owners equal to all P's and round 1's set equal to the all-P selection."""
    out = ["| dim | P | generators held: main | now | held radius | bins, main: all P (s) | "
           "now: held (s) | cell build, main (s) | now (s) | owner search, main (s) | now (s) | "
           "end of move, main: gather (bytes) | now: round 1 (bytes) | round 1 (s) | "
           "round 2, when needed (s) | round 2 sent (bytes) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['dim']} | {r['P']} | {r['P']:,} | {r['held']:.0f} | {r['held_R']:.3g} | "
                   f"{r['bins_s']:.2g} | {r['held_bins_s']:.2g} | {r['cells_near_s']:.3g} | "
                   f"{r['held_cells_s']:.3g} | {r['owner_ring_s']:.3g} | "
                   f"{r['held_owner_s']:.3g} | {4 * 8 * r['P']:,} | {r['round1_bytes']:,} | "
                   f"{r['round1_s']:.2g} | {r['round2_s']:.2g} | {r['round2_bytes']:,} |")
    return "\n".join(out)


def relay_table(rows):
    """round 1 after a move per rank (mean of 16 ranks): one record (40 bytes) to every held
    rank as on main, against the relay of VD3::Relay (this rank's asks to its parents, 8 bytes
    per id, then one message per hop to each rank that takes records from it while it owes it
    some, 40 bytes per record): messages sent (mean, most of the 16), messages received, bytes
    sent, records taken directly from their generator (no nearer face neighbour holds them)
    and the hops (the deepest chain that ends at these ranks)."""
    out = ["| dim | P | held | round 1 direct: messages sent per rank | bytes | relay: messages "
           "sent per rank (mean) | most | received | bytes sent | records taken directly | "
           "hops |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['dim']} | {r['P']} | {r['held']:.0f} | {r['direct_msgs']:.0f} | "
                   f"{r['direct_msgs'] * 40:,.0f} | {r['relay_sent']:.1f} | "
                   f"{r['relay_sent_max']} | {r['relay_recv']:.1f} | {r['relay_bytes']:,.0f} | "
                   f"{r['relay_direct']:.1f} | {r['relay_hops']} |")
    return "\n".join(out)


def install_table(rows):
    """what stays O(P) per rank once, at the install (the vd3 command and the first rebuild):
    the sweep for coincident generators (a sort of all P), the bins of all P, the rank's own
    and near cells from them and the cut to the held set, timed; the arrays of all P held
    meanwhile (the command's fractions, weights and order, the comm's ids, fractions,
    coordinates and weights; not the bins), and the held set kept after it."""
    out = ["| dim | P | install per rank (s) | arrays of all P (KiB) | held after it |",
           "|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['dim']} | {r['P']} | {r['install_s']:.3g} | "
                   f"{r['install_bytes'] / 1024:,.0f} | {r['held']:.0f} |")
    return "\n".join(out)


def figure(rows, path):
    """time per rank of one centroidal trial step against P, before and now"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    for dim, mark in ((2, "o"), (3, "s")):
        rs = [r for r in rows if r["dim"] == dim]
        if not rs:
            continue
        P = [r["P"] for r in rs]
        ax.loglog(P, [r["trial_all_s"] for r in rs], mark + "--", label=f"{dim}-d before: all P")
        ax.loglog(P, [r["trial_bins_s"] for r in rs], mark + "-", label=f"{dim}-d now: bins")
    ax.set_xlabel("ranks P")
    ax.set_ylabel("s per rank, one trial step (5000 atoms)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


if __name__ == "__main__":
    main()
