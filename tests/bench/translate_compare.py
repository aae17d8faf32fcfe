#!/usr/bin/env python3
"""Translation time per pattern formula for two or more builds, side by side.

Each formula is timed in every build before the next formula (the order of the
builds alternates between rounds), so that a machine whose speed drifts during
the run slows all builds alike; each formula's time is its minimum over the
rounds. Prints, per build, the median, mean and maximum over the 146 formulas,
and for each build after the first its ratios to the first: the ratio of the
medians and the median of the per-formula ratios.

Usage: python3 tests/bench/translate_compare.py [--rounds N] BUILD [BUILD ...]
  e.g. a checkout of 0da6f44 (the revision measured at 22.5 us on 2026-12-15)
  built in /tmp/old:  python3 tests/bench/translate_compare.py /tmp/old/build build
"""
import argparse
import collections
import csv
import os
import statistics
import subprocess
import sys

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--rounds", type=int, default=3)
parser.add_argument("builds", nargs="+")
args = parser.parse_args()
benches = [os.path.join(b, "tests", "bench", "translate_bench") for b in args.builds]
for b in benches:
    if not os.access(b, os.X_OK):
        sys.exit(f"{b}: error: no translate_bench there (cmake --build BUILD --target translate_bench)")
with open(os.path.join(root, "tests", "data", "ltl_patterns.csv"), newline="") as f:
    ids = [row["id"] for row in csv.DictReader(f)]

times = {b: collections.defaultdict(list) for b in benches}
for r in range(args.rounds):
    for formula in ids:
        for b in benches if r % 2 == 0 else benches[::-1]:
            out = subprocess.run([b, f"--benchmark_filter=BM_Translate/{formula}$", "--benchmark_min_time=0.03",
                                  "--benchmark_format=csv"], capture_output=True, text=True, check=True).stdout
            for line in out.splitlines():
                if line.startswith('"BM_Translate/'):
                    fields = line.split(",")
                    times[b][fields[0].strip('"')].append(float(fields[2]))

best = {b: {k: min(v) for k, v in times[b].items()} for b in benches}
for b, build in zip(benches, args.builds):
    per = best[b]
    worst = max(per, key=per.get)
    print(f"{build}: {len(per)} formulas, median {statistics.median(per.values()):.1f} us, "
          f"mean {statistics.fmean(per.values()):.1f} us, max {per[worst]:.0f} us ({worst.split('/')[1]})")
first = best[benches[0]]
for b, build in zip(benches[1:], args.builds[1:]):
    per = best[b]
    print(f"{build} / {args.builds[0]}: medians {statistics.median(per.values()) / statistics.median(first.values()):.2f}x, "
          f"per-formula ratios' median {statistics.median(per[k] / first[k] for k in per):.2f}x, "
          f"maxima {max(per.values()) / max(first.values()):.2f}x")
