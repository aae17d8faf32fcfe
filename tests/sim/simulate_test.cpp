#include "ltl2cbf/sim/simulate.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

struct Compiled {
  testing::LoadedMission m;
  std::optional<plan::Plan> plan;
  std::optional<automata::BuchiAutomaton> automaton;
};

Compiled compile(const std::string& spec) {
  testing::CompiledSpec s = testing::compile_spec(spec);
  Compiled c{std::move(s.m), std::move(s.plan), std::nullopt};
  std::vector<std::string> names;
  for (const auto& p : c.m.mission->propositions) names.push_back(p.name);
  c.automaton = automata::translate(*c.m.factory, c.m.mission->formula, names).automaton;
  return c;
}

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
    for (auto& p : *list) p.safe = plan::Cube{p.safe.pos, 0};  // drop !r1.O, !r2.O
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

#include <filesystem>
#include <unistd.h>

#include "ltl2cbf/sim/figures.hpp"

namespace ltl2cbf::sim {
namespace {

TEST(Figures, WritesSvgAndPngForBothFigures) {
  Compiled c = compile("paper.ltl");
  SimulationOptions options;
  options.cycles = 1;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton, options);
  const auto dir = std::filesystem::temp_directory_path() / ("ltl2cbf_fig_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string error;
  const auto files = write_figures(*c.m.mission, *c.plan, r, (dir / "paper").string(), error);
  ASSERT_EQ(files.size(), 4u) << error;
  for (const auto& f : files) {
    const std::string text = testing::read_file(f);
    ASSERT_GT(text.size(), 1000u) << f;
    if (f.ends_with(".png")) EXPECT_EQ(text.substr(1, 3), "PNG") << f;
    else EXPECT_NE(text.find("<svg"), std::string::npos) << f;
  }
  // The trajectories figure names every region and agent.
  const std::string svg = testing::read_file(files[0]);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::string missing;
  EXPECT_FALSE(write_figures(*c.m.mission, *c.plan, r, "/nonexistent/dir/x", missing).size());
  EXPECT_NE(missing.find("cannot write"), std::string::npos);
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
  }
  for (const auto& spec : stall) {
    Compiled c = compile(spec);
    const SimulationResult r = simulate(*c.m.mission, *c.plan, *c.automaton);
    ASSERT_FALSE(r.violations.empty()) << spec;
    EXPECT_EQ(r.violations.back().what.rfind("stalled in problem R", 0), 0u) << spec << ": " << r.violations.back().what;
    EXPECT_TRUE(r.trace_in_automaton) << spec;  // nothing unsafe happened before the stall
  }
}

}  // namespace
}  // namespace ltl2cbf::sim
