#include "ltl2cbf/plan/parts.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "ltl2cbf/plan/check_plan.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "mission_fixtures.hpp"
#include "team_missions.hpp"

namespace ltl2cbf::plan {
namespace {

std::vector<std::string> formulas(const std::vector<FormulaPart>& parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.push_back(ltl::to_string(p.formula));
  return out;
}

TEST(IndependentParts, SplitByAgentsAndJoinedByConstraints) {
  {  // the paper: link couples r1 and r2
    auto m = testing::load_spec("paper.ltl");
    EXPECT_EQ(independent_parts(*m.factory, *m.mission).size(), 1u);
  }
  {  // mutual exclusion joins the two robots
    auto m = testing::load_spec("mutual_exclusion.ltl");
    EXPECT_EQ(independent_parts(*m.factory, *m.mission).size(), 1u);
  }
  {  // eight robots, two conjuncts each
    auto m = testing::load_spec("patrol8.ltl");
    const auto parts = independent_parts(*m.factory, *m.mission);
    ASSERT_EQ(parts.size(), 8u);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      EXPECT_EQ(parts[i].agents, std::vector<std::size_t>{i});
      EXPECT_EQ(parts[i].formula->op(), ltl::Op::And) << formulas(parts)[i];
    }
  }
  {  // a conjunct over two robots joins their parts; the third stays alone
    auto m = testing::load_mission_text("t", R"(workspace [0, 3] x [0, 1]
agent a single_integrator at (0.2, 0.5)
agent b single_integrator at (1.2, 0.5)
agent c single_integrator at (2.2, 0.5)
region X circle center (0.5, 0.5) radius 0.1
region Y circle center (1.5, 0.5) radius 0.1
region Z circle center (2.5, 0.5) radius 0.1
spec: F a.X & F c.Z & G F b.Y & G !(a.X & b.X)
)");
    ASSERT_TRUE(m.mission) << m.errors;
    const auto parts = independent_parts(*m.factory, *m.mission);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].agents, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(parts[1].agents, std::vector<std::size_t>{2});
    EXPECT_EQ(formulas(parts)[1], "Fc.Z");
  }
}

// Eight robots that each visit a cell and settle in another: the product
// automaton (3^8 = 6561 states) exceeds the translator's budget for the
// whole formula, the parts do not; the composed plan is proven, and runs.
TEST(BuildPlanInParts, IndependentSequencesOfEightRobots) {
  driver::Compilation c = driver::compile_mission_text("seq8.ltl", testing::sequencing_team(8));
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  ASSERT_EQ(c.automata.size(), 8u);
  ASSERT_EQ(c.searches.size(), 8u);
  // Side by side: every robot moves in the same problems.
  ASSERT_FALSE(c.plan->prefix_problems.empty());
  EXPECT_EQ(c.plan->prefix_problems[0].goal.pos.size(), 8u);
  const sim::SimulationResult r = sim::simulate(*c.mission, *c.plan, c.automata);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.cycles, 3u);
  // And the plan file proves again part by part.
  const driver::Compilation loaded = driver::load_plan_text("seq8.json", write_plan_json(*c.mission, *c.plan));
  EXPECT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics);
  EXPECT_EQ(loaded.automata.size(), 8u);
}

// Each part's proof reads the composed plan through its own propositions
// first (parts.cpp): the plan kept passes the proof against the whole plan
// too, for every part.
TEST(BuildPlanInParts, EachPartsProofHoldsForTheWholePlan) {
  const driver::Compilation c = driver::compile_mission_text("cover.ltl", testing::coverage_block(81));
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  ASSERT_EQ(c.negated.size(), 81u);  // more than the whole formula could have states for
  geometry::Realizability real(*c.mission);
  for (const auto& negated : c.negated) EXPECT_TRUE(check_plan(*c.plan, negated, real));
}

// Where the whole formula translates, the plan with the shorter estimated
// duration is kept: the patrol's robots in lockstep (parts), sequencing's
// three robots interleaved by the product's lasso (whole).
TEST(BuildPlanInParts, KeepsTheFasterOfPartsAndWhole) {
  driver::Compilation patrol = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/patrol8.ltl");
  ASSERT_TRUE(patrol.ok());
  EXPECT_EQ(patrol.automata.size(), 8u);
  driver::Compilation sequencing = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/sequencing.ltl");
  ASSERT_TRUE(sequencing.ok());
  EXPECT_EQ(sequencing.automata.size(), 1u);
  EXPECT_EQ(independent_parts(*sequencing.factory, *sequencing.mission).size(), 3u);
}

// Side by side, problem j runs every part's problem j (a part that has none
// keeps its last letter); one after another, each part's problems run while
// the others keep theirs.
TEST(ComposePlans, SideBySideAndOneAfterAnother) {
  Plan a, b;
  Letter start{{}, {0, 1, 2, 3}};
  for (Plan* p : {&a, &b}) {
    p->initial_letter = start;
    p->prefix = {start};
  }
  // Part a over propositions 0, 1: prefix to {0}, cycle {1} then {0}.
  a.prefix_problems = {make_problem(start, Letter{{0}, {}})};
  a.prefix.push_back(Letter{{0}, {}});
  a.cycle_problems = {make_problem(Letter{{0}, {}}, Letter{{1}, {}}), make_problem(Letter{{1}, {}}, Letter{{0}, {}})};
  a.cycle = {Letter{{1}, {}}, Letter{{0}, {}}};
  // Part b over 2, 3: no prefix, cycle {2}.
  b.cycle_problems = {make_problem(start, Letter{{2}, {}})};
  b.cycle = {Letter{{2}, {}}};
  const std::vector<Bits> props{Bits(0b0011), Bits(0b1100)};
  const Plan side = compose_plans({a, b}, props, false);
  ASSERT_EQ(side.prefix_problems.size(), 1u);
  ASSERT_EQ(side.cycle_problems.size(), 2u);
  // Prefix: a moves, b keeps its start literals (!2, !3).
  EXPECT_EQ(side.prefix_problems[0].goal, (Letter{{0}, {}}));
  EXPECT_EQ(side.prefix_problems[0].safe, (Letter{{}, {2, 3}}));
  EXPECT_EQ(side.prefix_problems[0].from, start);
  // Cycle step 0: both move; step 1: a moves, b keeps {2}.
  EXPECT_EQ(side.cycle_problems[0].goal, (Letter{{1, 2}, {}}));
  EXPECT_EQ(side.cycle_problems[1].goal, (Letter{{0}, {}}));
  EXPECT_TRUE(side.cycle_problems[1].safe.requires_true(2));
  EXPECT_EQ(side.cycle.back(), side.cycle_problems.back().to);
  const Plan seq = compose_plans({a, b}, props, true);
  ASSERT_EQ(seq.cycle_problems.size(), 3u);  // a's two, then b's one
  EXPECT_EQ(seq.cycle_problems[0].goal, (Letter{{1}, {}}));
  EXPECT_TRUE(seq.cycle_problems[0].safe.requires_false(2));  // b still as at its start
  EXPECT_EQ(seq.cycle_problems[2].goal, (Letter{{2}, {}}));
  EXPECT_TRUE(seq.cycle_problems[2].safe.requires_true(0));  // a back at its entry letter
}

}  // namespace
}  // namespace ltl2cbf::plan
