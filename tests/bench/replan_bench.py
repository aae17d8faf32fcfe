#!/usr/bin/env python3
"""Replanning latency, side by side with each mission's compile time, in one
run: from the event (or the stall) to the new plan's executor, ready for
its first step, proof included (the `in X ms` of `ltl2cbf simulate
--events`), five runs each, p50 and worst; the compile time is `ltl2cbf
check`'s wall time, best of three.

  python3 tests/bench/replan_bench.py BUILD_DIR
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
# (mission, robots, events, simulated seconds)
SCENARIOS = [
    ("tests/replan/two_doors.ltl", 1, "3 block DoorLow\n", 6),
    ("tests/replan/two_doors.ltl", 1, "3 obstacle Crate box x [-0.1, 0.1] y [-0.45, -0.15]\n", 6),
    ("tests/replan/pinned.ltl", 2, "", 16),  # the stall at 12.7 s, replanned
    ("tests/replan/shared_cells.ltl", 2, "1 lose r2\n", 3),
    ("specs/mutual_exclusion.ltl", 2, "5 block Pad\n6 open Pad\n", 8),
    ("specs/five_robots.ltl", 5, "4 block Pb\n5 open Pb\n", 7),
    ("specs/swarm100.ltl", 100, "5 lose r50\n", 6),
    ("specs/coverage100.ltl", 100, "5 lose r1\n", 6),
]


def main():
    tool = os.path.join(os.path.abspath(sys.argv[1]), "ltl2cbf")
    print("| mission | robots | replans | replanning p50 | worst | made a plan | compile (check) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for mission, robots, events, seconds in SCENARIOS:
            path = os.path.join(ROOT, mission)
            ev = os.path.join(tmp, "events")
            with open(ev, "w") as f:
                f.write(events)
            ms, made = [], []
            for _ in range(5):
                out = subprocess.run([tool, "simulate", path, "--time", str(seconds), "--events", ev],
                                     capture_output=True, text=True, timeout=600).stdout
                for m in re.finditer(r"^(replanned|no plan from here) at .* in ([0-9.]+) ms", out, re.M):
                    made.append(m.group(1) == "replanned")
                    ms.append(float(m.group(2)))
            best = 1e9
            for _ in range(3):
                t0 = time.perf_counter()
                subprocess.run([tool, "check", path], capture_output=True, timeout=600)
                best = min(best, time.perf_counter() - t0)
            print("| %s | %d | %s | %s | %s | %d of %d | %.0f ms |" % (
                os.path.basename(mission), robots, events.strip().replace("\n", "; ") or "(a stall)",
                "%.1f ms" % statistics.median(ms) if ms else "-", "%.1f ms" % max(ms) if ms else "-",
                sum(made), len(made), best * 1e3))


if __name__ == "__main__":
    main()
