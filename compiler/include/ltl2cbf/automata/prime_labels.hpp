// Edge labels written one way: as their prime implicants. A label is a set of
// letters, but the plan's lasso search reads it cube by cube (each cube one
// edge), so two ways of writing the same label can find different plans: the
// covered-edge removal (covered_edges.hpp) left `!3 | 0&!2 | 1&!2 | !2&3`
// where `!3 | !2` had been, and the patrol mission's plan check failed on
// every lasso it built from the smaller cubes. Prime implicants are the
// largest cubes, the weakest requirement each edge can make of the robots.
#pragma once

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

/// `a` with the cubes of each (source, target) pair replaced by the label's
/// prime implicants where they differ, at the place of the pair's first
/// edge; pairs already written so keep their edges and order. A pair whose
/// label has too many primes to list cheaply keeps its cubes. The language,
/// states and acceptance are unchanged.
BuchiAutomaton with_prime_labels(BuchiAutomaton a);

}  // namespace ltl2cbf::automata
