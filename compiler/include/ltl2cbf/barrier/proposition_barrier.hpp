// The barrier function behind each atomic proposition of a mission, over the
// team's stacked state (state_layout.hpp): "agent in region" is the region's
// h at the agent's point; a global constraint is its expression.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::barrier {

/// Stacked start positions [x0, y0, x1, y1, ...].
std::vector<double> start_state(const mission::Mission& mission);

/// h of proposition `i` at the stacked state `x` (size state_dim(agents)).
double proposition_value(const mission::Mission& mission, std::size_t i, std::span<const double> x);
/// Whether proposition `i` holds at `x` (h ≥ 0).
inline bool proposition_holds(const mission::Mission& mission, std::size_t i, std::span<const double> x) {
  return proposition_value(mission, i, x) >= 0;
}
/// ∇h of proposition `i` at `x`, into `g` (same size as x; zero outside the
/// agent's slice for region propositions).
void proposition_gradient(const mission::Mission& mission, std::size_t i, std::span<const double> x,
                          std::span<double> g);

/// The level a goal literal must reach for a visit: "r1.A" becomes true when
/// h ≥ visit_level — the controlled point `visit_margin` metres inside A
/// (level_at_depth); a global constraint when h ≥ kConstraintVisitLevel.
inline constexpr double kConstraintVisitLevel = 1e-3;
double visit_level(const mission::Mission& mission, std::size_t i);
/// The same for agent-in-region pairs whether or not a proposition names them.
double visit_level(const mission::Mission& mission, const mission::Region& region);
/// The level h must stay at or below while "!r1.O" holds: the agent's
/// clearance radius (its body around the controlled point) outside O, and
/// Remark 2's ε below that; −ε for a global constraint.
double avoid_level(const mission::Mission& mission, std::size_t i);
double avoid_level(const mission::Mission& mission, const mission::Agent& agent, const mission::Region& region);

/// The levels the planner keeps (realizability, routes): with declared
/// uncertainty, a visit is deeper and an avoided region wider by the agent's
/// margin (Agent::uncertainty_margin), as the executor's robust rows keep
/// them; without it, visit_level and avoid_level.
double planning_visit_level(const mission::Mission& mission, const mission::Agent& agent,
                            const mission::Region& region);
double planning_avoid_level(const mission::Mission& mission, const mission::Agent& agent,
                            const mission::Region& region);
/// The largest agent margin: regions' visit polygons are shared by the team.
double largest_uncertainty_margin(const mission::Mission& mission);

/// A bound on the Hessian of a global constraint's h over the workspace
/// (Frobenius norm of interval bounds of its second derivatives, Boost.Interval;
/// +inf when an expression cannot be bounded there) and how many agents it involves.
struct Curvature {
  double hessian = 0;
  std::size_t agents = 0;
  /// The sampled-data margin (region_barrier.hpp's sampled_margin) for
  /// displacements of at most `reach` per agent: ½·hessian·(agents·reach²).
  double margin(double reach) const { return 0.5 * hessian * static_cast<double>(agents) * reach * reach; }
};
Curvature constraint_curvature(const mission::Mission& mission, const mission::Constraint& constraint);

/// An enclosure [lo, hi] of a global constraint's h when each agent's point
/// lies in its box `boxes[agent]` = (lower-left, upper-right) corners
/// (Boost.Interval, rounded outward: every value is inside).
struct Range {
  double lo = 0, hi = 0;
};
Range constraint_range(const mission::Constraint& constraint,
                       const std::vector<std::pair<mission::Vec2, mission::Vec2>>& boxes);

/// The sampled-data margin of proposition i's literal at x (region_barrier.hpp).
double sampled_margin(const mission::Mission& mission, std::size_t i, bool inside, std::span<const double> x,
                      double reach);

/// The C++17 functions `h_<id>(const double* x)` and `grad_h_<id>(const
/// double* x, double* g)` of a global constraint over the stacked state.
void emit_constraint_cpp(std::ostream& out, const mission::Constraint& constraint, std::size_t state_dim,
                         const std::string& id);

}  // namespace ltl2cbf::barrier
