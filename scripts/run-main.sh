#!/usr/bin/env bash
# The README's first command: install what is missing, build in Release, run
# the main job: compile the paper's mission and simulate it for three cycles,
# with the figures and the viewer page (build/paper.html; open it in a
# browser) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target ltl2cbf _ltl2cbf
build/ltl2cbf compile specs/paper.ltl -o build/paper.json --dot build/paper.dot
build/ltl2cbf inspect build/paper.json
build/ltl2cbf simulate specs/paper.ltl --cycles 3 --csv build/paper.csv --figures build/paper --html build/paper.html
build/ltl2cbf simulate specs/paper_unicycles.ltl --cycles 6 --time 198
build/ltl2cbf simulate specs/patrol.ltl --robotarium --figures build/patrol
# The same mission as a Robotarium user runs it: the Python module in rps's simulator.
rps=../shared/vendor/robotarium_python_simulator
if [ -f "$rps/rps/robotarium.py" ]; then
  PYTHONPATH="build/python:$rps" MPLBACKEND=Agg /usr/bin/python3 examples/robotarium/paper_module.py
else
  echo "run-main.sh: the Robotarium simulator is not at $rps; skipping examples/robotarium/paper_module.py"
fi
echo "the plan viewer with the paper's run: build/paper.html (docs/figures/paper_viewer.png shows it)"
