#!/usr/bin/env bash
# Instructions per pattern formula (valgrind callgrind), the default pipeline
# against the one with direct simulation only, each `ltl2cbf translate -f`
# less the cost of translating "a" (process start, parse, output): figures
# that do not depend on the machine's load. Takes several minutes.
# Usage: bash tests/bench/translate_instructions.sh [build/ltl2cbf]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/ltl2cbf}
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" translate --stats "$@" 2>&1 >/dev/null |
            grep -o 'refs: *[0-9,]*' | tr -dc 0-9; }
base=$(count -f a)
out=$(mktemp)
/usr/bin/python3 -c 'import csv, sys; [print(r["formula"]) for r in csv.DictReader(open(sys.argv[1]))]' \
  tests/data/ltl_patterns.csv | while IFS= read -r f; do
  echo "$(count -f "$f") $(count -f "$f" --without wdba --without containment --without reverse --without merge)"
done > "$out"
/usr/bin/python3 - "$out" "$base" <<'PY'
import statistics, sys
base = int(sys.argv[2])
rows = [tuple(int(x) - base for x in l.split()) for l in open(sys.argv[1]) if l.strip()]
a = [r[0] for r in rows]; b = [r[1] for r in rows]
print("%d formulas: median %.0f vs %.0f instructions (%.2fx), total %.2fx, worst %d vs %d (%.2fx)" % (
    len(rows), statistics.median(a), statistics.median(b), statistics.median(a) / statistics.median(b),
    sum(a) / sum(b), max(a), max(b), max(a) / max(b)))
PY
rm -f "$out"
