"""Shared fixtures of the Python tests: where the sources and the built CLI are (ctest sets
AFMPC_SOURCE_DIR and AFMPC_CLI; tests/python/CMakeLists.txt), and running the CLI."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AFMPC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def scenario_path(name: str) -> pathlib.Path:
    """A shipped scenario file, e.g. 'e2_tracking.yaml' or 'flight/f1_steps.yaml'."""
    return SOURCE_DIR / "scenarios" / name


@pytest.fixture
def cli(tmp_path):
    """Runs the built afmpc CLI in a fresh folder; returns the CompletedProcess (text)."""
    exe = os.environ.get("AFMPC_CLI")
    if not exe:
        pytest.skip("AFMPC_CLI is not set (ctest sets it to the built afmpc)")

    def run(*args, check=True):
        p = subprocess.run([exe, *map(str, args)], cwd=tmp_path, capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"afmpc {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    run.folder = tmp_path
    return run
