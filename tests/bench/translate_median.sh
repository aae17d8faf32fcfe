#!/usr/bin/env bash
# Median, mean and maximum per-formula translation time (µs, parse included)
# over the 146 pattern formulas, from one run of translate_bench, next to the
# CSV's Spot and ltl2ba medians. Usage: bash tests/bench/translate_median.sh [build]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
"$build/tests/bench/translate_bench" --benchmark_filter='BM_Translate/' --benchmark_min_time=0.1 \
  --benchmark_format=csv 2>/dev/null | awk -F, '/^"BM_Translate/ { print $3 }' | sort -g > /tmp/ltl2cbf_times.$$
awk '{ t[NR] = $1; s += $1 } END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2;
       printf "ltl2cbf: %d formulas, median %.1f us, mean %.1f us, max %.0f us\n", NR, m, s / NR, t[NR] }' /tmp/ltl2cbf_times.$$
tail -n +2 tests/data/ltl_patterns.csv | awk -F, '{ print $10 }' | sort -g | awk '{ t[NR] = $1 } END { printf "Spot (CSV): median %.1f us\n", (t[73] + t[74]) / 2 }'
tail -n +2 tests/data/ltl_patterns.csv | awk -F, '{ print $11 }' | sort -g | awk '{ t[NR] = $1 } END { printf "ltl2ba (CSV): median %.1f us\n", (t[73] + t[74]) / 2 }'
rm -f /tmp/ltl2cbf_times.$$
