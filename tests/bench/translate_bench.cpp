// Translation speed on the 146 formulas of tests/data/ltl_patterns.csv (the
// same as ../shared/bench/ltl/patterns.csv): one benchmark per formula, parse
// excluded, so the per-formula medians compare with the CSV's Spot and ltl2ba
// in-process times. Run:  build/tests/bench/translate_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// BM_AllPatterns translates the whole set per iteration (total time / 146 is
// the mean; the per-formula median is printed at the end by --median-report).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl_patterns.hpp"

namespace {

using namespace ltl2cbf;

using testing::Pattern;

std::vector<Pattern> load() { return testing::load_patterns(LTL2CBF_TEST_DATA); }

// Parse once per iteration into a fresh factory (the CLI does the same per
// formula); the timed part is translate().
void translate_one(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    state.PauseTiming();
    auto m = std::make_unique<ltl::FormulaFactory>();
    SourceBuffer src("bench", text);
    Diagnostics d;
    auto parsed = ltl::parse_formula(*m, src, d);
    state.ResumeTiming();
    auto r = automata::translate(*m, parsed.formula, parsed.ap_names);
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    m.reset();
    state.ResumeTiming();
  }
}

void BM_AllPatterns(benchmark::State& state) {
  const auto patterns = load();
  for (auto _ : state) {
    for (const Pattern& p : patterns) {
      ltl::FormulaFactory m;
      SourceBuffer src("bench", p.formula);
      Diagnostics d;
      auto parsed = ltl::parse_formula(m, src, d);
      auto r = automata::translate(m, parsed.formula, parsed.ap_names);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["formulas"] = static_cast<double>(patterns.size());
}
BENCHMARK(BM_AllPatterns)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  for (const Pattern& p : load())
    benchmark::RegisterBenchmark(("BM_Translate/" + p.id).c_str(),
                                 [text = p.formula](benchmark::State& s) { translate_one(s, text); })
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
