// For tests that run plans the way Robotarium users do: compiles a mission
// (optionally for GRITSbots: --robotarium) and serves the runtime's unicycle
// step over a pipe. It prints each agent's start pose (x y θ), then for every
// line of poses (x y θ per agent) it answers one line: v ω per agent, the
// step status, the cycles completed and the active problem. A stand-in for
// the Python module until there is one (tests/robotarium/rps_run.py drives it).
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf_rt/executor.hpp"

int main(int argc, char** argv) {
  using namespace ltl2cbf;
  if (argc < 2) {
    std::fprintf(stderr, "usage: rps_step_server MISSION.ltl [--robotarium]\n");
    return 2;
  }
  driver::CompileOptions options;
  options.robotarium = argc > 2 && std::string(argv[2]) == "--robotarium";
  const driver::Compilation c = driver::compile_mission_file(argv[1], options);
  if (!c.ok()) {
    std::fprintf(stderr, "%s: the mission does not compile\n", argv[1]);
    return 1;
  }
  const mission::Mission& m = *c.mission;
  sim::HostPlan plan(m, *c.plan, m.params.dt);
  rt::Executor<sim::HostPlan> exec(plan);
  const std::size_t n = m.agents.size();
  for (const auto& a : m.agents) std::printf("%.17g %.17g %.17g\n", a.start.x, a.start.y, a.heading);
  std::fflush(stdout);
  std::vector<double> poses(3 * n), dxu(2 * n);
  for (;;) {
    for (double& v : poses)
      if (!(std::cin >> v)) return 0;
    const rt::StepStatus s = exec.step_unicycle(poses.data(), dxu.data());
    for (double v : dxu) std::printf("%.17g ", v);
    std::printf("%d %zu %zu\n", static_cast<int>(s), exec.cycles_completed(), exec.problem());
    std::fflush(stdout);
  }
}
