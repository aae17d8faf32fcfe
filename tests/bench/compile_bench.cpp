// Compiling specs/paper.ltl in process: parse and resolve, translate, CGAL
// realizability, lasso search and plan check (driver::compile_mission_text), and the JSON.
// Run: build/tests/bench/compile_bench
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/plan/plan_file.hpp"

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

}  // namespace

BENCHMARK_CAPTURE(compile, paper, std::string("paper.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, sequencing, std::string("sequencing.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, patrol, std::string("patrol.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, five_robots, std::string("five_robots.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, patrol8, std::string("patrol8.ltl"))->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
