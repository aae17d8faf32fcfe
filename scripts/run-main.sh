#!/usr/bin/env bash
# The README's first command: install what is missing, build in Release, run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target ltl2cbf
build/ltl2cbf translate -f 'G(F((r1.A & r2.B) & F(r1.C & r2.C))) & G(link & !r1.O & !r2.O)'
build/ltl2cbf compile specs/paper.ltl -o build/paper.json --dot build/paper.dot
build/ltl2cbf inspect build/paper.json
