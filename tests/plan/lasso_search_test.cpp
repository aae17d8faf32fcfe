#include "ltl2cbf/plan/lasso_search.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::plan {
namespace {

// One robot, two goals: near (0.5 m away) and far (2.5 m away).
constexpr const char* kTwoGoals =
    "workspace [-2, 2] x [-1, 1]\n"
    "agent r single_integrator at (0, 0)\n"
    "region Near circle center (0.5, 0) radius 0.1\n"
    "region Far circle center (-1.7, 0) radius 0.1\n";

struct Search {
  testing::LoadedMission m;
  std::optional<automata::BuchiAutomaton> a;
  std::unique_ptr<geometry::Realizability> real;
  std::unique_ptr<LassoSearch> search;
};

Search search_for(const std::string& spec) {
  Search s;
  s.m = testing::load_mission_text("t.ltl", std::string(kTwoGoals) + "spec: " + spec + "\n");
  EXPECT_TRUE(s.m.mission) << s.m.errors;
  s.a = testing::translate_mission(s.m);
  EXPECT_TRUE(s.a);
  const auto& mission = *s.m.mission;
  s.real = std::make_unique<geometry::Realizability>(mission);
  automata::Cube initial;
  const std::vector<double> x0 = barrier::start_state(mission);
  for (std::size_t i = 0; i < mission.propositions.size(); ++i)
    (barrier::proposition_holds(mission, i, x0) ? initial.pos : initial.neg).set(i);
  s.search = std::make_unique<LassoSearch>(*s.a, mission, *s.real, initial);
  return s;
}

std::size_t proposition(const mission::Mission& m, const char* name) {
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    if (m.propositions[i].name == name) return i;
  ADD_FAILURE() << name;
  return 0;
}

// Every candidate is a lasso of the product graph: its cycle passes an
// accepting state and ends where it is entered; they come cheapest first.
TEST(LassoSearch, CandidatesAreAcceptingLassosCheapestFirst) {
  Search s = search_for("G F r.Near | G F r.Far");
  const auto candidates = s.search->candidates();
  ASSERT_GE(candidates.size(), 2u);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto& c = candidates[k];
    ASSERT_FALSE(c.prefix.empty());
    ASSERT_FALSE(c.cycle.empty());
    EXPECT_EQ(c.cycle.back(), c.prefix.back()) << "the cycle ends at its entry";
    bool accepting = false;
    for (std::uint32_t n : c.cycle) accepting = accepting || s.a->accepting[s.search->state(n)];
    EXPECT_TRUE(accepting) << "candidate " << k;
    if (k > 0) {
      EXPECT_LE(candidates[k - 1].cost, c.cost);
    }
  }
}

// The cheapest lasso visits the near goal, not the far one: costs are the
// travel between the letters' witness positions.
TEST(LassoSearch, TheCheapestLassoTravelsLeast) {
  Search s = search_for("G F r.Near | G F r.Far");
  const auto candidates = s.search->candidates();
  ASSERT_FALSE(candidates.empty());
  const auto& m = *s.m.mission;
  const std::size_t near = proposition(m, "r.Near"), far = proposition(m, "r.Far");
  bool visits_near = false, visits_far = false;
  for (std::uint32_t n : candidates.front().cycle) {
    visits_near = visits_near || s.search->letter(n).pos.test(near);
    visits_far = visits_far || s.search->letter(n).pos.test(far);
  }
  EXPECT_TRUE(visits_near);
  EXPECT_FALSE(visits_far);
  // Out to Near and back: about 2 × 0.4 m to its edge.
  EXPECT_LT(candidates.front().cost, 2.0);
  EXPECT_GT(candidates.back().cost, candidates.front().cost);
}

// A formula whose only accepting cycles are unreachable from the start
// letter gives no candidate (G r.Far: r starts outside Far).
TEST(LassoSearch, NoCandidateWhenTheStartLetterRulesEveryLassoOut) {
  Search s = search_for("G r.Far");
  EXPECT_TRUE(s.search->candidates().empty());
}

}  // namespace
}  // namespace ltl2cbf::plan
