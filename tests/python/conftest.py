"""Fixtures of the Python module's tests, from the environment ctest sets (tests/CMakeLists.txt):
PROPLOAD_EXECUTABLE (the propload program), PROPLOAD_TABLE (the small test table, HDF5),
PROPLOAD_TABLE_V2 (a small table of format version 2),
PROPLOAD_SOURCE_DIR (the clone)."""
import json
import os
import subprocess

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set (run these tests through ctest)")
    return value


@pytest.fixture(scope="session")
def table_path():
    return _env("PROPLOAD_TABLE")


@pytest.fixture(scope="session")
def table_v2_path():
    return _env("PROPLOAD_TABLE_V2")


@pytest.fixture(scope="session")
def source_dir():
    return _env("PROPLOAD_SOURCE_DIR")


@pytest.fixture(scope="session")
def case_path(source_dir):
    return os.path.join(source_dir, "cases", "thesis_listing31", "case.xml")


@pytest.fixture(scope="session")
def cli():
    """Runs `propload COMMAND ... --json` and returns the parsed object (exit 0 or 1 accepted:
    1 only says that lookup flags were set)."""
    program = _env("PROPLOAD_EXECUTABLE")

    def run(*args):
        done = subprocess.run([program, *map(str, args), "--json"], capture_output=True, text=True)
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)

    return run
