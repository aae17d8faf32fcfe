#!/usr/bin/env bash
# The README's second command: install what is missing, build everything, run
# the whole test suite (ctest), then the same suite under AddressSanitizer and
# UndefinedBehaviorSanitizer (preset "asan"), then a short fuzzing run of each
# libFuzzer harness (preset "fuzz", clang).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLTL2CBF_BUILD_TESTS=ON
cmake --build build
ctest --test-dir build --output-on-failure -j2
echo "== sanitizers (build-asan) =="
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan
echo "== fuzzing (build-fuzz) =="
bash tests/fuzz/run.sh "${LTL2CBF_FUZZ_SECONDS:-30}"
