"""Shared fixtures: the catchopt program of the same build (CATCHOPT_PROGRAM)
and the source tree (CATCHOPT_SOURCE_DIR), both set by python/tests/CMakeLists.txt."""

import json
import math
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("CATCHOPT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
PROGRAM = os.environ.get("CATCHOPT_PROGRAM", "catchopt")
REFERENCE = os.path.join(SOURCE_DIR, "experiments", "reference.yaml")
CLOSED_LOOP = os.path.join(SOURCE_DIR, "experiments", "closed_loop.yaml")

# Fields of `catchopt solve --json` that are wall-clock times: they differ
# from run to run and are left out of the comparisons.
TIMING_KEYS = {"solve_ms", "setup_ms", "build_data_ms", "build_problem_ms", "oracle_ms", "timing_ms", "worker_ms"}


def run_cli(*arguments, check=True):
    completed = subprocess.run([PROGRAM, *arguments], capture_output=True, text=True)
    if check and completed.returncode != 0:
        raise AssertionError(f"catchopt {' '.join(arguments)}: exit {completed.returncode}: {completed.stderr}")
    return completed


def cli_json(*arguments):
    return json.loads(run_cli(*arguments, "--json").stdout)


def without_timings(value):
    """value with every timing field removed, at any depth."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMING_KEYS and not k.endswith("_ms")}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def close(a, b, tolerance=1e-12):
    """a and b equal to tolerance, relative to max(1, |b|); NaN equals NaN
    and JSON's null (which is how the CLI writes NaN)."""
    a = math.nan if a is None else a
    b = math.nan if b is None else b
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= tolerance * max(1.0, abs(b))


@pytest.fixture(scope="session")
def catchopt():
    import catchopt as module

    return module
