#include "ltl2cbf/sim/host_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <random>

#include "ltl2cbf_rt/executor.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

using Compiled = testing::CompiledSpec;
Compiled compile(const std::string& spec) { return testing::compile_spec(spec); }

// Every shape's and every constraint's gradient against central differences,
// away from the kinks of boxes and polygons (where h is a minimum of edges).
TEST(HostPlan, GradientsMatchFiniteDifferences) {
  for (const char* spec : {"shapes.ltl", "paper.ltl", "five_robots.ltl", "patrol.ltl"}) {
    Compiled c = compile(spec);
    const HostPlan plan(*c.m.mission, *c.plan, 0.01);
    const std::size_t n = plan.state_dim();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(-1.5, 1.5), uy(-0.9, 0.9);
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> x(n);
      for (std::size_t k = 0; k < n; ++k) x[k] = k % 2 ? uy(rng) : ux(rng);
      for (std::size_t i = 0; i < c.m.mission->propositions.size(); ++i) {
        std::vector<double> g(n);
        plan.gradient(i, x.data(), g.data());
        for (std::size_t k = 0; k < n; ++k) {
          const double h = 1e-7;
          std::vector<double> xp = x, xm = x;
          xp[k] += h;
          xm[k] -= h;
          const double fp = plan.value(i, xp.data()), fm = plan.value(i, xm.data());
          // Skip kinks: the one-sided slopes disagree there.
          const double f0 = plan.value(i, x.data());
          if (std::abs((fp - f0) - (f0 - fm)) > 1e-10) continue;
          EXPECT_NEAR(g[k], (fp - fm) / (2 * h), 1e-5) << spec << " proposition " << i << " d/dx" << k;
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 1000) << spec;
  }
}

TEST(HostPlan, TablesFollowThePlan) {
  Compiled c = compile("paper.ltl");
  const HostPlan plan(*c.m.mission, *c.plan, 0.02);
  EXPECT_EQ(plan.num_problems(), 3u);
  EXPECT_EQ(plan.first_cycle_problem(), 1u);
  EXPECT_DOUBLE_EQ(plan.parameters().dt, 0.02);
  EXPECT_EQ(plan.problem(0).goal_count, 2u);
  EXPECT_EQ(plan.problem(0).safe_count, 3u);
  EXPECT_TRUE(plan.is_region(0));
  EXPECT_FALSE(plan.is_region(4));
  EXPECT_TRUE(HostPlan::fits(*c.m.mission, *c.plan));
}

// The executor on hand-made situations.
struct HandMade {
  testing::CompiledSpec c;
  std::unique_ptr<HostPlan> plan;
  std::unique_ptr<rt::Executor<HostPlan>> exec;
};
HandMade hand_made(const std::string& text) {
  HandMade h{testing::compile_mission_text("t.ltl", text), nullptr, nullptr};
  if (!h.c.plan) return h;
  h.plan = std::make_unique<HostPlan>(*h.c.m.mission, *h.c.plan, 0.01);
  h.exec = std::make_unique<rt::Executor<HostPlan>>(*h.plan);
  return h;
}
TEST(Executor, SpeedLimitsRelaxTheReachRowNotSafety) {
  // The paper's formulation: one robot far from its goal with a tight speed
  // bound (the smallest a mission accepts): Theorem 1's row asks for
  // dh/dt ≥ γ = 1, but |∇h| = 600 and |u| ≤ 1e-3 give at most 0.6, so the
  // row is relaxed; safety holds.
  HandMade h = hand_made(
      "workspace [-2, 2] x [-2, 2]\nparam formulation = paper\n"
      "agent a single_integrator at (-1.5, 0) speed 0.001\n"
      "region G circle center (1.5, 0) radius 0.1\nregion O circle center (0, 1) radius 0.3\n"
      "spec: F a.G & G !a.O\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[2] = {-1.5, 0}, u[2];
  const rt::StepStatus s = exec.step(x, u);
  EXPECT_EQ(s, rt::StepStatus::kReachRelaxed);
  EXPECT_LE(std::hypot(u[0], u[1]), 1e-3 + 1e-15);  // the speed is a norm
  EXPECT_GT(u[0], 0.0);                             // still towards the goal
}

TEST(Executor, DistanceFormulationMovesAtTheRobotsSpeed) {
  // The same robot at 0.2 m/s: γ_j comes from the speed, so nothing is
  // relaxed, and the default nominal input heads for the goal at full speed
  // (within the octagon inscribed in the speed disc).
  HandMade h = hand_made(
      "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (-1.5, 0) speed 0.2\n"
      "region G circle center (1.5, 0) radius 0.1\nregion O circle center (0, 1) radius 0.3\n"
      "spec: F a.G & G !a.O\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[2] = {-1.5, 0}, u[2];
  EXPECT_EQ(exec.step(x, u), rt::StepStatus::kTracking);
  const double facet = std::cos(std::acos(-1.0) / 8);  // the octagon's facet lies across the x axis
  EXPECT_NEAR(u[0], 0.2 * facet, 1e-9);
  EXPECT_NEAR(u[1], 0.0, 1e-9);
  // Diagonally the octagon allows 0.2·cos(π/8) at a facet's middle, never more than 0.2.
  double y[2] = {1.5 - 1.0, -1.0};
  exec.step(y, u);
  EXPECT_LE(std::hypot(u[0], u[1]), 0.2 + 1e-12);
  EXPECT_GE(std::hypot(u[0], u[1]), 0.2 * 0.9238 - 1e-9);
}

TEST(Executor, EachAgentHasItsOwnSpeed) {
  HandMade h = hand_made(
      "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (-1.5, 0) speed 0.1\n"
      "agent b single_integrator at (-1.5, 1) speed 0.3\nagent c single_integrator at (-1.5, -1)\n"
      "region G box x [1, 1.8] y [-1.8, 1.8]\n"
      "spec: F (a.G & b.G & c.G)\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[6] = {-1.5, 0, -1.5, 1, -1.5, -1}, u[6];
  exec.step(x, u);
  const double facet = std::cos(std::acos(-1.0) / 8);  // the octagon's facet lies across the x axis
  EXPECT_NEAR(std::hypot(u[0], u[1]), 0.1 * facet, 1e-9);
  EXPECT_NEAR(std::hypot(u[2], u[3]), 0.3 * facet, 1e-9);
  // No bound declared: the nominal speed is γ (1 m/s), unlimited by the others.
  EXPECT_NEAR(std::hypot(u[4], u[5]), 1.0, 1e-9);
}

// The workspace is a bound on each input, not a row: pushed into the right
// and bottom walls, the robot stops at κ(ℓ) of each, and what blocks it is
// reported as the workspace's sides (1: x max, 2: y min); the QP's rows are
// the others (the obstacle's invariance row and the speed octagon).
TEST(Executor, TheWorkspaceIsABoundOnEachInput) {
  HandMade h = hand_made(
      "workspace [-1, 1] x [-1, 1]\nagent a single_integrator at (0.99, -0.99) speed 5\n"
      "region O circle center (-0.5, 0.5) radius 0.1\n"
      "spec: G !a.O\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[2] = {0.99, -0.99}, u[2];
  const double u_nom[2] = {3, -3};  // into the corner
  exec.step(x, u, u_nom);
  const auto& prm = h.plan->parameters();
  const double l = 0.01 - h.plan->agent(0).clearance_radius;  // the gap to both walls
  const double kappa = std::min(prm.gamma * std::pow(l, prm.rho), l / prm.dt);
  EXPECT_NEAR(u[0], kappa, 1e-9);
  EXPECT_NEAR(u[1], -kappa, 1e-9);
  EXPECT_EQ(exec.row_count(), 1 + 8);  // !a.O and the octagon
  bool sides[4] = {false, false, false, false};
  for (int k = 0; k < exec.blocking_count(); ++k) {
    const rt::RowTag tag = exec.blocking(k);
    if (tag.kind != rt::RowKind::kWorkspace) continue;
    EXPECT_EQ(tag.index, 0);
    sides[tag.other] = true;
  }
  EXPECT_FALSE(sides[0]);
  EXPECT_TRUE(sides[1]);
  EXPECT_TRUE(sides[2]);
  EXPECT_FALSE(sides[3]);
}

TEST(Executor, ConflictingSafetyRecoversWithBodiesFirst) {
  // "out" (a.x ≤ −1) and the workspace (a.x ≥ −1) leave only a line; at
  // x = −1 + 1e-9 "out" asks to move left, the workspace forbids it. The
  // recovery keeps the body row (the workspace) and relaxes "out". (With a
  // goal region, "G & out" would be refuted at compile time now.)
  HandMade h = hand_made(
      "workspace [-1, 1] x [-1, 1]\nagent a single_integrator at (-1, -1) speed 0.5\n"
      "constraint out: -1 - a.x >= 0\n"  // a.x ≤ −1: only the boundary
      "spec: G out\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[2] = {-1.0 + 1e-9, -1.0}, u[2];
  const rt::StepStatus s = exec.step(x, u);
  EXPECT_EQ(s, rt::StepStatus::kSafetyRelaxed);
  EXPECT_GE(x[0] + 0.01 * u[0], -1.0 - 1e-12);  // the body stays in the workspace
}

TEST(Executor, ASamplingDipNoLongerFreezesTheTeam) {
  // A coarse sample left the robot 1 cm past "band" (x ≤ 0.8). Recovering at
  // γ|ℓ|^ρ = 10 m/s is beyond its 0.2 m/s: the rows conflict. The old
  // executor returned u = 0 (kSafetyInfeasible) and, the state never
  // changing, stayed frozen for the rest of the run. Now the least-violation
  // input drives it back at its speed and tracking resumes.
  HandMade h = hand_made(
      "workspace [-1, 1] x [-1, 1]\nparam gamma = 100\n"
      "agent a single_integrator at (0, 0) speed 0.2\n"
      "region G circle center (0.5, 0.5) radius 0.1\n"
      "constraint band: 0.8 - a.x >= 0\n"
      "spec: F a.G & G band\n");
  ASSERT_TRUE(h.exec);
  auto& exec = *h.exec;
  double x[2] = {0.81, 0.0}, u[2];
  int relaxed = 0, frozen = 0, step = 0;
  rt::StepStatus s = exec.step(x, u);
  EXPECT_EQ(s, rt::StepStatus::kSafetyRelaxed);
  EXPECT_LT(u[0], -0.15);  // back, at about its speed
  for (; step < 100 && (s == rt::StepStatus::kSafetyRelaxed || step == 0); ++step) {
    relaxed += s == rt::StepStatus::kSafetyRelaxed;
    frozen += s == rt::StepStatus::kSafetyInfeasible;
    x[0] += 0.01 * u[0];
    x[1] += 0.01 * u[1];
    s = exec.step(x, u);
  }
  EXPECT_EQ(frozen, 0);
  EXPECT_LE(relaxed, 10) << "0.01 m at 0.2 m/s is 5 steps";
  EXPECT_NE(s, rt::StepStatus::kSafetyRelaxed);
  EXPECT_GE(0.8 - x[0], 0.0);  // band holds again
}

}  // namespace
}  // namespace ltl2cbf::sim
