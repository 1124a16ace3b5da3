"""Jets from a rough shocked tin surface under three decompositions: static (comm brick, fixed
grid), VD3 Lagrangian (fix vd3/balance sigma 0: the cells only follow the matter) and VD3
balanced (fix vd3/balance N, its defaults). Each runs in.csph_jet_vd3 on --work-np ranks (8,
oversubscribed: the work per rank) and on --np real ranks (2: the wall time).

    build/venv/bin/python examples/csph_jet_vd3/run_jet_vd3.py [--out DIR] [--np 2] [--work-np 8]
        [--var NAME VALUE ...]       # -var of in.csph_jet_vd3 (res, nper, tafter, amp, rough, ...)
    ./run.sh csph_jet_vd3            # the same as a scene

Work per rank: LAMMPS's histograms after every chunk of the run (neighbour pairs, Neighs: the
work of pair csph; owned particles, Nlocal), max/mean over the ranks, weighted by the chunk's
steps. Estimated time per step on the work ranks: the pairs of the busiest rank times the cost
of a pair-step measured on the real ranks (static run: its loop time over its steps times the
pairs of its busiest rank). Measured time per step: the loop time of the real-rank run over its
steps (with --repeat N the runs are made N times in turn and each chunk's least loop time
kept). Prints JETVD3 lines per decomposition and the speed-ups of the VD3 runs over static
against the ideal one (static's max/mean work), writes DIR/jet_vd3.json (read by plot_jet_vd3.py)."""
import argparse
import json
import sys
import time
from pathlib import Path

from csph_vd3.run_stats import chunks
from csph_vd3.runner import run_lammps

HERE = Path(__file__).resolve().parent
DECOMPS = ("static", "lagrangian", "balanced")
# the comparison's default size (in.csph_jet_vd3's own defaults are its short regression run):
# 2 wavelengths of 32 particles (taller than wide: LAMMPS splits 2 ranks along x, the direction
# the jets leave in), 6 800 particles, to 100 ns after breakout
SIZE = {"res": 32, "nper": 2, "tafter": 1.0e-7, "chunk": 50}


def series(stdout: str) -> dict:
    """Per chunk of the run: the step at its end and its steps, loop time, max and mean of the
    pairs and of the owned particles per rank."""
    out = {k: [] for k in ("step", "steps", "loop", "pairs_max", "pairs_mean", "atoms_max",
                           "atoms_mean")}
    step = 0
    for c in chunks(stdout):
        if not c["steps"]:
            continue
        step += c["steps"]
        for key, v in (("step", step), ("steps", c["steps"]), ("loop", c["loop"]),
                       ("pairs_max", c["Neighs"][1]), ("pairs_mean", c["Neighs"][0]),
                       ("atoms_max", c["Nlocal"][1]), ("atoms_mean", c["Nlocal"][0])):
            out[key].append(v)
    return out


def weighted(s: dict, key: str) -> float:
    """The step-weighted sum of a per-chunk column (pair-steps of the busiest rank, ...)."""
    return sum(n * v for n, v in zip(s["steps"], s[key]))


def run(decomp: str, nprocs: int, variables: dict, folder: Path, dump: bool) -> dict:
    res = run_lammps((HERE / "in.csph_jet_vd3").read_text(), nprocs=nprocs, cwd=folder,
                     variables={**variables, "decomp": decomp, "dump": int(dump)}, timeout=3600)
    if not res.ok:
        sys.exit(f"run_jet_vd3: {decomp} on {nprocs} ranks failed:\n{res.stdout[-3000:]}\n"
                 f"{res.stderr[-2000:]}")
    s = series(res.stdout)
    last = [ln for ln in res.stdout.splitlines() if ln.startswith("JETVD3 run ")][-1].split()
    s.update(decomp=decomp, nprocs=nprocs, folder=str(folder), particles=int(last[last.index("particles") + 1]),
             nsteps=sum(s["steps"]), loop_total=sum(s["loop"]),
             thermo=[r for b in res.thermo for r in b])
    s["imbalance_pairs"] = weighted(s, "pairs_max") / weighted(s, "pairs_mean")
    s["imbalance_atoms"] = weighted(s, "atoms_max") / weighted(s, "atoms_mean")
    return s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=HERE / "out", help="run folders and jet_vd3.json")
    ap.add_argument("--np", type=int, default=2, help="real MPI ranks of the timed runs (default 2)")
    ap.add_argument("--work-np", type=int, default=8, help="ranks of the work-per-rank runs (default 8)")
    ap.add_argument("--var", nargs=2, action="append", metavar=("NAME", "VALUE"), default=[],
                    help="-var NAME VALUE of in.csph_jet_vd3 (over the default size)")
    ap.add_argument("--decomps", nargs="+", default=list(DECOMPS), choices=DECOMPS)
    ap.add_argument("--no-dump", action="store_true",
                    help="no owner dumps and cells files in the work runs (large runs; no figures)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="timed runs of each decomposition, in turn; per chunk the least loop time "
                         "is kept (the one least slowed by other jobs on the machine; default 1)")
    args = ap.parse_args(argv)
    if args.np < 2:
        sys.exit("run_jet_vd3: --np must be at least 2 (on one rank the decompositions are the same)")
    variables = {**SIZE, **dict(args.var)}
    t0 = time.perf_counter()
    work, timed = {}, {}
    for d in args.decomps:
        work[d] = run(d, args.work_np, variables, args.out / f"{d}_np{args.work_np}", dump=not args.no_dump)
    for k in range(args.repeat):
        for d in args.decomps:
            t = run(d, args.np, variables, args.out / f"{d}_np{args.np}", dump=False)
            if d in timed:
                # the same chunks every time (the thermo does not depend on the timing)
                t["loop"] = [min(a, b) for a, b in zip(timed[d]["loop"], t["loop"])]
                t["loop_total"] = sum(t["loop"])
            timed[d] = t
    runtime = time.perf_counter() - t0

    # cost of one pair-step of the busiest rank on the real ranks (the static run, else the first)
    ref = timed.get("static", timed[args.decomps[0]])
    cost = ref["loop_total"] / weighted(ref, "pairs_max")
    for d in args.decomps:
        w, t = work[d], timed[d]
        w["est_step"] = cost * weighted(w, "pairs_max") / w["nsteps"]
        t["step_time"] = t["loop_total"] / t["nsteps"]
        print(f"JETVD3 {d} work imbalance {w['imbalance_pairs']:.3f} (pairs max/mean over {args.work_np} "
              f"ranks, step-weighted; particles {w['imbalance_atoms']:.3f}; last chunk "
              f"{w['pairs_max'][-1] / w['pairs_mean'][-1]:.3f}) estimated time per step "
              f"{1e3 * w['est_step']:.2f} ms on {args.work_np} ranks")
        print(f"JETVD3 {d} time per step {1e3 * t['step_time']:.2f} ms measured on {args.np} ranks "
              f"(loop time {t['loop_total']:.2f} s, {t['nsteps']} steps, least of {args.repeat} per chunk; work imbalance "
              f"{t['imbalance_pairs']:.3f})")
    ideal_w = work.get("static", {}).get("imbalance_pairs")
    ideal_t = timed.get("static", {}).get("imbalance_pairs")
    if ideal_w is not None:
        for d in args.decomps:
            if d == "static":
                continue
            est = work["static"]["est_step"] / work[d]["est_step"]
            meas = timed["static"]["step_time"] / timed[d]["step_time"]
            # the same from the particles per rank: with adaptive h every particle has about the
            # same number of interacting neighbours, while the list holds more pairs in dense matter
            est_n = weighted(work["static"], "atoms_max") / weighted(work[d], "atoms_max")
            print(f"JETVD3 {d} speed-up estimated {est:.3f} over static on {args.work_np} ranks (max "
                  f"pairs per rank; by max particles {est_n:.3f}, ideal "
                  f"{work['static']['imbalance_atoms']:.3f}) reference {ideal_w:.3f} (ideal: static's "
                  f"max/mean pairs; the seed's several-fold at 64 ranks is qualitative) difference "
                  f"{est - ideal_w:+.3f}")
            print(f"JETVD3 {d} speed-up measured {meas:.3f} over static on {args.np} ranks (loop "
                  f"time per step) reference {ideal_t:.3f} (ideal: static's max/mean pairs on "
                  f"{args.np} ranks) difference {meas - ideal_t:+.3f}")
    first = work[args.decomps[0]]
    print(f"JETVD3 particles {first['particles']} steps {first['nsteps']} variables "
          + " ".join(f"{k} {v}" for k, v in variables.items()))
    print(f"JETVD3 run time {runtime:.1f} s ({(1 + args.repeat) * len(args.decomps)} runs: "
          f"{args.work_np} and {args.np} ranks)")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "jet_vd3.json").write_text(json.dumps(
        {"variables": variables, "work_np": args.work_np, "np": args.np, "cost_pair_step": cost,
         "work": work, "timed": timed, "runtime": runtime}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
