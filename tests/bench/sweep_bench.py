#!/usr/bin/env python3
"""Sweeps of the paper's mission on GRITSbots under 1 cm position error, 1 deg
heading error, one control period of delay and a 0.02 m/s disturbance (10 %
of the GRITSbot's speed), side by side in one run:

  - RUNS runs with the rows for exact poses and RUNS with the bounds declared
    (`--robust`): the runs that kept every safety literal and body gap, with
    the Wilson interval the CLI prints;
  - the wall time of the same robust sweep with `--jobs 1` and `--jobs 2`, and
    through ltl2cbf.sweep on a local Dask cluster of two worker processes on
    127.0.0.1 (started before the clock, the cluster's start-up given apart),
    as runs per second and speed-ups over --jobs 1.

  python3 tests/bench/sweep_bench.py BUILD_DIR [RUNS]
"""
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
MISSION = os.path.join(HERE, "..", "..", "specs", "paper_unicycles.ltl")
FAULTS = ["--noise", "0.01", "--heading-noise", "0.0175", "--delay", "0.033", "--disturbance", "0.02"]


def cli(tool, runs, *args):
    start = time.perf_counter()
    out = subprocess.run([tool, "sweep", MISSION, "--runs", str(runs), *FAULTS, *args], check=True,
                         capture_output=True, text=True).stdout
    return time.perf_counter() - start, next(line for line in out.splitlines() if " runs: " in line)


def main():
    build = os.path.abspath(sys.argv[1])
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    tool = os.path.join(build, "ltl2cbf")
    sys.path.insert(0, os.path.join(build, "python"))
    import ltl2cbf
    import distributed

    print("| rows | result (`ltl2cbf sweep --runs %d --jobs 2`) |" % runs)
    print("| --- | --- |")
    for name, flags in (("for exact poses", []), ("robust to the declared bounds (--robust)", ["--robust"])):
        print("| %s | %s |" % (name, cli(tool, runs, "--jobs", "2", *flags)[1]))

    one, _ = cli(tool, runs, "--jobs", "1", "--robust")
    two, _ = cli(tool, runs, "--jobs", "2", "--robust")
    started = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
    client = distributed.Client(cluster)
    startup = time.perf_counter() - started
    plan = ltl2cbf.compile(MISSION)
    start = time.perf_counter()
    ltl2cbf.sweep(plan, runs=runs, client=client, robust=True, noise=0.01, heading_noise=0.0175, delay=0.033,
                  disturbance=0.02)
    dask = time.perf_counter() - start
    client.close()
    cluster.close()
    print()
    print("| robust sweep of %d runs | wall s | runs/s | speed-up over --jobs 1 |" % runs)
    print("| --- | --- | --- | --- |")
    for name, t in (("`--jobs 1` (one core)", one), ("`--jobs 2`", two),
                    ("`ltl2cbf.sweep`, Dask, 2 worker processes", dask)):
        print("| %s | %.2f | %.0f | %.2f |" % (name, t, runs / t, one / t))
    print("\n(the Dask cluster took %.2f s to start, outside the clock; compile and the cluster's proof of the plan "
          "inside it)" % startup)


if __name__ == "__main__":
    main()
