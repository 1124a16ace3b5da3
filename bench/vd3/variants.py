"""VD3 benchmark variants: one fix vd3/balance keyword set on a problem of bench/vd3, 8 ranks.

    LAMMPS_PLUGIN_PATH=... build/venv/bin/python bench/vd3/variants.py expand TAG sigma 0.7 ... thresh 1.03
    (TAG alone with no keywords runs the method TAG of in.vd3_bench, e.g. rcb; a TAG starting
    with "wall" installs 'vd3 images no', with "rand" 'vd3 init random 7')
    options before PROBLEM: --nchunk N: N runs of 300 steps (default 10); prints the largest
    ghost count of every chunk (the cells' shape over a long run). --seed S: velocity seed S
    instead of 87287. --jitter S: the lattice start displaced by up to 1e-6 sigma (seed S), so
    that no atom lies exactly on a face of the starting cells. --vd3 "KEYWORDS": the vd3 command
    of a keyword run (e.g. --vd3 "zone atoms"; default: plain vd3 or the TAG's prefix above)
"""
import sys, json
sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
from pathlib import Path
import numpy as np
import run_bench as rb
from csph_vd3.runner import run_lammps

def exp(problem, tag, args, nprocs=8, nchunk=10, chunk=300, seed=None, jitter=None, vd3=None):
    deck = (rb.HERE / "in.vd3_bench").read_text()
    if seed:
        deck = deck.replace("87287", str(seed))
    if jitter:
        for create in ('"create_atoms 1 region mat" &', '"create_atoms 1 box" &'):
            deck = deck.replace(create, create + f'\n  "displace_atoms all random 1e-6 1e-6 0 {jitter} units box" &')
    install = ("vd3 images no" if tag.startswith("wall") else
               "vd3 init random 7" if tag.startswith("rand") else "vd3")
    if vd3:
        install = "vd3 " + vd3
    deck = deck.replace('if "${method} == brick"', f'if "${{method}} == vd3x" then &\n  "{install}" &\n  "fix bal all vd3/balance ${{rebalance}} {args}"\nif "${{method}} == brick"')
    if args: deck = deck.replace("thermo_style custom step temp pe atoms f_bal",
                        "thermo_style custom step temp pe atoms f_bal f_bal[2] f_bal[5] f_bal[6]")
    cwd = rb.SCRATCH / f"variants_{problem}_{tag}"
    res = run_lammps(deck, nprocs=nprocs, cwd=cwd, variables={"problem": problem, "method": "vd3x" if args else tag,
                     "nchunk": nchunk, "chunk": chunk, "dumpevery": 100})
    assert res.ok, res.stdout[-2000:]
    text = res.stdout
    nloc = [tuple(map(float, s[1:])) for s in rb.STAT.findall(text) if s[0] == "Nlocal"]
    ngh = [tuple(map(float, s[1:])) for s in rb.STAT.findall(text) if s[0] == "Nghost"]
    loops = [float(m[0]) for m in rb.LOOP.findall(text)]
    imb = [hi / ave for ave, hi, lo in nloc]
    mv = rb.moved(rb.owners(cwd / "owners.dump"))
    rows = [r for b in res.thermo for r in b]
    cost = rows[-1].get("f_bal[6]", float("nan")) if args else float("nan")
    out = dict(imb_mean=np.mean(imb), imb_final=imb[-1], imb_late=np.mean(imb[2:]), ghost=np.mean([g[1] for g in ngh]),
               moved_all=np.mean(mv), moved_late=np.mean(mv[6:]), loop=sum(loops), cost=cost,
               costpct=100 * cost / sum(loops))
    print(problem, tag, args, " ".join(f"{k}={v:.3f}" for k, v in out.items()), flush=True)
    print("   moved", mv, "\n   imb", [round(x, 3) for x in imb], flush=True)
    print("   ghost max", [round(g[1]) for g in ngh], flush=True)
    print("   ghost mean", [round(g[0]) for g in ngh], f"mean {np.mean([g[0] for g in ngh]):.1f}", flush=True)
    return out

if __name__ == "__main__":
    argv, opt = sys.argv[1:], {"nchunk": 10, "seed": None, "jitter": None, "vd3": None}
    while argv[0].startswith("--"):
        key = argv[0][2:]
        opt[key], argv = (argv[1] if key == "vd3" else int(argv[1])), argv[2:]
    problem, tag = argv[0], argv[1]
    exp(problem, tag, " ".join(argv[2:]), **opt)
