"""Where the tests find the project: the specs, the built module (on
PYTHONPATH, set by ctest) and the Robotarium simulator (LTL2CBF_RPS_DIR)."""
import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SPECS = os.path.join(ROOT, "specs")
RPS_DIR = os.environ.get("LTL2CBF_RPS_DIR", os.path.join(ROOT, "..", "shared", "vendor", "robotarium_python_simulator"))


def spec(name):
    return os.path.join(SPECS, name)


@pytest.fixture
def rps():
    """The Robotarium simulator, or a skip saying where it was looked for."""
    if not os.path.exists(os.path.join(RPS_DIR, "rps", "robotarium.py")):
        pytest.skip("the Robotarium simulator (rps) is not at %s (set LTL2CBF_RPS_DIR)" % RPS_DIR)
    if RPS_DIR not in sys.path:
        sys.path.insert(0, RPS_DIR)
    os.environ.setdefault("MPLBACKEND", "Agg")
    import rps.robotarium as robotarium
    return robotarium
