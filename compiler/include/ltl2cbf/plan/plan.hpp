// The plan: an accepting lasso of letters and its constrained reachability
// problems R(Σ_j, Γ_j) (the paper's Definitions 3–5), checked against the
// formula.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

using automata::Cube;

/// One step R_j from letter a_j to a_{j+1} (Definition 4): Γ_j = what a_{j+1}
/// adds (`goal`), Σ_j = what both keep (`safe`). Bits index the mission's
/// propositions; `pos` must be or become true, `neg` false.
struct ReachProblem {
  Cube from, to;
  Cube goal;
  Cube safe;
};

ReachProblem make_problem(Cube from, Cube to);

struct Plan {
  std::size_t automaton_states = 0, automaton_edges = 0;
  std::size_t pruned_edges = 0;  ///< edges whose labels no realizable valuation satisfies
  Cube initial_letter;           ///< the full valuation at the start positions
  /// The lasso's letters: the word is prefix · cycle^ω. prefix[0] is the
  /// initial letter; the cycle ends with the prefix's last letter (its entry).
  std::vector<Cube> prefix, cycle;
  std::vector<ReachProblem> prefix_problems, cycle_problems;
  /// The automaton the lasso runs in (pruned of unrealizable edges), and the
  /// (source, target) pairs of its edges that the lasso takes.
  automata::BuchiAutomaton automaton;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> lasso_edges;
  double cost = 0;            ///< estimated travel (m) of the prefix and one cycle
  int lassos_rejected = 0;    ///< candidate lassos that failed the plan check
};

struct PlanOptions {
  int max_candidates = 64;  ///< lassos tried before giving up
};

/// Translates the mission's formula, prunes the edges that the geometry
/// cannot realize, searches accepting lassos by estimated travel from the
/// initial letter, and returns the first whose every trace satisfies the
/// formula (check_plan). On failure adds a diagnostic at the formula:
/// unsatisfiable, unrealizable (naming the propositions), violated at the
/// start (quoting the value), or no plan passed the check.
std::optional<Plan> build_plan(ltl::FormulaFactory& factory, const mission::Mission& mission,
                               const SourceBuffer& source, Diagnostics& diagnostics,
                               const PlanOptions& options = {});

/// The plan automaton's language — every trace the plan can produce, cycle
/// repeated forever, stutters allowed — intersected with `negated` (an
/// automaton of ¬φ over the same propositions); letters no realizable
/// valuation has are left out. True when the intersection is empty.
bool check_plan(const Plan& plan, const automata::BuchiAutomaton& negated, geometry::Realizability& realizability);

}  // namespace ltl2cbf::plan
