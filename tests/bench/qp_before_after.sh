#!/bin/sh
# IdentityQp now against IdentityQp at a git revision, side by side in one run
# on the shared S, M, L sequences (issue 17's "medians do not get worse").
# Then the same warm and cold solves interleaved (a median of per-round ratios,
# in five processes) and,
# with valgrind, instructions per warm solve of each version on S, Sb and M
# (callgrind: figures that do not depend on the machine's load).
# Usage: tests/bench/qp_before_after.sh REVISION   (a git revision: the solver to compare with, e.g. HEAD~1)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
if [ $# -ne 1 ]; then
  echo "usage: $0 REVISION   (the git revision whose identity_qp.hpp to compare with, e.g. HEAD~1)" >&2
  exit 2
fi
rev=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git -C "$root" show "$rev:runtime/include/ltl2cbf_rt/identity_qp.hpp" |
  sed -e 's|^namespace ltl2cbf::rt {|namespace ltl2cbf::rt_old {\nusing ltl2cbf::rt::QpStatus;|' \
      -e 's|^}  // namespace ltl2cbf::rt$|}  // namespace ltl2cbf::rt_old|' > "$work/identity_qp_old.hpp"
python3 - "$root/tests/bench/qp_bench.cpp" "$work/bench.cpp" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
# The dense solver's per-step loop, as qp_bench.cpp times it, over both versions.
start = s.index('void solve_sequence(benchmark::State& state, const std::string& file, bool warm) {')
end = s.index('\n}\n', start) + 3
body = s[start:end].replace('void solve_sequence(', 'template <class QP>\nvoid solve_sequence(').replace('  IdentityQp<> qp;', '  QP qp;')
out = ['#include <benchmark/benchmark.h>', '#include <algorithm>', '#include <chrono>',
       '#include "ltl2cbf_rt/identity_qp.hpp"', '#include "identity_qp_old.hpp"', '#include "runtime/qp_data.hpp"',
       'namespace {', body,
       'void now(benchmark::State& s, std::string f, bool w) { solve_sequence<ltl2cbf::rt::IdentityQp<>>(s, f, w); }',
       'void before(benchmark::State& s, std::string f, bool w) { solve_sequence<ltl2cbf::rt_old::IdentityQp<>>(s, f, w); }',
       '}  // namespace']
for m in re.finditer(r'BENCHMARK_CAPTURE\(solve_sequence, (\w+), (.*)\)->Unit\(benchmark::kMicrosecond\);', s):
    for f in ('now', 'before'):
        out.append(f'BENCHMARK_CAPTURE({f}, {m.group(1)}, {m.group(2)})->Unit(benchmark::kMicrosecond);')
out.append('BENCHMARK_MAIN();')
open(sys.argv[2], 'w').write('\n'.join(out) + '\n')
PY
g++ -std=c++17 -O3 -DNDEBUG -I"$root/runtime/include" -I"$root/tests" -I"$work" -I/usr/include/eigen3 \
  -DLTL2CBF_TEST_DATA="\"$root/tests/data\"" "$work/bench.cpp" -o "$work/bench" -lbenchmark -lpthread
"$work/bench" --benchmark_min_time=0.3 2>/dev/null | grep -E '^(now|before)/'
# Interleaved: 200 rounds of (20 warm passes now, 20 before), the median of
# the per-round ratios (a shared machine's load changes slower than a round).
cat > "$work/interleaved.cpp" <<'CPP'
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>
#include "ltl2cbf_rt/identity_qp.hpp"
#include "identity_qp_old.hpp"
#include "runtime/qp_data.hpp"
template <class QP> double microseconds_per_solve(const ltl2cbf::testing::QpSequence& seq, QP& qp, bool warm, double& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < 20; ++r)
    for (const auto& st : seq.steps) {
      qp.solve(st.A, st.b, st.f, seq.box ? seq.umax : 0.0, warm);
      sink += qp.solution()(0);
    }
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / (20.0 * seq.steps.size());
}
int main(int argc, char** argv) {
  const auto seq = ltl2cbf::testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + argv[1]);
  ltl2cbf::rt::IdentityQp<> now;
  ltl2cbf::rt_old::IdentityQp<> before;
  now.setup(seq.n, seq.m);
  before.setup(seq.n, seq.m);
  const auto median = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
  for (const bool warm : {true, false}) {
    std::vector<double> t_now, t_before, ratio;
    double sink = 0;
    for (int k = 0; k < 200; ++k) {
      t_now.push_back(microseconds_per_solve(seq, now, warm, sink));
      t_before.push_back(microseconds_per_solve(seq, before, warm, sink));
      ratio.push_back(t_now.back() / t_before.back());
    }
    std::printf("%s %s, interleaved: %.3f us per solve now, %.3f before, median ratio %.2fx%s\n", argv[1],
                warm ? "warm" : "cold", median(t_now), median(t_before), median(ratio), sink == sink ? "" : " ");
  }
}
CPP
g++ -std=c++17 -O3 -DNDEBUG -I"$root/runtime/include" -I"$root/tests" -I"$work" -I/usr/include/eigen3 \
  -DLTL2CBF_TEST_DATA="\"$root/tests/data\"" "$work/interleaved.cpp" -o "$work/interleaved"
# Five processes per file (a process's memory layout moves its ratio by a few
# per cent), each line one process; then the median of the five ratios.
for file in S.bin Sb.bin M.bin; do
  for run in 1 2 3 4 5; do "$work/interleaved" "$file"; done | tee "$work/runs"
  for mode in warm cold; do
    grep " $mode," "$work/runs" | sed 's/.*median ratio \([0-9.]*\)x.*/\1/' | sort -n |
      awk -v f="$file" -v m="$mode" '{ r[NR] = $1 } END { printf "%s %s: median of %d processes %.2fx (%.2fx to %.2fx)\n", f, m, NR, r[int((NR + 1) / 2)], r[1], r[NR] }'
  done
done
command -v valgrind > /dev/null || exit 0
cat > "$work/count.cpp" <<'CPP'
#include <cstdio>
#include <string>
#include "ltl2cbf_rt/identity_qp.hpp"
#include "identity_qp_old.hpp"
#include "runtime/qp_data.hpp"
// 100 warm passes over one sequence with the version named by argv[2].
template <class QP> double passes(const ltl2cbf::testing::QpSequence& seq) {
  QP qp;
  qp.setup(seq.n, seq.m);
  double sum = 0;
  for (int r = 0; r < 100; ++r)
    for (const auto& st : seq.steps) {
      qp.solve(st.A, st.b, st.f, seq.box ? seq.umax : 0.0, true);
      sum += qp.solution()(0);
    }
  return sum;
}
int main(int argc, char** argv) {
  const auto seq = ltl2cbf::testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + argv[1]);
  const int passes_run = argc > 2 ? (std::string(argv[2]) == "now" ? 1 : 2) : 0;
  if (passes_run == 1) std::printf("%f\n", passes<ltl2cbf::rt::IdentityQp<>>(seq));
  if (passes_run == 2) std::printf("%f\n", passes<ltl2cbf::rt_old::IdentityQp<>>(seq));
  return seq.steps.empty();
}
CPP
g++ -std=c++17 -O3 -DNDEBUG -I"$root/runtime/include" -I"$root/tests" -I"$work" -I/usr/include/eigen3 \
  -DLTL2CBF_TEST_DATA="\"$root/tests/data\"" "$work/count.cpp" -o "$work/count"
refs() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$work/count" "$@" 2>&1 | grep -o 'refs: *[0-9,]*' | tr -dc 0-9; }
for file in S.bin Sb.bin M.bin; do
  load=$(refs "$file")  # reading the file, no solve
  now=$(refs "$file" now)
  before=$(refs "$file" before)
  awk -v f="$file" -v l="$load" -v n="$now" -v b="$before" \
    'BEGIN { printf "%s warm: %.0f instructions per solve now, %.0f before (%.2fx)\n", f, (n - l) / 10000, (b - l) / 10000, (n - l) / (b - l) }'
done
