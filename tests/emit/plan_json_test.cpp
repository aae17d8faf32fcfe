#include "ltl2cbf/emit/plan_json.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mission_fixtures.hpp"

namespace ltl2cbf::emit {
namespace {

std::string compile_to_json(const std::string& spec) {
  auto m = testing::load_spec(spec);
  EXPECT_TRUE(m.mission) << m.errors;
  Diagnostics d;
  auto plan = plan::build_plan(*m.factory, *m.mission, *m.source, d);
  EXPECT_TRUE(plan) << format_diagnostics(d);
  std::ostringstream out;
  write_plan_json(out, *m.mission, *plan);
  return out.str();
}

TEST(PlanJson, DeterministicAndVersioned) {
  const std::string a = compile_to_json("paper.ltl");
  const std::string b = compile_to_json("paper.ltl");
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\"schema\": \"ltl2cbf-plan\",\n  \"version\": 1,"), std::string::npos);
  EXPECT_NE(a.find("\"formula\": \"G(F((r1.A & r2.B) & F(r1.C & r2.C))) & G(link & !r1.O & !r2.O)\""),
            std::string::npos);
  EXPECT_NE(a.find("\"lasso\": {"), std::string::npos);
  EXPECT_NE(a.find("\"gradient\": {\"r1.x\": "), std::string::npos);
}

TEST(PlanJson, CompositeBoundIsTheoremOne) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission);
  Diagnostics d;
  auto plan = plan::build_plan(*m.factory, *m.mission, *m.source, d);
  ASSERT_TRUE(plan);
  // Goals r1.C, r2.C: M = 1 each; the worst start is the workspace corner
  // farthest from C, (1.6, -1): h_C = 1 − 2.6²/0.16 − 1.4²/0.04 = −90.25.
  const TimeBounds b = worst_case_bounds(*m.mission, plan->cycle_problems[0]);
  EXPECT_NEAR(b.composite, (2 * 1.0 - 2 * (1 - 2.6 * 2.6 / 0.16 - 1.4 * 1.4 / 0.04)) / 1.0, 1e-9);
}

}  // namespace
}  // namespace ltl2cbf::emit
