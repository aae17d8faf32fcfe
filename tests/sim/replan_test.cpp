// Replanning while the team runs (plan/replan.hpp, simulate's events): a
// door closed on the way is gone around through the other, a lost robot's
// cell is taken by the other, no plan when no way is left, a replan from the
// start is proven, and the events file's errors are located.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/sim/events.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::sim {
namespace {

std::string read(const std::string& name) {
  std::ifstream in(std::string(LTL2CBF_TEST_REPLAN) + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

driver::Compilation compile(const std::string& name) {
  auto c = driver::compile_mission_file(std::string(LTL2CBF_TEST_REPLAN) + "/" + name);
  EXPECT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  return c;
}

SimulationResult run_with_events(const driver::Compilation& c, const std::string& events, std::size_t cycles) {
  SourceBuffer text("events", events);
  Diagnostics d;
  auto parsed = parse_events(text, *c.mission, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  SimulationOptions o;
  o.cycles = cycles;
  o.max_time = 120;
  o.events = parsed.value_or(std::vector<WorldEvent>{});
  o.replanner = driver::replanner(c);
  return simulate(*c.mission, *c.plan, c.automata, o);
}

/// The events of `text` (a test's own, expected to be right).
std::optional<std::vector<WorldEvent>> events_of(const driver::Compilation& c, const std::string& text) {
  SourceBuffer source("ok.events", text);
  Diagnostics d;
  auto e = parse_events(source, *c.mission, d);
  EXPECT_TRUE(e) << format_diagnostics(d);
  return e ? e : std::vector<WorldEvent>{};
}

/// A replan request at the mission's start: its initial letter, its start poses.
plan::ReplanRequest from_the_start(const driver::Compilation& c) {
  plan::ReplanRequest request;
  automata::Letter start;
  for (std::uint32_t p : c.plan->initial_letter.pos) start.set(p);
  request.trace = {start};
  for (const auto& a : c.mission->agents) request.poses.insert(request.poses.end(), {a.start.x, a.start.y, 0.0});
  return request;
}

bool inside_box(double x, double y, double x0, double x1, double y0, double y1) {
  return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

TEST(Replan, ADoorClosedOnTheWayIsGoneAroundThroughTheOther) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  const auto r = run_with_events(c, read("two_doors.events"), 2);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_TRUE(r.replans[0].ok) << r.replans[0].note;
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_EQ(r.cycles, 2u);
  // Before the event the plan goes through DoorLow (y in [-0.5, -0.1]); from
  // the event on r1 is never in it and crosses the wall through DoorHigh.
  int crossings = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    if (s.t < 3) continue;
    EXPECT_FALSE(inside_box(s.pose[0], s.pose[1], -0.1, 0.1, -0.5, -0.1)) << "in DoorLow at " << s.t;
    if ((r.samples[k - 1].pose[0] < 0) != (s.pose[0] < 0)) {
      ++crossings;
      EXPECT_GE(s.pose[1], 0.4) << s.t;
      EXPECT_LE(s.pose[1], 0.8) << s.t;
    }
  }
  EXPECT_GE(crossings, 3);
  // The problems after the swap are the new plan's.
  EXPECT_EQ(r.problems.back().plan, 1u);
}

TEST(Replan, ALostRobotsCellIsTakenByTheOther) {
  const auto c = compile("shared_cells.ltl");
  ASSERT_TRUE(c.ok());
  const auto r = run_with_events(c, read("shared_cells.events"), 2);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_TRUE(r.replans[0].ok) << r.replans[0].note;
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_EQ(r.cycles, 2u);
  // r2 stands where it was lost; r1 visits B (centre (1, 0.6), radius 0.2).
  bool r1_in_b = false;
  std::vector<double> lost_at;
  for (const auto& s : r.samples) {
    if (s.t < 1) continue;
    if (lost_at.empty()) lost_at = {s.pose[2], s.pose[3]};
    EXPECT_EQ(s.pose[2], lost_at[0]);
    EXPECT_EQ(s.pose[3], lost_at[1]);
    r1_in_b = r1_in_b || std::hypot(s.pose[0] - 1.0, s.pose[1] - 0.6) < 0.2;
  }
  EXPECT_TRUE(r1_in_b);
}

TEST(Replan, ADockBlockedHoldsTheTeamUntilItIsOpenedAgain) {
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/mutual_exclusion.ltl");
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  const auto r = run_with_events(c, "5 block Pad\n25 open Pad\n", 3);
  ASSERT_EQ(r.replans.size(), 2u);
  EXPECT_FALSE(r.replans[0].ok);  // G F r1.Pad cannot be met while the pad is blocked
  EXPECT_NE(r.replans[0].note.find("unrealizable"), std::string::npos) << r.replans[0].note;
  EXPECT_TRUE(r.replans[1].ok) << r.replans[1].note;
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_EQ(r.cycles, 3u);
  // Meanwhile every robot stands where it was at 5 s.
  std::vector<double> held;
  for (const auto& s : r.samples) {
    if (s.t < 5 || s.t >= 25) continue;
    if (held.empty()) held = s.pose;
    EXPECT_EQ(s.pose, held) << s.t;
  }
  EXPECT_FALSE(held.empty());
}

TEST(Replan, ALostRobotsOwnCellLeavesNoPlan) {
  // Each cell is one robot's: losing r2 outside B leaves G F r2.B unmeetable.
  const std::string text = read("shared_cells.ltl");
  const std::string own = text.substr(0, text.find("spec:")) + "spec: G F r1.A & G F r2.B\n";
  auto c = driver::compile_mission_text("own_cells.ltl", own);
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  const auto r = run_with_events(c, "1 lose r2\n", 2);
  EXPECT_EQ(r.stop_reason, StopReason::kNoPlan);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_FALSE(r.replans[0].ok);
  EXPECT_NE(r.replans[0].note.find("own_cells.ltl:8:7: error: unrealizable"), std::string::npos) << r.replans[0].note;
  EXPECT_NE(r.replans[0].note.find("note: 'GFr2.B' needs r2, which is lost since 1.0 s"), std::string::npos)
      << r.replans[0].note;
  EXPECT_NE(r.replans[0].note.find("note: r2 is lost since 1.0 s: its propositions keep their values (r2.B false)"),
            std::string::npos)
      << r.replans[0].note;
  EXPECT_EQ(r.replans[0].note.find("'GFr1.A'"), std::string::npos) << r.replans[0].note;
  EXPECT_LT(r.time, 1.1);  // no later event: the run ends there
}

TEST(Replan, ALostRobotNamesTheConjunctsLeftUnmet) {
  // patrol8: r3 lost beside B3 (its body inside the band it keeps from B3:
  // held robots are not asked to start clear); only r3's two conjuncts fail.
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/patrol8.ltl");
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  const auto r = run_with_events(c, "5 lose r3\n", 1);
  ASSERT_EQ(r.replans.size(), 1u);
  const std::string& note = r.replans[0].note;
  EXPECT_NE(note.find("'GFr3.A3' needs r3, which is lost since 5.0 s"), std::string::npos) << note;
  EXPECT_NE(note.find("'GFr3.B3' needs r3, which is lost since 5.0 s"), std::string::npos) << note;
  EXPECT_EQ(note.find("'GFr0.A0'"), std::string::npos) << note;
  EXPECT_EQ(note.find("starts too close"), std::string::npos) << note;
}

TEST(Replan, AnObstacleReportedOnTheWayIsGoneAroundUntilItIsOpened) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  // A crate in DoorLow at 3 s (a shape the mission does not have), cleared at 20 s.
  const auto r = run_with_events(c, "3 obstacle Crate box x [-0.1, 0.1] y [-0.45, -0.15]\n20 open Crate\n", 3);
  ASSERT_EQ(r.replans.size(), 2u);
  EXPECT_TRUE(r.replans[0].ok) << r.replans[0].note;
  EXPECT_TRUE(r.replans[1].ok) << r.replans[1].note;
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  int crossings = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    if (s.t < 3 || s.t >= 20) continue;
    EXPECT_FALSE(inside_box(s.pose[0], s.pose[1], -0.1, 0.1, -0.45, -0.15)) << "in the crate at " << s.t;
    if ((r.samples[k - 1].pose[0] < 0) != (s.pose[0] < 0)) {
      ++crossings;
      EXPECT_GE(s.pose[1], 0.4) << s.t;  // through DoorHigh
    }
  }
  EXPECT_GE(crossings, 1);
}

TEST(Replan, APlanMadeWhileRunningReadsBackAsAPlanFile) {
  // (What the DDS controller publishes for its monitor: the new plan keeps
  // r1 out of DoorLow, a proposition the formula does not name.)
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  auto request = from_the_start(c);
  request.changes.blocked = {5};  // DoorLow
  ASSERT_EQ(c.mission->regions[5].name, "DoorLow");
  const auto r = driver::replan(c, request);
  ASSERT_TRUE(r.replanned) << format_diagnostics(r.diagnostics);
  const std::string text = plan::write_plan_json(r.replanned->mission, r.replanned->result.plan);
  ltl::FormulaFactory factory;
  Diagnostics d;
  const auto file = plan::read_plan_json(SourceBuffer("plan.json", text), factory, d);
  ASSERT_TRUE(file) << format_diagnostics(d);
  ASSERT_EQ(file->mission.propositions.size(), c.mission->propositions.size() + 1);
  EXPECT_EQ(file->mission.propositions.back().name, "r1.DoorLow");
  EXPECT_EQ(file->plan.num_problems(), r.replanned->result.plan.num_problems());
  EXPECT_TRUE(file->plan.problem(0).safe.requires_false(static_cast<std::uint32_t>(c.mission->propositions.size())));
}

TEST(Replan, NoPlanWhenEveryWayIsBlocked) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  const auto r = run_with_events(c, "1 block DoorLow\n1 block DoorHigh\n", 2);
  EXPECT_EQ(r.stop_reason, StopReason::kNoPlan);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_FALSE(r.replans[0].ok);
  EXPECT_NE(r.replans[0].note.find("no route"), std::string::npos) << r.replans[0].note;
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.replans[0].event, "1 block DoorLow; 1 block DoorHigh");
}

TEST(Replan, ADockBlockedNamesTheBlockedRegionTheConjunctNeeds) {
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/mutual_exclusion.ltl");
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  const auto r = run_with_events(c, "5 block Pad\n", 3);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_NE(r.replans[0].note.find("needs Pad, which is blocked"), std::string::npos) << r.replans[0].note;
}

// pinned.ltl: the planner sends r1 to A through the wall's one doorway, where
// r2 (kept to Bay, the doorway) pins it: a stall the planner could not
// foresee (its routes ignore other robots). On the stall the team sets r1.A
// aside and goes to B.
TEST(Replan, AStallSetsTheStalledGoalAsideAndTheTeamGoesOn) {
  const auto c = compile("pinned.ltl");
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(c.plan->prefix_problems.front().goal.requires_true(0));  // r1.A first
  ASSERT_EQ(c.mission->propositions[0].name, "r1.A");
  const auto r = run_with_events(c, "", 2);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].event, "stall in R1 (r1.A set aside)");
  EXPECT_TRUE(r.replans[0].ok) << r.replans[0].note;
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations[0].what);
  EXPECT_GE(r.cycles, 2u);
  EXPECT_TRUE(r.lasso_satisfies);
  EXPECT_EQ(r.body_overlap_steps, 0u);
  // r1 never got to A (centre (1.2, 0), radius 0.15), and
  // is in B (centre (-1.4, -0.8), radius 0.15) at the end.
  for (const auto& s : r.samples) EXPECT_GT(std::hypot(s.pose[0] - 1.2, s.pose[1]), 0.15) << s.t;
  EXPECT_LT(std::hypot(r.samples.back().pose[0] + 1.4, r.samples.back().pose[1] + 0.8), 0.15);
}

TEST(Replan, WithoutReplanningOnAStallTheRunStalls) {
  const auto c = compile("pinned.ltl");
  ASSERT_TRUE(c.ok());
  SimulationOptions o;
  o.cycles = 2;
  o.max_time = 120;
  o.replanner = driver::replanner(c);
  o.replan_on_stall = false;
  const auto r = simulate(*c.mission, *c.plan, c.automata, o);
  EXPECT_EQ(r.stop_reason, StopReason::kStalled);
  EXPECT_TRUE(r.replans.empty());
}

TEST(Replan, AGoalSetAsideIsNotTheFirstMoveAndBothSetAsideLeaveNone) {
  const auto c = compile("pinned.ltl");
  ASSERT_TRUE(c.ok());
  plan::ReplanRequest request = from_the_start(c);
  request.changes.set_aside = {plan::Letter{{0}, {}}};  // r1.A
  auto r = driver::replan(c, request);
  ASSERT_TRUE(r.replanned) << format_diagnostics(r.diagnostics);
  const auto& first = r.replanned->result.plan.problem(0).goal;
  EXPECT_FALSE(first.requires_true(0));
  EXPECT_TRUE(first.requires_true(1));  // r1.B
  // Set aside for the first move only: A may come later in the plan.
  request.changes.set_aside.push_back(plan::Letter{{1}, {}});
  r = driver::replan(c, request);
  EXPECT_FALSE(r.replanned);
  const std::string text = format_diagnostics(r.diagnostics);
  EXPECT_NE(text.find("error: no plan found: no accepting run starts with a move other than those set aside"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("note: the team stalled on r1.B, set aside"), std::string::npos) << text;
}

TEST(Replan, FromTheStartWithoutChangesIsProven) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  plan::ReplanRequest request = from_the_start(c);
  const auto r = driver::replan(c, request);
  ASSERT_TRUE(r.replanned) << format_diagnostics(r.diagnostics);
  EXPECT_EQ(r.replanned->mission.propositions.size(), c.mission->propositions.size());
  EXPECT_FALSE(r.replanned->result.plan.cycle_problems.empty());
}

TEST(Replan, ATraceNoModelStartsWithHasNoPlan) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  plan::ReplanRequest request;
  automata::Letter in_wall;  // r1 inside WallMid: G !r1.WallMid is broken already
  in_wall.set(3);
  request.trace = {in_wall};
  for (const auto& a : c.mission->agents) request.poses.insert(request.poses.end(), {a.start.x, a.start.y, 0.0});
  ASSERT_EQ(c.mission->propositions[3].name, "r1.WallMid");
  const auto r = driver::replan(c, request);
  EXPECT_FALSE(r.replanned);
  EXPECT_NE(format_diagnostics(r.diagnostics).find("no model of the formula starts with the trace"), std::string::npos);
}

TEST(Events, BadLinesAreLocated) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  SourceBuffer text("bad.events",
                    "# fine\n1 block DoorLow\n2 bogus DoorHigh\n3 block Nowhere\nx lose r1\n4 lose\n5 lose r1 now\n");
  Diagnostics d;
  EXPECT_FALSE(parse_events(text, *c.mission, d));
  const std::string all = format_diagnostics(d);
  EXPECT_NE(all.find("bad.events:3:3: error: unknown event 'bogus'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:4:9: error: no region named 'Nowhere'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:5:1: error: expected a time in seconds"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:6:7: error: expected a name after 'lose'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:7:11: error: unexpected 'now'"), std::string::npos) << all;
}

TEST(Events, ObstaclesAreRegionsResolvedAsTheMissionsAndLocated) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  const auto e = events_of(c, "3 obstacle Crate circle center (0.5, 0.2) radius 0.1  # a crate\n9 open Crate\n");
  ASSERT_EQ(e->size(), 2u);
  EXPECT_EQ((*e)[0].kind, WorldEvent::Kind::Obstacle);
  EXPECT_EQ((*e)[0].obstacle.name, "Crate");
  EXPECT_EQ((*e)[0].obstacle.radius, 0.1);
  EXPECT_EQ((*e)[0].text, "3 obstacle Crate circle center (0.5, 0.2) radius 0.1");
  EXPECT_EQ((*e)[1].index, WorldEvent::kObstacle);
  plan::WorldChanges changes;
  apply_event((*e)[0], changes);
  ASSERT_EQ(changes.obstacles.size(), 1u);
  apply_event((*e)[1], changes);
  EXPECT_TRUE(changes.obstacles.empty());

  SourceBuffer bad("bad.events",
                   "3 obstacle Crate circle center (0.5, 0.2)\n4 obstacle Home circle center (0, 0) radius 0.1\n"
                   "5 obstacle Far box x [0, 9] y [0, 1]\n6 obstacle Odd blob size 3\n7 open Far\n"
                   "9 obstacle Z circle center (0, 0) radius 0.1 spec: G a\n");
  Diagnostics d2;
  EXPECT_FALSE(parse_events(bad, *c.mission, d2));
  const std::string all = format_diagnostics(d2);
  EXPECT_NE(all.find("bad.events:1:3: error: circle 'Crate' needs a 'radius' clause"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:2:12: error: the mission has a region named 'Home' already"), std::string::npos)
      << all;
  EXPECT_NE(all.find("bad.events:3:3: error: region 'Far' extends outside the workspace"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:4:16: error: unknown shape 'blob'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:5:8: error: no region named 'Far'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.events:6:46: error: expected one region, NAME SHAPE CLAUSES, and nothing after it"),
            std::string::npos)
      << all;
}

TEST(Events, SortedByTimeTiesInFileOrder) {
  const auto c = compile("two_doors.ltl");
  ASSERT_TRUE(c.ok());
  const auto e = events_of(c, "9 open DoorLow\n2 block DoorLow  # closes\n\n2 block DoorHigh\n");
  ASSERT_EQ(e->size(), 3u);
  EXPECT_EQ((*e)[0].text, "2 block DoorLow");
  EXPECT_EQ((*e)[1].text, "2 block DoorHigh");
  EXPECT_EQ((*e)[2].kind, WorldEvent::Kind::Open);
  EXPECT_EQ((*e)[2].t, 9.0);
}

}  // namespace
}  // namespace ltl2cbf::sim
