// The plan as JSON (schema "ltl2cbf-plan", version 1; documented in
// docs/plan-schema.md): the mission, the formula, the automaton's size, the
// lasso and every reachability problem with its functions, parameters and
// finite-time bounds. Deterministic: the same plan gives the same bytes.
#pragma once

#include <iosfwd>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::emit {

void write_plan_json(std::ostream& out, const mission::Mission& mission, const plan::Plan& plan);

/// Finite-time bounds of one problem (paper, Proposition 1 and Theorem 1),
/// evaluated from the worst start in the workspace (h at its minimum there)
/// and, for the first problem, from the real start.
struct TimeBounds {
  double composite = 0;  ///< (Σα_i M_i − Σα_i h_i(x₀)) / γ for the goal functions
  double invariance = 0; ///< max over Σ's functions of |h(x₀)|^(1−ρ)/(γ(1−ρ)) when violated at x₀ (0 if none)
};
TimeBounds worst_case_bounds(const mission::Mission& mission, const plan::ReachProblem& problem);

}  // namespace ltl2cbf::emit
