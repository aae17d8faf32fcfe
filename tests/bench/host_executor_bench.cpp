// One control step of a large team on the host, dense rows (IdentityQp)
// against sparse rows (SparseQp, CHOLMOD), side by side on the same states:
// the poses of a closed-loop run, replayed in order, of specs/swarm100.ltl
// (100 GRITSbots, 32 of them crossing through the others) and of
// specs/coverage100.ltl (100 GRITSbots spreading from a block to one cell
// each, 100 propositions).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace {

using namespace ltl2cbf;

struct Run {
  driver::Compilation c;
  std::unique_ptr<sim::HostPlan> plan;
  std::vector<std::vector<double>> poses;  // x, y, θ per agent, per step
};

Run make_run(const std::string& spec) {
  Run out;
  out.c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/" + spec);
  if (!out.c.ok()) return out;
  const auto& m = *out.c.mission;
  sim::SimulationOptions options;
  options.cycles = 1;
  options.substeps = 1;
  const auto result = sim::simulate(m, *out.c.plan, out.c.automata, options);
  for (const auto& s : result.samples) out.poses.push_back(s.pose);  // unicycles: x, y, θ each
  out.plan = std::make_unique<sim::HostPlan>(m, *out.c.plan, m.params.dt);
  return out;
}

const Run& run(int mission) {
  static Run swarm = make_run("swarm100.ltl"), coverage = make_run("coverage100.ltl");
  return mission == 0 ? swarm : coverage;
}

template <class Executor>
void step(benchmark::State& state) {
  const Run& r = run(static_cast<int>(state.range(0)));
  if (r.poses.empty()) {
    state.SkipWithError("the mission did not compile or run");
    return;
  }
  Executor exec(*r.plan);
  std::vector<double> dxu(r.plan->state_dim());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(exec.step_unicycle(r.poses[k].data(), dxu.data()));
    if (++k == r.poses.size()) {
      k = 0;
      state.PauseTiming();
      exec.reset();
      state.ResumeTiming();
    }
  }
  state.counters["rows"] = exec.row_count();
  state.counters["steps"] = static_cast<double>(r.poses.size());
}

}  // namespace

BENCHMARK_TEMPLATE(step, rt::Executor<sim::HostPlan>)->Name("swarm100/dense")->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(step, sim::HostExecutor)->Name("swarm100/sparse")->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(step, rt::Executor<sim::HostPlan>)->Name("coverage100/dense")->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(step, sim::HostExecutor)->Name("coverage100/sparse")->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
