#!/usr/bin/env bash
# The Python module as a user installs it: a fresh virtual environment
# outside the tree (Debian's python3, with its site packages so that numpy is
# there without a download), `pip install` from the source tree with no
# index and no build isolation (nothing downloaded), then, from outside the
# tree, `import ltl2cbf; ltl2cbf.compile(...)` and the Robotarium example in
# the Robotarium's simulator; a wheel that installs in a second environment;
# `pip uninstall` removes it.
#   tests/python/pip_install.sh SOURCE_DIR RPS_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
rps=$(cd "$2" 2>/dev/null && pwd || echo "$2")
work=$(mktemp -d /tmp/ltl2cbf_pip.XXXXXX)
trap 'rm -rf "$work"' EXIT
unset PYTHONPATH  # (ctest's: the build tree must not be what is imported)
export LTL2CBF_CMAKE_BUILD_DIR="$work/cmake" PIP_NO_INPUT=1 PIP_DISABLE_PIP_VERSION_CHECK=1

/usr/bin/python3 -m venv --system-site-packages "$work/venv"
py="$work/venv/bin/python"
"$py" -m pip install --no-build-isolation --no-index "$src/python" > "$work/install.log" 2>&1 || {
  tail -40 "$work/install.log"
  exit 1
}

mkdir -p "$work/user/specs"
cp "$src/specs/paper.ltl" "$work/user/specs/"
cp "$src/examples/robotarium/paper_module.py" "$work/user/"
cd "$work/user"
"$py" - "$work" <<'PY'
import sys
import ltl2cbf
assert ltl2cbf.__file__.startswith(sys.argv[1] + "/venv/"), ltl2cbf.__file__
assert ltl2cbf.__version__.count(".") == 2, ltl2cbf.__version__
plan = ltl2cbf.compile("specs/paper.ltl")
assert plan.name == "paper" and len(plan.agents) == 2
print("installed ltl2cbf", ltl2cbf.__version__, "at", ltl2cbf.__file__)
PY
if [ -f "$rps/rps/robotarium.py" ]; then
  out=$(PYTHONPATH="$rps" MPLBACKEND=Agg "$py" paper_module.py)
  echo "$out" | grep -q "No errors or warnings in your simulation!" || { echo "$out"; exit 1; }
  cycles=$(echo "$out" | tail -1 | cut -d' ' -f1)
  [ "$cycles" -ge 6 ] || { echo "the Robotarium example completed $cycles cycles: $out"; exit 1; }
  echo "the Robotarium example, from outside the tree: $cycles cycles, no errors"
else
  echo "skipped the Robotarium example: the Robotarium simulator (rps) is not at $rps"
fi

# A wheel (the CMake build is reused), installed into a second environment.
"$py" -m pip wheel --no-build-isolation --no-index --no-deps -w "$work/wheels" "$src/python" > "$work/wheel.log" 2>&1 || {
  tail -40 "$work/wheel.log"
  exit 1
}
wheel=$(ls "$work"/wheels/ltl2cbf-*.whl)
echo "wheel: $(basename "$wheel"), $(stat -c %s "$wheel") bytes"
/usr/bin/python3 -m venv --system-site-packages "$work/other"
"$work/other/bin/python" -m pip install --no-index "$wheel" > /dev/null
"$work/other/bin/python" -c "import ltl2cbf; ltl2cbf.compile('specs/paper.ltl')"

"$py" -m pip uninstall -y ltl2cbf > /dev/null
if "$py" -c "import ltl2cbf" 2> /dev/null; then
  echo "ltl2cbf is still importable after pip uninstall"
  exit 1
fi
[ -z "$(ls "$work"/venv/lib/python3*/site-packages | grep -i ltl2cbf)" ] || { echo "pip uninstall left files"; exit 1; }
echo "pip uninstall removed it"
