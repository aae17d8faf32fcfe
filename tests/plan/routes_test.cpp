#include "ltl2cbf/plan/routes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf_rt/executor.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::plan {
namespace {

using mission::Vec2;

// Every point of every leg keeps the agent's body where Σ_j wants it: out of
// the regions it must avoid, in those it must stay in, inside the workspace.
std::size_t expect_legs_clear(const mission::Mission& m, const Plan& plan, const std::string& spec) {
  std::size_t routes = 0;
  for (std::size_t j = 0; j < plan.num_problems(); ++j) {
    const ReachProblem& p = plan.problem(j);
    for (const Route& r : p.routes) {
      ++routes;
      const auto& agent = m.agents[r.agent];
      const double R = agent.clearance_radius();
      Vec2 at = r.start;
      for (Vec2 w : r.waypoints) {
        for (int k = 0; k <= 200; ++k) {
          const Vec2 q{at.x + (w.x - at.x) * k / 200, at.y + (w.y - at.y) * k / 200};
          // The first leg may start in the clearance band; from its end on, the route is clear.
          const bool first_leg_start = at.x == r.start.x && at.y == r.start.y && k == 0;
          if (first_leg_start) continue;
          EXPECT_GE(q.x, m.workspace.xmin + R - 1e-9) << spec << " R" << j + 1;
          EXPECT_LE(q.x, m.workspace.xmax - R + 1e-9) << spec << " R" << j + 1;
          EXPECT_GE(q.y, m.workspace.ymin + R - 1e-9) << spec << " R" << j + 1;
          EXPECT_LE(q.y, m.workspace.ymax - R + 1e-9) << spec << " R" << j + 1;
          for (const Literal& l : p.safe.literals()) {
            const auto& prop = m.propositions[l.proposition];
            if (!prop.is_region() || prop.agent != static_cast<int>(r.agent)) continue;
            const auto& region = m.regions[static_cast<std::size_t>(prop.region)];
            if (l.positive)
              EXPECT_GE(barrier::value(region, q), -1e-9) << spec << " R" << j + 1;
            else
              EXPECT_GE(barrier::distance(region, q), R - 1e-9) << spec << " R" << j + 1 << " " << region.name;
          }
        }
        at = w;
      }
    }
  }
  return routes;
}

TEST(Routes, LegsKeepTheBodyWhereSigmaWantsIt) {
  for (const char* spec : {"patrol.ltl", "wall_opening.ltl", "box_behind_obstacle.ltl", "reach_avoid.ltl", "shapes.ltl",
                           "paper_unicycles.ltl"}) {
    auto c = testing::compile_spec(spec);
    ASSERT_TRUE(c.plan) << spec;
    const std::size_t routes = expect_legs_clear(*c.m.mission, *c.plan, spec);
    if (std::string(spec) != "shapes.ltl" && std::string(spec) != "reach_avoid.ltl") {
      EXPECT_GT(routes, 0u) << spec;
    }
  }
}

TEST(Routes, TheWallIsPassedThroughItsOpening) {
  auto c = testing::compile_spec("wall_opening.ltl");
  ASSERT_TRUE(c.plan);
  bool through = false;
  for (std::size_t j = 0; j < c.plan->num_problems(); ++j)
    for (const Route& r : c.plan->problem(j).routes)
      for (Vec2 w : r.waypoints) through = through || (std::abs(w.x) <= 0.25 && w.y > 0.45 && w.y < 0.75);
  EXPECT_TRUE(through);
}

TEST(Routes, ALeaveGoalThatTheEnterGoalImpliesGetsNoRow) {
  auto c = testing::compile_spec("pickup_delivery.ltl");
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  std::size_t pickup = 0, drop = 0;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    if (m.propositions[i].name == "r1.Pickup") pickup = i;
    if (m.propositions[i].name == "r1.Drop") drop = i;
  }
  int implied = 0, alone = 0;
  for (std::size_t j = 0; j < c.plan->num_problems(); ++j) {
    const ReachProblem& p = c.plan->problem(j);
    if (!p.goal.requires_false(static_cast<std::uint32_t>(pickup))) continue;
    if (p.goal.requires_true(static_cast<std::uint32_t>(drop))) {
      EXPECT_TRUE(p.implied.requires_false(static_cast<std::uint32_t>(pickup)));
      ++implied;
    } else {
      EXPECT_TRUE(p.implied.empty());  // leaving alone is the goal itself
      ++alone;
    }
  }
  EXPECT_GT(implied, 0);
  // The runtime builds no row for it: the host plan's literal says so.
  sim::HostPlan host(m, *c.plan, m.params.dt);
  bool flagged = false;
  for (std::size_t j = 0; j < host.num_problems(); ++j)
    for (std::size_t k = 0; k < host.problem(j).goal_count; ++k) flagged = flagged || host.problem(j).goal[k].implied;
  EXPECT_TRUE(flagged);
}

TEST(Routes, ABoxGoalEndsAtAWaypointInsideIt) {
  auto c = testing::compile_spec("box_behind_obstacle.ltl");
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  int checked = 0;
  for (std::size_t j = 0; j < c.plan->num_problems(); ++j) {
    const ReachProblem& p = c.plan->problem(j);
    for (const Literal& l : p.goal.literals()) {
      const auto& prop = m.propositions[l.proposition];
      if (!l.positive || !prop.is_region()) continue;
      ASSERT_EQ(p.routes.size(), 1u) << "R" << j + 1;  // even a direct approach: boxes have corners
      const auto& region = m.regions[static_cast<std::size_t>(prop.region)];
      EXPECT_GE(barrier::value(region, p.routes[0].waypoints.back()),
                barrier::visit_level(m, region) + waypoint_tolerance(m) - 1e-9);
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);
}

TEST(Routes, OffWhenAskedAndInThePapersFormulation) {
  std::string text = testing::read_file(std::string(LTL2CBF_SPECS) + "/wall_opening.ltl");
  text.insert(text.find("spec:"), "param routes = 0\n");
  auto off = testing::compile_mission_text("t.ltl", text);
  ASSERT_TRUE(off.plan);
  for (std::size_t j = 0; j < off.plan->num_problems(); ++j) EXPECT_TRUE(off.plan->problem(j).routes.empty());
  auto paper = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(paper.plan);
  for (std::size_t j = 0; j < paper.plan->num_problems(); ++j) EXPECT_TRUE(paper.plan->problem(j).routes.empty());
}

TEST(Routes, TheFirstCyclePassGetsItsOwnRoutesWhenItStartsElsewhere) {
  auto c = testing::compile_spec("patrol.ltl");
  ASSERT_TRUE(c.plan);
  const auto& pl = *c.plan;
  ASSERT_GE(pl.prefix_problems.size(), pl.cycle_problems.size());
  // The prefix ends with a copy of the cycle (same letters), routed from the prefix's end.
  const std::size_t off = pl.prefix_problems.size() - pl.cycle_problems.size();
  for (std::size_t k = 0; k < pl.cycle_problems.size(); ++k) {
    EXPECT_EQ(pl.prefix_problems[off + k].goal, pl.cycle_problems[k].goal);
    EXPECT_EQ(pl.prefix_problems[off + k].safe, pl.cycle_problems[k].safe);
  }
  EXPECT_EQ(pl.prefix.size(), pl.prefix_problems.size() + 1);
}

TEST(Routes, CoupledConstraintsAreRefutedOrGivenAConfiguration) {
  // Refuted: two robots within 0.5 m cannot be 2.4 m apart.
  auto m = testing::load_spec("coupled_infeasible.ltl");
  ASSERT_TRUE(m.mission) << m.errors;
  geometry::Realizability real(*m.mission);
  automata::Cube both;
  for (std::size_t i = 0; i < m.mission->propositions.size(); ++i)
    both.pos |= std::uint64_t{1} << i;  // r1.A, r2.B, close
  const auto conflict = real.coupled_conflict(both);
  ASSERT_TRUE(conflict);
  EXPECT_EQ(m.mission->propositions[conflict->proposition].name, "close");
  EXPECT_LT(conflict->hi, 0);
  EXPECT_FALSE(real.realizable(both));
  // Feasible: the follower moves to make room for the leader's goal.
  auto f =
      testing::load_mission_text("t.ltl",
                                 "workspace [-2, 2] x [-1, 1]\n"
                                 "agent a single_integrator at (-1.5, 0)\nagent b single_integrator at (-1.5, 0.5)\n"
                                 "region G circle center (1.5, 0) radius 0.2\n"
                                 "constraint near: 1 - (a.x - b.x)^2 - (a.y - b.y)^2 >= 0\n"
                                 "spec: F a.G & G near\n");
  ASSERT_TRUE(f.mission) << f.errors;
  const auto& mm = *f.mission;
  Letter visit, keep;
  for (std::uint32_t i = 0; i < mm.propositions.size(); ++i)
    (mm.propositions[i].is_region() ? visit : keep).pos.push_back(i);
  const std::vector<Vec2> preferred{{1.5, 0}, {-1.5, 0.5}};
  const auto q = joint_configuration(mm, visit, keep, preferred, {0.025, 0.05, 1e-2});
  ASSERT_TRUE(q);
  EXPECT_GE(barrier::value(mm.regions[0], (*q)[0]), barrier::visit_level(mm, mm.regions[0]) + 0.025 - 1e-9);
  const std::vector<double> x{(*q)[0].x, (*q)[0].y, (*q)[1].x, (*q)[1].y};
  EXPECT_GE(mm.constraints[0].h.evaluate(x), 1e-2 - 1e-9);
  EXPECT_GT((*q)[1].x, 0.3);  // b came along, a metre behind
  // Impossible even for the iteration: far apart with a 0.1 m link.
  auto g = testing::load_mission_text(
      "t.ltl",
      "workspace [-2, 2] x [-1, 1]\n"
      "agent a single_integrator at (-1.5, 0)\nagent b single_integrator at (-1.4, 0)\n"
      "region G circle center (1.5, 0) radius 0.2\nregion H circle center (-1.5, 0) radius 0.2\n"
      "constraint near: 0.01 - (a.x - b.x)^2 - (a.y - b.y)^2 >= 0\n"
      "spec: F (a.G & b.H) & G near\n");
  ASSERT_TRUE(g.mission) << g.errors;
  Letter all;
  for (std::uint32_t i = 0; i < g.mission->propositions.size(); ++i) all.pos.push_back(i);
  NavigationBudget budget;
  geometry::Realizability greal(*g.mission);
  EXPECT_FALSE(coupled_letter_holds(*g.mission, greal, all, budget));
  EXPECT_LT(budget.sqp_iterations, NavigationBudget{}.sqp_iterations);  // it spent some of it
  NavigationBudget spent;
  spent.sqp_iterations = 0;
  EXPECT_TRUE(coupled_letter_holds(*g.mission, greal, all, spent));  // unknown: not set aside
}

TEST(Routes, TheExecutorFollowsTheRouteLegByLeg) {
  auto c = testing::compile_spec("wall_opening.ltl");
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  sim::HostPlan host(m, *c.plan, m.params.dt);
  rt::Executor<sim::HostPlan> exec(host);
  const rt::Route* route = exec.route(0);
  ASSERT_NE(route, nullptr);
  ASSERT_GE(route->count, 2);
  EXPECT_EQ(exec.waypoint(0), 0);
  double x[2] = {m.agents[0].start.x, m.agents[0].start.y}, u[2];
  exec.step(x, u);
  // Toward the first waypoint (the opening), not straight at the goal behind the wall.
  const double wx = route->points[0] - x[0], wy = route->points[1] - x[1];
  EXPECT_GT((u[0] * wx + u[1] * wy) / (std::hypot(u[0], u[1]) * std::hypot(wx, wy)), 0.99);
  // At the waypoint, the next leg.
  x[0] = route->points[0];
  x[1] = route->points[1];
  exec.step(x, u);
  EXPECT_EQ(exec.waypoint(0), 1);
  const double vx = route->points[2] - x[0], vy = route->points[3] - x[1];
  EXPECT_GT((u[0] * vx + u[1] * vy) / (std::hypot(u[0], u[1]) * std::hypot(vx, vy)), 0.99);
}

}  // namespace
}  // namespace ltl2cbf::plan
