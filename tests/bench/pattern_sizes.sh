#!/usr/bin/env bash
# State totals per family against the CSV's Spot (ltl2tgba -B) column, and
# ltl2ba's where the CSV has one, for the hand-picked patterns
# (tests/data/ltl_patterns.csv) and the shared random formulas
# (../shared/bench/ltl/random500.csv); then every formula where ltl2cbf's
# automaton is larger than Spot's or ltl2ba's.
# Usage: bash tests/bench/pattern_sizes.sh [build/ltl2cbf] [CSV ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/ltl2cbf}
shift || true
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  files=(tests/data/ltl_patterns.csv)
  [ -f ../shared/bench/ltl/random500.csv ] && files+=(../shared/bench/ltl/random500.csv)
fi
for csv in "${files[@]}"; do
  stats=$(mktemp)
  /usr/bin/python3 -c 'import csv, sys; [print(r["formula"]) for r in csv.DictReader(open(sys.argv[1]))]' "$csv" |
    "$bin" translate -F - --stats > "$stats"
  echo "## $csv"
  /usr/bin/python3 - "$csv" "$stats" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ours = [int(line.split(",")[0]) for line in open(sys.argv[2])]
assert len(ours) == len(rows), "one result per formula"
has_l2b = "ltl2ba_states" in rows[0]
fam, order = {}, []
larger_spot, larger_l2b, smaller = [], [], 0
for r, n in zip(rows, ours):
    f = r["family"]
    if f not in fam:
        fam[f] = [0, 0, 0, 0]
        order.append(f)
    spot = int(r["spot_ba_states"])
    l2b = int(r["ltl2ba_states"]) if has_l2b and r["ltl2ba_states"] else None
    a = fam[f]
    a[0] += 1; a[1] += n; a[2] += spot; a[3] += l2b or 0
    if n > spot: larger_spot.append((r["id"], n, spot, r["formula"]))
    if n < spot: smaller += 1
    if l2b is not None and n > l2b: larger_l2b.append((r["id"], n, l2b, r["formula"]))
print("| family | formulas | ltl2cbf states | Spot states |" + (" ltl2ba states |" if has_l2b else ""))
print("|---|---|---|---|" + ("---|" if has_l2b else ""))
tot = [0, 0, 0, 0]
for f in order:
    a = fam[f]
    tot = [x + y for x, y in zip(tot, a)]
    print("| %s | %d | %d | %d |" % (f, a[0], a[1], a[2]) + (" %d |" % a[3] if has_l2b else ""))
print("| total | %d | %d | %d |" % (tot[0], tot[1], tot[2]) + (" %d |" % tot[3] if has_l2b else ""))
print("larger than Spot: %d formulas; smaller: %d" % (len(larger_spot), smaller))
for i, n, s, text in larger_spot:
    print("  %s: %d states, Spot %d: %s" % (i, n, s, text))
if has_l2b:
    print("larger than ltl2ba: %d formulas" % len(larger_l2b))
    for i, n, s, text in larger_l2b:
        print("  %s: %d states, ltl2ba %d: %s" % (i, n, s, text))
PY
  rm -f "$stats"
done
