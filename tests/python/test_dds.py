"""ltl2cbf.dds.Controller: the DDS controller hosted in a Python process,
against robots, a clock and a monitor that are `ltl2cbf` processes of their
own (tests/dds/fleet_test.py's Team), all on 127.0.0.1 (loopback=True here,
CYCLONEDDS_URI for the processes) and on DDS domains of this test's own
(LTL2CBF_DDS_DOMAIN and the next)."""
import csv
import os
import signal
import subprocess
import sys
import threading

import pytest

import ltl2cbf
from ltl2cbf import dds
from conftest import ROOT, spec

sys.path.insert(0, os.path.join(ROOT, "tests", "dds"))
import fleet_test  # noqa: E402  (the processes' launcher)

TOOL = os.environ.get("LTL2CBF_TOOL", "")
DOMAIN = int(os.environ.get("LTL2CBF_DDS_DOMAIN", "211"))


@pytest.fixture(scope="module")
def five_robots():
    return ltl2cbf.compile(spec("five_robots.ltl"), robotarium=True)


def test_bad_options_raise_value_error(five_robots):
    for options in ({"pose_qos": "fast"}, {"cmd_qos": ""}, {"stale_after": -1}, {"stop_within": float("nan")},
                    {"pose_error": float("inf")}, {"domain": 500}, {"domain": -2}):
        with pytest.raises(ValueError):
            dds.Controller(five_robots, loopback=True, **options)
    with pytest.raises(TypeError):
        dds.Controller(None, loopback=True)
    with pytest.raises(ValueError, match="topic"):
        dds.Controller(five_robots, domain=DOMAIN + 1, loopback=True, pose_topic="no spaces {agent}")


def test_ctrl_c_stops_a_run_with_keyboard_interrupt(five_robots):
    # No robots: the controller waits for first poses (zero commands) until interrupted.
    ctl = dds.Controller(five_robots, domain=DOMAIN + 1, loopback=True)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ctl.run()
    timer.join()
    assert ctl.stats["waiting_steps"] > 0 and ctl.stats["steps"] == 0
    assert ctl.state["status"] == "waiting"


@pytest.mark.skipif(not TOOL, reason="LTL2CBF_TOOL (the ltl2cbf executable) is not set")
def test_controls_robots_as_ltl2cbf_run_does(five_robots, tmp_path):
    """five_robots on GRITSbots for 20 s of simulated time: a fleet process
    per robot, the clock keeper and the monitor; the controller here. The
    run is in lockstep with the clock, so it makes simulate's steps: the same
    problem at the same time, and the monitor sees nothing broken."""
    mission = spec("five_robots.ltl")
    team = fleet_test.Team(TOOL, mission, str(tmp_path), DOMAIN)
    try:
        team.start("monitor", "monitor", "--duration", "20")
        for agent in five_robots.agents:
            team.start("fleet_" + agent, "fleet", "--agents", agent)
        team.start("clock", "fleet", "--clock-only", "--publish-clock")
        ctl = dds.Controller(five_robots, domain=DOMAIN, loopback=True, use_sim_time=True)
        stats = ctl.run(duration=20)
        assert team.procs["monitor"].wait(timeout=60) == 0, team.output("monitor")
    finally:
        team.stop_all()
    report = team.output("monitor")
    assert "violations: 0" in report, report
    state = ctl.state
    assert stats["steps"] > 500 and stats["missed_deadlines"] == 0
    assert state["status"] != "waiting" and abs(state["t"] - 20) < 0.1
    # simulate's problem at the controller's last step.
    table = str(tmp_path / "simulate.csv")
    # (exit status 1: no cycle completes in 25 s; the CSV is what is compared)
    subprocess.run([TOOL, "simulate", mission, "--robotarium", "--time", "25", "--csv", table],
                   stdout=subprocess.DEVNULL, timeout=120)
    with open(table) as f:
        rows = [r for r in csv.DictReader(f)]
    at = min(rows, key=lambda r: abs(float(r["t"]) - state["t"]))
    assert abs(float(at["t"]) - state["t"]) < 1e-6
    assert int(at["problem"]) == state["problem"] == ctl.problem + 1
    assert ctl.problem >= 2, "20 s of five_robots passes two switches"
    assert "steps: " in ctl.summary()
