#!/usr/bin/env bash
# Runs every bad, hostile and odd input of the tree through a built ltl2cbf
# (default build/ltl2cbf; pass build-asan/ltl2cbf for the sanitizer build) and
# counts the outcomes: located error (file:line:col or file: error), unlocated
# error (ltl2cbf: error), accepted (exit 0), crash (signal or sanitizer report),
# hang (over 20 s). The regression corpus proper is in the GoogleTest suite;
# this gives the figures.
set -uo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/ltl2cbf}")
located=0 unlocated=0 accepted=0 crashes=0 hangs=0
run() {  # dir, args...
  local dir=$1; shift
  local err status
  err=$(cd "$dir" && timeout 20 "$bin" "$@" 2>&1 >/dev/null)
  status=$?
  local what="$dir: $*"
  what=${what:0:120}
  if [ $status -eq 124 ]; then hangs=$((hangs + 1)); echo "HANG: $what"
  elif [ $status -gt 1 ] || grep -q "Sanitizer" <<<"$err"; then crashes=$((crashes + 1)); echo "CRASH ($status): $what"
  elif [ $status -eq 0 ]; then accepted=$((accepted + 1)); echo "accepted: $what"
  elif grep -q "^ltl2cbf: error" <<<"$err"; then unlocated=$((unlocated + 1))
  else located=$((located + 1)); fi
}
for f in tests/diagnostics/hostile/*.ltl tests/diagnostics/missions/*.ltl; do
  for cmd in check compile simulate; do run "$(dirname "$f")" $cmd "$(basename "$f")"; done
done
for f in tests/diagnostics/plans/*.json; do
  for cmd in inspect simulate; do run "$(dirname "$f")" $cmd "$(basename "$f")"; done
done
for f in tests/diagnostics/*.formulas; do run "$(dirname "$f")" translate -F "$(basename "$f")"; done
for args in "check /dev/zero" "check /dev/urandom" "check specs" "inspect specs" "simulate /dev/null" \
            "simulate specs/paper.ltl --cycles -1" "simulate specs/paper.ltl --cycles 1e12" \
            "simulate specs/paper.ltl --cycles 2.5" "simulate specs/paper.ltl --dt 1e-9" "simulate specs/paper.ltl --dt 0" \
            "simulate specs/paper.ltl --dt nan" "simulate specs/paper.ltl --dt inf" "simulate specs/paper.ltl --time nan" \
            "simulate specs/paper.ltl --dt 0.01x" "simulate specs/paper.ltl --time -1" "compile specs/paper.ltl -o /dev/full" \
            "translate -f X" "translate" "frobnicate" "check" "compile specs/paper.ltl --bogus"; do
  # shellcheck disable=SC2086
  run . $args
done
for f in "$(python3 -c "print(' & '.join('F p%d' % i for i in range(20)))")" \
         "$(python3 -c "print(' & '.join('G F p%d' % i for i in range(30)))")" \
         "$(python3 -c "print(' xor '.join('p%d' % i for i in range(30)))")" \
         "$(python3 -c "print(''.join('(p%d <-> ' % i for i in range(25)) + 'p25' + ')' * 25)")"; do
  run . translate -f "$f" --stats
done
deep=$(mktemp)
python3 -c "print('(' * 100000 + 'a' + ')' * 100000)" >"$deep"   # too long for a command line: a file
run . translate -F "$deep" --stats
rm -f "$deep"
for f in tests/data/valid_missions/*.ltl; do run "$(dirname "$f")" check "$(basename "$f")"; done
echo "located errors $located, unlocated errors $unlocated, accepted $accepted, crashes $crashes, hangs $hangs"
[ $crashes -eq 0 ] && [ $hangs -eq 0 ]
