// Edges of a generalized Büchi automaton that other edges make redundant.
// An edge q → t whose every letter other edges q → t also read, with at
// least the same acceptance, adds no word and no accepting run that the
// other edges lack; left in, it still costs the degeneralization copies of
// itself at every level (a waiting loop on `true` beside the loops that
// count G F b and G F ¬b keeps every level looping on every letter, and no
// later simulation can tell which copy to drop).
#pragma once

#include "ltl2cbf/automata/gba.hpp"

namespace ltl2cbf::automata {

/// `gba` without its covered edges that accept nothing: such an edge goes
/// when the edges with the same source and target that remain cover its
/// label and one of them accepts something there. The language is the same, and every
/// accepting run has an accepting counterpart through the same states. Edges
/// that accept something stay: the check that another accepts more on each of
/// their letters costs more than it has been seen to gain. States are kept as
/// they are (unreachable ones too).
GeneralizedBuchi without_covered_edges(GeneralizedBuchi gba);

}  // namespace ltl2cbf::automata
