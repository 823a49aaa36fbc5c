"""Shared fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt gives
SMOOTHBENCH_CLI, the smoothbench executable of the same build, and PYTHONPATH=<build>/python)."""
import json
import os
import pathlib
import subprocess

import pytest

import smoothbench


@pytest.fixture(scope="session")
def source_dir() -> pathlib.Path:
    return pathlib.Path(smoothbench._core.source_directory)


@pytest.fixture(scope="session")
def corpus_dir(source_dir) -> pathlib.Path:
    return source_dir / "data" / "scenarios"


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("SMOOTHBENCH_CLI")
    if not path:
        pytest.fail("SMOOTHBENCH_CLI must name the smoothbench executable (ctest sets it)")
    return path


def run_cli(cli, *args):
    """The executable's exit code and its JSON output (None when stdout is empty)."""
    done = subprocess.run([cli, *args], capture_output=True, text=True, check=False)
    return done.returncode, (json.loads(done.stdout) if done.stdout.strip() else None), done.stderr
