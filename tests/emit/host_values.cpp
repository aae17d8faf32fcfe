// The host side of the generated-versus-host comparison: compiles a mission
// (as `ltl2cbf compile` does) and prints its host plan's barrier values at
// the shared sample points (sample_points.hpp).
// Usage: host_values MISSION.ltl > host.txt
#include <cstdio>

#include "emit/sample_points.hpp"
#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"

int main(int argc, char** argv) {
  using namespace ltl2cbf;
  if (argc != 2) {
    std::fprintf(stderr, "usage: host_values MISSION.ltl\n");
    return 2;
  }
  const driver::Compilation c = driver::compile_mission_file(argv[1]);
  if (!c.ok()) {
    std::fputs(format_diagnostics(c.diagnostics).c_str(), stderr);
    return 1;
  }
  const mission::Mission& m = *c.mission;
  const sim::HostPlan host(m, *c.plan, m.params.dt);
  testing::print_barrier_samples(host, m.propositions.size(), 2 * m.agents.size(), m.workspace.xmin, m.workspace.xmax,
                                 m.workspace.ymin, m.workspace.ymax, stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
