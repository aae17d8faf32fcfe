"""Per-step cost of a control step from Python, side by side in one run:
ltl2cbf.Executor.step_unicycle (the C++ runtime through the module), the
portable numpy executor, and the Robotarium's usual safety QP (rps's
create_uni_barrier_certificate_with_boundary, cvxopt) on the same states.

The states are a closed-loop run of each mission on GRITSbots
(ltl2cbf.simulate); every method is timed on every state, interleaved
(state by state, method by method), and medians are reported with their
ratio to ltl2cbf's. Run (after the README's first command):

  PYTHONPATH=build/python:../shared/vendor/robotarium_python_simulator MPLBACKEND=Agg \\
    /usr/bin/python3 tests/bench/python_step_bench.py [STATES]
"""
import os
import sys
import time

import numpy as np

import ltl2cbf
from ltl2cbf.portable import PortableExecutor
from rps.utilities.barrier_certificates import create_uni_barrier_certificate_with_boundary

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STATES = int(sys.argv[1]) if len(sys.argv) > 1 else 1000


def bench(name, plan):
    run = ltl2cbf.simulate(plan, cycles=1, substeps=1)
    poses = run.poses[:STATES]
    cpp, portable = ltl2cbf.Executor(plan), PortableExecutor(plan.to_json())
    barrier = create_uni_barrier_certificate_with_boundary()
    times = {"ltl2cbf.Executor.step_unicycle": [], "portable (numpy)": [], "rps barrier certificate (cvxopt)": []}
    clock = time.perf_counter
    for x in poses:
        t0 = clock()
        dxu, _ = cpp.step_unicycle(x)
        t1 = clock()
        portable.step_unicycle(x)
        t2 = clock()
        barrier(dxu, x)  # the Robotarium's QP, given ltl2cbf's input as its nominal one
        t3 = clock()
        times["ltl2cbf.Executor.step_unicycle"].append(t1 - t0)
        times["portable (numpy)"].append(t2 - t1)
        times["rps barrier certificate (cvxopt)"].append(t3 - t2)
    base = np.median(times["ltl2cbf.Executor.step_unicycle"])
    print("%s (%d robots, %d states):" % (name, len(plan.agents), len(poses)))
    for method, t in times.items():
        t = np.array(t) * 1e6
        print("  %-34s median %8.1f us  p90 %8.1f us  (%.1fx ltl2cbf's)" % (
            method, np.median(t), np.percentile(t, 90), np.median(t) / (base * 1e6)))


bench("paper_unicycles", ltl2cbf.compile(os.path.join(ROOT, "specs", "paper_unicycles.ltl")))
bench("five_robots", ltl2cbf.compile(os.path.join(ROOT, "specs", "five_robots.ltl"), robotarium=True))
