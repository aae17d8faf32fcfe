// Navigation: what each agent does during each problem of a plan, so that a
// mission with a path completes (the CBF-QP alone stops at the face of a wall).
//
// For problem j and each agent with region goals, a shortest route
// (geometry/route.hpp) through its free space — the workspace, inside the
// regions Σ_j keeps true, outside those it keeps false, every boundary moved
// `route_clearance` further than the body needs — to the point of its goal
// set (Γ_j ∧ Σ_j at the visit level, a waypoint tolerance deeper) closest to
// the route's last bend. The runtime follows it leg by leg: a nominal input
// toward the next waypoint at the agent's speed and a reach row
// ∇ℓ·u ≥ rate on ℓ = tolerance − |p − waypoint| (Theorem 1 for one smooth,
// bounded function per leg), with Σ_j's invariance rows unchanged; so the plan
// check, which only assumes Σ_j until Γ_j ∧ Σ_j, covers it as it is.
//
// Direct routes to smooth goals (circles, ellipses, half-planes) are not
// stored: the runtime heads for the goal's h as before (the paper's QP). Goals
// with corners (boxes, polygons) always get their final waypoint, so no
// gradient switches between edges on the way.
//
// Coupled constraints (global constraints Σ_j keeps or Γ_j asks): a small
// sequential QP over every agent's position looks for a configuration where
// the goals, Σ_j, the bodies' separation and the constraints hold together,
// closest to where the agents are; agents that must move to make room get a
// route too (nominal input only: they have no goal). When none is found the
// problem gets a warning at the constraint: not proven, not refuted.
#pragma once

#include <optional>
#include <vector>

#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

/// Work budgets for one compilation (hostile missions must not hang it): the
/// joint-configuration iterations, the visibility tests of route searches, and
/// the team size up to which coupled constraints get configurations. Beyond
/// them, routes and configurations are skipped with a warning ("not checked").
struct NavigationBudget {
  long sqp_iterations = 20'000;
  double route_pairs = 4e6;
  std::size_t max_agents = 64;
};

/// The runtime's arrival radius at a waypoint: half the route clearance, so
/// that cutting a corner by it still keeps half the clearance.
double waypoint_tolerance(const mission::Mission& mission);

/// Fills `implied` and `routes` of every problem of `plan`, with positions
/// carried from the start through the prefix and the cycle (the cycle's
/// routes start where the cycle ends). When the cycle's first pass starts
/// elsewhere than its later passes, the cycle is unrolled once into the prefix
/// (the word prefix·cycle·cycle^ω is the same). Warnings only: a problem
/// without a route keeps the direct approach. Returns how many problems with
/// coupled constraints got no joint configuration (so that planning can
/// prefer a lasso without). Precondition: check_plan(plan).
std::size_t add_routes(const mission::Mission& mission, Plan& plan, geometry::Realizability& realizability,
                       const SourceBuffer& source, Diagnostics& diagnostics, NavigationBudget& budget);

/// How deep a configuration must satisfy its literals (m, and h units for constraints).
struct ConfigurationMargins {
  double visit = 0;       ///< beyond the visit level, for literals to visit
  double clearance = 0;   ///< beyond the body, for regions to avoid, the workspace and other bodies
  double constraint = 0;  ///< constraint literals: h ≥ this (or h ≤ −this)
};

/// Positions for every agent (indexed by agent) where the literals of
/// `visit` hold at their visit levels (regions to enter; constraints) and
/// those of `keep` hold (regions at h ≥ clearance, avoided ones with the body
/// out), inside the workspace, bodies apart, with `margins`; found by a
/// sequential QP (the runtime's IdentityQp on the linearisation, in a trust
/// region) from `initial` (default: `preferred`), each agent staying as
/// close to `preferred` as it can. Nothing when 200 iterations find none: a
/// heuristic, never a proof. `iterations`, when given, is a budget the
/// iterations are taken from (nothing once it is spent); teams larger than
/// NavigationBudget::max_agents get nothing.
std::optional<std::vector<mission::Vec2>> joint_configuration(const mission::Mission& mission, const Letter& visit,
                                                              const Letter& keep,
                                                              const std::vector<mission::Vec2>& preferred,
                                                              const ConfigurationMargins& margins,
                                                              const std::vector<mission::Vec2>* initial = nullptr,
                                                              long* iterations = nullptr);

/// Whether cube-level letter `letter` (its constraint literals with the
/// region literals of the agents they involve) has a joint configuration at
/// the runtime's own levels; true when it has no constraint literal.
/// Tried from the start positions and from each agent's realizability witness.
/// True also when the budget does not allow the check (unknown is not set aside).
bool coupled_letter_holds(const mission::Mission& mission, geometry::Realizability& realizability, const Letter& letter,
                          NavigationBudget& budget);

}  // namespace ltl2cbf::plan
