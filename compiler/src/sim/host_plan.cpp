#include "ltl2cbf/sim/host_plan.hpp"

#include <bit>
#include <cmath>

#include "ltl2cbf/emit/plan_json.hpp"
#include "ltl2cbf/sim/program.hpp"

namespace ltl2cbf::sim {
namespace {

std::size_t fill(const mission::Mission& m, plan::Cube c, HostLiteral* out) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    if (c.pos >> i & 1) out[k++] = {static_cast<unsigned char>(i), 1};
    if (c.neg >> i & 1) out[k++] = {static_cast<unsigned char>(i), -1};
  }
  return k;
}

}  // namespace

bool HostPlan::fits(const mission::Mission& m, const plan::Plan& plan) {
  if (2 * m.agents.size() > kMaxStateDim || m.propositions.size() > 255) return false;
  for (const auto& c : m.constraints) {
    Program program;
    if (!compile_expression(c.h, program) || !program.valid()) return false;
    for (std::size_t v = 0; v < 2 * m.agents.size(); ++v) {
      Program g;
      if (!compile_expression(c.h.derivative(static_cast<int>(v)), g) || !g.valid()) return false;
    }
  }
  for (const auto* list : {&plan.prefix_problems, &plan.cycle_problems})
    for (const auto& p : *list)
      if (static_cast<std::size_t>(std::popcount(p.goal.pos | p.goal.neg)) > kMaxGoals ||
          static_cast<std::size_t>(std::popcount(p.safe.pos | p.safe.neg)) > kMaxSafe)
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
      q.goal_count = fill(m, p.goal, q.goal);
      q.safe_count = fill(m, p.safe, q.safe);
      q.time_bound = emit::worst_case_bounds(m, p).composite;
      problems_.push_back(q);
    }
  first_cycle_ = plan.prefix_problems.size();
  for (const auto& c : m.constraints) {
    Program value;
    compile_expression(c.h, value);
    constraint_values_.push_back(value);
    std::vector<Program> g(2 * m.agents.size());
    for (std::size_t v = 0; v < g.size(); ++v) compile_expression(c.h.derivative(static_cast<int>(v)), g[v]);
    constraint_gradients_.push_back(std::move(g));
  }
}

double HostPlan::value(std::size_t i, const double* x) const {
  const auto& p = mission_.propositions[i];
  if (p.is_region()) {
    const auto a = static_cast<std::size_t>(p.agent);
    return mission_.regions[static_cast<std::size_t>(p.region)].value({x[2 * a], x[2 * a + 1]});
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
  const auto a = static_cast<std::size_t>(p.agent);
  const auto& r = mission_.regions[static_cast<std::size_t>(p.region)];
  const double px = x[2 * a], py = x[2 * a + 1];
  double* ga = g + 2 * a;
  using Shape = mission::Region::Shape;
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      const double dx = px - r.center.x, dy = py - r.center.y;
      ga[0] = -(2 * r.P[0] * dx + (r.P[1] + r.P[2]) * dy);
      ga[1] = -((r.P[1] + r.P[2]) * dx + 2 * r.P[3] * dy);
      return;
    }
    case Shape::Box:
    case Shape::Polygon: {
      // The active (smallest-margin) edge's inward normal.
      double best = 1e300;
      for (std::size_t e = 0; e < r.vertices.size(); ++e) {
        const auto v0 = r.vertices[e], v1 = r.vertices[(e + 1) % r.vertices.size()];
        const double ex = v1.x - v0.x, ey = v1.y - v0.y, len = std::hypot(ex, ey);
        const double h = (ex * (py - v0.y) - ey * (px - v0.x)) / len;
        if (h < best) {
          best = h;
          ga[0] = -ey / len;
          ga[1] = ex / len;
        }
      }
      return;
    }
    case Shape::HalfPlane:
      ga[0] = -r.normal.x;
      ga[1] = -r.normal.y;
      return;
  }
}

}  // namespace ltl2cbf::sim
