#!/usr/bin/env bash
# The README's second command: install what is missing, then over the presets
# of CMakePresets.json build everything and run the whole test suite
# ("release"), the same suite under AddressSanitizer and
# UndefinedBehaviorSanitizer ("asan"), then a short fuzzing run of each
# libFuzzer harness ("fuzz", clang). Each stage prints its time.
set -euo pipefail
cd "$(dirname "$0")/.."
stage() {  # NAME COMMAND...
  local name=$1 start=$SECONDS
  shift
  echo "== $name =="
  "$@"
  echo "== $name: $((SECONDS - start)) s =="
}
stage "install" bash scripts/deps.sh
stage "release: build" bash -c 'cmake --preset release >/dev/null && cmake --build --preset release'
stage "release: tests" ctest --preset release
stage "sanitizers: build (build-asan)" bash -c 'cmake --preset asan >/dev/null && cmake --build --preset asan'
stage "sanitizers: tests" ctest --preset asan
stage "fuzzing (build-fuzz)" bash tests/fuzz/run.sh "${LTL2CBF_FUZZ_SECONDS:-30}"
echo "== all stages: $SECONDS s =="
