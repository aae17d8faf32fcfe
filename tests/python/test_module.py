"""The compiled module: compile, load, Plan, Executor, Monitor, simulate."""
import json
import os
import re

import numpy as np
import pytest

import ltl2cbf
from conftest import ROOT, spec


@pytest.fixture(scope="module")
def paper():
    return ltl2cbf.compile(spec("paper.ltl"))


@pytest.fixture(scope="module")
def gritsbots():
    return ltl2cbf.compile(spec("paper_unicycles.ltl"))


def test_plan_names_and_problems(paper):
    assert paper.name == "paper"
    assert paper.agents == ["r1", "r2"]
    assert paper.regions == ["A", "B", "C", "O"]
    assert paper.constraints == ["link"]
    assert paper.propositions == ["r1.A", "r2.B", "r1.C", "r2.C", "link", "r1.O", "r2.O"]
    assert paper.dynamics == ["single_integrator"] * 2
    problems = paper.problems
    assert [p["in_cycle"] for p in problems] == [False, True, True]
    assert [g["proposition"] for g in problems[0]["goal"]] == ["r1.A", "r2.B"]
    assert {(s["proposition"], s["sense"]) for s in problems[0]["safe"]} == {("link", True), ("r1.O", False),
                                                                            ("r2.O", False)}
    assert all(p["time_bound"] > 0 and p["reach_rate"] > 0 for p in problems)
    assert paper.parameters["formulation"] == "paper"


def test_values_and_initial_poses(paper):
    poses = paper.initial_poses()
    assert poses.shape == (3, 2)
    np.testing.assert_allclose(poses[:2], [[-1.3, -1.0], [-0.5, -0.6]])
    # Connectivity at the start: (−1.0 + 0.8)² + 0.2 − (0.3² + 0.1²) = 0.14; A's centre has h = 1.
    assert paper.value("link", poses[:2]) == pytest.approx(0.14, abs=1e-12)
    assert paper.value("r1.A", np.array([[0.9, 0.0], [0.7, 0.0]])) == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(KeyError, match="no proposition 'r3.A'"):
        paper.value("r3.A", poses[:2])
    with pytest.raises(ValueError, match="2×2 array"):
        paper.value("link", np.zeros(4))


def test_compile_text_and_overrides():
    text = open(spec("paper.ltl")).read()
    plan = ltl2cbf.compile(text, dt=0.033, formulation="distance", collisions=False)
    assert plan.dt == 0.033
    assert plan.parameters["formulation"] == "distance"
    assert plan.parameters["collisions"] is False
    assert ltl2cbf.compile(spec("paper.ltl"), robotarium=True).dynamics == ["unicycle"] * 2


def test_errors_carry_the_located_diagnostic():
    with pytest.raises(ltl2cbf.Error) as e:
        ltl2cbf.compile(spec("paper.ltl"), dt=-1)
    assert "paper.ltl:8:12: error: dt must be positive, not -1" in str(e.value)
    assert "^~~~" in str(e.value)  # the caret under the value
    with pytest.raises(ltl2cbf.Error, match=r"mission.ltl:3:9: error: unknown atomic proposition .r1.Nowhere."):
        ltl2cbf.compile("workspace [-1, 1] x [-1, 1]\nagent r1 single_integrator at (0, 0)\nspec: F r1.Nowhere\n")
    with pytest.raises(ltl2cbf.Error, match="unknown parameter 'speed'"):
        ltl2cbf.compile(spec("paper.ltl"), speed=1)
    with pytest.raises(ltl2cbf.Error, match="cannot read 'no/such.ltl': no such file"):
        ltl2cbf.compile("no/such.ltl")
    with pytest.raises(TypeError):
        ltl2cbf.compile(spec("paper.ltl"), dt=[1])
    assert issubclass(ltl2cbf.Error, ValueError)


def test_to_json_and_load_round_trip(paper, tmp_path):
    text = paper.to_json()
    assert json.loads(text)["schema"] == "ltl2cbf-plan"
    path = tmp_path / "plan.json"
    path.write_text(text)
    loaded = ltl2cbf.load(path)
    assert loaded.to_json() == text
    assert loaded.propositions == paper.propositions
    edited = json.loads(text)
    edited["problems"]["cycle"][0]["safe"] = []  # some trace could now leave the connectivity set
    path.write_text(json.dumps(edited))
    with pytest.raises(ltl2cbf.Error, match="does not prove its formula"):
        ltl2cbf.load(path)
    assert "problem" in paper.summary().lower()


def test_executor_steps_points_and_unicycles(paper, gritsbots):
    ctl = ltl2cbf.Executor(paper)
    u, status = ctl.step(paper.initial_poses()[:2])
    assert u.shape == (2, 2) and isinstance(status, ltl2cbf.Status) and status == ltl2cbf.Status.TRACKING
    u_nom = np.array([[0.1, 0.0], [0.0, 0.1]])
    u2, _ = ctl.step(paper.initial_poses()[:2], u_nom)
    assert not np.allclose(u, u2)
    bad = paper.initial_poses()[:2].copy()
    bad[0, 1] = np.nan
    u, status = ctl.step(bad)
    assert status == ltl2cbf.Status.INVALID_INPUT and not u.any()
    with pytest.raises(ValueError, match="points must be a 2×2 array"):
        ctl.step(np.zeros((3, 2)))
    g = ltl2cbf.Executor(gritsbots)
    dxu, status = g.step_unicycle(gritsbots.initial_poses())
    assert dxu.shape == (2, 2)
    # Within the GRITSbots' wheel limits: |v ± ω·L/2| / r ≤ 0.2 / 0.016.
    assert np.all(np.abs(dxu[0]) + np.abs(dxu[1]) * 0.055 <= 0.2 + 1e-12)
    assert g.problem == 0 and g.cycles_completed == 0


def test_unicycle_steps_of_single_integrators_warn(paper):
    ctl = ltl2cbf.Executor(paper)
    with pytest.warns(UserWarning, match="r1, r2 are single integrators.*robotarium=True"):
        dxu, _ = ctl.step_unicycle(paper.initial_poses())
    u, _ = ltl2cbf.Executor(paper).step(paper.initial_poses()[:2])
    np.testing.assert_allclose(dxu, u)  # (u_x, u_y), as documented


def test_executor_runs_cycles_and_resets(gritsbots):
    ctl = ltl2cbf.Executor(gritsbots)
    poses = gritsbots.initial_poses()
    dt = gritsbots.dt
    for _ in range(3000):
        dxu, _ = ctl.step_unicycle(poses)
        poses = poses + dt * np.vstack([dxu[0] * np.cos(poses[2]), dxu[0] * np.sin(poses[2]), dxu[1]])
        if ctl.cycles_completed >= 2:
            break
    assert ctl.cycles_completed >= 2
    ctl.reset()
    assert ctl.problem == 0 and ctl.cycles_completed == 0


def test_simulate_returns_arrays(gritsbots):
    r = ltl2cbf.simulate(gritsbots, cycles=2)
    assert r.ok and r.cycles == 2 and r.stop_reason == "cycles_completed"
    k = len(r.t)
    assert r.poses.shape == (k, 3, 2) and r.h.shape == (k, 7) and r.problem.shape == (k,)
    assert r.h[:, 4].min() >= 0 and r.h[:, 5:].max() < 0  # link kept, O never entered
    assert r.min_h[4] >= 0 and r.actuator_exceedances == 0
    assert set(np.unique(r.status)) <= {int(s) for s in ltl2cbf.Status}


def test_monitor_agrees_with_simulate_and_catches_violations(gritsbots):
    r = ltl2cbf.simulate(gritsbots, cycles=1, substeps=1)
    mon = ltl2cbf.Monitor(gritsbots)
    for t, poses, problem in zip(r.t, r.poses, r.problem):
        assert mon.observe(t, poses, int(problem))
    assert mon.ok and mon.trace_in_automaton and not mon.violations
    np.testing.assert_allclose(mon.h, r.h[-1], atol=1e-12)
    assert mon.min_body_gap > 0
    inside_o = np.array([[0.25, -1.0], [0.0, -0.6], [0.0, 0.0]])
    assert not mon.observe(r.t[-1] + 0.033, inside_o, int(r.problem[-1]))
    text = " ".join(v for _, v in mon.violations)
    assert "!r1.O was required" in text and "overlapped region O" in text
    with pytest.raises(ValueError, match="does not exist"):
        mon.observe(0.0, inside_o, 99)
    with pytest.raises(ValueError, match="is a unicycle"):
        mon.observe(0.0, inside_o[:2], 0)


def test_simulate_replans_for_events():
    """A door closed on the way (docs/replanning.md): the run replans from
    where it is and completes its cycles; bad events raise ltl2cbf.Error with
    the located text."""
    path = os.path.join(ROOT, "tests", "replan", "two_doors.ltl")
    plan = ltl2cbf.compile(path)
    r = ltl2cbf.simulate(plan, cycles=2, events=[(3.0, "block", "DoorLow")])
    assert r.ok and r.cycles == 2
    assert len(r.replans) == 1 and r.replans[0]["ok"] and r.replans[0]["event"] == "3.0 block DoorLow"
    after = r.t >= 3.0
    in_door = (np.abs(r.poses[:, 0, 0]) <= 0.1) & (r.poses[:, 1, 0] >= -0.5) & (r.poses[:, 1, 0] <= -0.1)
    assert not np.any(in_door & after)
    with pytest.raises(ltl2cbf.Error, match=r"<events>:1:9: error: no region named 'Nowhere'"):
        ltl2cbf.simulate(plan, events="3 block Nowhere\n")
    with pytest.raises(TypeError):
        ltl2cbf.simulate(plan, events=[(3.0, "block")])


def test_a_stall_in_a_users_loop_sets_the_goal_aside():
    """pinned.ltl: r2, kept to Bay, pins r1 in the corridor to A. The executor
    sees the stall, sets r1.A aside from there and the loop goes on to B on the
    new plan; with replan_on_stall=False the stall stays."""
    plan = ltl2cbf.compile(os.path.join(ROOT, "tests", "replan", "pinned.ltl"))
    for replan_on_stall in (True, False):
        ex = ltl2cbf.Executor(plan, replan_on_stall=replan_on_stall)
        x = plan.initial_poses()[:2, :].copy()
        statuses = []
        for _ in range(4000):
            u, status = ex.step(x)
            statuses.append(status)
            x = x + u * plan.dt
            if ex.cycles_completed >= 1:
                break
        in_b = np.hypot(x[0, 0] + 1.4, x[1, 0] + 0.8) < 0.15
        if replan_on_stall:
            assert ex.replans == 1 and ex.current_plan is not plan
            assert ex.cycles_completed >= 1 and in_b
        else:
            assert ex.replans == 0 and not in_b and statuses[-1] == ltl2cbf.Status.STALLED
    result = ltl2cbf.simulate(plan, cycles=2)
    assert result.ok and [r["event"] for r in result.replans] == ["stall in R1 (r1.A set aside)"]
    assert result.plan[0] == 0 and result.plan[-1] == 1 and result.replans[0]["lasso"].startswith("r1.B")
    assert not ltl2cbf.simulate(plan, cycles=2, max_time=60, replan_on_stall=False).ok


def test_an_obstacle_added_in_a_users_loop_is_kept_out_of():
    """add_obstacle takes a region as a mission file writes it: the robot keeps
    out of it (through DoorHigh), open() clears it, a bad one is located."""
    plan = ltl2cbf.compile(os.path.join(ROOT, "tests", "replan", "two_doors.ltl"))
    ex = ltl2cbf.Executor(plan)
    x = np.array([[-1.2], [-0.3]])
    inside = 0
    for k in range(6000):
        if k == 300:
            assert ex.add_obstacle("Crate box x [-0.1, 0.1] y [-0.45, -0.15]")
            assert "r1.Crate" in ex.current_plan.propositions
        u, status = ex.step(x)
        x = x + u * plan.dt
        inside += k >= 300 and -0.1 <= x[0, 0] <= 0.1 and -0.45 <= x[1, 0] <= -0.15
        if ex.cycles_completed >= 1:
            break
    assert ex.cycles_completed == 1 and inside == 0
    assert ex.open("Crate") and "r1.Crate" not in ex.current_plan.propositions
    with pytest.raises(ltl2cbf.Error, match=r"add_obstacle:1:45: error: the radius must be positive"):
        ex.add_obstacle("Ball circle center (0, 0) radius -1")
    result = ltl2cbf.simulate(plan, cycles=2, events=[(3.0, "obstacle", "Crate box x [-0.1, 0.1] y [-0.45, -0.15]")])
    assert result.ok and result.replans[0]["ok"]


def test_the_version_is_the_projects():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        version = re.search(r"project\(ltl2cbf VERSION ([0-9.]+)", f.read()).group(1)
    assert ltl2cbf.__version__ == version


def test_simulate_injects_faults_reproducibly():
    """Noise, delay, disturbance and lost steps as simulate --noise ...
    injects them: the same seed gives the same run, another seed another;
    bad values raise with the range."""
    plan = ltl2cbf.compile(os.path.join(ROOT, "specs", "paper_unicycles.ltl"))
    kw = dict(cycles=1, noise=0.005, heading_noise=0.01, delay=0.033, disturbance=0.01, drop=0.05)
    a = ltl2cbf.simulate(plan, seed=3, **kw)
    b = ltl2cbf.simulate(plan, seed=3, **kw)
    c = ltl2cbf.simulate(plan, seed=4, **kw)
    assert np.array_equal(a.poses, b.poses) and not np.array_equal(a.poses[:len(c.poses)], c.poses[:len(a.poses)])
    assert a.dropped_steps > 0 and ltl2cbf.simulate(plan, cycles=1).dropped_steps == 0
    bounded = dict(cycles=1, noise=0.01, heading_noise=0.0175, delay=0.033, disturbance=0.02, seed=2)
    assert not ltl2cbf.simulate(plan, **bounded).ok and ltl2cbf.simulate(plan, robust=True, **bounded).ok
    with pytest.raises(ValueError, match=r"delay must be in \[0, 10\] s, not -1"):
        ltl2cbf.simulate(plan, delay=-1)
    with pytest.raises(ValueError, match="noise_kind must be 'uniform' or 'gaussian'"):
        ltl2cbf.simulate(plan, noise_kind="pink")


def test_executor_replans_in_a_users_loop():
    """A script that steps the executor itself closes a door mid-run: the
    executor replans from where the robot is and the robot goes through the
    other door; with both closed there is no plan and the robot is sent zero."""
    plan = ltl2cbf.compile(os.path.join(ROOT, "tests", "replan", "two_doors.ltl"))
    ex = ltl2cbf.Executor(plan)
    with pytest.raises(ValueError, match="needs a step first"):
        ex.replan()
    x = np.array([[-1.2], [-0.3]])
    crossings = []
    for k in range(8000):
        if k == 300:
            assert ex.block("DoorLow") and not ex.holding
            assert "r1.DoorLow" in ex.current_plan.propositions and ex.current_plan is not plan
        u, status = ex.step(x)
        nxt = x + u * plan.dt
        if k >= 300 and (x[0, 0] < 0) != (nxt[0, 0] < 0):
            crossings.append(float(nxt[1, 0]))
        x = nxt
        if ex.cycles_completed >= 2:
            break
    assert ex.cycles_completed == 2
    assert crossings and all(0.4 <= y <= 0.8 for y in crossings)  # through DoorHigh
    assert not ex.block("DoorHigh") and ex.holding and "no route" in ex.replan_note
    u, status = ex.step(x)
    assert np.all(u == 0) and status == ltl2cbf.Status.STALLED
    with pytest.raises(ValueError, match="no region named 'Nowhere'"):
        ex.block("Nowhere")
    with pytest.raises(ValueError, match="no agent named 'r9'"):
        ex.lose("r9")
