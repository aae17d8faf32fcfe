// A plan as the runtime's Executor reads it, built at run time from a
// compiled mission (the host-side twin of the generated headers): used by
// `ltl2cbf simulate` on any mission without generating code. Capacities are
// 0 ("sized at construction"): any team size.
#pragma once

#include <cstddef>
#include <vector>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf_rt/executor.hpp"
#include "ltl2cbf_rt/expression_program.hpp"
#include "ltl2cbf_rt/host/host_rows.hpp"
#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::sim {

class HostPlan {
 public:
  static constexpr std::size_t kMaxStateDim = 0, kMaxGoals = 0, kMaxSafe = 0;
  /// Host runs may take poses from a network (dds/): late, noisy or missing.
  static constexpr bool kPoseMargins = true;

  /// Literals without a fixed capacity: `goal` and `safe` point into the plan.
  using Problem = rt::ProblemView;

  /// Preconditions: fits(mission, plan). `mission` outlives this.
  HostPlan(const mission::Mission& mission, const plan::Plan& plan, double dt);
  HostPlan(const HostPlan&) = delete;
  HostPlan& operator=(const HostPlan&) = delete;
  /// Whether the runtime can run the mission: at most 65535 propositions, and
  /// each constraint's program and its derivatives fitting 256 instructions.
  static bool fits(const mission::Mission& mission, const plan::Plan& plan);

  std::size_t state_dim() const { return barrier::state_dim(agents_.size()); }
  std::size_t num_agents() const { return agents_.size(); }
  std::size_t num_problems() const { return problems_.size(); }
  std::size_t first_cycle_problem() const { return first_cycle_; }
  const rt::Parameters& parameters() const { return params_; }
  const rt::Workspace& workspace() const { return workspace_; }
  bool is_region(std::size_t i) const { return mission_.propositions[i].is_region(); }
  std::size_t agent_of(std::size_t i) const { return static_cast<std::size_t>(mission_.propositions[i].agent); }
  const rt::Agent& agent(std::size_t i) const { return agents_[i]; }
  const Problem& problem(std::size_t j) const { return problems_[j]; }
  /// h of proposition i at the stacked (controlled-point) state x.
  double value(std::size_t i, const double* x) const;
  /// ∇h of proposition i at x, into g[state_dim()].
  void gradient(std::size_t i, const double* x, double* g) const;
  /// ∇h of region proposition i with respect to its agent's point, into g[2].
  void region_gradient(std::size_t i, const double* x, double* g) const;
  double visit_level(std::size_t i) const { return visit_[i]; }
  double avoid_level(std::size_t i) const { return avoid_[i]; }
  double sampled_margin(std::size_t i, bool inside, const double* x, double reach) const;

 private:
  const mission::Mission& mission_;
  std::vector<rt::Agent> agents_;
  std::vector<Problem> problems_;
  std::vector<std::vector<rt::Literal>> literals_;              // storage behind problems_
  std::vector<std::vector<std::vector<double>>> route_points_;  // [problem][route] x, y, ...
  std::vector<std::vector<rt::Route>> routes_;                  // [problem]
  std::size_t first_cycle_ = 0;
  rt::Parameters params_{};
  rt::Workspace workspace_{};
  std::vector<double> visit_, avoid_;
  std::vector<barrier::Curvature> curvature_;  // per constraint
  // Constraints run as the runtime's postfix programs, as plans loaded at run
  // time do: h and each partial derivative it depends on.
  using Program = rt::ExpressionProgram<256, 64>;
  std::vector<Program> constraint_values_;
  std::vector<std::vector<std::pair<std::size_t, Program>>> constraint_gradients_;  // [constraint] (variable, ∂h)
};

/// The executor host runs use (simulate, the Python module): the runtime's,
/// with dense rows for small teams and sparse ones for large (host_rows.hpp).
using HostExecutor = rt::Executor<HostPlan, rt::host::HostRows>;

}  // namespace ltl2cbf::sim
