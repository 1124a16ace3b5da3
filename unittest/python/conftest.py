"""Shared pytest fixtures: every test runs against this checkout's build (build/lmp,
build/plugins, the venv's lammps module) and fails loudly if a plugin style is missing."""
import pytest

from csph_vd3 import check_plugins
from csph_vd3.lmp import lammps
from csph_vd3.runner import run_lammps


@pytest.fixture(scope="session", autouse=True)
def plugins_loaded():
    return check_plugins.check()


@pytest.fixture
def lmp():
    """A fresh serial LAMMPS instance (Python module) with our plugins; closed afterwards."""
    inst = lammps(check=False)
    yield inst
    inst.close()


@pytest.fixture
def run(tmp_path):
    """run(input_text, nprocs=1, **kw): build/lmp in a temporary folder, thermo parsed."""
    def _run(text, nprocs=1, **kw):
        return run_lammps(text, nprocs=nprocs, cwd=kw.pop("cwd", tmp_path), **kw)
    return _run


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "long: a long scene (minutes); run only in the full set, CSPH_VD3_FULL=1 ./test.sh")


def pytest_collection_modifyitems(config, items):
    """Tests marked long are left out of the quick set (the test command, CI) unless CSPH_VD3_FULL
    is set: the same switch as the long example inputs of layer 3."""
    import os
    if os.environ.get("CSPH_VD3_FULL", "") not in ("", "0"):
        return
    skip = pytest.mark.skip(reason="long: run with CSPH_VD3_FULL=1")
    for item in items:
        if "long" in item.keywords:
            item.add_marker(skip)
