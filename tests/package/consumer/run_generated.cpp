// ltl2cbf::runtime alone (Eigen, no compiler): the generated plan of the
// paper's mission, run until one cycle is complete.
#include <cstdio>

#include "ltl2cbf_rt/executor.hpp"
#include "plan_data.hpp"

int main() {
  using Plan = ltl2cbf::generated::paper::Plan;
  const Plan plan{};
  ltl2cbf::rt::Executor<Plan> exec(plan);
  double x[Plan::kStateDim], u[Plan::kStateDim];
  for (std::size_t i = 0; i < Plan::kNumAgents; ++i) {
    x[2 * i] = Plan::agent(i).x0;
    x[2 * i + 1] = Plan::agent(i).y0;
  }
  int steps = 0;
  while (exec.cycles_completed() < 1 && steps < 100000) {
    exec.step(x, u);
    for (std::size_t k = 0; k < Plan::kStateDim; ++k) x[k] += Plan::parameters().dt * u[k];
    ++steps;
  }
  std::printf("run_generated: %zu cycle in %d steps\n", exec.cycles_completed(), steps);
  return exec.cycles_completed() == 1 ? 0 : 1;
}
