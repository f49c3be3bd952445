# The aglib tests run under CTest (tests/python/CMakeLists.txt), which puts the build tree's
# module on PYTHONPATH and names sotool in $SOTOOL.
import os
import pathlib
import subprocess

import pytest

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent.parent
OBJECTS = SOURCE / "tests" / "scenarios" / "objects"


def sotool(*arguments, cwd=HERE):
    """Runs sotool; returns (exit code, standard output, standard error)."""
    done = subprocess.run([os.environ["SOTOOL"], *map(str, arguments)], cwd=cwd, capture_output=True,
                          text=True, timeout=120)
    return done.returncode, done.stdout, done.stderr


@pytest.fixture
def ag():
    """aglib with a new, empty world."""
    import aglib
    aglib.reset()
    return aglib
