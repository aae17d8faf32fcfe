// Labels rewritten as their prime implicants: the same letters per pair of
// states, the same automaton where labels are already prime.
#include "ltl2cbf/automata/prime_labels.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace ltl2cbf::automata {
namespace {

Cube lit(std::size_t p, bool positive) { return Cube::literal(p, positive); }

BuchiAutomaton two_states(std::vector<BuchiEdge> first) {
  BuchiAutomaton a;
  a.propositions = {"p0", "p1", "p2", "p3"};
  a.accepting = {false, true};
  a.edges = {std::move(first), {{1, Cube{}}}};
  return a;
}

// Patrol's label `!3 | 0&!2 | 1&!2 | !2&3` is `!3 | !2`; the edge to the
// other state, between its cubes, keeps its place.
TEST(PrimeLabels, APairsCubesBecomeItsPrimesAtItsFirstEdge) {
  const Cube n2 = lit(2, false), n3 = lit(3, false);
  const BuchiAutomaton a =
      two_states({{0, n3}, {0, lit(0, true) & n2}, {1, lit(1, true)}, {0, lit(1, true) & n2}, {0, n2 & lit(3, true)}});
  const BuchiAutomaton b = with_prime_labels(a);
  ASSERT_EQ(b.edges[0].size(), 3u);
  EXPECT_EQ(b.edges[0][0].target, 0u);
  EXPECT_EQ(b.edges[0][1].target, 0u);
  EXPECT_EQ(b.edges[0][2], (BuchiEdge{1, lit(1, true)}));
  std::vector<Cube> labels{b.edges[0][0].label, b.edges[0][1].label};
  std::sort(labels.begin(), labels.end());
  std::vector<Cube> primes{n2, n3};
  std::sort(primes.begin(), primes.end());
  EXPECT_EQ(labels, primes);
  EXPECT_EQ(b.edges[1], a.edges[1]);
  EXPECT_EQ(b.accepting, a.accepting);
}

TEST(PrimeLabels, PrimeLabelsStayAsTheyAre) {
  // `!0 | !1` to state 0, listed in an order no sort would give, and one cube to state 1.
  const BuchiAutomaton a = two_states({{0, lit(1, false)}, {1, lit(0, true) & lit(1, true)}, {0, lit(0, false)}});
  EXPECT_EQ(with_prime_labels(a), a);
}

}  // namespace
}  // namespace ltl2cbf::automata
