#include "ltl2cbf/plan/time_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/resolve/uncertainty.hpp"
#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::plan {

GoalBound goal_bound(const mission::Mission& m, Literal literal) {
  const auto& p = m.propositions[literal.proposition];
  const auto b = barrier::bounds(m.regions[static_cast<std::size_t>(p.region)], m.workspace);
  GoalBound g;
  // avoid − h is bounded by avoid − min h and is at worst avoid − max h.
  const double avoid = barrier::avoid_level(m, literal.proposition);
  g.max = literal.positive ? b.max : avoid - b.min;
  g.worst = literal.positive ? b.min : avoid - b.max;
  const double rho = m.params.rho;
  g.time_alone = g.worst >= 0 ? 0.0 : std::pow(-g.worst, 1 - rho) / (m.params.gamma * (1 - rho));
  return g;
}

double isotropic_speed(const mission::Mission& m, std::size_t agent) {
  return mission::isotropic_speed(m.agents[agent]);
}

double reach_rate(const mission::Mission& m, const ReachProblem& p) {
  if (m.params.formulation == mission::Formulation::Paper) return m.params.gamma;
  double rate = 0;
  bool any = false;
  for (const Literal& l : p.goal.literals()) {
    const auto& prop = m.propositions[l.proposition];
    if (!prop.is_region() || !l.positive) continue;
    const std::size_t agent = static_cast<std::size_t>(prop.agent);
    // The robust rows reserve uncertainty_rate for the errors (uncertainty.hpp):
    // the rate Theorem 1 can count on is what is left.
    double v = isotropic_speed(m, agent);
    if (!(v > 0)) v = m.params.gamma;
    v -= m.agents[agent].uncertainty_rate;
    const double g = barrier::min_gradient_norm(m.regions[static_cast<std::size_t>(prop.region)]);
    rate = any ? std::min(rate, v * g) : v * g;
    any = true;
  }
  return any ? 0.9 * m.params.alpha * rate : m.params.gamma;
}

TimeBounds worst_case_bounds(const mission::Mission& m, const ReachProblem& p) {
  double sum_max = 0, sum_min = 0, own = 0;
  const double a = m.params.alpha;
  const double rate = reach_rate(m, p);
  for (const Literal& l : p.goal.literals()) {
    if (!m.propositions[l.proposition].is_region()) continue;
    const GoalBound g = goal_bound(m, l);
    if (!l.positive) {
      // Its own row rises at min(γ|ℓ|^ρ, γ_j): at most |worst|/γ_j at the
      // capped rate, then Proposition 1's time.
      own = std::max(own, (g.worst < 0 ? -g.worst / rate : 0.0) + g.time_alone);
      continue;
    }
    sum_max += a * g.max;
    sum_min += a * g.worst;
  }
  return {rate, std::max((sum_max - sum_min) / rate, own), 0};
}

}  // namespace ltl2cbf::plan
