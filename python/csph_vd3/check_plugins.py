"""Fail loudly unless every style that our plugin sources register is loaded by build/lmp.

LAMMPS only warns when `plugin load` fails and errors later with "Unrecognized ... style";
the run and test paths call this first so a broken plugin stops with a clear message.
The expected styles are read from the registration files (src/*/*_plugin.cpp):
every `plugin.style = "..."` followed by `plugin.name = "..."`.
"""
import re
import subprocess
import sys

from csph_vd3.paths import LMP, REPO, plugin_dir, run_env

_LOAD_FAILURE = re.compile(r"^(?:Open of file .* failed.*|Plugin symbol lookup failure.*)$", re.M)
_STYLE = re.compile(r'plugin\.style\s*=\s*"(\w+)"\s*;\s*plugin\.name\s*=\s*"([^"]+)"')


def expected_styles() -> set:
    found = set()
    for f in sorted((REPO / "src").glob("*/*_plugin.cpp")):
        found.update(_STYLE.findall(f.read_text()))
    return found


def loaded_styles() -> set:
    out = subprocess.run([str(LMP), "-log", "none", "-echo", "none", "-nocite"], input="plugin list\n",
                         capture_output=True, text=True, env=run_env(), timeout=60)
    if out.returncode != 0:
        raise RuntimeError(f"{LMP} failed (exit {out.returncode}):\n{out.stdout}\n{out.stderr}")
    failed = _LOAD_FAILURE.findall(out.stdout + out.stderr)
    if failed:  # LAMMPS only logs these (src/PLUGIN/plugin.cpp:100,113) and goes on
        raise RuntimeError("a plugin failed to load:\n" + "\n".join(failed))
    return set(re.findall(r"^\s*\d+:\s*(\w+) style plugin (\S+)", out.stdout, re.M))


def check() -> set:
    want = expected_styles()
    have = loaded_styles()
    missing = want - have
    if missing:
        raise RuntimeError(
            f"plugins in {plugin_dir()} do not provide: "
            + ", ".join(f"{k} {n}" for k, n in sorted(missing))
            + " (rebuild with cmake/setup.sh)")
    return have


if __name__ == "__main__":
    try:
        styles = check()
    except Exception as exc:  # noqa: BLE001 - the message is the point
        print(f"ERROR: {exc}", file=sys.stderr)
        sys.exit(1)
    print(f"{len(styles)} plugin styles loaded from {plugin_dir()}:")
    for kind, name in sorted(styles):
        print(f"  {kind} {name}")
