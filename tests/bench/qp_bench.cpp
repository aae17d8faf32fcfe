// The runtime's QP solver on the shared CBF-QP sequences (tests/data/qp):
// per-solve time, cold (fresh workspace state each step) and warm (the
// previous step's active set tried first). tests/bench/qp_compare.sh runs
// this next to cvxopt on the same steps and prints the ratios.
#include <benchmark/benchmark.h>

#include "ltl2cbf_rt/identity_qp.hpp"
#include "runtime/qp_data.hpp"

namespace {

using ltl2cbf::rt::IdentityQp;

void solve_sequence(benchmark::State& state, const std::string& file, bool warm) {
  const auto seq = ltl2cbf::testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + file);
  if (seq.steps.empty()) {
    state.SkipWithError("missing data");
    return;
  }
  IdentityQp<> qp;
  // The sparse row index pays off for the larger teams.
  // Row capacity keeps each row's scale factor for the solve.
  if (seq.n >= 50) qp.setup(seq.n, seq.m, static_cast<int>(seq.colidx.size()));
  else qp.setup(seq.n, seq.m);
  const double umax = seq.box ? seq.umax : 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& st = seq.steps[k];
    benchmark::DoNotOptimize(qp.solve(st.A, st.b, st.f, umax, warm));
    k = (k + 1) % seq.steps.size();
  }
  state.counters["n"] = seq.n;
  state.counters["m"] = seq.m;
}

}  // namespace

BENCHMARK_CAPTURE(solve_sequence, S_cold, std::string("S.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, S_warm, std::string("S.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, Sb_cold, std::string("Sb.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, Sb_warm, std::string("Sb.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, M_cold, std::string("M.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, M_warm, std::string("M.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, L_cold, std::string("L.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, L_warm, std::string("L.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
