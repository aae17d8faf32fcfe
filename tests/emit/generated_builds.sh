#!/usr/bin/env bash
# Every compilable mission of specs/: emit its C++ headers and build them,
# with the runtime's Executor instantiated on the generated Plan, as C++17
# with the firmware's flags (-fno-exceptions -fno-rtti -Werror); then its C
# interface, used from a C99 program (-pedantic -Werror) over the emitted
# implementation file. Both in double and in float (rt::FloatExecutor, and the
# C interface emitted with --scalar float): every plan's barrier functions,
# sampled-data margins and QP must work in single precision too.
# And the generated barrier functions against the host's: every proposition's
# value, gradient and sampled-data margins at the same sample points
# (sample_points.hpp), printed by the generated plan and by host_values, must
# agree exactly: both are the runtime's one implementation
# (ltl2cbf_rt/region_barrier.hpp) over the same numbers.
# Usage: generated_builds.sh SOURCE_DIR LTL2CBF_BINARY WORK_DIR CXX CC HOST_VALUES [SPEC...]
# With SPEC names (the sanitizer build: its compiler and host_values are the
# sanitized programs, the generated code is not), only those specs.
set -euo pipefail
src=$1 bin=$2 work=$3 cxx=${4:-c++} cc=${5:-cc} host_values=$6
shift 6
only=("$@")
mkdir -p "$work"
count=0
for spec in "$src"/specs/*.ltl; do
  name=$(basename "$spec" .ltl)
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " =~ " $name " ]]; then continue; fi
  "$bin" check "$spec" >/dev/null 2>&1 || continue   # the two failing specs
  agents=$(grep -c '^agent ' "$spec")
  if [ "$agents" -gt 16 ]; then   # fixed capacities grow as agents²: large teams run the host executor
    echo "$name: $agents agents, not a firmware plan (skipped)"
    continue
  fi
  "$bin" compile "$spec" -o /dev/null --emit-cpp "$work/$name"
  cat > "$work/$name/check.cpp" <<CPP
#include "plan_data.hpp"
#include "emit/sample_points.hpp"
#include "ltl2cbf_rt/executor.hpp"
namespace gen = ltl2cbf::generated::$name;
int main(int argc, char**) {
  const gen::Plan plan{};
  if (argc > 1) {  // the barrier values at the sample points, to compare with the host's
    const auto w = plan.workspace();
    ltl2cbf::testing::print_barrier_samples(plan, gen::Plan::kNumPropositions, gen::Plan::kStateDim, w.xmin, w.xmax,
                                            w.ymin, w.ymax, stdout);
    return 0;
  }
  ltl2cbf::rt::Executor<gen::Plan> exec(plan);
  double x[gen::Plan::kStateDim] = {}, u[gen::Plan::kStateDim];
  for (std::size_t i = 0; i < gen::Plan::kNumAgents; ++i) { x[2 * i] = gen::Plan::agent(i).x0; x[2 * i + 1] = gen::Plan::agent(i).y0; }
  for (int k = 0; k < 100; ++k) { exec.step(x, u); for (std::size_t c = 0; c < gen::Plan::kStateDim; ++c) x[c] += 0.01 * u[c]; }
  if (exec.qp_status() != ltl2cbf::rt::QpStatus::kSolved) return 1;
  // The same in single precision: no step refused, every QP solved.
  ltl2cbf::rt::FloatExecutor<gen::Plan> single(plan);
  float xf[gen::Plan::kStateDim] = {}, uf[gen::Plan::kStateDim];
  for (std::size_t i = 0; i < gen::Plan::kNumAgents; ++i) { xf[2 * i] = float(gen::Plan::agent(i).x0); xf[2 * i + 1] = float(gen::Plan::agent(i).y0); }
  for (int k = 0; k < 100; ++k) {
    if (single.step(xf, uf) == ltl2cbf::rt::StepStatus::kInvalidInput) return 2;
    for (std::size_t c = 0; c < gen::Plan::kStateDim; ++c) xf[c] += 0.01f * uf[c];
  }
  return single.qp_status() == ltl2cbf::rt::QpStatus::kSolved ? 0 : 3;
}
CPP
  "$cxx" -std=c++17 -O1 -fno-exceptions -fno-rtti -Wall -Wextra -Werror -I"$work/$name" -I"$src/runtime/include" \
    -I"$src/tests" -isystem /usr/include/eigen3 "$work/$name/check.cpp" -o "$work/$name/check"
  "$work/$name/check"
  "$work/$name/check" values > "$work/$name/generated_values.txt"
  "$host_values" "$spec" > "$work/$name/host_values.txt"
  /usr/bin/python3 - "$work/$name/generated_values.txt" "$work/$name/host_values.txt" "$name" <<'PY'
import math, sys
gen, host, name = open(sys.argv[1]).read().split("\n"), open(sys.argv[2]).read().split("\n"), sys.argv[3]
assert len(gen) == len(host) and len(gen) > 1, "%s: %d generated lines, %d host lines" % (name, len(gen), len(host))
worst = 0.0
for g, h in zip(gen, host):
    for a, b in zip(g.split(), h.split()):
        x, y = float(a), float(b)
        if math.isnan(x) and math.isnan(y) or x == y:
            continue
        err = abs(x - y) / max(1.0, abs(x), abs(y)) if math.isfinite(x) and math.isfinite(y) else math.inf
        worst = max(worst, err)
        if err > 0:
            sys.exit("%s: generated and host barrier values differ: %s | %s" % (name, g, h))
print("%s: %d values of %d propositions agree with the host's (largest relative difference %.1e)"
      % (name, sum(len(l.split()) - 2 for l in gen if l), len(set(l.split()[1] for l in gen if l)), worst))
PY
  id=$(basename "$(ls "$work/$name"/ltl2cbf_*.h)" .h)   # ltl2cbf_<mission as a C identifier>
  ID=$(echo "$id" | tr a-z A-Z)
  for scalar in double float; do
  dir="$work/$name"
  if [ "$scalar" = float ]; then
    dir="$work/$name/float"
    "$bin" compile "$spec" -o /dev/null --emit-cpp "$dir" --scalar float
    grep -q "typedef float ${id}_real;" "$dir/$id.h"
  fi
  cat > "$dir/check_c.c" <<C
#include <stdio.h>
#include "$id.h"
int main(void) {
  ${id}_real x[${ID}_STATE_DIM], u[${ID}_STATE_DIM], pose[3];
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
    for (a = 0; a < ${ID}_STATE_DIM; ++a) x[a] += (${id}_real)0.01 * u[a];
  }
  for (a = 0; a < ${ID}_NUM_PROPOSITIONS; ++a)
    if (!${id}_proposition_name(a)) return 1;
  return ${id}_qp_status() == LTL2CBF_QP_SOLVED ? 0 : 1;
}
C
  "$cc" -std=c99 -pedantic -O1 -Wall -Wextra -Werror -I"$dir" -c "$dir/check_c.c" -o "$dir/check_c.o"
  "$cxx" -std=c++17 -O1 -fno-exceptions -fno-rtti -Wall -Wextra -Werror -I"$dir" -I"$src/runtime/include" \
    -isystem /usr/include/eigen3 -c "$dir/$id.cpp" -o "$dir/impl.o"
  "$cxx" "$dir/check_c.o" "$dir/impl.o" -o "$dir/check_c"
  "$dir/check_c" || { echo "$name: the C interface in $scalar failed" >&2; exit 1; }
  done
  count=$((count + 1))
done
echo "$count generated plans built and ran 100 steps, from C++ and from C, in double and in float"
[ "$count" -ge $([ ${#only[@]} -gt 0 ] && echo ${#only[@]} || echo 9) ]
