"""The portable executor (python/ltl2cbf/portable.py) against the C++ one,
step for step on the same states: the C++ executor drives the robots and the
portable one is asked at every state the robots pass through."""
import ast
import json
import os

import numpy as np
import pytest

import ltl2cbf
from ltl2cbf import portable
from conftest import spec


def lockstep(plan, unicycles, cycles=1, max_steps=40000):
    """Runs both until the C++ executor completes `cycles` cycles; returns the worst input difference and steps."""
    cpp = ltl2cbf.Executor(plan)
    py = portable.PortableExecutor(plan.to_json())
    poses = plan.initial_poses().copy()
    np.testing.assert_array_equal(py.initial_poses(), poses)
    worst, steps, dt = 0.0, 0, plan.dt
    while cpp.cycles_completed < cycles and steps < max_steps:
        if unicycles:
            (u1, s1), (u2, s2) = cpp.step_unicycle(poses), py.step_unicycle(poses)
        else:
            (u1, s1), (u2, s2) = cpp.step(poses[:2]), py.step(poses[:2])
        worst = max(worst, float(np.abs(u1 - u2).max()))
        assert int(s1) == s2, "step %d: status %s against %s" % (steps, s1, s2)
        assert (cpp.problem, cpp.cycles_completed) == (py.problem, py.cycles_completed), "step %d" % steps
        if unicycles:  # exact arcs are not needed: both see the same poses
            poses = poses + dt * np.vstack([u1[0] * np.cos(poses[2]), u1[0] * np.sin(poses[2]), u1[1]])
        else:
            poses[:2] += dt * u1
        steps += 1
    assert cpp.cycles_completed >= cycles, "no full cycle in %d steps" % max_steps
    return worst, steps


def test_paper_plan_over_a_full_cycle_within_1e9():
    # The paper's plan as published (single integrators at 100 Hz, its
    # quadratic ellipses): the prefix and one full cycle, ~33 000 steps.
    worst, steps = lockstep(ltl2cbf.compile(spec("paper.ltl")), unicycles=False)
    assert worst <= 1e-9, worst
    assert steps > 30000


@pytest.mark.parametrize("name,robotarium", [("paper_unicycles.ltl", False), ("reach_avoid.ltl", True),
                                             ("shapes.ltl", True), ("five_robots.ltl", True),
                                             ("pickup_delivery.ltl", True), ("obstacle_beside_route.ltl", True)])
def test_gritsbot_plans_with_routes_polygons_and_half_planes(name, robotarium):
    worst, _ = lockstep(ltl2cbf.compile(spec(name), robotarium=robotarium), unicycles=True)
    assert worst <= 1e-9, worst


def test_relaxed_and_degenerate_steps_agree_to_their_conditioning():
    # patrol on GRITSbots relaxes its reach row at a wall's corner (the slack
    # rows, weight 1e-3, make that QP's condition number ~1e6) and turns in
    # place at a vertex of the wheel-limit diamond where a third row passes
    # (a degenerate vertex): there the two exact solvers agree to ~3e-9 rad/s
    # in ω (1.5e-10 m/s at the controlled point), elsewhere to ~1e-14.
    plan = ltl2cbf.compile(spec("patrol.ltl"), robotarium=True)
    cpp, py = ltl2cbf.Executor(plan), portable.PortableExecutor(plan.to_json())
    poses = plan.initial_poses().copy()
    relaxed = 0
    for _ in range(1500):
        (u1, s1), (u2, s2) = cpp.step_unicycle(poses), py.step_unicycle(poses)
        assert int(s1) == s2
        relaxed += s2 == portable.Status.REACH_RELAXED
        np.testing.assert_allclose(u1, u2, rtol=0, atol=1e-7 if s2 == portable.Status.REACH_RELAXED else 1e-8)
        poses = poses + plan.dt * np.vstack([u1[0] * np.cos(poses[2]), u1[0] * np.sin(poses[2]), u1[1]])
    assert relaxed > 0


def test_the_qp_is_exact_on_random_problems():
    rng = np.random.default_rng(3)
    solved = infeasible = 0
    for _ in range(300):
        n, m = rng.integers(2, 6), rng.integers(1, 10)
        A, b, f = rng.normal(size=(m, n)) * 10.0 ** rng.uniform(-6, 6, size=(m, 1)), rng.normal(size=m), rng.normal(size=n)
        b *= np.sqrt((A * A).sum(axis=1))
        z, ok = portable.solve_identity_qp(A, b, f)
        # Brute force: every active set of at most n rows, the KKT point that is feasible and dual feasible.
        best = None
        from itertools import combinations
        for q in range(0, min(n, m) + 1):
            for S in combinations(range(m), q):
                N = A[list(S)].T
                if q and np.linalg.matrix_rank(N) < q:
                    continue
                lam = np.linalg.solve(N.T @ N, b[list(S)] + N.T @ f) if q else np.zeros(0)
                zz = -f + N @ lam if q else -f
                if np.all(lam >= -1e-9) and np.all(A @ zz - b >= -1e-9 * np.sqrt((A * A).sum(axis=1))):
                    best = zz
                    break
            if best is not None:
                break
        if best is None:
            infeasible += 1
            assert not ok
        else:
            solved += 1
            assert ok
            np.testing.assert_allclose(z, best, atol=1e-8)
    assert solved > 100 and infeasible > 10


def test_portable_file_uses_only_numpy_and_the_standard_library():
    source = open(portable.__file__).read()
    imported = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add((node.module or "").split(".")[0] if node.level == 0 else "relative")
    assert imported <= {"json", "math", "numpy"}, imported


def test_plans_it_cannot_run_are_refused_with_the_path():
    plan = json.loads(ltl2cbf.compile(spec("paper.ltl")).to_json())
    old = json.loads(json.dumps(plan))
    del old["mission"]["constraints"][0]["curvature"]
    with pytest.raises(portable.PlanError, match="constraints/0: no \"curvature\".*compile it again"):
        portable.PortableExecutor(old)
    with pytest.raises(portable.PlanError, match="/version"):
        portable.PortableExecutor(dict(plan, version=3))
    with pytest.raises(portable.PlanError, match="not an ltl2cbf plan"):
        portable.PortableExecutor({"schema": "other"})
    ctl = portable.PortableExecutor(plan)
    with pytest.raises(ValueError, match="poses must be a 3×2 array"):
        ctl.step_unicycle(np.zeros((2, 2)))
    u, status = ctl.step(np.full((2, 2), np.inf))
    assert status == portable.Status.INVALID_INPUT and not u.any()


def test_damaged_plans_give_plan_errors_only():
    text = ltl2cbf.compile(spec("reach_avoid.ltl"), robotarium=True).to_json()
    rng = np.random.default_rng(11)
    refused = 0
    for _ in range(400):
        chars = list(text)
        for _ in range(rng.integers(1, 4)):  # a few bytes changed, deleted or duplicated
            k = int(rng.integers(0, len(chars)))
            op = rng.integers(0, 3)
            if op == 0:
                chars[k] = chr(int(rng.integers(32, 127)))
            elif op == 1:
                del chars[k]
            else:
                chars.insert(k, chars[k])
        try:
            ctl = portable.PortableExecutor("".join(chars))
            ctl.step_unicycle(ctl.initial_poses())
        except portable.PlanError:
            refused += 1
    assert refused > 100


def test_a_hundred_robots_sparse_path_agrees_with_the_portable_executor():
    # 100 agents: the module's executor keeps its rows sparse and solves with
    # SparseQp (CHOLMOD); the portable one is dense numpy. Same inputs.
    plan = ltl2cbf.compile(spec("swarm100.ltl"))
    cpp, py = ltl2cbf.Executor(plan), portable.PortableExecutor(plan.to_json())
    poses = plan.initial_poses().copy()
    for _ in range(8):
        (u1, s1), (u2, s2) = cpp.step_unicycle(poses), py.step_unicycle(poses)
        assert int(s1) == s2
        np.testing.assert_allclose(u1, u2, rtol=0, atol=1e-9)
        poses = poses + plan.dt * np.vstack([u1[0] * np.cos(poses[2]), u1[0] * np.sin(poses[2]), u1[1]])


def test_portable_statuses_are_the_runtimes():
    """portable.py is one file by design, so it keeps its own copy of the step statuses: exactly the runtime's."""
    names = [n for n in vars(portable.Status) if n.isupper()]
    assert {n: getattr(portable.Status, n) for n in names} == {s.name: int(s) for s in ltl2cbf.Status}
    assert [name for name, _ in ltl2cbf._ltl2cbf.step_status_names()] == [s.name.lower() for s in ltl2cbf.Status]
