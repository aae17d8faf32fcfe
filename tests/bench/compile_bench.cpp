// Compiling the specs in process: parse and resolve, translate, CGAL
// realizability, lasso search and plan check (driver::compile_mission_text),
// and the JSON; and generated teams of growing size.
// Run: build/tests/bench/compile_bench
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "team_missions.hpp"

namespace {

using namespace ltl2cbf;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void compile(benchmark::State& state, const std::string& spec) {
  const std::string text = read(std::string(LTL2CBF_SPECS) + "/" + spec);
  for (auto _ : state) {
    const driver::Compilation c = driver::compile_mission_text(spec, text);
    std::string json = plan::write_plan_json(*c.mission, *c.plan);
    benchmark::DoNotOptimize(json);
  }
}

/// Compile time against team size: independent sequences (3^n states as one
/// automaton; planned part by part) and coverage (n G F conjuncts).
void team(benchmark::State& state, bool coverage) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = coverage ? testing::coverage_team(n) : testing::sequencing_team(n);
  for (auto _ : state) {
    const driver::Compilation c = driver::compile_mission_text("team.ltl", text);
    if (!c.ok()) {
      state.SkipWithError("the team's mission did not compile");
      return;
    }
    std::string json = plan::write_plan_json(*c.mission, *c.plan);
    benchmark::DoNotOptimize(json);
  }
  state.counters["robots"] = n;
}

}  // namespace

BENCHMARK_CAPTURE(team, sequencing, false)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(team, coverage, true)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, coverage100, std::string("coverage100.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, paper, std::string("paper.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, sequencing, std::string("sequencing.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, patrol, std::string("patrol.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, five_robots, std::string("five_robots.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, patrol8, std::string("patrol8.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
