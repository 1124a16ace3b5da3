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
