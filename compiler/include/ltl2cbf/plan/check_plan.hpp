// The proof of a plan against the formula: a product of the plan's automaton
// with an automaton of the negation, which must have no accepting cycle.
#pragma once

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::plan {

/// The plan automaton's language — every trace the plan can produce as the
/// executor runs it (during problem j every instant satisfies Σ_j; it ends at
/// the first instant Γ_j ∧ Σ_j holds), cycle repeated forever, stutters
/// allowed — intersected with `negated` (an automaton of ¬φ over the same
/// propositions); letters no realizable valuation has are left out. True when
/// the intersection is empty and every problem can end (Γ_j ∧ Σ_j is
/// realizable). False also when a letter names a proposition beyond the
/// automaton's, or when the cycle is empty.
bool check_plan(const Plan& plan, const automata::BuchiAutomaton& negated, geometry::Realizability& realizability);

}  // namespace ltl2cbf::plan
