#!/usr/bin/env bash
# The README's second command: install what is missing, build everything, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLTL2CBF_BUILD_TESTS=ON
cmake --build build
ctest --test-dir build --output-on-failure -j2
