#include "ltl2cbf/sim/host_plan.hpp"

#include <cmath>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/plan/time_bounds.hpp"
#include "ltl2cbf/sim/program.hpp"

namespace ltl2cbf::sim {
namespace {

std::size_t fill(const plan::Letter& c, HostLiteral* out) {
  std::size_t k = 0;
  for (const plan::Literal& l : c.literals())
    out[k++] = {static_cast<unsigned char>(l.proposition), static_cast<signed char>(l.positive ? 1 : -1)};
  return k;
}

}  // namespace

bool HostPlan::fits(const mission::Mission& m, const plan::Plan& plan) {
  const std::size_t dim = barrier::state_dim(m.agents.size());
  if (dim > kMaxStateDim || m.propositions.size() > 255) return false;
  for (const auto& c : m.constraints) {
    Program program;
    if (!compile_expression(c.h, program) || !program.valid()) return false;
    for (std::size_t v = 0; v < dim; ++v) {
      Program g;
      if (!compile_expression(c.h.derivative(static_cast<int>(v)), g) || !g.valid()) return false;
    }
  }
  for (const auto* list : {&plan.prefix_problems, &plan.cycle_problems})
    for (const auto& p : *list)
      if (p.goal.size() > kMaxGoals || p.safe.size() > kMaxSafe)
        return false;
  return true;
}

HostPlan::HostPlan(const mission::Mission& m, const plan::Plan& plan, double dt) : mission_(m) {
  params_ = {m.params.gamma, m.params.rho, m.params.epsilon, m.params.alpha, dt};
  workspace_ = {m.workspace.xmin, m.workspace.xmax, m.workspace.ymin, m.workspace.ymax};
  for (const auto& a : m.agents) agents_.push_back({a.max_speed ? *a.max_speed : -1.0});
  for (const auto* list : {&plan.prefix_problems, &plan.cycle_problems})
    for (const auto& p : *list) {
      Problem q;
      q.goal_count = fill(p.goal, q.goal);
      q.safe_count = fill(p.safe, q.safe);
      q.time_bound = plan::worst_case_bounds(m, p).composite;
      problems_.push_back(q);
    }
  first_cycle_ = plan.prefix_problems.size();
  for (const auto& c : m.constraints) {
    Program value;
    compile_expression(c.h, value);
    constraint_values_.push_back(value);
    std::vector<Program> g(barrier::state_dim(m.agents.size()));
    for (std::size_t v = 0; v < g.size(); ++v) compile_expression(c.h.derivative(static_cast<int>(v)), g[v]);
    constraint_gradients_.push_back(std::move(g));
  }
}

double HostPlan::value(std::size_t i, const double* x) const {
  const auto& p = mission_.propositions[i];
  if (p.is_region()) {
    const std::size_t o = barrier::agent_offset(static_cast<std::size_t>(p.agent));
    return barrier::value(mission_.regions[static_cast<std::size_t>(p.region)], {x[o], x[o + 1]});
  }
  return constraint_values_[static_cast<std::size_t>(p.constraint)].evaluate(x);
}

void HostPlan::gradient(std::size_t i, const double* x, double* g) const {
  for (std::size_t k = 0; k < state_dim(); ++k) g[k] = 0;
  const auto& p = mission_.propositions[i];
  if (!p.is_region()) {
    const auto& grads = constraint_gradients_[static_cast<std::size_t>(p.constraint)];
    for (std::size_t k = 0; k < state_dim(); ++k) g[k] = grads[k].evaluate(x);
    return;
  }
  const std::size_t o = barrier::agent_offset(static_cast<std::size_t>(p.agent));
  const mission::Vec2 d = barrier::gradient(mission_.regions[static_cast<std::size_t>(p.region)], {x[o], x[o + 1]});
  g[o] = d.x;
  g[o + 1] = d.y;
}

}  // namespace ltl2cbf::sim
