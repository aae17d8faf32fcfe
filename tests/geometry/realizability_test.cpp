#include "ltl2cbf/geometry/realizability.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/barrier/proposition_barrier.hpp"

#include "mission_fixtures.hpp"

namespace ltl2cbf::geometry {
namespace {

TEST(Realizability, PaperRegions) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission) << m.errors;
  Realizability real(*m.mission);
  const std::uint64_t A = 1, B = 2, C = 4, O = 8;
  EXPECT_TRUE(real.realizable(0, A, 0));
  EXPECT_TRUE(real.realizable(0, 0, A | B | C | O));
  EXPECT_FALSE(real.realizable(0, A | B, 0));  // disjoint ellipses
  EXPECT_FALSE(real.realizable(0, A, A));
  EXPECT_TRUE(real.realizable(0, A, O));
  auto w = real.witness(0, C, O);
  ASSERT_TRUE(w);
  EXPECT_GT(barrier::value(m.mission->regions[2], *w), 0);
}

TEST(Realizability, CurvedRegionsAreApproximatedSoundly) {
  // Two circles 2e-5 apart: their circumscribed polygons overlap, their
  // inscribed ones do not, and "in both" must not be claimed. "In P and
  // outside Q" must be: the circumscribed Q removes only a sliver of P.
  auto m = testing::load_mission_text(
      "t.ltl",
      "workspace [-3, 3] x [-3, 3]\nparam visit_margin = 0\nagent a single_integrator at (0, 0)\n"
      "region P circle center (-1, 0) radius 0.99999\n"
      "region Q circle center (1, 0) radius 0.99999\n"
      "region S box x [-0.5, 0.5] y [-0.5, 0.5]\n"
      "region T box x [0, 2] y [0, 2]\n"
      "spec: F a.P & F a.Q & F a.S & F a.T\n");
  ASSERT_TRUE(m.mission) << m.errors;
  Realizability real(*m.mission);
  EXPECT_FALSE(real.realizable(0, 1 | 2, 0));
  EXPECT_TRUE(real.realizable(0, 4 | 8, 0));  // boxes overlap in [0, 0.5]²
  EXPECT_TRUE(real.realizable(0, 1, 2));
  EXPECT_TRUE(real.realizable(0, 4, 8));  // S minus T is non-empty
  // Polygons touching along an edge only: regularized intersection is empty.
  auto n = testing::load_mission_text(
      "t.ltl",
      "workspace [-3, 3] x [-3, 3]\nparam visit_margin = 0\nagent a single_integrator at (0, 0)\n"
      "region L box x [-1, 0] y [0, 1]\nregion R box x [0, 1] y [0, 1]\n"
      "spec: F a.L & F a.R\n");
  ASSERT_TRUE(n.mission) << n.errors;
  Realizability r2(*n.mission);
  EXPECT_FALSE(r2.realizable(0, 1 | 2, 0));
}

// Realizability asks what the runtime does: a visit is the controlled point
// visit_margin inside, and a region to avoid keeps the whole body out.
TEST(Realizability, VisitMarginsAndBodies) {
  auto m = testing::load_mission_text("t.ltl",
                                      "workspace [-1, 1] x [-1, 1]\n"
                                      "agent p single_integrator at (-0.5, -0.5)\n"
                                      "agent u unicycle at (-0.5, 0.5)\n"
                                      "region Tiny circle center (-0.5, 0) radius 0.015\n"
                                      "region G box x [0, 0.1] y [0, 0.1]\n"
                                      "region O box x [0.1, 0.3] y [-1, 1]\n"
                                      "spec: F p.Tiny & F (p.G & !p.O) & F (u.G & !u.O)\n");
  ASSERT_TRUE(m.mission) << m.errors;
  Realizability real(*m.mission);
  const std::uint64_t tiny = 1, G = 2, O = 4;
  EXPECT_FALSE(real.realizable(0, tiny, 0));  // 1.5 cm of radius, 2 cm of margin
  EXPECT_FALSE(real.visitable(0, 0));
  EXPECT_TRUE(real.realizable(0, G, O));   // a point fits 2 cm inside G and ε from O
  EXPECT_FALSE(real.realizable(1, G, O));  // a GRITSbot's body (9.25 cm around its point) does not
  EXPECT_TRUE(real.realizable(1, G, 0));
}

TEST(Realizability, CubesCheckEachAgent) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission);
  Realizability real(*m.mission);
  // Bits follow the propositions: r1.A r2.B r1.C r2.C link r1.O r2.O.
  EXPECT_TRUE(real.realizable(automata::Cube{0b0000011, 0}));   // r1 in A, r2 in B
  EXPECT_FALSE(real.realizable(automata::Cube{0b0000101, 0}));  // r1 in A and C
  EXPECT_TRUE(real.realizable(automata::Cube{0b0010000, 0b1100000}));
}

}  // namespace
}  // namespace ltl2cbf::geometry
