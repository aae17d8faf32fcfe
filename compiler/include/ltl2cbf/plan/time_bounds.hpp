// Finite-time bounds of a reachability problem (the paper's Proposition 1 and
// Theorem 1), evaluated from the worst start in the workspace.
#pragma once

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::plan {

struct TimeBounds {
  double composite = 0;  ///< (Σα_i M_i − Σα_i min h_i) / γ over the goal functions (region literals)
  double invariance = 0; ///< Σ's rows start satisfied (the previous step ended inside Σ): 0
};
TimeBounds worst_case_bounds(const mission::Mission& mission, const ReachProblem& problem);

/// The bound M of goal literal `literal`'s function ℓ (h for "true", −h − ε
/// for "false") over the workspace, and its worst value there. Region
/// propositions only.
struct GoalBound {
  double max = 0;    ///< M
  double worst = 0;  ///< min of ℓ over the workspace
  double time_alone = 0;  ///< Proposition 1: |worst|^(1−ρ) / (γ(1−ρ)), 0 when worst ≥ 0
};
GoalBound goal_bound(const mission::Mission& mission, Literal literal);

}  // namespace ltl2cbf::plan
