// Covered edges of a generalized automaton: which go, which stay, and that
// the language stays (the translation's oracle tests cover it on formulas).
#include "ltl2cbf/automata/covered_edges.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

Cube lit(std::size_t p, bool positive) { return Cube::literal(p, positive); }

GbaEdge edge(Cube label, std::uint32_t target, std::initializer_list<std::size_t> sets = {}) {
  GbaEdge e{label, target, {}, {}};
  for (std::size_t k : sets) e.acc.set(k);
  return e;
}

// G F b ∧ G F ¬b waited for on one state: the loop on `true` beside the two
// counting loops reads nothing they do not, and accepts less.
TEST(CoveredEdges, AWaitingLoopBesideTheCountingLoopsGoes) {
  GeneralizedBuchi g{{{edge(lit(0, true), 0, {1}), edge(lit(0, false), 0, {0}), edge(Cube{}, 0)}}, 2};
  const GeneralizedBuchi out = without_covered_edges(g);
  ASSERT_EQ(out.edges.size(), 1u);
  ASSERT_EQ(out.edges[0].size(), 2u);
  EXPECT_EQ(out.edges[0][0], g.edges[0][0]);
  EXPECT_EQ(out.edges[0][1], g.edges[0][1]);
}

TEST(CoveredEdges, WhatOnlyOneEdgeReadsStays) {
  GeneralizedBuchi g{{
                         // half of `true` is read by another edge to the same target
                         {edge(lit(0, true), 1, {0}), edge(Cube{}, 1)},
                         // the same label, another target
                         {edge(lit(0, true), 0, {0}), edge(lit(0, true), 1)},
                         // the label covered, but the edge accepts: it stays
                         {edge(Cube{}, 1, {0}), edge(lit(1, true), 1)},
                     },
                     1};
  const GeneralizedBuchi out = without_covered_edges(g);
  EXPECT_EQ(out.edges[0], g.edges[0]);
  EXPECT_EQ(out.edges[1], g.edges[1]);
  ASSERT_EQ(out.edges[2].size(), 1u);  // b is covered by `true` (which accepts more)
  EXPECT_EQ(out.edges[2][0], g.edges[2][0]);
}

// Edges that accept nothing and cover only one another stay: they cost the
// degeneralization no copies that the other does not.
TEST(CoveredEdges, EqualEdgesThatAcceptNothingStay) {
  GeneralizedBuchi g{{{edge(lit(0, false), 0), edge(lit(0, false), 0), edge(lit(0, true), 0, {0})}}, 1};
  EXPECT_EQ(without_covered_edges(g).edges, g.edges);
  // With no acceptance set at all, nothing is counted and nothing goes.
  GeneralizedBuchi safety{{{edge(lit(0, false), 0), edge(Cube{}, 0)}}, 0};
  EXPECT_EQ(without_covered_edges(safety).edges, safety.edges);
}

// p0 is read by p1 and p0 ∧ ¬p1 together, neither alone; p1 and ¬p0 ∧ ¬p1
// are read by no other edge.
TEST(CoveredEdges, ALabelCoveredByTwoEdgesTogetherGoes) {
  GeneralizedBuchi g{{{edge(lit(1, true), 0), edge(lit(0, true) & lit(1, false), 0, {0}),
                       edge(lit(0, false) & lit(1, false), 0), edge(lit(0, true), 0)}},
                     1};
  const GeneralizedBuchi out = without_covered_edges(g);
  ASSERT_EQ(out.edges[0].size(), 3u);
  EXPECT_EQ(out.edges[0][0], g.edges[0][0]);
  EXPECT_EQ(out.edges[0][1], g.edges[0][1]);
  EXPECT_EQ(out.edges[0][2], g.edges[0][2]);
}

}  // namespace
}  // namespace ltl2cbf::automata
