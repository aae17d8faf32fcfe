// An automaton started where a run already is: after a trace w, the states a
// nondeterministic Büchi automaton can be in form a set S; the words it
// accepts from S are those v with w·v accepted. Replanning (plan/replan.hpp)
// plans in φ's automaton from S and proves against ¬φ's from its own set.
#pragma once

#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/automata/cube.hpp"

namespace ltl2cbf::automata {

/// `a` with a fresh initial state whose edges are those of every state in
/// `states` (one flag per state of `a`), each label conjoined with `restrict`
/// (edges it makes unsatisfiable are left out). The fresh state is not
/// accepting (no edge enters it); the others keep their flags, and their
/// edges are restricted the same way. Empty `states` (no run reads w) gives
/// an automaton that accepts nothing. Precondition: states.size() == a.num_states().
BuchiAutomaton start_at(const BuchiAutomaton& a, const std::vector<bool>& states, const Cube& restrict = {});

/// The states `a` can be in after reading `letter` from `states` (one flag
/// per state): the targets of the edges from them whose label holds.
std::vector<bool> step(const BuchiAutomaton& a, const std::vector<bool>& states, const Letter& letter);

/// The states `a` can be in after reading `trace` from its initial state
/// (every flag false: no run reads it).
std::vector<bool> states_after(const BuchiAutomaton& a, const std::vector<Letter>& trace);

}  // namespace ltl2cbf::automata
