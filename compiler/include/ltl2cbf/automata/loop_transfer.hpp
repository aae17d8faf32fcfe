// Self-loops that another state can take over. A state t whose loop (label L)
// another state u also reads (u → u and u → t on every letter of L), entered
// only from states that could enter u instead with the same letters, does not
// need its loop: a run that enters t and loops there k times can enter u, loop
// there k − 1 times and step into t on the last, visiting t once; a run that
// loops in t forever loops in u, so u must accept if t does. Without its loop
// t may become equivalent to another state: in rand-298's automaton, the
// state "no b from here" loops on ¬a ∧ ¬b as the state "a Z not yet followed
// by an X" does; without the loop it is simulated by "a ∧ ¬b forever" and
// merges with it (6 states → 5, Spot's size). Removing edges only removes
// words, and every accepting run has a counterpart: the language is the same.
#pragma once

#include <optional>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

/// `a` without the self-loops that another state takes over (above), tried
/// state by state on the automaton as it becomes; nothing when no loop can
/// go. The initial state keeps its loops (a run may start in them).
std::optional<BuchiAutomaton> without_transferable_loops(const BuchiAutomaton& a);

}  // namespace ltl2cbf::automata
