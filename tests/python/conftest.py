"""Shared fixtures of the Python module's tests: the build's command line and module, and one plan of the example
from each (the same seed) that several tests compare.

ctest runs these with PYTHONPATH=<build>/python, ARENA_CLI=<build>/arena and ARENA_SOURCE_DIR set (python/CMakeLists.txt).
"""

import json
import os
import pathlib
import subprocess

import pytest

import arena

SOURCE = pathlib.Path(os.environ.get("ARENA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLE = SOURCE / "examples" / "powerline.yaml"
SEED = 7


def cli_path():
    path = os.environ.get("ARENA_CLI")
    if not path:
        pytest.fail("ARENA_CLI is not set: run the tests through ctest (or set it to the build's arena)")
    return path


def run_cli(*args, check=True):
    """Runs `arena ARGS...`; returns the completed process (stdout and stderr as text)."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"arena {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
    return done


def cli_error(*args):
    """The one-line message `arena ARGS...` prints for bad input (exit 2), without its `arena: error: ` prefix."""
    done = run_cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("arena: error: ")
    return line[len("arena: error: "):]


@pytest.fixture(scope="session")
def example():
    return arena.load_scenario(EXAMPLE)


@pytest.fixture(scope="session")
def environment(example):
    return arena.build_environment(example)


@pytest.fixture(scope="session")
def cli_plan(tmp_path_factory):
    """`arena plan` of the example: the folder holding its result.json and trajectory.csv, and the document."""
    out = tmp_path_factory.mktemp("cli_plan")
    run_cli("plan", EXAMPLE, "--seed", SEED, "--threads", 1, "--no-report", "-q", "--out", out)
    with open(out / "result.json") as f:
        return out, json.load(f)


@pytest.fixture(scope="session")
def python_plan(example):
    """arena.plan of the example with the command line's seed (its own environment, as `arena plan` builds it)."""
    return arena.plan(example, seed=SEED, threads=1)
