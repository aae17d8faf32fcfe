// Planning a large team part by part. A formula whose top-level conjuncts
// fall into groups over disjoint agents (φ = φ_1 ∧ … ∧ φ_k, no agent or
// coupled constraint shared between groups) is translated, planned and
// proved per group; the parts' plans run side by side. The product
// automaton of the whole formula, exponential in the number of parts (eight
// robots with F(a_i ∧ F b_i) each: 3^8 states), is never built.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/build_plan.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

/// A group of the formula's top-level conjuncts and the agents they concern
/// (sorted): the agents of its region propositions and those each of its
/// constraint propositions' h depends on.
struct FormulaPart {
  ltl::Formula formula = nullptr;
  std::vector<std::size_t> agents;
};

/// The mission formula's top-level conjuncts grouped into parts over disjoint
/// agents (connected components of "share an agent"), in the order of their
/// first conjunct. One part, the whole formula, when it does not split: a
/// single conjunct, conjuncts all linked, or a conjunct without propositions.
std::vector<FormulaPart> independent_parts(ltl::FormulaFactory& factory, const mission::Mission& mission);

/// One part's automata over the mission's propositions: of φ_i and of ¬φ_i.
struct PartAutomata {
  automata::BuchiAutomaton automaton, negated;
};

/// Plans each part with build_plan (one shared realizability table) and
/// composes the parts' plans into one: problem j of the composition runs
/// problem j of every part at once (a part whose prefix or cycle is shorter
/// keeps its last letter meanwhile); the plan is then proved against every
/// ¬φ_i (check_plan). When that side-by-side plan fails a proof (a part
/// whose reached goals may not be left while the others finish), the parts
/// run one after another instead, the others keeping their letters, which is
/// a stuttering of each part's own proven plan.
/// `whole`, when given, holds the automata of the whole formula (small
/// enough to have been translated): it is planned too, and the plan with the
/// shorter estimated_duration kept (ties: the whole formula's), since a lasso
/// over the product can interleave the parts better than lockstep.
/// Precondition: `parts` is not empty; with one part and no `whole` this is
/// build_plan. Diagnostics as build_plan's, of the plan kept.
std::optional<PlanResult> build_plan_in_parts(const mission::Mission& mission, const std::vector<PartAutomata>& parts,
                                              const PartAutomata* whole, const SourceBuffer& source,
                                              Diagnostics& diagnostics, const PlanOptions& options = {});

/// The sum over the prefix and one cycle of each problem's shortest_time: what
/// the plan would take at best.
double estimated_duration(const Plan& plan);

/// The plans of parts over disjoint propositions (`propositions[i]` those of
/// part i) composed side by side (`sequential` false) or one after another.
/// Preconditions: every plan starts from `initial_letter`; each plan's letters
/// other than the initial one mention only its part's propositions.
Plan compose_plans(const std::vector<Plan>& plans, const std::vector<Bits>& propositions, bool sequential);

}  // namespace ltl2cbf::plan
