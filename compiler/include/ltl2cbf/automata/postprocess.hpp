// Language-preserving reductions of Büchi automata.
#pragma once

#include <optional>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

/// Removes states that are unreachable or cannot reach an accepting cycle
/// (SCC pruning), and renumbers the rest in breadth-first order from the
/// initial state. If nothing is accepted, returns empty_automaton().
BuchiAutomaton remove_useless_states(const BuchiAutomaton& a);
/// The same, reusing a temporary's edge lists (no copy of the kept edges).
BuchiAutomaton remove_useless_states(BuchiAutomaton&& a);

/// Direct simulation (Dill, Hu & Wong-Toi 1991; Etessami & Holzmann 2000):
/// sim[p][q] when q directly simulates p. Labels are cubes, so the step
/// condition asks that each of p's edges be covered by the union of q's edges
/// into simulating targets. Quadratic in states: call on small automata.
/// `work` bounds the cube operations of the covering checks (decreased as
/// they run); a check the budget cannot finish counts as failed, so the
/// result is then a smaller simulation (at least the identity), never a
/// wrong one.
std::vector<std::vector<bool>> direct_simulation(const BuchiAutomaton& a, std::uint64_t& work);
inline std::vector<std::vector<bool>> direct_simulation(const BuchiAutomaton& a) {
  std::uint64_t unlimited = ~std::uint64_t{0};
  return direct_simulation(a, unlimited);
}

/// Reverse (backward direct) simulation (Somenzi & Bloem 2000, §4): sim[p][q]
/// when q reverse-simulates p: p accepting ⇒ q accepting, p initial ⇒ q
/// initial, and every edge into p is covered by edges into q from states
/// reverse-simulating its source. Its equivalence is good for quotienting
/// (Clemente & Mayr 2019). `work` as for direct_simulation.
std::vector<std::vector<bool>> reverse_simulation(const BuchiAutomaton& a, std::uint64_t& work);

/// Quotient by reverse-simulation equivalence, pruned (remove_useless_states).
/// `max_work` as for reduce().
BuchiAutomaton reverse_quotient(const BuchiAutomaton& a, std::uint64_t max_work = 1'000'000);

/// Whether some state lies on no cycle (its acceptance mark is then free).
bool has_transient_states(const BuchiAutomaton& a);

/// Quotient by direct-simulation equivalence, and removal of edges into
/// states that a sibling edge's target strictly simulates (Somenzi & Bloem
/// 2000, §4; sound for direct simulation, Clemente & Mayr 2019), repeated with
/// remove_useless_states until nothing changes. Automata with more than
/// `max_states` states are only pruned. `max_work` bounds the simulation's
/// cube operations over all rounds (tens of milliseconds): an automaton whose
/// simulation needs more is reduced less (G F p0 & ... & G F p99, whose 101
/// states are already minimal, would need seconds).
/// With `reverse`, each round also quotients by reverse-simulation equivalence.
/// States on no cycle have a free acceptance mark: with `transient_accepting`
/// they are marked accepting for the simulation (more states simulate them),
/// else non-accepting (they can merge with a non-accepting twin); neither
/// choice is always smaller.
BuchiAutomaton reduce(BuchiAutomaton a, std::size_t max_states = 1500, std::uint64_t max_work = 1'000'000,
                      bool reverse = true, bool transient_accepting = true);

/// Whether no word is accepted by both `a` and `b` (same propositions): no
/// cycle of their product, reachable from the initial pair, visits accepting
/// states of both (one SCC holding both kinds of states and a cycle).
/// `work` bounds the product edges built (decreased as they are); nothing
/// when it runs out, or when the product could have more than 2^20 states.
std::optional<bool> languages_disjoint(const BuchiAutomaton& a, const BuchiAutomaton& b, std::uint64_t& work);

}  // namespace ltl2cbf::automata
