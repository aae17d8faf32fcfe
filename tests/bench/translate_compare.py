#!/usr/bin/env python3
"""Translation time and size per formula for two or more ltl2cbf binaries, side by side.

Every round runs each binary once over the whole formula file (`translate --stats -F`,
whose time is the translation alone, inside the process), the binaries' order alternating
between rounds so that a machine whose speed drifts slows them alike; a formula's time is
its minimum over the rounds. Prints, per formula file and binary: the median, 90th
percentile and worst time per formula, total states, formulas above Spot's and ltl2ba's
sizes (where the file has them); for each binary after the first, its per-formula time
ratios to the first (median, 90th percentile, worst); and Spot's in-process times where the
file records them (patterns.csv: `spot_ba_time_us`, measured on another 2-core machine).

Usage: python3 tests/bench/translate_compare.py [--rounds N] [--without R ...] [--csv FILE ...] BINARY [BINARY ...]
  e.g. the revision before the reductions, built in a worktree:
    git worktree add /tmp/old68 68c60a2 && cmake -S /tmp/old68 -B /tmp/old68/build -DCMAKE_BUILD_TYPE=Release \\
      && cmake --build /tmp/old68/build -j2 --target ltl2cbf
    python3 tests/bench/translate_compare.py /tmp/old68/build/ltl2cbf build/ltl2cbf
  `--without R` is passed to the last binary only (the reductions' switches, which older builds lack).
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
shared = os.path.join(os.path.dirname(root), "shared", "bench", "ltl")
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--without", action="append", default=[])
parser.add_argument("--csv", action="append", default=[])
parser.add_argument("--list", type=int, default=0, help="also list the N formulas with the largest ratio")
parser.add_argument("--stages", action="store_true",
                    help="also print where the last binary's time goes, stage by stage (translate --profile)")
parser.add_argument("binaries", nargs="+")
args = parser.parse_args()
for b in args.binaries:
    if not os.access(b, os.X_OK):
        sys.exit(f"{b}: error: not an executable ltl2cbf")
files = args.csv or [os.path.join(root, "tests", "data", "ltl_patterns.csv"), os.path.join(shared, "random500.csv")]


def quantile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))]


def run(binary, path, extra):
    out = subprocess.run([binary, "translate", "--stats", "-F", path] + extra, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{binary}: error: translate failed on {path}:\n{out.stderr}")
    return [tuple(float(x) for x in line.split(",")) for line in out.stdout.splitlines()]


def compare(csv_path):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    with tempfile.NamedTemporaryFile("w", suffix=".ltl", delete=False) as tmp:
        tmp.write("".join(r["formula"] + "\n" for r in rows))
    extra = {b: [] for b in args.binaries}
    for r in args.without:
        extra[args.binaries[-1]] += ["--without", r]
    best = {b: [float("inf")] * len(rows) for b in args.binaries}
    states = {}
    try:
        for k in range(args.rounds):
            for b in args.binaries if k % 2 == 0 else args.binaries[::-1]:
                stats = run(b, tmp.name, extra[b])
                if len(stats) != len(rows):
                    sys.exit(f"{b}: error: {len(stats)} results for {len(rows)} formulas of {csv_path}")
                states[b] = [int(s[0]) for s in stats]
                best[b] = [min(t, s[2]) for t, s in zip(best[b], stats)]
        report(csv_path, rows, best, states, extra, tmp.name)
    finally:
        os.unlink(tmp.name)


def report(csv_path, rows, best, states, extra, formula_file):
    name = os.path.basename(csv_path)
    print(f"## {name}: {len(rows)} formulas, best of {args.rounds} rounds (us per formula)\n")
    has = {c: c in rows[0] for c in ("spot_ba_states", "ltl2ba_states", "spot_ba_time_us")}
    head = "| binary | median | p90 | worst | total ms | states |"
    if has["spot_ba_states"]:
        head += " above Spot |"
    if has["ltl2ba_states"]:
        head += " above ltl2ba |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for b in args.binaries:
        t = best[b]
        worst = max(range(len(t)), key=t.__getitem__)
        line = (f"| {b} | {statistics.median(t):.1f} | {quantile(t, 0.9):.0f} | {t[worst]:.0f} ({rows[worst]['id']}) "
                f"| {sum(t) / 1000:.1f} | {sum(states[b])} |")
        for col in ("spot_ba_states", "ltl2ba_states"):
            if has[col]:
                above = [r["id"] for r, s in zip(rows, states[b]) if s > int(r[col])]
                line += f" {len(above)}" + (f" ({', '.join(above[:8])}{', ...' if len(above) > 8 else ''})" if above else "") + " |"
        print(line)
    if has["spot_ba_time_us"]:
        spot = [float(r["spot_ba_time_us"]) for r in rows]
        line = (f"| Spot -B (recorded) | {statistics.median(spot):.1f} | {quantile(spot, 0.9):.0f} | {max(spot):.0f} "
                f"| {sum(spot) / 1000:.1f} | {sum(int(r['spot_ba_states']) for r in rows)} |")
        print(line + (" |" if has["spot_ba_states"] else "") + (" |" if has["ltl2ba_states"] else ""))
    print()
    first = best[args.binaries[0]]
    for b in args.binaries[1:]:
        ratios = [x / max(y, 0.5) for x, y in zip(best[b], first)]
        print(f"{b} / {args.binaries[0]} per formula: median {statistics.median(ratios):.2f}x, "
              f"p90 {quantile(ratios, 0.9):.2f}x, worst {max(ratios):.1f}x; "
              f"medians {statistics.median(best[b]) / statistics.median(first):.2f}x, "
              f"p90s {quantile(best[b], 0.9) / quantile(first, 0.9):.2f}x")
        if args.list:
            order = sorted(range(len(rows)), key=lambda i: -ratios[i])[: args.list]
            for i in order:
                print(f"  {rows[i]['id']}: {first[i]:.0f} -> {best[b][i]:.0f} us, "
                      f"{states[args.binaries[0]][i]} -> {states[b][i]} states: {rows[i]['formula']}")
    if args.stages:
        b = args.binaries[-1]
        profile = formula_file + ".csv"
        try:
            subprocess.run([b, "translate", "--stats", "-F", formula_file, "--profile", profile] + extra[b],
                           capture_output=True, check=True)
            with open(profile, newline="") as f:
                stages = list(csv.DictReader(f))
        finally:
            if os.path.exists(profile):
                os.unlink(profile)
        print(f"\n{b}, time per stage over the file (one run): " + ", ".join(
            f"{r['stage']} {r['share']} % ({r['runs']} runs)" for r in stages if int(r["runs"]) > 0))
    if has["spot_ba_time_us"]:
        for b in args.binaries:
            spot_ratio = [s / max(x, 0.5) for s, x in zip(spot, best[b])]
            print(f"Spot / {b}: per formula median {statistics.median(spot_ratio):.1f}x, "
                  f"medians {statistics.median(spot) / statistics.median(best[b]):.1f}x")
    print()


for path in files:
    compare(path)
