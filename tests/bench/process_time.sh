#!/usr/bin/env bash
# Whole-process time of `ltl2cbf translate -f` on the paper's formula: N runs,
# wall time per run, next to the same loop running /bin/true (process start-up
# of the shell loop itself). Usage: bash tests/bench/process_time.sh [N] [build/ltl2cbf]
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-500}
bin=${2:-build/ltl2cbf}
f='G(F((r1.A & r2.B) & F(r1.C & r2.C))) & G(link & !r1.O & !r2.O)'
per_run() { # command...
  local start end
  start=$(date +%s%N)
  for ((i = 0; i < n; i++)); do "$@" > /dev/null; done
  end=$(date +%s%N)
  awk -v a="$start" -v b="$end" -v n="$n" 'BEGIN { printf "%.3f", (b - a) / n / 1e6 }'
}
echo "ltl2cbf translate -f: $(per_run "$bin" translate -f "$f") ms per process"
echo "/bin/true:            $(per_run /bin/true) ms per process"
