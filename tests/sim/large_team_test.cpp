// Large teams: the executor's rows per agent (each literal's gradient kept to
// its agent) and its neighbour grid change no input, bit for bit; and a
// thousand robots keep every guarantee on a short closed-loop run.
#include <gtest/gtest.h>

#include <climits>
#include <cstring>

#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "mission_fixtures.hpp"
#include "team_missions.hpp"

namespace ltl2cbf::sim {
namespace {

// HostPlan without region_gradient: the executor writes each literal's
// gradient over the whole state, as for plans that do not offer it.
class WholeGradients {
 public:
  static constexpr std::size_t kMaxStateDim = 0, kMaxGoals = 0, kMaxSafe = 0;
  static constexpr bool kPoseMargins = true;
  using Problem = HostPlan::Problem;
  explicit WholeGradients(const HostPlan& plan) : plan_(plan) {}
  std::size_t state_dim() const { return plan_.state_dim(); }
  std::size_t num_agents() const { return plan_.num_agents(); }
  std::size_t num_problems() const { return plan_.num_problems(); }
  std::size_t first_cycle_problem() const { return plan_.first_cycle_problem(); }
  const rt::Parameters& parameters() const { return plan_.parameters(); }
  const rt::Workspace& workspace() const { return plan_.workspace(); }
  bool is_region(std::size_t i) const { return plan_.is_region(i); }
  std::size_t agent_of(std::size_t i) const { return plan_.agent_of(i); }
  const rt::Agent& agent(std::size_t i) const { return plan_.agent(i); }
  const Problem& problem(std::size_t j) const { return plan_.problem(j); }
  double value(std::size_t i, const double* x) const { return plan_.value(i, x); }
  void gradient(std::size_t i, const double* x, double* g) const { plan_.gradient(i, x, g); }
  double visit_level(std::size_t i) const { return plan_.visit_level(i); }
  double avoid_level(std::size_t i) const { return plan_.avoid_level(i); }
  double sampled_margin(std::size_t i, bool inside, const double* x, double reach) const {
    return plan_.sampled_margin(i, inside, x, reach);
  }

 private:
  const HostPlan& plan_;
};
static_assert(!rt::has_region_gradient<WholeGradients, double>() && rt::has_region_gradient<HostPlan, double>());

// The executor as large teams run it (region gradients, the grid) against
// whole gradients and every pair scanned, on the same closed-loop states.
// collision_rows: how many collision rows the steps had.
void expect_same_inputs(const testing::CompiledSpec& c, int steps, int& collision_rows) {
  const auto& m = *c.m.mission;
  const HostPlan plan(m, *c.plan, m.params.dt);
  const WholeGradients whole(plan);
  HostExecutor fast(plan);
  rt::ExecutorOptions every_pair;
  every_pair.neighbour_grid_from = INT_MAX;
  rt::Executor<WholeGradients, rt::host::HostRows> plain(whole, every_pair);
  Plant plant(m);
  std::vector<double> u1(plan.state_dim()), u2(plan.state_dim());
  collision_rows = 0;
  for (int k = 0; k < steps; ++k) {
    const auto s1 = fast.step_unicycle(plant.poses().data(), u1.data());
    const auto s2 = plain.step_unicycle(plant.poses().data(), u2.data());
    ASSERT_EQ(s1, s2) << "step " << k;
    ASSERT_EQ(fast.row_count(), plain.row_count()) << "step " << k;
    ASSERT_EQ(fast.collision_rows_dropped(), plain.collision_rows_dropped()) << "step " << k;
    ASSERT_EQ(std::memcmp(u1.data(), u2.data(), u1.size() * sizeof(double)), 0) << "step " << k;
    for (int r = 0; r < fast.row_count(); ++r) collision_rows += fast.row_tag(r).kind == rt::RowKind::kCollision;
    plant.advance(u1.data(), m.params.dt);
  }
}

TEST(LargeTeams, RowsPerAgentAndTheGridChangeNoInputOnACoverageBlock) {
  int collision_rows = 0;
  expect_same_inputs(testing::compile_mission_text("coverage144.ltl", testing::coverage_block(144)), 120,
                     collision_rows);
  EXPECT_GT(collision_rows, 0);
}

TEST(LargeTeams, RowsPerAgentAndTheGridChangeNoInputInACrowd) {
  int collision_rows = 0;
  expect_same_inputs(testing::compile_spec("swarm100.ltl"), 200, collision_rows);
  EXPECT_GT(collision_rows, 0);
}

// The recovery path at scale: a block of 100 GRITSbots squeezed to 40 % of
// its spacing (every body overlaps its neighbours, no input satisfies every
// row) is relaxed by the sparse solver as by the dense rows and IdentityQp,
// step after step where it stands. The sparse solver hands such a step to the
// dual method early (SparseQp.NamingDependentRowsOneAtATimeIsBounded),
// started from its guess (IdentityQp.ASuggestedStartGivesTheSameOptimum).
TEST(LargeTeams, ASqueezedBlockIsRelaxedAsTheDenseRowsRelaxIt) {
  const auto c = testing::compile_mission_text("coverage100.ltl", testing::coverage_block(100));
  ASSERT_TRUE(c.plan.has_value());
  const auto& m = *c.m.mission;
  const HostPlan plan(m, *c.plan, m.params.dt);
  HostExecutor sparse(plan);
  rt::Executor<HostPlan, rt::DenseRows> dense(plan);
  std::vector<double> poses, u1(plan.state_dim()), u2(plan.state_dim());
  for (const auto& a : m.agents) poses.insert(poses.end(), {0.4 * a.start.x, 0.4 * a.start.y, a.heading});
  for (int k = 0; k < 3; ++k) {
    const auto s1 = sparse.step_unicycle(poses.data(), u1.data());
    const auto s2 = dense.step_unicycle(poses.data(), u2.data());
    ASSERT_EQ(s1, rt::StepStatus::kSafetyRelaxed) << "step " << k;
    ASSERT_EQ(s2, s1) << "step " << k;
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < u1.size(); ++i) {
      worst = std::max(worst, std::abs(u1[i] - u2[i]));
      largest = std::max(largest, std::abs(u2[i]));
    }
    EXPECT_GT(largest, 0.0) << "step " << k;
    // Bodies' slack weighs 1e-7 against the inputs: the relaxed optimum is
    // that sensitive to rounding, and two orders of the same rows (the dense
    // and the sparse path) differ by about 1e-4 of the largest input.
    EXPECT_LE(worst, 1e-3 * (1 + largest)) << "step " << k;
  }
}

// The done-when's short run: 1 000 GRITSbots from a packed block, simulated
// with its checks between samples (bodies against each other and the
// workspace, wheel commands, the trace against the automata).
TEST(LargeTeams, AThousandRobotsKeepEveryGuaranteeOnAShortRun) {
  const auto c = testing::compile_mission_text("coverage1000.ltl", testing::coverage_block(1000));
  ASSERT_TRUE(c.plan.has_value());
  SimulationOptions options;
  options.cycles = 1000;
  options.max_time = 1.0;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  EXPECT_GE(r.steps, 30u);
  EXPECT_EQ(r.safety_violations, 0u);
  EXPECT_EQ(r.collision_steps, 0);
  EXPECT_EQ(r.body_overlap_steps, 0);
  EXPECT_EQ(r.actuator_exceedances, 0);
  EXPECT_EQ(r.frozen_steps, 0);
  EXPECT_EQ(r.infeasible_steps, 0);
  EXPECT_TRUE(r.trace_in_automaton);
  EXPECT_GT(r.min_body_gap, 0.0);
  // The robots moved: some went from the block toward their cells.
  double moved = 0;
  const auto &first = r.samples.front().pose, &last = r.samples.back().pose;
  for (std::size_t a = 0; a < 1000; ++a)
    moved = std::max(moved, std::hypot(last[3 * a] - first[3 * a], last[3 * a + 1] - first[3 * a + 1]));
  EXPECT_GT(moved, 0.05);
}

}  // namespace
}  // namespace ltl2cbf::sim
