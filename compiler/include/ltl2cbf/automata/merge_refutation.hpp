// Words that refute merges of states without an automaton of the complement:
// the cheap first test of state merging (merge.hpp).
#pragma once

#include <vector>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

/// Pairs of states whose merge a word refutes, and whether every pair is.
struct MergeRefutations {
  std::vector<char> refuted;  ///< n × n, symmetric: refuted[q * n + r] when merging q and r adds the word
  bool all = false;           ///< every pair refuted: merge_states() would merge nothing
};

/// Tries the pairs of states (q, r), q < r, in merge_states()' order, up to
/// the first that no word refutes (merging ∅ then needs the complement's
/// automaton anyway, and the pairs after it are left to the product walk).
/// A pair is refuted by a word that `a` rejects and the automaton with q and
/// r merged (as merge_states() merges them) accepts; each coarser partition
/// accepts it too, so the pair fails after any other merge as well. For x,
/// y the pair in either order, the words read the shortest word into x
/// (`u_x`), then
///   - an accepting lasso from y (the shortest path to the nearest accepting
///     state on a cycle, then its shortest cycle): u_x · lasso(y);
///   - the shortest path from x back into the merged state (to y, or to x
///     itself when q or r is accepting), repeated: accepting in the merged
///     automaton when the merged state or a state on the path is.
/// Each word reads the smallest letter of every label on its way (its
/// positive literals), then the largest (all but its negative ones): the
/// letters that reach the fewest and the most other edges. Precondition: every state
/// reachable and with an accepting run (remove_useless_states), as the
/// reductions leave automata. Nothing is refuted for fewer than two states.
MergeRefutations refute_merges_by_words(const BuchiAutomaton& a);

}  // namespace ltl2cbf::automata
