"""Start LAMMPS (Python module of this checkout's build) with the project's plugins loaded."""
import os

from csph_vd3.paths import plugin_dir


def lammps(args=None, check=True, screen=False):
    """A lammps.lammps instance with LAMMPS_PLUGIN_PATH pointing at our plugins.

    Plugins in LAMMPS_PLUGIN_PATH are loaded at start and after every `clear`
    (src/PLUGIN/plugin.cpp:74-86), so no `plugin load` line is needed in inputs.
    screen=True keeps LAMMPS's own progress output on stdout.
    """
    os.environ["LAMMPS_PLUGIN_PATH"] = str(plugin_dir())
    if check:
        from csph_vd3.check_plugins import check as _check
        _check()
    from lammps import lammps as _lammps
    args = list(args or [])
    base = ([] if "-log" in args else ["-log", "none"]) + ["-nocite"] + ([] if screen else ["-screen", "none"])
    return _lammps(cmdargs=base + args)
