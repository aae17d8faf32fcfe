// Generalized Büchi → state-based Büchi, SCC by SCC: within each strongly
// connected component only the acceptance sets that some but not all of its
// inner edges carry are counted (and of those, none implied on every inner
// edge by another counted set), so SCCs whose edges all accept need one copy
// per state and non-accepting SCCs one non-accepting copy; elsewhere the
// classic counter construction (e.g. Baier & Katoen, Principles of Model
// Checking, Theorem 4.56), with letter-wise acceptance split per edge.
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/automata/gba.hpp"

namespace ltl2cbf::automata {

/// The Büchi automaton over `propositions` accepting what `gba` accepts.
/// `order`: a permutation of 0 … gba.acceptance_sets − 1, the order in which
/// each SCC counts its sets (it changes the result's size, not its language).
/// Only states reachable from the initial one are built; the result is not
/// reduced (postprocess.hpp does that).
BuchiAutomaton degeneralize(const GeneralizedBuchi& gba, const std::vector<std::string>& propositions,
                            const std::vector<int>& order);

}  // namespace ltl2cbf::automata
