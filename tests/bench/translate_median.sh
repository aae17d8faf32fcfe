#!/usr/bin/env bash
# Median, mean and maximum per-formula translation time (µs, parse included)
# over the 146 pattern formulas, from one run of translate_bench (the default
# pipeline and, interleaved, the pipeline with direct simulation only: no
# reverse simulation, obligation minimisation, containment rewriting or state
# merging), next
# to the CSV's Spot and ltl2ba medians.
# Each formula's time is the median of 3 repetitions (the machines are shared).
# Usage: bash tests/bench/translate_median.sh [build]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
out=$(mktemp)
"$build/tests/bench/translate_bench" --benchmark_filter='BM_Translate' --benchmark_min_time=0.1 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null > "$out"
for family in BM_Translate BM_TranslateDirectOnly; do
  awk -F, -v f="\"$family/" 'index($1, f) == 1 && $1 ~ /_median"$/ { print $3 }' "$out" | sort -g |
    awk -v name="$family" '{ t[NR] = $1; s += $1 } END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2;
       printf "%s: %d formulas, median %.1f us, mean %.1f us, max %.0f us\n", name, NR, m, s / NR, t[NR] }'
done
tail -n +2 tests/data/ltl_patterns.csv | awk -F, '{ print $10 }' | sort -g | awk '{ t[NR] = $1 } END { printf "Spot (CSV): median %.1f us\n", (t[73] + t[74]) / 2 }'
tail -n +2 tests/data/ltl_patterns.csv | awk -F, '{ print $11 }' | sort -g | awk '{ t[NR] = $1 } END { printf "ltl2ba (CSV): median %.1f us\n", (t[73] + t[74]) / 2 }'
rm -f "$out"
