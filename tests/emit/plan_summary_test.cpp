#include "ltl2cbf/emit/plan_summary.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mission_fixtures.hpp"

namespace ltl2cbf::emit {
namespace {

TEST(PlanSummary, PaperAsInTheReadme) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  std::ostringstream out;
  write_plan_summary(out, *c.m.mission, *c.plan);
  const std::string s = out.str();
  EXPECT_EQ(s.rfind("mission paper: 2 agents, 4 regions, 1 constraints\n", 0), 0u) << s;
  EXPECT_NE(s.find("automaton  3 states, 8 edges (2 pruned as geometrically unrealizable)\n"), std::string::npos) << s;
  EXPECT_NE(s.find(", dt 0.01 s, no routes\n"), std::string::npos) << s;  // the paper's QP as published
  EXPECT_NE(s.find("lasso  prefix:  {link & !r1.A & !r2.B & !r1.C & !r2.C & !r1.O & !r2.O}  "
                   "{r1.A & r2.B & link & !r1.O & !r2.O}\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("  R3 (cycle)\n    goal  Γ: r1.A, r2.B\n    safe  Σ: link, !r1.O, !r2.O\n"), std::string::npos);
  EXPECT_NE(s.find("time bound (Theorem 1, worst start in the workspace): 182.5 s\n"), std::string::npos);
}

// Edges the planner set aside (no joint configuration found for their coupled
// constraints, not proven impossible) are counted after the pruned ones.
TEST(PlanSummary, CountsTheEdgesSetAside) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  c.plan->doubtful_edges = 2;
  std::ostringstream out;
  write_plan_summary(out, *c.m.mission, *c.plan);
  EXPECT_NE(out.str().find("automaton  3 states, 8 edges (2 pruned as geometrically unrealizable, 2 set aside: no "
                           "joint configuration found for their coupled constraints)\n"),
            std::string::npos)
      << out.str();
}

}  // namespace
}  // namespace ltl2cbf::emit
