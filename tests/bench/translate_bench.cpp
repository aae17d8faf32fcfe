// Translation speed on the 146 formulas of tests/data/ltl_patterns.csv (the
// same as ../shared/bench/ltl/patterns.csv): one benchmark per formula (parse
// and translate), so the per-formula times compare with the CSV's Spot and
// ltl2ba in-process times. Run:  build/tests/bench/translate_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// BM_AllPatterns translates the whole set per iteration (its time / 146 is the
// mean). tests/bench/translate_median.sh prints the per-formula median.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl_patterns.hpp"

namespace {

using namespace ltl2cbf;

using testing::Pattern;

std::vector<Pattern> load() { return testing::load_patterns(LTL2CBF_TEST_DATA); }

// Parse and translate, each iteration with a fresh factory (as the CLI does
// per formula). Parsing is a small part; it is included because pausing the
// timer costs more than it.
void translate_one(benchmark::State& state, const std::string& text, const automata::TranslateOptions& options) {
  for (auto _ : state) {
    ltl::FormulaFactory m;
    SourceBuffer src("bench", text);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    auto r = automata::translate(m, parsed.formula, parsed.ap_names, d, options);
    benchmark::DoNotOptimize(r);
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
      auto r = automata::translate(m, parsed.formula, parsed.ap_names, d);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["formulas"] = static_cast<double>(patterns.size());
}
BENCHMARK(BM_AllPatterns)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // BM_Translate: the default pipeline; BM_TranslateDirectOnly: rewriting and
  // direct simulation only, without reverse simulation, the obligation
  // minimisation (wdba.hpp), the containment rewriting (containment.hpp) and
  // the state merging (merge_states), to measure what they cost.
  automata::TranslateOptions no_obligations;
  no_obligations.minimize_obligations = false;
  no_obligations.containment = false;
  no_obligations.reverse_simulation = false;
  no_obligations.merge_states = false;
  for (const Pattern& p : load()) {
    benchmark::RegisterBenchmark(("BM_Translate/" + p.id).c_str(), [text = p.formula](benchmark::State& s) {
      translate_one(s, text, {});
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_TranslateDirectOnly/" + p.id).c_str(), [text = p.formula,
                                                                              no_obligations](benchmark::State& s) {
      translate_one(s, text, no_obligations);
    })->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
