// Large teams side by side in one run: for coverage missions of n GRITSbots
// (tests/team_missions.hpp coverage_block: a packed block spreading to one
// cell each, G F r_i.C_i for every robot), the compile time (parse to proved
// plan, driver::compile_mission_text), the control step of the executor
// alone (sim::HostExecutor on the poses of a closed-loop run, replayed in
// order: p50 and p99), and simulate's throughput (simulated seconds per
// second of wall time, with its default checks and substeps), and the
// recovery path: a step of the block squeezed until its bodies overlap, and
// of the block with a jam of nine robots in its middle (the QP infeasible,
// the step relaxed).
//
// Run: build/tests/bench/large_teams_bench [--sizes 100,400,1000] [--seconds S] [--write-missions DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "ltl2cbf_rt/host/to_string.hpp"
#include "team_missions.hpp"

namespace {

using namespace ltl2cbf;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Recovery {
  double median_ms = 0;  // median of 11 steps where the team stands, from a fresh executor
  std::string status;    // of the last step
};

struct Row {
  int robots = 0;
  double compile_s = 0, step_p50_ms = 0, step_p99_ms = 0, simulated_per_s = 0, simulated_s = 0;
  Recovery recovery, jammed;  // the block squeezed until every body overlaps; a jam of nine in its middle
  std::size_t steps = 0;
  std::string error;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

Recovery recovery_step(const sim::HostPlan& plan, const std::vector<double>& poses) {
  sim::HostExecutor exec(plan);
  std::vector<double> dxu(plan.state_dim()), ms;
  Recovery r;
  for (int k = 0; k < 11; ++k) {
    const auto start = Clock::now();
    r.status = rt::to_string(exec.step_unicycle(poses.data(), dxu.data()));
    ms.push_back(1e3 * seconds_since(start));
  }
  r.median_ms = quantile(ms, 0.5);
  return r;
}

Row measure(int n, double seconds, const std::string& write_dir) {
  Row row;
  row.robots = n;
  const std::string text = testing::coverage_block(n), name = "coverage" + std::to_string(n) + ".ltl";
  if (!write_dir.empty()) std::ofstream(write_dir + "/" + name) << text;
  auto start = Clock::now();
  const driver::Compilation c = driver::compile_mission_text(name, text);
  row.compile_s = seconds_since(start);
  if (!c.ok()) {
    row.error = "did not compile";
    return row;
  }
  sim::SimulationOptions options;
  options.cycles = 1000;  // the time limit ends the run
  options.max_time = seconds;
  start = Clock::now();
  const sim::SimulationResult result = sim::simulate(*c.mission, *c.plan, c.automata, options);
  const double wall = seconds_since(start);
  row.simulated_s = result.time;
  row.simulated_per_s = wall > 0 ? result.time / wall : 0;
  // The executor alone, on the run's poses in order.
  const sim::HostPlan plan(*c.mission, *c.plan, c.mission->params.dt);
  sim::HostExecutor exec(plan);
  std::vector<double> dxu(plan.state_dim()), step_ms;
  for (const auto& sample : result.samples) {
    start = Clock::now();
    exec.step_unicycle(sample.pose.data(), dxu.data());
    step_ms.push_back(1e3 * seconds_since(start));
  }
  row.steps = step_ms.size();
  row.step_p50_ms = quantile(step_ms, 0.5);
  row.step_p99_ms = quantile(step_ms, 0.99);
  if (result.collision_steps > 0 || result.body_overlap_steps > 0) row.error = "bodies overlapped";
  // The recovery path: the block squeezed to 40 % of its spacing (every
  // body overlaps its neighbours), and the block as it starts with a jam in
  // its middle (the robots within 1.5 spacings of the middle one squeezed
  // the same way); each stepped where it stands from a fresh executor.
  const auto& agents = c.mission->agents;
  const auto& middle = agents[agents.size() / 2].start;
  double spacing = 1e300;
  for (const auto& a : agents)
    if (&a.start != &middle) spacing = std::min(spacing, std::hypot(a.start.x - middle.x, a.start.y - middle.y));
  std::vector<double> squeezed, jammed;
  for (const auto& a : agents) {
    squeezed.insert(squeezed.end(), {0.4 * a.start.x, 0.4 * a.start.y, a.heading});
    const bool near = std::hypot(a.start.x - middle.x, a.start.y - middle.y) <= 1.5 * spacing;
    const double k = near ? 0.4 : 1.0;
    jammed.insert(jammed.end(),
                  {middle.x + k * (a.start.x - middle.x), middle.y + k * (a.start.y - middle.y), a.heading});
  }
  row.recovery = recovery_step(plan, squeezed);
  row.jammed = recovery_step(plan, jammed);
  return row;
}

std::vector<int> parse_sizes(const std::string& text) {
  std::vector<int> sizes;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t comma = text.find(',', at);
    const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 100000) return {};
    sizes.push_back(static_cast<int>(v));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{100, 400, 1000};
  double seconds = 5;
  std::string write_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--sizes" && has_value) {
      sizes = parse_sizes(argv[++i]);
    } else if (arg == "--seconds" && has_value) {
      char* end = nullptr;
      seconds = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(seconds > 0)) sizes.clear();
    } else if (arg == "--write-missions" && has_value) {
      write_dir = argv[++i];
    } else {
      sizes.clear();
    }
    if (sizes.empty()) {
      std::fprintf(stderr,
                   "usage: large_teams_bench [--sizes N,N,...] [--seconds S] [--write-missions DIR]\n"
                   "error: bad argument near '%s'\n",
                   arg.c_str());
      return 1;
    }
  }
  std::printf(
      "| robots | compile s | executor step p50 ms | p99 ms | simulate: simulated s per s | steps | recovery step ms "
      "(status): all overlap | a jam of 9 | note |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    const Row r = measure(n, seconds, write_dir);
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f | %zu | %.2f (%s) | %.2f (%s) | %s |\n", r.robots, r.compile_s,
                r.step_p50_ms, r.step_p99_ms, r.simulated_per_s, r.steps, r.recovery.median_ms,
                r.recovery.status.c_str(), r.jammed.median_ms, r.jammed.status.c_str(), r.error.c_str());
    std::fflush(stdout);
  }
  return 0;
}
