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
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata);
  EXPECT_EQ(r.cycles, 3u);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.min_h[4], 0.0);  // link at every step
  EXPECT_LT(r.max_h[5], 0.0);  // r1 never in O
  EXPECT_LT(r.max_h[6], 0.0);  // r2 never in O
  EXPECT_TRUE(r.trace_in_automaton);
  EXPECT_TRUE(r.lasso_satisfies);
  for (const auto& p : r.problems)
    if (p.end >= 0) {
      EXPECT_LE(p.end - p.start, p.bound + 0.01) << "problem R" << p.problem + 1;
    }
  EXPECT_EQ(r.samples.size(), r.steps);
}

// The issue's acceptance run: the paper's mission on GRITSbots at the
// Robotarium's period, checked ten times per period.
TEST(Simulate, PaperOnRobotariumUnicyclesKeepsEveryGuarantee) {
  Compiled c = compile("paper_unicycles.ltl");
  ASSERT_DOUBLE_EQ(c.m.mission->params.dt, 0.033);
  SimulationOptions options;
  options.cycles = 6;
  options.max_time = 198;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  EXPECT_EQ(r.cycles, 6u) << "in " << r.time << " s";
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.min_h[4], 0.0);  // link, at every sample and between samples
  EXPECT_LT(r.max_h[5], 0.0);
  EXPECT_LT(r.max_h[6], 0.0);
  EXPECT_EQ(r.body_overlap_steps, 0);  // no body in O or outside the workspace
  EXPECT_EQ(r.collision_steps, 0);
  EXPECT_GT(r.min_body_gap, 0.0);
  EXPECT_EQ(r.actuator_exceedances, 0);
  EXPECT_EQ(r.frozen_steps, 0);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_EQ(r.samples[0].pose.size(), 6u);  // x, y, θ per robot
}

TEST(Simulate, MonitorCatchesAViolatingPlan) {
  // A plan that forgets the obstacle on the straight way to the goal: the
  // robot crosses O, and the monitor must say so.
  Compiled c = testing::compile_mission_text("wall.ltl", R"(workspace [-2, 2] x [-1, 1]
agent r single_integrator at (-1.5, 0) speed 0.5
region A circle center (1.5, 0) radius 0.2
region O circle center (0, 0) radius 0.3
spec: F r.A & G !r.O
)");
  ASSERT_TRUE(c.plan);
  plan::Plan bad = *c.plan;
  for (auto* list : {&bad.prefix_problems, &bad.cycle_problems})
    for (auto& p : *list) {
      p.safe = plan::Letter{p.safe.pos, {}};  // drop !r.O
      p.routes.clear();                       // and the route around it
    }
  const SimulationResult r = simulate(*c.m.mission, bad, c.automata);
  EXPECT_GE(r.max_h[1], 0.0) << "the straight path to A crosses O";
  EXPECT_FALSE(r.trace_in_automaton);
  EXPECT_FALSE(r.ok());
}

// The patrol without its routes: the CBF-QP alone stops at the wall's corner.
Compiled patrol_without_routes() {
  return testing::compile_mission_text(
      "patrol_without_routes.ltl",
      testing::read_file(std::string(LTL2CBF_SPECS) + "/../tests/data/missions/patrol_without_routes.ltl"));
}

TEST(Simulate, AForestOfObstaclesIsCrossedOnItsRoutes) {
  Compiled c = testing::compile_mission_text(
      "forest.ltl", testing::read_file(std::string(LTL2CBF_SPECS) + "/../tests/data/missions/forest.ltl"));
  ASSERT_TRUE(c.plan);
  std::size_t waypoints = 0;
  for (std::size_t j = 0; j < c.plan->num_problems(); ++j)
    for (const auto& r : c.plan->problem(j).routes) waypoints += r.waypoints.size();
  EXPECT_GT(waypoints, 2u);  // it bends around obstacles
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_EQ(r.stop_reason, StopReason::kCyclesCompleted);
}

TEST(Simulate, BlockedRobotsAreReportedAsAStall) {
  Compiled c = patrol_without_routes();
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.back().what.rfind("stalled: ", 0), 0u) << r.violations.back().what;
  // The report names the problem, the robot and where it is, and what blocks it.
  EXPECT_NE(r.stall_report.find("problem R"), std::string::npos) << r.stall_report;
  EXPECT_NE(r.stall_report.find(" at ("), std::string::npos) << r.stall_report;
  EXPECT_NE(r.stall_report.find("blocked by:"), std::string::npos) << r.stall_report;
  // And what to change: the wall on the straight way, with no route planned around it.
  EXPECT_NE(r.stall_report.find("the straight way from r2 to P1 crosses region Wall"), std::string::npos)
      << r.stall_report;
  EXPECT_NE(r.stall_report.find("no route around it"), std::string::npos) << r.stall_report;
}

}  // namespace
}  // namespace ltl2cbf::sim

namespace ltl2cbf::sim {
namespace {

// Every mission of specs/ that compiles either completes three cycles with no
// violation, or stops with a stall report (robots blocking each other or an
// obstacle: a deadlock of the CBF-QP, not a wrong answer).
// Eight robots, two cells each (G F × 16, independent per robot: eight
// 3-state automata, planned part by part and run side by side): every robot
// visits both of its cells every cycle, bodies apart, wheels within limits.
TEST(Simulate, EightRobotPatrolVisitsEveryCellEachCycle) {
  Compiled c = compile("patrol8.ltl");
  ASSERT_EQ(c.automata.size(), 8u);
  for (const auto& a : c.automata) EXPECT_EQ(a.num_states(), 3u);
  SimulationOptions options;
  options.cycles = 2;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  ASSERT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_EQ(r.cycles, 2u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_GE(r.max_h[i], 0.0) << c.m.mission->propositions[i].name;
  EXPECT_GT(r.min_body_gap, 0.0);
  EXPECT_EQ(r.actuator_exceedances, 0);
}

// A hundred GRITSbots, one cell each (100 propositions, past one machine
// word): the block spreads, every robot reaches its own cell every cycle,
// bodies never touch, wheels within limits.
TEST(Simulate, HundredRobotsCoverEveryCell) {
  Compiled c = compile("coverage100.ltl");
  ASSERT_EQ(c.m.mission->propositions.size(), 100u);
  SimulationOptions options;
  options.cycles = 2;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  ASSERT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.cycles, 2u);  // once parked, a cycle ends at the step it starts
  for (std::size_t i = 0; i < 100; ++i) EXPECT_GE(r.max_h[i], 0.0) << c.m.mission->propositions[i].name;
  EXPECT_GT(r.min_body_gap, 0.0);
  EXPECT_EQ(r.actuator_exceedances, 0);
  EXPECT_GT(r.trace.back().extent(), 64u);  // letters over propositions past 64
}

TEST(Simulate, EverySpecCompletesOrReportsAStall) {
  const std::vector<std::string> complete = {"paper.ltl",
                                             "paper_unicycles.ltl",
                                             "prefix.ltl",
                                             "reach_avoid.ltl",
                                             "shapes.ltl",
                                             "mutual_exclusion.ltl",
                                             "sequencing.ltl",
                                             "five_robots.ltl",
                                             "patrol.ltl",
                                             "wall_opening.ltl",
                                             "obstacle_beside_route.ltl",
                                             "pickup_delivery.ltl",
                                             "box_behind_obstacle.ltl",
                                             "patrol8.ltl",
                                             "swarm100.ltl",
                                             "coverage100.ltl"};
  const std::vector<std::string> stall = {};
  for (const auto& spec : complete) {
    Compiled c = compile(spec);
    const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata);
    EXPECT_TRUE(r.ok()) << spec << ": " << (r.violations.empty() ? "" : r.violations[0].what);
    EXPECT_GE(r.cycles, 3u) << spec;
    EXPECT_EQ(r.stop_reason, StopReason::kCyclesCompleted) << spec;
  }
  for (const auto& spec : stall) {  // none left: kept for missions that need it
    Compiled c = compile(spec);
    const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata);
    ASSERT_FALSE(r.violations.empty()) << spec;
    EXPECT_EQ(r.violations.back().what.rfind("stalled: ", 0), 0u) << spec << ": " << r.violations.back().what;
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
  SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  EXPECT_EQ(r.stop_reason, StopReason::kTimeLimit);
  EXPECT_FALSE(r.ok());
  options.max_time = 0;
  options.max_steps = 100;
  r = simulate(*c.m.mission, *c.plan, c.automata, options);
  EXPECT_EQ(r.steps, 100u);
  EXPECT_EQ(r.stop_reason, StopReason::kStepLimit);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_NE(r.violations.back().what.find("within the step limit (100 steps)"), std::string::npos);
  EXPECT_STREQ(to_string(StopReason::kStalled), "stalled");
}

}  // namespace
}  // namespace ltl2cbf::sim
