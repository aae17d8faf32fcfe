// The executor's hooks for poses from a network (host plans): a held agent
// gets no input and the others keep clear of it; a pose margin keeps bodies
// that much further apart; resume() starts at a given problem.
#include <gtest/gtest.h>

#include <cmath>

#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

// b's straight way to its goal runs through a, which has a goal of its own.
const char* kCrossing = R"(workspace [-1.6, 1.6] x [-1.0, 1.0]
agent a single_integrator at (0.0, 0.0) speed 0.2 radius 0.1
agent b single_integrator at (-1.0, 0.0) speed 0.2 radius 0.1
region Goal circle center (1.0, 0.0) radius 0.1
region Back circle center (-1.0, 0.0) radius 0.1
region Top circle center (0.0, 0.8) radius 0.1
spec: G F (b.Goal & F b.Back) & F a.Top
)";

double gap(const Plant& plant) {
  const auto& x = plant.points();
  return std::hypot(x[0] - x[2], x[1] - x[3]) - 0.2;
}

struct Outcome {
  double min_gap = 1e9, max_input_a = 0, moved = 0;
};

Outcome drive(const HostPlan& plan, const mission::Mission& m, double margin, bool hold, int steps) {
  HostExecutor exec(plan);
  Plant plant(m);
  std::vector<double> u(plan.state_dim());
  Outcome r;
  const double x0 = plant.points()[0], y0 = plant.points()[1];
  for (int k = 0; k < steps; ++k) {
    exec.set_pose_margin(1, margin);
    exec.set_held(0, hold);
    exec.step(plant.points().data(), u.data());
    r.max_input_a = std::max(r.max_input_a, std::hypot(u[0], u[1]));
    plant.advance(u.data(), m.params.dt);
    r.min_gap = std::min(r.min_gap, gap(plant));
  }
  r.moved = std::hypot(plant.points()[0] - x0, plant.points()[1] - y0);
  return r;
}

TEST(PoseMargins, AHeldAgentGetsNoInputAndTheOthersKeepClear) {
  auto c = testing::compile_mission_text("crossing.ltl", kCrossing);
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  HostPlan plan(m, *c.plan, m.params.dt);
  const int steps = static_cast<int>(20 / m.params.dt);
  const Outcome held = drive(plan, m, 0, true, steps);
  EXPECT_EQ(held.max_input_a, 0.0);
  EXPECT_EQ(held.moved, 0.0);
  EXPECT_GE(held.min_gap, 0.0);
  // Without holding, a heads for Top: the hold is what kept it still.
  const Outcome loose = drive(plan, m, 0, false, steps);
  EXPECT_GT(loose.max_input_a, 1e-3);
}

TEST(PoseMargins, AMarginKeepsTheBodiesThatMuchFurtherApart) {
  auto c = testing::compile_mission_text("crossing.ltl", kCrossing);
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  HostPlan plan(m, *c.plan, m.params.dt);
  const int steps = static_cast<int>(20 / m.params.dt);
  const Outcome plain = drive(plan, m, 0, true, steps);
  const Outcome wide = drive(plan, m, 0.15, true, steps);
  // b drives up to a: with the margin it stops 0.15 m further off.
  EXPECT_LT(plain.min_gap, 0.05);
  EXPECT_GE(wide.min_gap, 0.15 - 1e-6);
  EXPECT_LT(wide.min_gap, 0.2);
}

// a is held just outside a region it must keep out of, with a margin that
// reaches into it (a robot gone silent): no input can keep a's literal, and
// its row must not drag b's rows into the least-violation recovery with it.
const char* kHeldBesideZone = R"(workspace [-1.6, 1.6] x [-1.0, 1.0]
agent a single_integrator at (0.0, 0.5) speed 0.2 radius 0.1
agent b single_integrator at (-1.0, -0.5) speed 0.2 radius 0.1
region Zone box x [-0.3, 0.3] y [0.0, 0.35]
region Goal circle center (1.0, -0.5) radius 0.1
spec: G !a.Zone & F b.Goal
)";

TEST(PoseMargins, ALiteralOnlyAHeldAgentActsOnRelaxesNothingElse) {
  auto c = testing::compile_mission_text("held_beside_zone.ltl", kHeldBesideZone);
  ASSERT_TRUE(c.plan);
  const auto& m = *c.m.mission;
  HostPlan plan(m, *c.plan, m.params.dt);
  HostExecutor exec(plan);
  Plant plant(m);
  std::vector<double> u(plan.state_dim());
  int relaxed = 0;
  for (int k = 0; k < static_cast<int>(20 / m.params.dt); ++k) {
    exec.set_pose_margin(0, 0.3);
    exec.set_held(0, true);
    if (exec.step(plant.points().data(), u.data()) == rt::StepStatus::kSafetyRelaxed) ++relaxed;
    plant.advance(u.data(), m.params.dt);
  }
  EXPECT_EQ(relaxed, 0);
  EXPECT_LT(std::hypot(plant.points()[2] - 1.0, plant.points()[3] + 0.5), 0.1);  // b reached its goal
}

TEST(PoseMargins, ResumeStartsAtTheGivenProblem) {
  auto c = testing::compile_spec("paper.ltl");
  const auto& m = *c.m.mission;
  HostPlan plan(m, *c.plan, m.params.dt);
  ASSERT_GE(plan.num_problems(), 2u);
  HostExecutor exec(plan);
  const std::size_t last = plan.num_problems() - 1;
  exec.resume(last, 4);
  EXPECT_EQ(exec.problem(), last);
  EXPECT_EQ(exec.cycles_completed(), 4u);
  EXPECT_EQ(exec.time_in_problem(), 0.0);
  exec.reset();
  EXPECT_EQ(exec.problem(), 0u);
  EXPECT_EQ(exec.cycles_completed(), 0u);
}

}  // namespace
}  // namespace ltl2cbf::sim
