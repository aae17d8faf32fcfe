// The control step as a Robotarium loop runs it: Executor::step_unicycle on
// a team of N GRITSbot unicycles (0.033 s), every robot crossing the arena
// to the mirror of its start so that neighbours meet: collision rows for the
// pairs in range, workspace, wheel-limit and obstacle rows, one QP per step.
// The figure is the mean time of one control step along a 300-step run
// (the team moves between iterations, as it does on the testbed).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "ltl2cbf_rt/executor.hpp"
#include "runtime/team_plan.hpp"

namespace {

using ltl2cbf::rt::Dynamics;
using ltl2cbf::rt::Executor;
using ltl2cbf::testing::TeamPlan;

void team_step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double spacing = 0.35, half = 0.5 * spacing * side + 0.5;
  std::vector<double> starts;
  std::vector<TeamPlan::Disc> goals;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * spacing * (side - 1) + spacing * (i % side),
                 y = -0.5 * spacing * (side - 1) + spacing * (i / side);
    starts.insert(starts.end(), {x, y});
    goals.push_back({-x, -y, 0.08});  // through the centre: everyone meets
  }
  const TeamPlan plan(starts, goals, {0, 0, 0}, Dynamics::kUnicycle, 0.2, 0.033, {-half, half, -half, half});
  Executor<TeamPlan> exec(plan);
  std::vector<double> poses, dxu(2 * n), initial;
  for (int i = 0; i < n; ++i)
    poses.insert(poses.end(), {starts[2 * i], starts[2 * i + 1], std::atan2(-starts[2 * i + 1], -starts[2 * i])});
  initial = poses;
  int k = 0;
  long rows = 0, steps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(exec.step_unicycle(poses.data(), dxu.data()));
    rows += exec.row_count();
    ++steps;
    for (int i = 0; i < n; ++i) {
      poses[3 * i] += 0.033 * dxu[2 * i] * std::cos(poses[3 * i + 2]);
      poses[3 * i + 1] += 0.033 * dxu[2 * i] * std::sin(poses[3 * i + 2]);
      poses[3 * i + 2] += 0.033 * dxu[2 * i + 1];
    }
    if (++k == 300) {  // start the run again
      k = 0;
      poses = initial;
      exec.reset();
    }
  }
  state.counters["robots"] = n;
  state.counters["rows"] = static_cast<double>(rows) / static_cast<double>(steps);
}

}  // namespace

BENCHMARK(team_step)->Arg(2)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
