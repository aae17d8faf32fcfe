#include "ltl2cbf/plan/time_bounds.hpp"

#include <cmath>

#include "ltl2cbf/barrier/region_barrier.hpp"

namespace ltl2cbf::plan {

GoalBound goal_bound(const mission::Mission& m, Literal literal) {
  const auto& p = m.propositions[literal.proposition];
  const auto b = barrier::bounds(m.regions[static_cast<std::size_t>(p.region)], m.workspace);
  GoalBound g;
  // −h − ε is bounded by −min h − ε and is at worst −max h − ε.
  g.max = literal.positive ? b.max : -b.min - m.params.epsilon;
  g.worst = literal.positive ? b.min : -b.max - m.params.epsilon;
  const double rho = m.params.rho;
  g.time_alone = g.worst >= 0 ? 0.0 : std::pow(-g.worst, 1 - rho) / (m.params.gamma * (1 - rho));
  return g;
}

TimeBounds worst_case_bounds(const mission::Mission& m, const ReachProblem& p) {
  double sum_max = 0, sum_min = 0;
  const double a = m.params.alpha;
  for (const Literal& l : p.goal.literals()) {
    if (!m.propositions[l.proposition].is_region()) continue;
    const GoalBound g = goal_bound(m, l);
    sum_max += a * g.max;
    sum_min += a * g.worst;
  }
  return {(sum_max - sum_min) / m.params.gamma, 0};
}

}  // namespace ltl2cbf::plan
