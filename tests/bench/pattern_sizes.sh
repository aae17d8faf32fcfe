#!/usr/bin/env bash
# State totals per family on tests/data/ltl_patterns.csv, against the CSV's
# Spot (ltl2tgba -B) and ltl2ba columns. Usage: bash tests/bench/pattern_sizes.sh [build/ltl2cbf]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/ltl2cbf}
csv=tests/data/ltl_patterns.csv
tail -n +2 "$csv" | cut -d, -f3 | "$bin" translate -F - --stats > /tmp/ltl2cbf_pattern_stats.$$
tail -n +2 "$csv" | paste -d, - /tmp/ltl2cbf_pattern_stats.$$ | awk -F, '
  { fam=$2; ours=$12; spot=$4; l2b=$8
    n[fam]++; o[fam]+=ours; s[fam]+=spot; l[fam]+=l2b; if (!(fam in seen)) { seen[fam]=1; order[++k]=fam }
    if (ours > l2b) above++
    to+=ours; ts+=spot; tl+=l2b; tn++ }
  END { print "| family | formulas | ltl2cbf states | Spot states | ltl2ba states |"
        print "|---|---|---|---|---|"
        for (i=1;i<=k;i++) { f=order[i]; printf "| %s | %d | %d | %d | %d |\n", f, n[f], o[f], s[f], l[f] }
        printf "| total | %d | %d | %d | %d |\n", tn, to, ts, tl
        printf "formulas with more states than ltl2ba: %d\n", above+0 }'
rm -f /tmp/ltl2cbf_pattern_stats.$$
