#include "ltl2cbf/sim/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

TEST(Report, TextAndCsvOfOneCycle) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  SimulationOptions options;
  options.cycles = 1;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  const std::string text = report_text(*c.m.mission, r, options);
  EXPECT_EQ(text.rfind("simulated ", 0), 0u) << text;
  EXPECT_NE(text.find(" steps of 0.01 s): 1 of 1 cycles completed\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  h_link     "), std::string::npos) << text;
  EXPECT_NE(text.find("with its last cycle repeated it satisfies the formula"), std::string::npos);
  EXPECT_EQ(text.find("violation"), std::string::npos);
  const std::string csv = csv_text(*c.m.mission, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,r1.x,r1.y,r2.x,r2.y,problem,plan,h_r1.A,h_r2.B,h_r1.C,h_r2.C,h_link,h_r1.O,h_r2.O,status,replan");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.samples.size() + 1);
}

}  // namespace
}  // namespace ltl2cbf::sim
