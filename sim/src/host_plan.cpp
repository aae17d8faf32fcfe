#include "ltl2cbf/sim/host_plan.hpp"

#include <cmath>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/plan/routes.hpp"
#include "ltl2cbf/plan/time_bounds.hpp"
#include "ltl2cbf/sim/program.hpp"

namespace ltl2cbf::sim {
namespace {

std::vector<rt::Literal> literals(const plan::Letter& c, const plan::Letter* implied = nullptr) {
  std::vector<rt::Literal> out;
  for (const plan::Literal& l : c.literals())
    out.push_back(
        {static_cast<std::uint16_t>(l.proposition), static_cast<signed char>(l.positive ? 1 : -1),
         implied && (l.positive ? implied->requires_true(l.proposition) : implied->requires_false(l.proposition))});
  return out;
}

}  // namespace

bool HostPlan::fits(const mission::Mission& m, const plan::Plan&) {
  const std::size_t dim = barrier::state_dim(m.agents.size());
  if (m.propositions.size() > 65535 || m.agents.size() > 65535) return false;
  for (const auto& c : m.constraints) {
    Program program;
    if (!compile_expression(c.h, program) || !program.valid()) return false;
    for (std::size_t v = 0; v < dim; ++v) {
      if (!c.h.depends_on(static_cast<int>(v))) continue;
      Program g;
      if (!compile_expression(c.h.derivative(static_cast<int>(v)), g) || !g.valid()) return false;
    }
  }
  return true;
}

HostPlan::HostPlan(const mission::Mission& m, const plan::Plan& plan, double dt) : mission_(m) {
  params_ = {m.params.gamma,
             m.params.rho,
             m.params.epsilon,
             m.params.alpha,
             dt,
             m.params.visit_margin,
             m.params.collision_margin,
             m.params.collisions,
             m.params.formulation == mission::Formulation::Paper ? rt::Formulation::kPaper : rt::Formulation::kDistance,
             plan::waypoint_tolerance(m)};
  const auto& u = m.params.uncertainty;
  params_.uncertainty = {u.position_error, u.heading_error, u.delay, u.disturbance};
  workspace_ = {m.workspace.xmin, m.workspace.xmax, m.workspace.ymin, m.workspace.ymax};
  for (const auto& a : m.agents)
    agents_.push_back(
        {a.dynamics == mission::Dynamics::Unicycle ? rt::Dynamics::kUnicycle : rt::Dynamics::kSingleIntegrator,
         a.start.x, a.start.y, a.heading, a.max_speed ? *a.max_speed : -1.0, a.projection_distance, a.radius,
         a.body_offset, a.clearance_radius()});
  for (const auto* list : {&plan.prefix_problems, &plan.cycle_problems})
    for (const auto& p : *list) {
      literals_.push_back(literals(p.goal, &p.implied));
      literals_.push_back(literals(p.safe));
      const auto b = plan::worst_case_bounds(m, p);
      problems_.push_back({0, nullptr, 0, nullptr, b.composite, b.rate, 0, nullptr});
      std::vector<std::vector<double>> points;
      for (const auto& r : p.routes) {
        points.emplace_back();
        for (const auto& w : r.waypoints) {
          points.back().push_back(w.x);
          points.back().push_back(w.y);
        }
      }
      route_points_.push_back(std::move(points));
      routes_.emplace_back();
      for (std::size_t k = 0; k < p.routes.size(); ++k)
        routes_.back().push_back({static_cast<std::uint16_t>(p.routes[k].agent), p.routes[k].required,
                                  static_cast<std::uint16_t>(p.routes[k].waypoints.size()),
                                  route_points_.back()[k].data()});
    }
  for (std::size_t j = 0; j < problems_.size(); ++j) {
    problems_[j].goal_count = literals_[2 * j].size();
    problems_[j].goal = literals_[2 * j].data();
    problems_[j].safe_count = literals_[2 * j + 1].size();
    problems_[j].safe = literals_[2 * j + 1].data();
    problems_[j].route_count = routes_[j].size();
    problems_[j].routes = routes_[j].data();
  }
  first_cycle_ = plan.prefix_problems.size();
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    visit_.push_back(barrier::visit_level(m, i));
    avoid_.push_back(barrier::avoid_level(m, i));
  }
  for (const auto& c : m.constraints) {
    curvature_.push_back(barrier::constraint_curvature(m, c));
    Program value;
    compile_expression(c.h, value);
    constraint_values_.push_back(value);
    std::vector<std::pair<std::size_t, Program>> g;
    for (std::size_t v = 0; v < state_dim(); ++v) {
      if (!c.h.depends_on(static_cast<int>(v))) continue;
      Program d;
      compile_expression(c.h.derivative(static_cast<int>(v)), d);
      g.emplace_back(v, d);
    }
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
    for (const auto& [v, program] : constraint_gradients_[static_cast<std::size_t>(p.constraint)])
      g[v] = program.evaluate(x);
    return;
  }
  region_gradient(i, x, g + barrier::agent_offset(static_cast<std::size_t>(p.agent)));
}

void HostPlan::region_gradient(std::size_t i, const double* x, double* g) const {
  const auto& p = mission_.propositions[i];
  const std::size_t o = barrier::agent_offset(static_cast<std::size_t>(p.agent));
  const mission::Vec2 d = barrier::gradient(mission_.regions[static_cast<std::size_t>(p.region)], {x[o], x[o + 1]});
  g[0] = d.x;
  g[1] = d.y;
}

double HostPlan::sampled_margin(std::size_t i, bool inside, const double* x, double reach) const {
  const auto& p = mission_.propositions[i];
  if (!p.is_region()) {
    const barrier::Curvature& c = curvature_[static_cast<std::size_t>(p.constraint)];
    return std::isfinite(c.hessian) ? c.margin(reach) : 0.0;  // unbounded: reported by the compiler
  }
  const std::size_t o = barrier::agent_offset(static_cast<std::size_t>(p.agent));
  return barrier::sampled_margin(mission_.regions[static_cast<std::size_t>(p.region)], inside, {x[o], x[o + 1]}, reach);
}

}  // namespace ltl2cbf::sim
