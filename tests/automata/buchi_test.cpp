#include "ltl2cbf/automata/buchi.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

// GF a: state 1 (accepting) is entered on a.
BuchiAutomaton infinitely_often_a() {
  BuchiAutomaton a;
  a.propositions = {"a"};
  a.accepting = {false, true};
  const Cube pa{1, 0}, na{0, 1};
  a.edges = {{{0, na}, {1, pa}}, {{0, na}, {1, pa}}};
  return a;
}

TEST(Buchi, AcceptsLassoWords) {
  const BuchiAutomaton a = infinitely_often_a();
  EXPECT_TRUE(accepts(a, {{0, 0}, {1}}));
  EXPECT_TRUE(accepts(a, {{}, {0, 0, 1}}));
  EXPECT_FALSE(accepts(a, {{1, 1}, {0}}));
}

// An accepting state the prefix passes once is no accepting cycle, however
// long the prefix; one reached only late in the cycle is.
TEST(Buchi, AcceptsOnlyWithAnAcceptingCycle) {
  BuchiAutomaton a;  // 0 -a-> 1 (accepting) -t-> 2 -t-> 2: F a, wrongly accepting only once
  a.propositions = {"a"};
  a.accepting = {false, true, false};
  a.edges = {{{0, Cube{}}, {1, Cube{1, 0}}}, {{2, Cube{}}}, {{2, Cube{}}}};
  EXPECT_FALSE(accepts(a, {{0, 1, 0}, {0}}));
  EXPECT_FALSE(accepts(a, {{}, {1}}));
  a.edges[2].push_back({1, Cube{0, 1}});  // back to 1 on !a: G F(a) then !a
  EXPECT_TRUE(accepts(a, {{1}, {1, 1, 0}}));
  EXPECT_FALSE(accepts(a, {{1}, {1}}));
  LassoWorkspace work;  // the buffers carry nothing from one word to the next
  EXPECT_TRUE(accepts(a, {{1}, {1, 1, 0}}, work));
  EXPECT_FALSE(accepts(a, {{1}, {1}}, work));
  EXPECT_TRUE(accepts(a, {{}, {1, 0}}, work));
}

TEST(Buchi, Properties) {
  const BuchiAutomaton a = infinitely_often_a();
  EXPECT_TRUE(a.is_deterministic());
  EXPECT_TRUE(a.is_complete());
  EXPECT_EQ(a.num_edges(), 4u);
  BuchiAutomaton b = a;
  b.edges[0].push_back({0, Cube{}});
  EXPECT_FALSE(b.is_deterministic());
  b.edges[1].pop_back();
  EXPECT_FALSE(b.is_complete());
}

TEST(Buchi, SccsAreReverseTopological) {
  BuchiAutomaton a;
  a.accepting = {false, false, false};
  a.edges = {{{1, Cube{}}}, {{2, Cube{}}, {1, Cube{}}}, {}};
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(a, count);
  EXPECT_EQ(count, 3u);
  EXPECT_GT(scc[0], scc[1]);
  EXPECT_GT(scc[1], scc[2]);
}

}  // namespace
}  // namespace ltl2cbf::automata
