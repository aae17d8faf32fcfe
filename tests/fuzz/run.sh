#!/usr/bin/env bash
# Runs each libFuzzer harness for SECONDS seconds (default 30) from its seed
# corpus in tests/fuzz/corpus/<harness>/, on a copy (the tree is not changed).
# Builds the "fuzz" preset first. Exits 1 on any crash, leak, timeout or
# sanitizer report; crashing inputs are kept in build-fuzz/artifacts/.
# Long run (the closing note's figures): bash tests/fuzz/run.sh 0 10000000   (10^7 executions each)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-30}
runs=${2:-0}
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found; skipping the fuzzing run"
  exit 0
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target fuzz_ltl fuzz_mission fuzz_plan fuzz_run fuzz_step
mkdir -p build-fuzz/artifacts
status=0
for harness in ltl mission plan run step; do
  work=$(mktemp -d)
  cp -r "tests/fuzz/corpus/$harness/." "$work/"
  limits=(-timeout=60 -rss_limit_mb=2048 -max_len=16384 -artifact_prefix=build-fuzz/artifacts/)
  if [ "$runs" -gt 0 ]; then limits+=(-runs="$runs"); else limits+=(-max_total_time="$seconds"); fi
  if "build-fuzz/tests/fuzz/fuzz_$harness" "${limits[@]}" "$work" >"build-fuzz/fuzz_$harness.log" 2>&1; then
    echo "fuzz_$harness: $(grep -o 'Done [0-9]* runs in [0-9]* second(s)' "build-fuzz/fuzz_$harness.log" | tail -1), no crash"
  else
    echo "fuzz_$harness: FAILED, see build-fuzz/fuzz_$harness.log and build-fuzz/artifacts/"
    grep -m 5 -E "ERROR|SUMMARY|deadly" "build-fuzz/fuzz_$harness.log" || true
    status=1
  fi
  rm -rf "$work"
done
exit $status
