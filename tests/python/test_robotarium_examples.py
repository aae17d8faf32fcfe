"""examples/robotarium/ run in the Robotarium's simulator (rps) as its users
run them: the module's script from the project root, the portable one as a
submission (the script, portable.py and plan.json in one folder). Every pose
rps steps through is recorded, and the mission's guarantees are recomputed
from them, not taken from ltl2cbf."""
import contextlib
import io
import os
import runpy
import shutil

import numpy as np
import pytest

import ltl2cbf
from conftest import ROOT, spec


def run_in_rps(robotarium, script, cwd):
    poses = []
    original_step, original_init = robotarium.Robotarium.step, robotarium.Robotarium.__init__

    def step(self):
        if getattr(self, "_ltl2cbf_recording", False):  # not rps's own drive to the initial conditions
            poses.append(self._poses.copy())
        original_step(self)

    def init(self, *args, **kwargs):
        kwargs["show_figure"] = False  # headless; the scripts run the same with a figure
        original_init(self, *args, **kwargs)
        self._ltl2cbf_recording = True

    robotarium.Robotarium.step, robotarium.Robotarium.__init__ = step, init
    here, out = os.getcwd(), io.StringIO()
    try:
        os.chdir(cwd)
        with contextlib.redirect_stdout(out):
            g = runpy.run_path(script, run_name="__main__")
    finally:
        os.chdir(here)
        robotarium.Robotarium.step, robotarium.Robotarium.__init__ = original_step, original_init
    return g, np.array(poses), out.getvalue()


def check_run(g, poses, printed):
    r, ctl = g["r"], g["ctl"]
    assert len(poses) == 6000
    assert ctl.cycles_completed >= 6, printed
    assert not r._errors, r._errors  # no robots too close, none outside, no actuator limit exceeded
    assert "No errors or warnings in your simulation!" in printed
    # Recomputed from rps's poses: the paper's connectivity h ≥ 0 at the
    # controlled points and no controlled point in O, at every step.
    plan = ltl2cbf.compile(spec("paper.ltl"), robotarium=True, formulation="distance")
    pts = poses[:, :2, :] + 0.05 * np.stack([np.cos(poses[:, 2, :]), np.sin(poses[:, 2, :])], axis=1)
    link = (pts[:, 0, 1] + 0.8) ** 2 + 0.2 - (pts[:, 0, 1] - pts[:, 0, 0]) ** 2 - (pts[:, 1, 1] - pts[:, 1, 0]) ** 2
    assert link.min() >= 0, link.min()
    q = ((pts[:, 0, :] - 0.3) / 0.3) ** 2 + (pts[:, 1, :] / 0.35) ** 2  # O: centre (0.3, 0), axes (0.3, 0.35)
    assert q.min() > 1, q.min()
    # The bodies (GRITSbot discs, 0.025 m ahead of the pose) never overlap O either.
    centres = poses[:, :2, :] + 0.025 * np.stack([np.cos(poses[:, 2, :]), np.sin(poses[:, 2, :])], axis=1)
    for c in centres[:: 10]:
        for i in range(2):
            assert plan.value("r%d.O" % (i + 1), c) < 0
    return link.min()


def test_module_script_in_rps(rps):
    g, poses, printed = run_in_rps(rps, os.path.join(ROOT, "examples", "robotarium", "paper_module.py"), ROOT)
    check_run(g, poses, printed)


def test_portable_submission_in_rps(rps, tmp_path):
    shutil.copy(os.path.join(ROOT, "examples", "robotarium", "paper_portable.py"), tmp_path)
    shutil.copy(ltl2cbf.portable.__file__ if hasattr(ltl2cbf, "portable") else
                os.path.join(os.path.dirname(ltl2cbf.__file__), "portable.py"), tmp_path / "portable.py")
    plan = ltl2cbf.compile(spec("paper.ltl"), robotarium=True, formulation="distance")
    (tmp_path / "plan.json").write_text(plan.to_json())
    import sys
    sys.path.insert(0, str(tmp_path))
    try:
        g, poses, printed = run_in_rps(rps, str(tmp_path / "paper_portable.py"), tmp_path)
    finally:
        sys.path.remove(str(tmp_path))
    check_run(g, poses, printed)


def test_the_python_docs_show_the_module_script_as_it_is():
    script = open(os.path.join(ROOT, "examples", "robotarium", "paper_module.py")).read()
    code = script.split('"""', 2)[2].strip()
    assert code in open(os.path.join(ROOT, "docs", "python.md")).read()
