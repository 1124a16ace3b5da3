"""The scenes of examples/ that `./run.sh SCENE` runs at their default size: each prints its
observables against their references and its run time.

    build/venv/bin/python -m csph_vd3.main_job --list
    build/venv/bin/python -m csph_vd3.main_job csph_ejecta [--np N] [--var NAME VALUE ...]

A scene is an input examples/<name>/in.<name> (or a driver script of the example that runs its
stages, md_to_sph) whose run prints lines `TAG observable value unit
reference value ... difference value ...`; run_scene() runs it in a scratch folder (or --out) and
returns the parsed lines."""
import re
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from csph_vd3.paths import EXAMPLES, run_env
from csph_vd3.runner import Result, run_lammps


@dataclass(frozen=True)
class Scene:
    name: str
    what: str          # one line for --list
    tag: str           # prefix of the lines the input prints with its observables
    plot: str = ""     # the example's plot script, run in the scene's folder after the run
    driver: str = ""   # a Python script of the example that runs the scene (in place of in.<name>)
    # a Python script of the example that measures the observables from the run's records (its
    # TAG lines join the input's) and writes its figures, run in the scene's folder with the log
    # as its argument (so it is not also the plot script)
    observe: str = ""
    nprocs: int = 1    # the ranks of `./run.sh SCENE` without --np (the driver's --np)


# the shock tube is the main job itself (./run.sh with no scene); these are the example scenes
SCENES = {
    "csph_ejecta": Scene("csph_ejecta", "Mie-Grueneisen tin at 930 m/s onto a rigid wall, sinusoidal free "
                         "surface: free-surface velocity vs 2 up, jet (spike) velocity vs "
                         "Dimonte-Ramaprabhu, ejected mass", "EJECTA", "plot_ejecta.py"),
    "csph_flyer_plate": Scene("csph_flyer_plate", "Cu -> Cu at 1 km/s with von Mises strength: the "
                              "shocked normal stress vs the Hugoniot + 2Y/3", "FLYER",
                              "plot_flyer_plate.py"),
    "csph_taylor_bar": Scene("csph_taylor_bar", "Taylor bar, 42CrMo4 at 287 m/s, Johnson-Cook: final "
                             "length and diameter vs the Abaqus reference (in.machdyn_taylor_bar: "
                             "the same with MACHDYN)", "TAYLOR", "plot_taylor_bar.py"),
    "csph_b4c_lif": Scene("csph_b4c_lif", "B4C flyer -> B4C target -> LiF window at 1.4 km/s, JH-2: the "
                          "VISAR interface velocity, its HEL step and plateau vs the models' "
                          "references", "B4C_LIF", observe="visar.py"),
    "csph_spall": Scene("csph_spall", "Cu flyer at 400 m/s onto a Cu target with spall (1.5 GPa, fracture "
                        "time 100 ns): the free-surface pull-back and the spall strength it implies",
                        "SPALL", observe="pullback.py"),
    "csph_wire": Scene("csph_wire", "Al wire explosion: a hot compressed Mie-Grueneisen/Johnson-Cook "
                       "cylinder cavitates and fragments under the pair fracture rule rho0/1.1: "
                       "fragments, rms radial speed vs the energy balance", "WIRE",
                       "plot_wire.py", observe="observe.py"),
    "csph_gold_layer": Scene("csph_gold_layer", "a shock (PMMA at 1 km/s onto a rigid wall) through a "
                             "ballistically deposited layer of 9 um gold disks: shock speed in the layer, "
                             "transmitted shock speed and pressure vs the mixture-Hugoniot estimate",
                             "GOLD", "plot_gold_layer.py", observe="observe.py"),
    "md_to_sph": Scene("md_to_sph", "MD-to-SPH workflow: EAM copper Hugoniot (fix nphug) and cavitation "
                       "density by MD, fitted c0 s Gamma0 and f vs published, a CSPH flyer plate "
                       "with them", "MD2SPH", "plot_md_to_sph.py", "run_md_to_sph.py"),
    "csph_jet_vd3": Scene("csph_jet_vd3", "jets from a rough shocked tin surface under static, VD3 "
                          "Lagrangian (sigma 0) and VD3 balanced decompositions: work per rank on 8 "
                          "ranks, time per step on 2, speed-up vs the ideal max/mean", "JETVD3",
                          "plot_jet_vd3.py", "run_jet_vd3.py", nprocs=2),
    "csph_suspension": Scene("csph_suspension", "a piston shock (Ms 2.54) from a gas into a suspension of "
                             "water disks (phi 0.05, eta 0.75): reflected pressure, transmitted front speed "
                             "and relaxation length vs the dusty-gas estimates, the run without particles",
                             "SUSP", "plot_suspension.py", observe="observe.py"),
    "csph_sedov": Scene("csph_sedov", "2-D Sedov-Taylor blast (gamma 1.4): shock radius vs the exact "
                        "R(t) = xi0 (E t^2/rho0)^(1/4)", "SEDOV"),
}
SHOCK_TUBE = ("shock_tube", "the main job (./run.sh with no scene): LAMMPS SPH's shock3d.lmp and CSPH on its "
              "initial data, L1 errors vs the exact Riemann solution, run times, a PNG")


def listing() -> list[tuple[str, str]]:
    """(name, description) of every scene ./run.sh knows, the default first."""
    return [SHOCK_TUBE] + [(s.name, s.what) for s in SCENES.values()]


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse(stdout: str, tag: str) -> dict:
    """The tagged lines of a run: {'lines': [...], 'free-surface velocity': (value, reference), ...}
    for every line of the form `TAG <name> <value> ... reference <value> ...`, and 'run time'."""
    out = {"lines": [ln for ln in stdout.splitlines() if ln.startswith(tag + " ")]}
    for ln in out["lines"]:
        body = ln[len(tag) + 1:]
        m = re.match(rf"([a-zA-Z -]+?) ({_NUM})\b", body)
        if not m:
            continue
        name, value = m.group(1).strip(), float(m.group(2))
        ref = re.search(rf"\breference ({_NUM})", body)
        out[name] = (value, float(ref.group(1))) if ref else value
    return out


def _script(folder: Path, *argv) -> list[str]:
    """Run a Python script of the example in its folder; its non-empty output lines."""
    import subprocess
    import sys
    res = subprocess.run([sys.executable, *argv], cwd=folder, capture_output=True, text=True)
    return [ln for ln in (res.stdout + res.stderr).splitlines() if ln.strip()]


def _driver(work: Path, script: str, nprocs: int, variables: dict | None, timeout: float) -> Result:
    """Run the scene's driver script in its folder: --out out --np N --var NAME VALUE ..."""
    import subprocess
    import sys
    cmd = [sys.executable, script, "--out", "out", "--np", str(nprocs)]
    for k, v in (variables or {}).items():
        cmd += ["--var", str(k), str(v)]
    out = subprocess.run(cmd, cwd=work, capture_output=True, text=True, env=run_env(), timeout=timeout)
    return Result(out.returncode, out.stdout, out.stderr)


def plot(name: str, folder: Path) -> list[str]:
    """The scene's figures from the run in `folder` (its plot script's output lines)."""
    scene = SCENES[name]
    return _script(folder, scene.plot) if scene.plot else []


def run_scene(name: str, nprocs: int = 1, variables: dict | None = None, out: Path | None = None,
              screen: bool = False, timeout: float = 3600) -> dict:
    """Run examples/<name>/in.<name> (default size unless `variables`) on `nprocs` ranks in a copy of
    its folder (`out`, or a scratch folder that is removed); return parse() of its output plus
    'wall' (seconds of the whole LAMMPS process), 'ok', 'stdout' and 'folder' (None if scratch)."""
    scene = SCENES[name]
    src = EXAMPLES / name
    tmp = None
    if out is None:
        tmp = tempfile.TemporaryDirectory(prefix=f"scene-{name}-")
        work = Path(tmp.name) / name
    else:
        work = Path(out)
        if work.exists():
            shutil.rmtree(work)
    shutil.copytree(src, work, ignore=shutil.ignore_patterns("log.*", "*.png", "dump.*", "out"))
    try:
        t0 = time.perf_counter()
        if scene.driver:
            res = _driver(work, scene.driver, nprocs, variables, timeout)
        else:
            res = run_lammps((work / f"in.{name}").read_text(), nprocs=nprocs, cwd=work,
                             variables=variables, timeout=timeout, log="log.scene")
        wall = time.perf_counter() - t0
        if screen:
            print(res.stdout[-4000:] if res.ok else res.stdout[-4000:] + res.stderr[-2000:])
        found = parse(res.stdout, scene.tag)
        if scene.observe and res.ok:
            # observables measured from the run's records (a time series) by the example's script
            lines = [ln for ln in _script(work, scene.observe, "log.scene")
                     if ln.startswith(scene.tag + " ")]
            found.update({k: v for k, v in parse("\n".join(lines), scene.tag).items() if k != "lines"})
            found["lines"] = found["lines"] + lines
        if name == "csph_sedov" and res.ok:
            # the Sedov example prints no observable itself: its own script measures the shock
            # front from the dump (and writes out/sedov.png)
            found["lines"] = [f"SEDOV {ln}" for ln in _script(work, "sedov_radius.py")] + \
                [f"SEDOV run time {wall:.2f} s (LAMMPS process, {nprocs} rank(s))"]
        found.update(ok=res.ok, wall=wall, stdout=res.stdout, stderr=res.stderr,
                     folder=None if tmp else work)
        return found
    finally:
        if tmp is not None:
            tmp.cleanup()
