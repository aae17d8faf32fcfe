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

/// check_plan() for the negation of one independent part of the formula,
/// the plan seen first through the propositions `negated` reads: a letter
/// with fewer literals is realizable whenever the whole one is, so that
/// product has every trace the whole plan's has, and its proof is the
/// whole plan's (at the cost of the part's size, not the team's). Only when
/// it fails (other agents' literals, or coupled constraints between them,
/// ruled a letter out) is the whole plan checked.
bool check_plan_part(const Plan& plan, const automata::BuchiAutomaton& negated, geometry::Realizability& realizability);

}  // namespace ltl2cbf::plan
