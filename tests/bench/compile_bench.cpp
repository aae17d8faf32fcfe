// Compiling specs/paper.ltl in process: parse and resolve, translate, CGAL
// realizability, lasso search and plan check (build_plan), and the JSON.
// Run: build/tests/bench/compile_bench
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "ltl2cbf/emit/plan_json.hpp"
#include "ltl2cbf/mission/resolve.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace {

using namespace ltl2cbf;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void compile(benchmark::State& state, const std::string& spec) {
  const SourceBuffer source(spec, read(std::string(LTL2CBF_SPECS) + "/" + spec));
  for (auto _ : state) {
    ltl::FormulaFactory factory;
    Diagnostics d;
    auto mission = mission::parse_mission(factory, source, d);
    auto plan = plan::build_plan(factory, *mission, source, d);
    std::ostringstream json;
    emit::write_plan_json(json, *mission, *plan);
    benchmark::DoNotOptimize(json);
  }
}

}  // namespace

BENCHMARK_CAPTURE(compile, paper, std::string("paper.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, sequencing, std::string("sequencing.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, patrol, std::string("patrol.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, five_robots, std::string("five_robots.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
