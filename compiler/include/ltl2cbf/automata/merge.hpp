// State merging checked against the complement: the reduction that merges
// what no simulation relates.
#pragma once

#include <cstdint>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

/// Merges states while the language stays the same. Merging q and r (edges
/// into either go to the merged state, which has both's edges and is
/// accepting if either was) only adds words: each run maps to a run of the
/// merged automaton, visiting accepting states as often. So when the merged
/// automaton is still disjoint from `negation` (an automaton of the
/// complement language), it accepts exactly the same words.
///
/// Pairs of states are tried in order of their indices and each merge kept is
/// final (greedy). A pair that fails once fails after any further merge (a
/// coarser quotient accepts a superset of the words), so each pair is tried at
/// most once: at most n(n−1)/2 disjointness checks for n states. The checks
/// walk the product of the merged automaton, seen through the partition
/// without building it, with `negation` (the steps of the plain product from
/// each pair of states found once, for every check); `max_work` bounds the
/// label pairs compared and the steps taken over all checks, and when it runs
/// out the merges kept so far stand. The result is pruned
/// (remove_useless_states). Nothing is merged when the two automata have more
/// than 2^20 pairs of states.
///
/// `refuted` (n × n, or empty) marks pairs known to fail already, from
/// refute_merges_by_words() (merge_refutation.hpp): they are not walked.
///
/// This merges, e.g., the initial state of G F !b | F !a into the state
/// waiting for !a (postponed branching: the G F part can be entered later,
/// its language being suffix-closed), 5 states → 3.
BuchiAutomaton merge_states(const BuchiAutomaton& a, const BuchiAutomaton& negation, std::uint64_t max_work = 100'000,
                            const std::vector<char>& refuted = {});

}  // namespace ltl2cbf::automata
