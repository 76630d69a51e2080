"""The scripts of examples/python run and write their figures."""

import os
import subprocess
import sys
import tempfile

import pytest

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")
SCRIPTS = {"time_and_energy_optimal.py": "time_and_energy_optimal.png", "b_init_sweep.py": "b_init_sweep.png",
           "solver_comparison.py": "solver_comparison.png"}


@pytest.mark.parametrize("script", sorted(SCRIPTS))
def test_example_writes_its_png(script):
    pytest.importorskip("matplotlib")
    if script == "solver_comparison.py":
        pytest.importorskip("pandas")
    with tempfile.TemporaryDirectory() as folder:
        completed = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), folder], capture_output=True,
                                   text=True)
        assert completed.returncode == 0, completed.stderr
        png = os.path.join(folder, SCRIPTS[script])
        with open(png, "rb") as file:
            assert file.read(8) == b"\x89PNG\r\n\x1a\n"
        assert os.path.getsize(png) > 10_000


def test_every_example_is_run():
    scripts = {name for name in os.listdir(EXAMPLES) if name.endswith(".py") and not name.startswith("_")}
    assert scripts == set(SCRIPTS)


def test_benchmark_runs():
    script = os.path.join(SOURCE_DIR, "benchmarks", "python", "bench_python.py")
    completed = subprocess.run([sys.executable, script, "5", "4"], capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    assert "overhead" in completed.stdout and "speed-up" in completed.stdout
