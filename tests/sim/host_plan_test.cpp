#include "ltl2cbf/sim/host_plan.hpp"

#include <gtest/gtest.h>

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
TEST(Executor, SpeedLimitsRelaxTheReachRowNotSafety) {
  // One robot far from its goal with a tight speed bound: Theorem 1's row
  // asks for dh/dt ≥ γ = 1, but |∇h| = 600 and |u| ≤ 1e-4 give at most 0.06,
  // so the row is relaxed; the bound and the safety rows hold.
  auto c = testing::compile_mission_text("t.ltl",
                                      "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (-1.5, 0) speed 0.0001\n"
                                      "region G circle center (1.5, 0) radius 0.1\nregion O circle center (0, 1) radius 0.3\n"
                                      "spec: F a.G & G !a.O\n");
  ASSERT_TRUE(c.plan);
  const HostPlan plan(*c.m.mission, *c.plan, 0.01);
  rt::Executor<HostPlan> exec(plan);
  double x[2] = {-1.5, 0}, u[2];
  const rt::StepStatus s = exec.step(x, u);
  EXPECT_EQ(s, rt::StepStatus::kReachRelaxed);
  EXPECT_LE(std::abs(u[0]), 1e-4 + 1e-15);
  EXPECT_GT(u[0], 0.0);  // still towards the goal
}

TEST(Executor, ConflictingSafetyIsReportedAndStops) {
  // "out" (a.x ≤ −1) and the workspace (a.x ≥ −1) leave only a line; with
  // the sampling margin, their invariance rows conflict at the boundary.
  auto c = testing::compile_mission_text("t.ltl",
                                      "workspace [-1, 1] x [-1, 1]\nagent a single_integrator at (-1, -1)\n"
                                      "region G circle center (0.5, 0.5) radius 0.1\n"
                                      "constraint out: -1 - a.x >= 0\n"  // a.x ≤ −1: only the boundary
                                      "spec: F a.G & G out\n");
  ASSERT_TRUE(c.plan);
  const HostPlan plan(*c.m.mission, *c.plan, 0.01);
  rt::Executor<HostPlan> exec(plan);
  double x[2] = {-1.0 + 1e-9, -1.0}, u[2];
  const rt::StepStatus s = exec.step(x, u);
  EXPECT_EQ(s, rt::StepStatus::kSafetyInfeasible);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
}

}  // namespace
}  // namespace ltl2cbf::sim
