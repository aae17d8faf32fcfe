#include "ltl2cbf/plan/plan.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/automata/translate.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::plan {
namespace {

std::uint64_t bits(const mission::Mission& m, std::initializer_list<const char*> names) {
  std::uint64_t b = 0;
  for (const char* n : names)
    for (std::size_t i = 0; i < m.propositions.size(); ++i)
      if (m.propositions[i].name == n) b |= std::uint64_t{1} << i;
  return b;
}

TEST(BuildPlan, PaperSectionVI) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission) << m.errors;
  Diagnostics d;
  auto plan = build_plan(*m.factory, *m.mission, *m.source, d);
  ASSERT_TRUE(plan) << format_diagnostics(d);
  const auto& mm = *m.mission;
  // (R1 R2)^ω after a first step R1 out of the initial letter.
  ASSERT_EQ(plan->prefix_problems.size(), 1u);
  ASSERT_EQ(plan->cycle_problems.size(), 2u);
  const Cube gamma1{bits(mm, {"r1.A", "r2.B"}), 0};
  const Cube gamma2{bits(mm, {"r1.C", "r2.C"}), 0};
  const Cube sigma{bits(mm, {"link"}), bits(mm, {"r1.O", "r2.O"})};
  EXPECT_EQ(plan->prefix_problems[0].goal, gamma1);
  EXPECT_EQ(plan->prefix_problems[0].safe, sigma);
  EXPECT_EQ(plan->cycle_problems[0].goal, gamma2);
  EXPECT_EQ(plan->cycle_problems[0].safe, sigma);
  EXPECT_EQ(plan->cycle_problems[1].goal, gamma1);
  EXPECT_EQ(plan->cycle_problems[1].safe, sigma);
  // The paper's a_1: link true, everything else false.
  EXPECT_EQ(plan->initial_letter, (Cube{bits(mm, {"link"}), bits(mm, {"r1.A", "r2.B", "r1.C", "r2.C", "r1.O", "r2.O"})}));
  EXPECT_EQ(plan->lassos_rejected, 0);
  EXPECT_GT(plan->pruned_edges, 0u);  // labels with r1 in A and C at once, say
}

TEST(CheckPlan, RejectsAPlanThatNeverReachesC) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission);
  const auto& mm = *m.mission;
  Diagnostics d;
  auto plan = build_plan(*m.factory, mm, *m.source, d);
  ASSERT_TRUE(plan);
  geometry::Realizability real(mm);
  std::vector<std::string> names;
  for (const auto& p : mm.propositions) names.push_back(p.name);
  auto negated = automata::translate(*m.factory, m.factory->not_(mm.formula), names);
  ASSERT_TRUE(negated.automaton);
  EXPECT_TRUE(check_plan(*plan, *negated.automaton, real));
  // Cycle between A/B and "outside O" only: C is never visited.
  Plan bad = *plan;
  const Cube ab = plan->prefix.back();
  const Cube out{bits(mm, {"link"}), bits(mm, {"r1.O", "r2.O", "r1.A"})};
  bad.cycle = {out, ab};
  bad.cycle_problems = {make_problem(ab, out), make_problem(out, ab)};
  EXPECT_FALSE(check_plan(bad, *negated.automaton, real));
  // A cycle whose safety set forgets the obstacle: traces may enter O.
  Plan unsafe = *plan;
  const Cube c_loose{bits(mm, {"r1.C", "r2.C", "link"}), 0};
  unsafe.cycle = {c_loose, ab};
  unsafe.cycle_problems = {make_problem(ab, c_loose), make_problem(c_loose, ab)};
  EXPECT_FALSE(check_plan(unsafe, *negated.automaton, real));
}

TEST(MakeProblem, Definition4) {
  const Cube a{0b0011, 0b0100}, b{0b0110, 0b1000};
  const ReachProblem p = make_problem(a, b);
  EXPECT_EQ(p.goal, (Cube{0b0100, 0b1000}));  // what b adds
  EXPECT_EQ(p.safe, (Cube{0b0010, 0}));       // what both keep
}

}  // namespace
}  // namespace ltl2cbf::plan
