#include "ltl2cbf/automata/postprocess.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

TEST(Postprocess, RemovesStatesThatCannotAccept) {
  BuchiAutomaton a;
  a.propositions = {"a"};
  // 0 -> 1 (accepting loop), 0 -> 2 (dead end), 3 unreachable.
  a.accepting = {false, true, true, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{0, 1}}}, {{1, Cube{}}}, {}, {{3, Cube{}}}};
  const BuchiAutomaton b = remove_useless_states(a);
  EXPECT_EQ(b.num_states(), 2u);
  EXPECT_TRUE(accepts(b, {{1}, {0}}));
  EXPECT_FALSE(accepts(b, {{0}, {0}}));
}

TEST(Postprocess, NothingAcceptedGivesTheEmptyAutomaton) {
  BuchiAutomaton a;
  a.accepting = {false, false};
  a.edges = {{{1, Cube{}}}, {{1, Cube{}}}};
  const BuchiAutomaton b = remove_useless_states(a);
  EXPECT_EQ(b.num_states(), 1u);
  EXPECT_TRUE(b.edges[0].empty());
}

TEST(Postprocess, MergesSimulationEquivalentStates) {
  // Two copies of an accepting true-loop behind a and !a: one state suffices.
  BuchiAutomaton a;
  a.propositions = {"a"};
  a.accepting = {false, true, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{0, 1}}}, {{1, Cube{}}}, {{2, Cube{}}}};
  const auto sim = direct_simulation(a);
  EXPECT_TRUE(sim[1][2] && sim[2][1]);
  const BuchiAutomaton b = reduce(a);
  EXPECT_EQ(b.num_states(), 1u);  // the initial state becomes the accepting loop
  EXPECT_TRUE(accepts(b, {{}, {0}}));
}

TEST(Postprocess, PrunesEdgesToSimulatedSiblings) {
  // 0 -a-> 1 where 1 only loops on a (non-accepting), and 0 -a-> 2 accepting
  // true-loop: 2 simulates 1, so the edge into 1 goes.
  BuchiAutomaton a;
  a.propositions = {"a"};
  a.accepting = {false, false, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{1, 0}}, {0, Cube{0, 1}}}, {{1, Cube{1, 0}}, {2, Cube{}}}, {{2, Cube{}}}};
  const BuchiAutomaton b = reduce(a);
  EXPECT_EQ(b.num_states(), 2u);
  EXPECT_TRUE(accepts(b, {{0, 1}, {0}}));
  EXPECT_FALSE(accepts(b, {{}, {0}}));
}

}  // namespace
}  // namespace ltl2cbf::automata
