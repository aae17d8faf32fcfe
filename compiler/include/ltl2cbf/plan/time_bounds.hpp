// Finite-time bounds of a reachability problem (the paper's Proposition 1 and
// Theorem 1), evaluated from the worst start in the workspace.
#pragma once

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::plan {

struct TimeBounds {
  double rate = 0;  ///< γ_j, the composite row's rate (reach_rate)
  /// (Σα_i M_i − Σα_i min h_i) / γ_j over the composite goals (regions to
  /// enter); at least each region-to-leave goal's own bound.
  double composite = 0;
  double invariance = 0;  ///< Σ's rows start satisfied (the previous step ended inside Σ): 0
};

/// The composite reach row's rate γ_j. Paper formulation: the mission's γ.
/// Distance formulation, where every h is in metres: γ_j = 0.9·α·min_i v_i·g_i
/// over the composite goals, v_i the speed agent i can reach in every
/// direction (its octagon's or wheel diamond's inradius; γ when it has no
/// bound) and g_i the smallest ‖∇h_i‖ outside the region — so that any one
/// robot can satisfy the row alone within its limits, and the robots move at
/// their speed (the default nominal input) with the row as the certificate.
double reach_rate(const mission::Mission& mission, const ReachProblem& problem);
/// The speed agent `agent` can reach in every direction (m/s), or 0 when unbounded.
double isotropic_speed(const mission::Mission& mission, std::size_t agent);
TimeBounds worst_case_bounds(const mission::Mission& mission, const ReachProblem& problem);

/// The bound M of goal literal `literal`'s function ℓ (h for "true",
/// avoid_level − h for "false") over the workspace, and its worst value there. Region
/// propositions only.
struct GoalBound {
  double max = 0;         ///< M
  double worst = 0;       ///< min of ℓ over the workspace
  double time_alone = 0;  ///< Proposition 1: |worst|^(1−ρ) / (γ(1−ρ)), 0 when worst ≥ 0
};
GoalBound goal_bound(const mission::Mission& mission, Literal literal);

}  // namespace ltl2cbf::plan
