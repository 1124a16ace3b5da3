"""Running a verification case and measuring it: final state from a LAMMPS dump, L1 errors
against an exact solution, run time from LAMMPS's own "Loop time" line."""
import re
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from csph_vd3.errors import l1  # noqa: F401  (the one L1 definition; re-exported to the cases)
from csph_vd3.runner import run_lammps

_LOOP = re.compile(r"Loop time of\s+(\S+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms")
_MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes")


@dataclass
class Measurement:
    """One run of one case: L1 errors (dict over 'rho', 'u', 'p' or a case's own keys), the
    time spent in LAMMPS's run loop (wall, s), particles, steps, the time reached, and the
    final profile (arrays in `profile`: x, rho, u, p and the exact values rho_ex, u_ex, p_ex
    at the same x, sorted by x)."""
    case: str
    method: str
    resolution: int
    particles: int
    steps: int
    wall: float
    l1: dict
    t_final: float
    nprocs: int = 1
    process_wall: float = 0.0
    memory_mb: float = 0.0
    extra: dict = field(default_factory=dict)
    profile: dict = field(default_factory=dict, repr=False)
    log: str = field(default="", repr=False)

    def row(self):
        """A flat dict for tables."""
        out = {"case": self.case, "method": self.method, "resolution": self.resolution,
               "particles": self.particles, "steps": self.steps, "wall_s": self.wall,
               "t_final": self.t_final}
        out.update({f"L1_{k}": v for k, v in self.l1.items()})
        out.update(self.extra)
        return out


class RunError(RuntimeError):
    pass


def read_dump(path):
    """Last snapshot of a LAMMPS text dump (custom style): dict column -> numpy array, plus
    the timestep under key '_step'."""
    lines = Path(path).read_text().splitlines()
    starts = [i for i, ln in enumerate(lines) if ln.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise RunError(f"no snapshot in {path}")
    i0 = starts[-1]
    step = int(lines[i0 + 1])
    n = int(lines[i0 + 3])
    k = i0 + 4
    while not lines[k].startswith("ITEM: ATOMS"):
        k += 1
    cols = lines[k].split()[2:]
    data = np.array([ln.split() for ln in lines[k + 1:k + 1 + n]], dtype=float).reshape(n, len(cols))
    out = {c: data[:, j] for j, c in enumerate(cols)}
    out["_step"] = step
    return out


def run_input(text, nprocs=1, cwd=None, timeout=1800):
    """Run an input with build/lmp; returns (Result, folder, process wall time).  The input
    must write its final state with `write_dump ... final.dump`."""
    folder = Path(cwd) if cwd else Path(tempfile.mkdtemp(prefix="csph-case-"))
    t0 = time.perf_counter()
    res = run_lammps(text, nprocs=nprocs, cwd=folder, timeout=timeout)
    wall = time.perf_counter() - t0
    if not res.ok:
        text = (res.stdout + res.stderr).splitlines()
        errs = [ln for ln in text if "ERROR" in ln and "ORTE" not in ln]
        tail = "\n".join(text[-15:] + errs[-1:])
        raise RunError(f"LAMMPS failed in {folder}:\n{tail}")
    return res, folder, wall


def loop_stats(stdout):
    """(loop wall time summed over all runs, steps, atoms, nprocs, memory MB/rank) of a log."""
    hits = _LOOP.findall(stdout)
    if not hits:
        raise RunError("no 'Loop time' line in the LAMMPS output")
    wall = sum(float(h[0]) for h in hits)
    steps = sum(int(h[2]) for h in hits)
    mem = _MEM.findall(stdout)
    return wall, steps, int(hits[-1][3]), int(hits[-1][1]), float(mem[-1]) if mem else 0.0


def final_time(stdout, default):
    """Simulated time at the end: the 'CASE_FINAL_TIME' line adaptive-step inputs print (fix
    halt ends the run between thermo lines), else the nominal end time of fixed-step runs."""
    hits = re.findall(r"^CASE_FINAL_TIME (\S+)", stdout, re.M)
    return float(hits[-1]) if hits else float(default)
