"""Hostile calls into the Python module, as tests/diagnostics/ is for the CLI.

Each case runs in its own interpreter, so that a crash (a signal) fails that
case alone and is reported as a crash: every case must end with its expected
exception type and message, or with the expected safe result (zero commands
and INVALID_INPUT for non-finite input), never with a signal, a hang or a
silent acceptance. The argument ranges are the CLI's (sim/simulate.hpp)."""
import os
import subprocess
import sys
import textwrap

import pytest

from conftest import spec

PRELUDE = textwrap.dedent("""
    import json, math
    import numpy as np
    import ltl2cbf
    from ltl2cbf import portable
    NAN, INF = float("nan"), float("inf")
    def paper():
        return ltl2cbf.compile(%r)
    def gritsbots():
        return ltl2cbf.compile(%r, robotarium=True)
    def zero_invalid(result):
        u, status = result
        assert status == ltl2cbf.Status.INVALID_INPUT or status == portable.Status.INVALID_INPUT, status
        assert np.all(u == 0), u
        print("SAFE")
""") % (spec("paper.ltl"), spec("paper_unicycles.ltl"))

# (name, code, expected exception type or "SAFE", part of the message)
CASES = [
    # Plans that are not plans.
    ("executor_of_none", "ltl2cbf.Executor(None)", "TypeError", "takes a Plan"),
    ("raw_executor_of_none", "ltl2cbf._ltl2cbf.Executor(None, 10.0)", "TypeError", "takes a Plan"),
    ("monitor_of_none", "ltl2cbf.Monitor(None)", "TypeError", "takes a Plan"),
    ("simulate_none", "ltl2cbf.simulate(None)", "TypeError", "takes a Plan"),
    ("executor_of_a_string", "ltl2cbf.Executor('paper.json')", "TypeError", ""),
    # Arguments outside the CLI's ranges.
    ("stall_time_negative", "ltl2cbf.Executor(paper(), stall_time=-1)", "ValueError",
     "stall_time must be in [0.001, 1e+07] s, not -1"),
    ("stall_time_nan", "ltl2cbf.Executor(paper(), stall_time=NAN)", "ValueError", "stall_time must be in"),
    ("stall_time_inf", "ltl2cbf.Executor(paper(), stall_time=INF)", "ValueError", "stall_time must be in"),
    ("stall_time_word", "ltl2cbf.Executor(paper(), stall_time='long')", "TypeError", ""),
    ("simulate_dt_tiny", "ltl2cbf.simulate(paper(), dt=1e-300)", "ValueError",
     "dt must be in [1e-05, 10] s (or 0 for the default), not 1e-300"),
    ("simulate_dt_nan", "ltl2cbf.simulate(paper(), dt=NAN)", "ValueError", "dt must be in"),
    ("simulate_dt_negative", "ltl2cbf.simulate(paper(), dt=-0.01)", "ValueError", "dt must be in"),
    ("simulate_dt_huge", "ltl2cbf.simulate(paper(), dt=1e9)", "ValueError", "dt must be in"),
    ("simulate_max_time_nan", "ltl2cbf.simulate(paper(), max_time=NAN)", "ValueError", "max_time must be in"),
    ("simulate_max_time_negative", "ltl2cbf.simulate(paper(), max_time=-1)", "ValueError", "max_time must be in"),
    ("simulate_max_time_inf", "ltl2cbf.simulate(paper(), max_time=INF)", "ValueError", "max_time must be in"),
    ("simulate_cycles_zero", "ltl2cbf.simulate(paper(), cycles=0)", "ValueError", "cycles must be in [1, 100000]"),
    ("simulate_cycles_huge", "ltl2cbf.simulate(paper(), cycles=10**6)", "ValueError", "cycles must be in"),
    ("simulate_cycles_negative", "ltl2cbf.simulate(paper(), cycles=-1)", "TypeError", ""),
    ("simulate_cycles_float", "ltl2cbf.simulate(paper(), cycles=2.5)", "TypeError", ""),
    ("simulate_substeps_zero", "ltl2cbf.simulate(paper(), substeps=0)", "ValueError", "substeps must be in [1, 1000]"),
    ("simulate_substeps_huge", "ltl2cbf.simulate(paper(), substeps=10**6)", "ValueError", "substeps must be in"),
    ("simulate_stall_time_zero", "ltl2cbf.simulate(paper(), stall_time=0)", "ValueError", "stall_time must be in"),
    # Loading: paths, texts and what is neither.
    ("load_none", "ltl2cbf.load(None)", "TypeError", "takes a plan file's path or its JSON text"),
    ("load_number", "ltl2cbf.load(42)", "TypeError", "takes a plan file's path or its JSON text"),
    ("load_missing_file", "ltl2cbf.load('/nonexistent/plan.json')", "Error", "cannot read"),
    ("load_empty_path", "ltl2cbf.load('')", "Error", "cannot read"),
    ("load_broken_json_text", "ltl2cbf.load('{\"schema\": ')", "Error", "invalid JSON"),
    ("load_json_array_text", "ltl2cbf.load('[1, 2]')", "Error", "expected a plan object"),
    ("load_edited_gamma", "j = json.loads(paper().to_json()); j['problems']['cycle'][0]['gamma'] = 3.0\n"
     "ltl2cbf.load(json.dumps(j))", "Error", "/problems/cycle/0/gamma: expected 1.0, found 3.0"),
    ("load_time_bound_word", "j = json.loads(paper().to_json()); j['problems']['cycle'][0]['time_bound']['composite'] = 'soon'\n"
     "ltl2cbf.load(json.dumps(j))", "Error", "/problems/cycle/0/time_bound/composite: expected a number, found a string"),
    ("load_a_directory", "ltl2cbf.load('/')", "Error", "directory"),
    # Compiling what is not a mission.
    ("compile_none", "ltl2cbf.compile(None)", "TypeError", "takes a path or the mission's text"),
    ("compile_missing_file", "ltl2cbf.compile('/nonexistent.ltl')", "Error", "cannot read"),
    ("compile_no_spec", "ltl2cbf.compile('workspace [0, 1] x [0, 1]\\n')", "Error", "error:"),
    ("compile_dt_nan", "ltl2cbf.compile(%r, dt=NAN)" % spec("paper.ltl"), "Error", "dt"),
    ("compile_dt_word", "ltl2cbf.compile(%r, dt='fast')" % spec("paper.ltl"), "Error", "dt"),
    ("compile_parameter_object", "ltl2cbf.compile(%r, gamma=object())" % spec("paper.ltl"), "TypeError",
     "parameter gamma: expected a number"),
    ("compile_tiny_speed", "ltl2cbf.compile('workspace [-1, 1] x [-1, 1]\\nagent r single_integrator at (0, 0) "
     "speed 1e-300\\nregion A circle center (0.5, 0.5) radius 0.2\\nspec: G F r.A\\n')", "Error",
     "the speed bound must be in [0.001, 1000] m/s"),
    ("compile_huge_product", "ltl2cbf.compile('workspace [-1, 1] x [-1, 1]\\nagent r single_integrator at (0, 0)\\n"
     "region A circle center (0.5, 0.5) radius 0.2\\nconstraint c: 1 + ' + ' * '.join('(r.x + %d)' % (i + 2) "
     "for i in range(300)) + ' >= 0\\nspec: G F r.A & G c\\n')", "Error", "too large to differentiate"),
    # Arrays of the wrong shape or kind.
    ("step_wrong_shape", "ltl2cbf.Executor(paper()).step(np.zeros((3, 2)))", "ValueError", "points must be a 2×2 array"),
    ("step_none", "ltl2cbf.Executor(paper()).step(None)", "ValueError", "points must be a 2×2 array"),
    ("step_strings", "ltl2cbf.Executor(paper()).step(np.array([['a', 'b'], ['c', 'd']]))", "TypeError",
     "incompatible function arguments"),
    ("step_unicycle_wrong_shape", "ltl2cbf.Executor(gritsbots()).step_unicycle(np.zeros((2, 2)))", "ValueError",
     "poses must be a 3×2 array"),
    ("step_one_dimensional", "ltl2cbf.Executor(paper()).step(np.zeros(4))", "ValueError", "points must be a 2×2"),
    ("monitor_time_nan", "p = paper(); ltl2cbf.Monitor(p).observe(NAN, p.initial_poses(), 0)", "ValueError",
     "t must be a finite time"),
    ("monitor_no_such_problem", "p = paper(); ltl2cbf.Monitor(p).observe(0.0, p.initial_poses(), 99)", "ValueError",
     "problem 99 does not exist"),
    ("monitor_wrong_shape", "ltl2cbf.Monitor(paper()).observe(0.0, np.zeros((4, 2)), 0)", "ValueError", "poses must be"),
    ("value_unknown_proposition", "ltl2cbf.paper = paper(); ltl2cbf.paper.value('r9.Z', np.zeros((2, 2)))", "KeyError",
     "no proposition 'r9.Z'"),
    # Non-finite input: zero commands and INVALID_INPUT on every command path.
    ("step_nan_point", "zero_invalid(ltl2cbf.Executor(paper()).step(np.array([[NAN, 0.0], [0.0, 0.0]])))", "SAFE", ""),
    ("step_inf_point", "zero_invalid(ltl2cbf.Executor(paper()).step(np.full((2, 2), -INF)))", "SAFE", ""),
    ("step_nan_nominal", "p = paper(); zero_invalid(ltl2cbf.Executor(p).step(p.initial_poses()[:2], "
     "np.array([[0.0, NAN], [0.0, 0.0]])))", "SAFE", ""),
    ("step_unicycle_nan_heading", "p = gritsbots(); q = p.initial_poses(); q[2, 1] = NAN\n"
     "zero_invalid(ltl2cbf.Executor(p).step_unicycle(q))", "SAFE", ""),
    ("step_unicycle_inf_heading", "p = gritsbots(); q = p.initial_poses(); q[2, 0] = INF\n"
     "zero_invalid(ltl2cbf.Executor(p).step_unicycle(q))", "SAFE", ""),
    ("step_unicycle_nan_position", "p = gritsbots(); q = p.initial_poses(); q[0, 0] = NAN\n"
     "zero_invalid(ltl2cbf.Executor(p).step_unicycle(q))", "SAFE", ""),
    ("portable_nan_heading", "p = gritsbots(); q = p.initial_poses(); q[2, 1] = NAN\n"
     "zero_invalid(portable.PortableExecutor(json.loads(p.to_json())).step_unicycle(q))", "SAFE", ""),
    ("portable_inf_heading", "p = gritsbots(); q = p.initial_poses(); q[2, 0] = -INF\n"
     "zero_invalid(portable.PortableExecutor(json.loads(p.to_json())).step_unicycle(q))", "SAFE", ""),
    ("portable_nan_point", "p = paper(); zero_invalid(portable.PortableExecutor(json.loads(p.to_json()))"
     ".step(np.array([[0.0, 0.0], [NAN, 0.0]])))", "SAFE", ""),
]

RUNNER = textwrap.dedent("""
    import sys
    try:
        exec(compile(sys.argv[1], "<case>", "exec"))
    except BaseException as e:
        print("RAISED", type(e).__name__, str(e).replace("\\n", " "))
    else:
        print("RETURNED")
""")


@pytest.mark.parametrize("name,code,expected,message", CASES, ids=[c[0] for c in CASES])
def test_hostile_call(name, code, expected, message):
    p = subprocess.run([sys.executable, "-c", RUNNER, PRELUDE + code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, "%s: the interpreter died (status %d)\n%s" % (name, p.returncode, p.stderr[-2000:])
    out = p.stdout.strip().splitlines()
    assert out, p.stderr
    last = out[-1]
    if expected == "SAFE":
        assert "SAFE" in out, "%s: %s\n%s" % (name, last, p.stderr[-2000:])
        return
    assert last.startswith("RAISED %s " % expected) or last == "RAISED %s" % expected, \
        "%s: expected %s, got %s" % (name, expected, last)
    assert message in last, "%s: %r not in %r" % (name, message, last)


def test_a_plan_loads_from_its_json_text_as_from_its_file(tmp_path):
    import ltl2cbf
    plan = ltl2cbf.compile(spec("paper.ltl"))
    text = plan.to_json()
    from_text = ltl2cbf.load(text)
    path = tmp_path / "paper.json"
    path.write_text(text)
    from_file = ltl2cbf.load(path)
    assert from_text.to_json() == from_file.to_json() == text
    assert ltl2cbf.load("  \n" + text).problems == plan.problems
