#include "ltl2cbf/plan/build_plan.hpp"

#include "ltl2cbf/plan/check_plan.hpp"
#include "ltl2cbf/plan/plan.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/automata/translate.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::plan {
namespace {

std::vector<std::uint32_t> bits(const mission::Mission& m, std::initializer_list<const char*> names) {
  std::vector<std::uint32_t> b;
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    for (const char* n : names)
      if (m.propositions[i].name == n) b.push_back(static_cast<std::uint32_t>(i));
  return b;
}
using Cube = Letter;

TEST(BuildPlan, PaperSectionVI) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan) << c.m.errors;
  const auto& mm = *c.m.mission;
  const auto& plan = c.plan;
  // (R1 R2)^ω after a first step R1 out of the initial letter.
  ASSERT_EQ(plan->prefix_problems.size(), 1u);
  ASSERT_EQ(plan->cycle_problems.size(), 2u);
  const Cube gamma1{bits(mm, {"r1.A", "r2.B"}), {}};
  const Cube gamma2{bits(mm, {"r1.C", "r2.C"}), {}};
  const Cube sigma{bits(mm, {"link"}), bits(mm, {"r1.O", "r2.O"})};
  EXPECT_EQ(plan->prefix_problems[0].goal, gamma1);
  EXPECT_EQ(plan->prefix_problems[0].safe, sigma);
  EXPECT_EQ(plan->cycle_problems[0].goal, gamma2);
  EXPECT_EQ(plan->cycle_problems[0].safe, sigma);
  EXPECT_EQ(plan->cycle_problems[1].goal, gamma1);
  EXPECT_EQ(plan->cycle_problems[1].safe, sigma);
  // The paper's a_1: link true, everything else false.
  EXPECT_EQ(plan->initial_letter,
            (Cube{bits(mm, {"link"}), bits(mm, {"r1.A", "r2.B", "r1.C", "r2.C", "r1.O", "r2.O"})}));
  EXPECT_EQ(plan->lassos_rejected, 0);
  EXPECT_GT(plan->pruned_edges, 0u);  // labels with r1 in A and C at once, say
}

TEST(CheckPlan, RejectsAPlanThatNeverReachesC) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  const auto& mm = *c.m.mission;
  const auto& plan = c.plan;
  geometry::Realizability real(mm);
  auto negated = testing::translate_mission(c.m, true);
  ASSERT_TRUE(negated);
  EXPECT_TRUE(check_plan(*plan, *negated, real));
  // Cycle between A/B and "outside O" only: C is never visited.
  Plan bad = *plan;
  const Cube ab = plan->prefix.back();
  const Cube out{bits(mm, {"link"}), bits(mm, {"r1.O", "r2.O", "r1.A"})};
  bad.cycle = {out, ab};
  bad.cycle_problems = {make_problem(ab, out), make_problem(out, ab)};
  EXPECT_FALSE(check_plan(bad, *negated, real));
  // A cycle whose safety set forgets the obstacle: traces may enter O.
  Plan unsafe = *plan;
  const Cube c_loose{bits(mm, {"r1.C", "r2.C", "link"}), {}};
  unsafe.cycle = {c_loose, ab};
  unsafe.cycle_problems = {make_problem(ab, c_loose), make_problem(c_loose, ab)};
  EXPECT_FALSE(check_plan(unsafe, *negated, real));
}

TEST(MakeProblem, Definition4) {
  const Letter a{{0, 1}, {2}}, b{{1, 2}, {3}};
  const ReachProblem p = make_problem(a, b);
  EXPECT_EQ(p.goal, (Letter{{2}, {3}}));  // what b adds
  EXPECT_EQ(p.safe, (Letter{{1}, {}}));   // what both keep
}

TEST(Letter, LiteralsInPropositionOrder) {
  const Letter l{{0, 3, 70}, {1, 2}};
  const std::vector<Literal> expected{{0, true}, {1, false}, {2, false}, {3, true}, {70, true}};
  EXPECT_EQ(l.literals(), expected);
  EXPECT_EQ(Letter::of(expected), l);
  EXPECT_TRUE(l.requires_true(70));
  EXPECT_TRUE(l.requires_false(2));
  EXPECT_FALSE(l.requires_true(2));
  EXPECT_EQ(l.size(), 5u);
}

TEST(CheckPlan, RefusesLettersBeyondTheAutomatonsPropositions) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  geometry::Realizability real(*c.m.mission);
  auto negated = testing::translate_mission(c.m, true);
  ASSERT_TRUE(negated);
  Plan odd = *c.plan;
  odd.cycle_problems[0].safe.pos.push_back(99);
  EXPECT_FALSE(check_plan(odd, *negated, real));
}

}  // namespace
}  // namespace ltl2cbf::plan
