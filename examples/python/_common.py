"""What the examples share: the source tree's folders and where PNGs go
(the first argument, else CATCHOPT_EXAMPLE_OUT, else the working directory)."""

import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only: the examples also run headless in the tests

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
REFERENCE = os.path.join(SOURCE_DIR, "experiments", "reference.yaml")


def output_path(name):
    folder = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("CATCHOPT_EXAMPLE_OUT", ".")
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)
