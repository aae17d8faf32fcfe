// A hand-written plan for teams of any size (capacities 0: sized at
// construction, as host plans are): agent i must reach the disc goal_i
// (distance formulation, h = r − ‖p − c‖) while keeping out of one shared
// disc obstacle. For tests and benchmarks of the executor alone.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::testing {

class TeamPlan {
 public:
  static constexpr std::size_t kMaxStateDim = 0, kMaxGoals = 0, kMaxSafe = 0;
  using Problem = rt::ProblemView;
  struct Disc {
    double x, y, r;
  };

  /// Agents start at `starts` (x, y pairs) and go to discs `goals`; every
  /// agent avoids `obstacle` (radius 0: none).
  TeamPlan(const std::vector<double>& starts, const std::vector<Disc>& goals, Disc obstacle, rt::Dynamics dynamics,
           double speed, double dt, rt::Workspace workspace)
      : goals_(goals), obstacle_(obstacle), workspace_(workspace) {
    const std::size_t n = goals.size();
    params_ = {1.0, 0.5, 0.01, 1.0, dt, 0.02, 0.005, true, rt::Formulation::kDistance, 0.0};
    const bool uni = dynamics == rt::Dynamics::kUnicycle;
    for (std::size_t i = 0; i < n; ++i) {
      const double radius = uni ? 0.0675 : 0.05, offset = uni ? 0.025 : 0.0, l = uni ? 0.05 : 0.0;
      agents_.push_back({dynamics, starts[2 * i], starts[2 * i + 1], 0.0, speed, 0.05, radius, offset,
                         radius + std::abs(l - offset)});
    }
    // Propositions: 2i = agent i in goal i, 2i + 1 = agent i in the obstacle.
    for (std::size_t i = 0; i < n; ++i) {
      goal_literals_.push_back({static_cast<std::uint16_t>(2 * i), 1});
      if (obstacle.r > 0) safe_literals_.push_back({static_cast<std::uint16_t>(2 * i + 1), -1});
    }
    problem_ = {goal_literals_.size(), goal_literals_.data(), safe_literals_.size(), safe_literals_.data(), 1e9,
                0.9 * speed * 0.5};
  }

  std::size_t state_dim() const { return 2 * agents_.size(); }
  std::size_t num_agents() const { return agents_.size(); }
  std::size_t num_problems() const { return 1; }
  std::size_t first_cycle_problem() const { return 0; }
  const rt::Parameters& parameters() const { return params_; }
  const rt::Workspace& workspace() const { return workspace_; }
  const rt::Agent& agent(std::size_t i) const { return agents_[i]; }
  bool is_region(std::size_t) const { return true; }
  std::size_t agent_of(std::size_t i) const { return i / 2; }
  const Problem& problem(std::size_t) const { return problem_; }
  double value(std::size_t i, const double* x) const {
    const Disc& d = disc(i);
    return d.r - std::hypot(x[2 * (i / 2)] - d.x, x[2 * (i / 2) + 1] - d.y);
  }
  void gradient(std::size_t i, const double* x, double* g) const {
    for (std::size_t k = 0; k < state_dim(); ++k) g[k] = 0;
    const Disc& d = disc(i);
    const double dx = x[2 * (i / 2)] - d.x, dy = x[2 * (i / 2) + 1] - d.y, r = std::hypot(dx, dy);
    if (r > 0) {
      g[2 * (i / 2)] = -dx / r;
      g[2 * (i / 2) + 1] = -dy / r;
    }
  }
  double visit_level(std::size_t) const { return params_.visit_margin; }
  double avoid_level(std::size_t i) const { return -agents_[i / 2].clearance_radius - params_.epsilon; }
  // r − ‖·‖ is concave: ½·reach²/(distance from the centre) bounds its curvature near the edge.
  double sampled_margin(std::size_t i, bool inside, const double* x, double reach) const {
    if (!inside) return 0.0;
    const double h = value(i, x), r = disc(i).r;
    if (h > reach) return 0.0;
    const double nearest = r - h - reach;
    return nearest > 0 ? 0.5 * reach * reach / nearest : 2 * reach;
  }

 private:
  const Disc& disc(std::size_t i) const { return i % 2 == 0 ? goals_[i / 2] : obstacle_; }
  std::vector<Disc> goals_;
  Disc obstacle_;
  rt::Workspace workspace_;
  rt::Parameters params_{};
  std::vector<rt::Agent> agents_;
  std::vector<rt::Literal> goal_literals_, safe_literals_;
  Problem problem_;
};

}  // namespace ltl2cbf::testing
