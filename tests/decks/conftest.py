"""Shared set-up of the deck tests: the plugin-enabled LIGGGHTS under test and the helpers of
inputs/verify/run_cases.py (the same functions that the verification run uses)."""
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "inputs", "verify"))


@pytest.fixture(scope="session")
def liggghts():
    path = os.environ.get("WETGRAN_LIGGGHTS", os.path.join(ROOT, "build", "liggghts"))
    if not os.access(path, os.X_OK):
        pytest.fail("no plugin-enabled liggghts at {} (build it, or set WETGRAN_LIGGGHTS)".format(path))
    return path
