"""VD3 on sparse scenes (in.vd3_sparse): balance before every rebalance and atoms moved by it.

    LAMMPS_PLUGIN_PATH=<plugins> build/venv/bin/python bench/vd3/sparse.py [--scenes disk sphere jet]
        [--methods rcb vd3 vd3old] [--args "keywords"] [--vd3 "keywords"] [--np 8] [--nsteps 3000]
        [--tag NAME] [--seed S] [--jitter S] [--no-save]

--args: keywords of fix vd3/balance (method vd3x); --vd3: keywords of the vd3 command (e.g.
"relay 0"). --seed S: velocity seed S instead of 87287; --jitter S: the lattice start displaced
by up to 1e-6 sigma (seed S: no atom on a face of the starting cells). --no-save: print only
(the run folders keep owners.dump).

For every rebalance step r (multiples of the rebalance interval), from the owners dumped at r - 1
and r: the imbalance before it (max/mean atoms owned at r - 1) and the atoms whose owner changed
from r - 1 to r (the rebalance's migration, plus one ordinary step's exchange). Results go to
bench/vd3/results/sparse.json (merged, keyed scene/method[/tag]) and sparse.md.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from csph_vd3.paths import BUILD          # noqa: E402
from csph_vd3.runner import run_lammps    # noqa: E402
from run_bench import owners              # noqa: E402

OUT = HERE / "results"
RUNS = BUILD / "bench-runs" / "vd3_sparse"    # run folders (ignored build/)
LABEL = {"rcb": "tiled + fix balance rcb (counts, 1.05)",
         "rcbevery": "tiled + fix balance rcb (counts, 1.0: every rebalance)",
         "vd3": "vd3 + fix vd3/balance N (defaults)",
         "vd3old": "vd3 zone atoms + the former 15-keyword line"}


def history(snaps, steps, every, nprocs):
    """per rebalance: step, imbalance at step-1, atoms that changed owner from step-1 to step."""
    rows = []
    index = {s: i for i, s in enumerate(steps)}
    for s in steps:
        if s % every or s - 1 not in index:
            continue
        a, b = snaps[index[s - 1]], snaps[index[s]]
        counts = np.bincount(a[:, 1], minlength=nprocs)
        _, ia, ib = np.intersect1d(a[:, 0], b[:, 0], return_indices=True)
        rows.append(dict(step=s, imbalance=float(counts.max() * nprocs / counts.sum()),
                         empty=int(np.sum(counts == 0)),
                         moved=int(np.sum(a[ia, 1] != b[ib, 1])), natoms=int(len(a))))
    return rows


def dump_steps(path):
    lines = path.read_text().splitlines()
    return [int(lines[i + 1]) for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]


def run(scene, method, args="", nprocs=8, nsteps=3000, every=100, tag=None, vd3="", seed=None,
        jitter=None):
    name = f"{scene}_{tag or method}"
    cwd = RUNS / f"sparse_{name}"
    variables = {"scene": scene, "method": "vd3x" if args else method, "nsteps": nsteps,
                 "rebalance": every}
    if args:
        variables["args"] = args
    if vd3:
        variables["vd3"] = vd3
    if seed:
        variables["seed"] = seed
    if jitter:
        variables["jitter"] = jitter
    res = run_lammps((HERE / "in.vd3_sparse").read_text(), nprocs=nprocs, cwd=cwd,
                     variables=variables, timeout=1800)
    if not res.ok:
        raise RuntimeError(f"{name} failed:\n{res.stdout[-3000:]}\n{res.stderr[-2000:]}")
    snaps = owners(cwd / "owners.dump")
    rows = history(snaps, dump_steps(cwd / "owners.dump"), every, nprocs)
    imb = np.array([r["imbalance"] for r in rows])
    mv = np.array([r["moved"] for r in rows])
    out = dict(scene=scene, method=method, args=args, nprocs=nprocs, nsteps=nsteps, every=every,
               natoms=rows[0]["natoms"], history=rows,
               imbalance_mean=float(imb.mean()), imbalance_median=float(np.median(imb)),
               imbalance_max=float(imb.max()), moved_mean=float(mv.mean()),
               moved_max=int(mv.max()), empty_max=max(r["empty"] for r in rows))
    print(f"{name}: imbalance mean {out['imbalance_mean']:.3f} median "
          f"{out['imbalance_median']:.3f} max {out['imbalance_max']:.3f}; moved per rebalance "
          f"mean {out['moved_mean']:.1f} max {out['moved_max']} of {out['natoms']}; "
          f"ranks with no atom (most) {out['empty_max']}", flush=True)
    return name, out


def table(data):
    lines = ["# VD3 on sparse scenes (in.vd3_sparse, sparse.py)", "",
             "Per rebalance (every 100 steps): imbalance = max/mean atoms owned one step before it; "
             "moved = atoms whose owner changed from that step to the rebalance step. "
             "Oversubscribed ranks; no timings.", "",
             "Regenerate (all rows, one run each, ~5 min on 2 cores): `LAMMPS_PLUGIN_PATH=<plugins> "
             "build/venv/bin/python bench/vd3/sparse.py --methods rcb rcbevery vd3 vd3old` "
             "(`--scenes`, `--methods` select; rows of other runs are kept).", "",
             "| scene | method | atoms | ranks | imbalance mean / median / max | moved per "
             "rebalance mean / max | moved vs rcb | ranks without atoms (most) |",
             "|---|---|---|---|---|---|---|---|"]
    for key in sorted(data):
        d = data[key]
        rcb = data.get(f"{d['scene']}/rcb")
        ratio = f"{d['moved_mean'] / rcb['moved_mean']:.2f}" if rcb and rcb["moved_mean"] else "-"
        label = LABEL.get(d["method"], d["method"]) + (f" `{d['args']}`" if d["args"] else "")
        lines.append(f"| {d['scene']} | {label} | {d['natoms']} | {d['nprocs']} | "
                     f"{d['imbalance_mean']:.3f} / {d['imbalance_median']:.3f} / "
                     f"{d['imbalance_max']:.3f} | {d['moved_mean']:.1f} / {d['moved_max']} | "
                     f"{ratio} | {d['empty_max']} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["disk", "sphere", "jet"])
    ap.add_argument("--methods", nargs="+", default=["rcb", "vd3", "vd3old"])
    ap.add_argument("--args", default="")
    ap.add_argument("--vd3", default="")
    ap.add_argument("--tag")
    ap.add_argument("--np", type=int, default=8)
    ap.add_argument("--nsteps", type=int, default=3000)
    ap.add_argument("--seed", type=int)
    ap.add_argument("--jitter", type=int)
    ap.add_argument("--no-save", action="store_true")
    a = ap.parse_args()
    path = OUT / "sparse.json"
    data = json.loads(path.read_text()) if path.exists() else {}
    for scene in a.scenes:
        for method in ([a.tag or "vd3x"] if a.args else a.methods):
            name, out = run(scene, method, a.args, a.np, a.nsteps, tag=a.tag, vd3=a.vd3,
                            seed=a.seed, jitter=a.jitter)
            data[f"{scene}/{a.tag or method}"] = out
    if not a.no_save:
        OUT.mkdir(exist_ok=True)
        path.write_text(json.dumps(data, indent=1))
        (OUT / "sparse.md").write_text(table(data))


if __name__ == "__main__":
    main()
