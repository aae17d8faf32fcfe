#!/usr/bin/env python3
"""The executor's pose margins under injected faults: the paper's mission on
GRITSbots with 1 cm position error, 1 deg heading error, one control period of
delay and a 0.02 m/s velocity disturbance (10 % of the GRITSbot's speed),
RUNS seeds with the rows made for exact poses and the same seeds with
`--robust`, side by side in one run: the runs with no violation, with the
Wilson interval (95 %).

  python3 tests/bench/robust_margins_bench.py BUILD_DIR [RUNS]
"""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MISSION = os.path.join(HERE, "..", "..", "specs", "paper_unicycles.ltl")
FAULTS = ["--noise", "0.01", "--heading-noise", "0.0175", "--delay", "0.033", "--disturbance", "0.02"]


def wilson(k, n, z=1.96):
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def main():
    tool = os.path.join(os.path.abspath(sys.argv[1]), "ltl2cbf")
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    print("| rows | runs | no violation | Wilson 95 % | cycle completed |")
    print("| --- | --- | --- | --- | --- |")
    for label, extra in (("for exact poses", []), ("with pose margins (--robust)", ["--robust"])):
        clean = completed = 0
        for seed in range(1, runs + 1):
            r = subprocess.run([tool, "simulate", MISSION, "--cycles", "1", "--seed", str(seed)] + FAULTS + extra,
                               capture_output=True, text=True, timeout=600)
            clean += r.returncode == 0 and "violation" not in r.stdout
            completed += ": 1 of 1 cycles completed" in r.stdout
        lo, hi = wilson(clean, runs)
        print("| %s | %d | %d (%.1f %%) | [%.1f %%, %.1f %%] | %d |" % (
            label, runs, clean, 100.0 * clean / runs, 100 * lo, 100 * hi, completed))


if __name__ == "__main__":
    main()
