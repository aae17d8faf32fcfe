// The runtime's QP solver on the shared CBF-QP sequences (tests/data/qp):
// per-solve time, cold (fresh workspace state each step) and warm (the
// previous step's active set tried first). tests/bench/qp_compare.sh runs
// this next to cvxopt on the same steps and prints the ratios.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "ltl2cbf_rt/host/sparse_qp.hpp"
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
  if (seq.n >= 50)
    qp.setup(seq.n, seq.m, static_cast<int>(seq.colidx.size()));
  else
    qp.setup(seq.n, seq.m);
  const double umax = seq.box ? seq.umax : 0.0;
  std::size_t k = 0;
  std::vector<double> times;
  for (auto _ : state) {
    const auto& st = seq.steps[k];
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(qp.solve(st.A, st.b, st.f, umax, warm));
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    k = (k + 1) % seq.steps.size();
  }
  std::sort(times.begin(), times.end());
  state.counters["n"] = seq.n;
  state.counters["m"] = seq.m;
  state.counters["median_us"] = times[times.size() / 2];
}

std::string path_of(const std::string& file);

/// The dense solver on XL: each step's dense A (98 MB) is filled outside the timing.
void dense_xl(benchmark::State& state, bool warm) {
  const auto seq = ltl2cbf::testing::load_qp_sequence(path_of("XL.bin"), false);
  if (seq.steps.empty()) {
    state.SkipWithError(("missing " + path_of("XL.bin")).c_str());
    return;
  }
  IdentityQp<> qp;
  qp.setup(seq.n, seq.m, static_cast<int>(seq.colidx.size()));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(seq.m, seq.n);
  std::size_t k = 0;
  std::vector<double> times;
  for (auto _ : state) {
    state.PauseTiming();
    A.setZero();
    for (int i = 0; i < seq.m; ++i)
      for (int e = seq.rowptr[static_cast<std::size_t>(i)]; e < seq.rowptr[static_cast<std::size_t>(i) + 1]; ++e)
        A(i, seq.colidx[static_cast<std::size_t>(e)]) = seq.values[k][static_cast<std::size_t>(e)];
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(qp.solve(A, seq.steps[k].b, seq.steps[k].f, seq.umax, warm));
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    k = (k + 1) % seq.steps.size();
  }
  std::sort(times.begin(), times.end());
  state.counters["median_us"] = times[times.size() / 2];
}

std::string path_of(const std::string& file) {
  return file == "XL.bin" ? std::string(LTL2CBF_SHARED_QP) + "/" + file
                          : std::string(LTL2CBF_TEST_DATA) + "/qp/" + file;
}

/// The sparse solver (CHOLMOD) on the same sequences; also the worst error
/// against the files' exact optima and how often it needed the dual method.
void sparse_sequence(benchmark::State& state, const std::string& file, bool warm) {
  const auto seq = ltl2cbf::testing::load_qp_sequence(path_of(file), false);
  if (seq.steps.empty()) {
    state.SkipWithError(("missing " + path_of(file)).c_str());
    return;
  }
  ltl2cbf::rt::host::SparseQp qp;
  const double umax = seq.box ? seq.umax : 0.0;
  std::size_t k = 0;
  double worst = 0, solves = 0, fallbacks = 0, iterations = 0;
  if (warm) {  // a persistent workspace has solved the previous step: the first, cold, solve is not timed
    const ltl2cbf::rt::host::CsrView A{seq.m, seq.n, seq.rowptr.data(), seq.colidx.data(), seq.values[0].data()};
    qp.solve(A, seq.steps[0].b.data(), seq.steps[0].f.data(), umax, false);
    k = 1;
  }
  std::vector<double> times;
  for (auto _ : state) {
    const auto& st = seq.steps[k];
    const ltl2cbf::rt::host::CsrView A{seq.m, seq.n, seq.rowptr.data(), seq.colidx.data(), seq.values[k].data()};
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(qp.solve(A, st.b.data(), st.f.data(), umax, warm));
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    state.PauseTiming();
    worst = std::max(worst, (qp.solution() - st.xref).lpNorm<Eigen::Infinity>());
    fallbacks += qp.stats().fell_back;
    iterations += qp.stats().iterations;
    ++solves;
    k = (k + 1) % seq.steps.size();
    if (warm && k == 0) {  // the sequence starts again: its first step is a cold start, not timed
      const ltl2cbf::rt::host::CsrView A0{seq.m, seq.n, seq.rowptr.data(), seq.colidx.data(), seq.values[0].data()};
      qp.solve(A0, seq.steps[0].b.data(), seq.steps[0].f.data(), umax, false);
      k = 1;
    }
    state.ResumeTiming();
  }
  std::sort(times.begin(), times.end());
  state.counters["median_us"] = times.empty() ? 0.0 : times[times.size() / 2];
  state.counters["n"] = seq.n;
  state.counters["m"] = seq.m;
  state.counters["max_error"] = worst;
  state.counters["fallbacks"] = fallbacks / solves;
  state.counters["iterations"] = iterations / solves;
}

}  // namespace

BENCHMARK_CAPTURE(sparse_sequence, S_warm_sparse, std::string("S.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sparse_sequence, M_warm_sparse, std::string("M.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sparse_sequence, L_cold_sparse, std::string("L.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sparse_sequence, L_warm_sparse, std::string("L.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sparse_sequence, XL_cold_sparse, std::string("XL.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sparse_sequence, XL_warm_sparse, std::string("XL.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(dense_xl, XL_warm, true)->Unit(benchmark::kMicrosecond)->Iterations(12);
BENCHMARK_CAPTURE(solve_sequence, S_cold, std::string("S.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, S_warm, std::string("S.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, Sb_cold, std::string("Sb.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, Sb_warm, std::string("Sb.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, M_cold, std::string("M.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, M_warm, std::string("M.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, L_cold, std::string("L.bin"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(solve_sequence, L_warm, std::string("L.bin"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
