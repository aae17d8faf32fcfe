#!/usr/bin/env bash
# Every compilable mission of specs/: emit its C++ headers and build them,
# with the runtime's Executor instantiated on the generated Plan, as C++17
# with the firmware's flags (-fno-exceptions -fno-rtti -Werror); then its C
# interface, used from a C99 program (-pedantic -Werror) over the emitted
# implementation file.
# Usage: generated_builds.sh SOURCE_DIR LTL2CBF_BINARY WORK_DIR CXX CC
set -euo pipefail
src=$1 bin=$2 work=$3 cxx=${4:-c++} cc=${5:-cc}
mkdir -p "$work"
count=0
for spec in "$src"/specs/*.ltl; do
  name=$(basename "$spec" .ltl)
  "$bin" check "$spec" >/dev/null 2>&1 || continue   # the two failing specs
  agents=$(grep -c '^agent ' "$spec")
  if [ "$agents" -gt 16 ]; then   # fixed capacities grow as agents²: large teams run the host executor
    echo "$name: $agents agents, not a firmware plan (skipped)"
    continue
  fi
  "$bin" compile "$spec" -o /dev/null --emit-cpp "$work/$name"
  cat > "$work/$name/check.cpp" <<CPP
#include "plan_data.hpp"
#include "ltl2cbf_rt/executor.hpp"
namespace gen = ltl2cbf::generated::$name;
int main() {
  const gen::Plan plan{};
  ltl2cbf::rt::Executor<gen::Plan> exec(plan);
  double x[gen::Plan::kStateDim] = {}, u[gen::Plan::kStateDim];
  for (std::size_t i = 0; i < gen::Plan::kNumAgents; ++i) { x[2 * i] = gen::Plan::agent(i).x0; x[2 * i + 1] = gen::Plan::agent(i).y0; }
  for (int k = 0; k < 100; ++k) { exec.step(x, u); for (std::size_t c = 0; c < gen::Plan::kStateDim; ++c) x[c] += 0.01 * u[c]; }
  return exec.qp_status() == ltl2cbf::rt::QpStatus::kSolved ? 0 : 1;
}
CPP
  "$cxx" -std=c++17 -O1 -fno-exceptions -fno-rtti -Wall -Wextra -Werror -I"$work/$name" -I"$src/runtime/include" \
    -isystem /usr/include/eigen3 "$work/$name/check.cpp" -o "$work/$name/check"
  "$work/$name/check"
  id=$(basename "$(ls "$work/$name"/ltl2cbf_*.h)" .h)   # ltl2cbf_<mission as a C identifier>
  ID=$(echo "$id" | tr a-z A-Z)
  cat > "$work/$name/check_c.c" <<C
#include <stdio.h>
#include "$id.h"
int main(void) {
  double x[${ID}_STATE_DIM], u[${ID}_STATE_DIM], pose[3];
  size_t a;
  int k;
  ${id}_init();
  for (a = 0; a < ${ID}_NUM_AGENTS; ++a) {
    if (${id}_start_pose(a, pose) != 0) return 1;
    x[2 * a] = pose[0];
    x[2 * a + 1] = pose[1];
  }
  for (k = 0; k < 100; ++k) {
    ${id}_step(x, u);
    for (a = 0; a < ${ID}_STATE_DIM; ++a) x[a] += 0.01 * u[a];
  }
  for (a = 0; a < ${ID}_NUM_PROPOSITIONS; ++a)
    if (!${id}_proposition_name(a)) return 1;
  return ${id}_qp_status() == LTL2CBF_QP_SOLVED ? 0 : 1;
}
C
  "$cc" -std=c99 -pedantic -O1 -Wall -Wextra -Werror -I"$work/$name" -c "$work/$name/check_c.c" -o "$work/$name/check_c.o"
  "$cxx" -std=c++17 -O1 -fno-exceptions -fno-rtti -Wall -Wextra -Werror -I"$work/$name" -I"$src/runtime/include" \
    -isystem /usr/include/eigen3 -c "$work/$name/$id.cpp" -o "$work/$name/impl.o"
  "$cxx" "$work/$name/check_c.o" "$work/$name/impl.o" -o "$work/$name/check_c"
  "$work/$name/check_c"
  count=$((count + 1))
done
echo "$count generated plans built and ran 100 steps, from C++ and from C"
[ "$count" -ge 9 ]
