// Planning: the lasso search over the formula's automaton, pruned of what the
// geometry cannot realize, turned into constrained reachability problems and
// proven against the negation (check_plan.hpp) before it is returned.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"
#include "ltl2cbf/support/progress.hpp"

namespace ltl2cbf::plan {

/// What planning found besides the plan: the automaton the lasso runs in
/// (the formula's, pruned of unrealizable edges) and the (source, target)
/// pairs of its edges that the lasso takes. Not stored in plan files.
struct PlanSearch {
  automata::BuchiAutomaton automaton;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> lasso_edges;
};

struct PlanOptions {
  int max_candidates = 64;  ///< lassos tried before giving up
  /// Agents held where they are (lost robots, plan/replan.hpp): their bodies
  /// are not asked to start clear of the regions they keep out of.
  std::vector<std::size_t> held_agents;
  /// Goals the team stalled on where it is now (plan/replan.hpp): the plan's
  /// first move, out of the letter that holds at the start, asks for none of
  /// them again. (Later moves may: the goal is set aside, not forbidden.)
  std::vector<automata::Cube> set_aside;
  /// Planning part by part: "planning" per part, then "proving" per part
  /// (the composed plan against each part's negation).
  Progress progress;
};

struct PlanResult {
  Plan plan;
  /// One per automaton planned in: the formula's, or each independent part's (plan/parts.hpp).
  std::vector<PlanSearch> searches;
  bool in_parts = false;  ///< planned part by part (build_plan_in_parts), not over the whole formula
};

/// Prunes the edges of `automaton` (the formula's, over the mission's
/// propositions) that the geometry cannot realize, searches accepting lassos by
/// estimated travel from the initial letter, and returns the first whose
/// every trace satisfies the formula (check_plan against `negated`, an
/// automaton of ¬φ). On failure adds a diagnostic at the formula:
/// unsatisfiable, unrealizable (naming the propositions), violated at the
/// start (quoting the value), or no plan passed the check.
std::optional<PlanResult> build_plan(const mission::Mission& mission, const automata::BuchiAutomaton& automaton,
                                     const automata::BuchiAutomaton& negated, const SourceBuffer& source,
                                     Diagnostics& diagnostics, const PlanOptions& options = {});
/// The same with the mission's realizability tables built by the caller
/// (shared when planning several parts of one mission).
std::optional<PlanResult> build_plan(const mission::Mission& mission, const automata::BuchiAutomaton& automaton,
                                     const automata::BuchiAutomaton& negated, const SourceBuffer& source,
                                     Diagnostics& diagnostics, const PlanOptions& options,
                                     geometry::Realizability& realizability);

}  // namespace ltl2cbf::plan
