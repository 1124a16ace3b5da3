"""The per-rank statistics LAMMPS prints after every run: the loop time and the histograms of
owned atoms (Nlocal), ghosts (Nghost) and neighbour pairs (Neighs) over the ranks, as ave / max /
min. A run cut into chunks (`run N` repeated) gives them over time; the benchmarks of bench/vd3
and the jet scene (examples/csph_jet_vd3) read them so.

    chunks(stdout) -> [{"loop": s, "procs": P, "steps": n, "Nlocal": (ave, max, min), ...}, ...]
"""
import re

STAT = re.compile(r"^(Nlocal|Nghost|Neighs):\s+(\S+) ave\s+(\S+) max\s+(\S+) min", re.M)
LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", re.M)


def chunks(text: str) -> list[dict]:
    """One record per run of a LAMMPS output: its loop time, ranks and steps, and the
    (ave, max, min) of each histogram printed after its loop line (before the next run's)."""
    loops = list(LOOP.finditer(text))
    out = []
    for i, m in enumerate(loops):
        end = loops[i + 1].start() if i + 1 < len(loops) else len(text)
        rec = {"loop": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3))}
        for name, ave, most, least in STAT.findall(text, m.end(), end):
            rec[name] = (float(ave), float(most), float(least))
        out.append(rec)
    return out
