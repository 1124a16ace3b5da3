"""Where this checkout's build lives (cmake/setup.sh writes it all under <repo>/build)."""
import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BUILD = REPO / "build"
LMP = BUILD / "lmp"
VENV_PYTHON = BUILD / "venv" / "bin" / "python"
POTENTIALS = REPO / "potentials"
EXAMPLES = REPO / "examples"


def plugin_dir() -> Path:
    """The folder the plugins are loaded from: $LAMMPS_PLUGIN_PATH if set, else build/plugins."""
    env = os.environ.get("LAMMPS_PLUGIN_PATH")
    return Path(env) if env else BUILD / "plugins"


def lammps_paths() -> dict:
    """LAMMPS_SRC and LAMMPS_BUILD of this checkout, as written by cmake/setup.sh."""
    out = {}
    for line in (BUILD / "paths.sh").read_text().splitlines():
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip().strip('"')
    return out


def run_env(extra: dict | None = None) -> dict:
    """Environment for running build/lmp: plugins from plugin_dir(), Open MPI allowed as root
    and oversubscribed (tests run 4 ranks on 2 cores)."""
    env = dict(os.environ)
    env["LAMMPS_PLUGIN_PATH"] = str(plugin_dir())
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env.setdefault("OMP_NUM_THREADS", "1")
    if extra:
        env.update(extra)
    return env
