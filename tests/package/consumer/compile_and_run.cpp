// ltl2cbf::compiler: the driver API compiles a mission given on the command
// line and the runtime runs it on a host plan (ltl2cbf::sim).
#include <cstdio>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf_rt/executor.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const ltl2cbf::driver::Compilation c = ltl2cbf::driver::compile_mission_file(argv[1]);
  if (!c.ok()) {
    std::fputs(ltl2cbf::format_diagnostics(c.diagnostics).c_str(), stderr);
    return 1;
  }
  ltl2cbf::sim::HostPlan plan(*c.mission, *c.plan, c.mission->params.dt);
  ltl2cbf::rt::Executor<ltl2cbf::sim::HostPlan> exec(plan);
  std::vector<double> x, u(plan.state_dim());
  for (const auto& a : c.mission->agents) x.insert(x.end(), {a.start.x, a.start.y});
  const auto status = exec.step(x.data(), u.data());
  std::printf("compile_and_run: %s, %zu problems, first step status %d\n", c.mission->name.c_str(), plan.num_problems(),
              static_cast<int>(status));
  return 0;
}
