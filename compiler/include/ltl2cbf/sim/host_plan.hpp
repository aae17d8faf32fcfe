// A plan as the runtime's Executor reads it, built at run time from a
// compiled mission (the host-side twin of the generated headers): used by
// `ltl2cbf simulate` on any mission without generating code.
#pragma once

#include <cstddef>
#include <vector>

#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf_rt/expression_program.hpp"

namespace ltl2cbf::sim {

struct HostLiteral {
  unsigned char proposition;
  signed char sense;  ///< +1: must be (become) true; −1: false
};

class HostPlan {
 public:
  // Capacities of the executor's fixed-size QP (it lives on the stack).
  static constexpr std::size_t kMaxStateDim = 32;  ///< 16 agents
  static constexpr std::size_t kMaxGoals = 16;
  static constexpr std::size_t kMaxSafe = 48;

  struct Problem {
    std::size_t goal_count = 0;
    HostLiteral goal[kMaxGoals];
    std::size_t safe_count = 0;
    HostLiteral safe[kMaxSafe];
    double time_bound = 0;
  };
  struct Agent {
    double max_speed;  ///< < 0: none
  };
  struct Parameters {
    double gamma, rho, epsilon, alpha, dt;
  };
  struct Workspace {
    double xmin, xmax, ymin, ymax;
  };

  /// Preconditions: at most 16 agents, 16 goal and 48 safe literals per
  /// problem, 255 propositions (checked by fits()). `mission` outlives this.
  HostPlan(const mission::Mission& mission, const plan::Plan& plan, double dt);
  /// Whether the mission fits the capacities above (including each
  /// constraint's program and its derivatives' fitting 256 instructions).
  static bool fits(const mission::Mission& mission, const plan::Plan& plan);

  std::size_t state_dim() const { return barrier::state_dim(agents_.size()); }
  std::size_t num_agents() const { return agents_.size(); }
  std::size_t num_problems() const { return problems_.size(); }
  std::size_t first_cycle_problem() const { return first_cycle_; }
  const Parameters& parameters() const { return params_; }
  const Workspace& workspace() const { return workspace_; }
  bool is_region(std::size_t i) const { return mission_.propositions[i].is_region(); }
  std::size_t agent_of(std::size_t i) const { return static_cast<std::size_t>(mission_.propositions[i].agent); }
  const Agent& agent(std::size_t i) const { return agents_[i]; }
  const Problem& problem(std::size_t j) const { return problems_[j]; }
  /// h of proposition i at the stacked (controlled-point) state x.
  double value(std::size_t i, const double* x) const;
  /// ∇h of proposition i at x, into g[state_dim()].
  void gradient(std::size_t i, const double* x, double* g) const;

 private:
  const mission::Mission& mission_;
  std::vector<Agent> agents_;
  std::vector<Problem> problems_;
  std::size_t first_cycle_ = 0;
  Parameters params_{};
  Workspace workspace_{};
  // Constraints run as the runtime's postfix programs, as plans loaded at run
  // time do: h and each partial derivative.
  using Program = rt::ExpressionProgram<256, 64>;
  std::vector<Program> constraint_values_;
  std::vector<std::vector<Program>> constraint_gradients_;  // [constraint][variable]
};

}  // namespace ltl2cbf::sim
