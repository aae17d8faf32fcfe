#include "ltl2cbf/sim/simulate.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/sim/host_plan.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

using Compiled = testing::CompiledSpec;
Compiled compile(const std::string& spec) { return testing::compile_spec(spec); }

TEST(Simulate, PaperThreeCycles) {
  Compiled c = compile("paper.ltl");
  const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
  EXPECT_EQ(r.cycles, 3u);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.min_h[4], 0.0);  // link at every step
  EXPECT_LT(r.max_h[5], 0.0);  // r1 never in O
  EXPECT_LT(r.max_h[6], 0.0);  // r2 never in O
  EXPECT_TRUE(r.trace_in_automaton);
  EXPECT_TRUE(r.lasso_satisfies);
  for (const auto& p : r.problems)
    if (p.end >= 0) EXPECT_LE(p.end - p.start, p.bound + 0.01) << "problem R" << p.problem + 1;
  EXPECT_EQ(r.samples.size(), r.steps);
}

TEST(Simulate, PaperOnRobotariumUnicycles) {
  Compiled c = compile("paper_unicycles.ltl");
  const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
  EXPECT_EQ(r.cycles, 3u);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.min_h[4], 0.0);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_EQ(r.samples[0].pose.size(), 6u);  // x, y, θ per robot
}

TEST(Simulate, MonitorCatchesAViolatingPlan) {
  // A plan whose cycle forgets the obstacle: the robots may cut through O,
  // and the monitor must say so (or the run must still avoid it by luck).
  Compiled c = compile("paper.ltl");
  plan::Plan bad = *c.plan;
  for (auto* list : {&bad.prefix_problems, &bad.cycle_problems})
    for (auto& p : *list) p.safe = plan::Letter{p.safe.pos, {}};  // drop !r1.O, !r2.O
  const SimulationResult r = simulate(*c.m.mission, bad, *c.automaton);
  const bool entered_obstacle = r.max_h[5] >= 0 || r.max_h[6] >= 0;
  EXPECT_TRUE(entered_obstacle) << "the straight paths from the start to A and B cross O";
  EXPECT_FALSE(r.trace_in_automaton);
  EXPECT_FALSE(r.ok());
}

TEST(Simulate, BlockedRobotsAreReportedAsAStall) {
  Compiled c = compile("patrol.ltl");
  const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.back().what.rfind("stalled in problem R", 0), 0u) << r.violations.back().what;
}

}  // namespace
}  // namespace ltl2cbf::sim

namespace ltl2cbf::sim {
namespace {

// Every mission of specs/ that compiles either completes three cycles with no
// violation, or stops with a stall report (robots blocking each other or an
// obstacle: a deadlock of the CBF-QP, not a wrong answer).
TEST(Simulate, EverySpecCompletesOrReportsAStall) {
  const std::vector<std::string> complete = {"paper.ltl", "paper_unicycles.ltl", "prefix.ltl", "reach_avoid.ltl",
                                             "shapes.ltl", "mutual_exclusion.ltl", "sequencing.ltl"};
  const std::vector<std::string> stall = {"patrol.ltl", "five_robots.ltl"};
  for (const auto& spec : complete) {
    Compiled c = compile(spec);
    const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
    EXPECT_TRUE(r.ok()) << spec << ": " << (r.violations.empty() ? "" : r.violations[0].what);
    EXPECT_GE(r.cycles, 3u) << spec;
    EXPECT_EQ(r.stop_reason, StopReason::kCyclesCompleted) << spec;
  }
  for (const auto& spec : stall) {
    Compiled c = compile(spec);
    const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
    ASSERT_FALSE(r.violations.empty()) << spec;
    EXPECT_EQ(r.violations.back().what.rfind("stalled in problem R", 0), 0u) << spec << ": " << r.violations.back().what;
    EXPECT_TRUE(r.trace_in_automaton) << spec;  // nothing unsafe happened before the stall
    EXPECT_EQ(r.stop_reason, StopReason::kStalled) << spec;
  }
}

}  // namespace
}  // namespace ltl2cbf::sim

namespace ltl2cbf::sim {
namespace {

TEST(Simulate, TimeLimitAndStepCapAreReasons) {
  Compiled c = compile("paper.ltl");
  SimulationOptions options;
  options.max_time = 5;
  SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton, options);
  EXPECT_EQ(r.stop_reason, StopReason::kTimeLimit);
  EXPECT_FALSE(r.ok());
  options.max_time = 0;
  options.max_steps = 100;
  r = simulate(*c.m.mission, *c.plan, *c.automaton, options);
  EXPECT_EQ(r.steps, 100u);
  EXPECT_EQ(r.stop_reason, StopReason::kStepLimit);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_NE(r.violations.back().what.find("within the step limit (100 steps)"), std::string::npos);
  EXPECT_STREQ(to_string(StopReason::kStalled), "stalled");
}

}  // namespace
}  // namespace ltl2cbf::sim
