// Self-loops another state takes over: which go, which stay.
#include "ltl2cbf/automata/loop_transfer.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

Cube lit(std::size_t p, bool positive) { return Cube::literal(p, positive); }

// rand-298's shape over z = p0 (the loop's letter) and w = p1: I enters U and
// T on z; U loops on z and enters T on z; T loops on z and leaves on w to S.
BuchiAutomaton shape(bool u_accepting) {
  BuchiAutomaton a;
  a.propositions = {"z", "w"};
  a.initial = 0;
  a.accepting = {true, u_accepting, true, true};  // I, U, T, S
  const Cube z = lit(0, true), w = lit(1, true);
  a.edges = {{{1, z}, {2, z}, {0, lit(0, false)}}, {{1, z}, {2, z}}, {{2, z}, {3, w}}, {{3, w}}};
  return a;
}

TEST(LoopTransfer, TheLoopOfAStateEveryEntryCouldAvoidGoes) {
  const auto out = without_transferable_loops(shape(true));
  ASSERT_TRUE(out);
  const BuchiAutomaton a = shape(true);
  EXPECT_EQ(out->edges[2], (std::vector<BuchiEdge>{{3, lit(1, true)}}));
  for (std::uint32_t s : {0u, 1u, 3u}) EXPECT_EQ(out->edges[s], a.edges[s]) << s;
}

TEST(LoopTransfer, ALoopStaysWhereTakingItOverWouldLoseWords) {
  // U rejects, T accepts: z forever through T is accepted, through U it would not be.
  EXPECT_FALSE(without_transferable_loops(shape(false)));
  // An entry into T that cannot enter U instead: I enters T on z | w.
  BuchiAutomaton wider = shape(true);
  wider.edges[0][1].label = Cube{};
  EXPECT_FALSE(without_transferable_loops(wider));
  // U cannot step into T on the loop's letters.
  BuchiAutomaton no_step = shape(true);
  no_step.edges[1][1].label = lit(0, true) & lit(1, true);
  EXPECT_FALSE(without_transferable_loops(no_step));
  // The initial state keeps its loop: a run may start in it.
  BuchiAutomaton initial = shape(true);
  initial.initial = 2;
  EXPECT_FALSE(without_transferable_loops(initial));
}

}  // namespace
}  // namespace ltl2cbf::automata
