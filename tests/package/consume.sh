#!/usr/bin/env bash
# Installs the build tree into a fresh prefix and builds a consumer project
# against it with find_package(ltl2cbf), as a user's project would.
# usage: consume.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/ltl2cbf"
test -f "$work/prefix/include/ltl2cbf_rt/executor.hpp"
test -f "$work/prefix/lib/cmake/ltl2cbf/ltl2cbfConfig.cmake"
# The installed CLI generates the plan headers the runtime-only program builds with.
"$work/prefix/bin/ltl2cbf" compile "$src/specs/paper.ltl" -o "$work/plan.json" --emit-cpp "$work/generated"
cmake -S "$src/tests/package/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DGENERATED_DIR="$work/generated" >/dev/null
cmake --build "$work/consumer"
"$work/consumer/run_generated"
"$work/consumer/compile_and_run" "$src/specs/paper.ltl"
"$work/consumer/host_controller" "$src/specs/paper.ltl"
