#include "ltl2cbf_rt/host/host_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
using rt::host::HostRows;
using rt::host::kSparseFromAgents;
namespace {

// The sparse rows and SparseQp give the dense executor's inputs, step for
// step on the same states, on the 100-robot crowd (200 inputs, ~1400 rows).
TEST(HostRows, SparseAndDenseExecutorsAgreeOnAHundredRobots) {
  auto c = testing::compile_spec("swarm100.ltl");
  const auto& m = *c.m.mission;
  ASSERT_EQ(m.agents.size(), 100u);
  HostPlan plan(m, *c.plan, m.params.dt);
  HostExecutor sparse(plan);
  rt::Executor<HostPlan> dense(plan);
  Plant plant(m);
  std::vector<double> u1(plan.state_dim()), u2(plan.state_dim());
  double worst = 0;
  int switched = 0;
  for (int k = 0; k < 400; ++k) {
    const auto s1 = sparse.step_unicycle(plant.poses().data(), u1.data());
    const auto s2 = dense.step_unicycle(plant.poses().data(), u2.data());
    ASSERT_EQ(s1, s2) << "step " << k;
    ASSERT_EQ(sparse.problem(), dense.problem()) << "step " << k;
    switched += s1 == rt::StepStatus::kSwitched;
    for (std::size_t i = 0; i < u1.size(); ++i) worst = std::max(worst, std::abs(u1[i] - u2[i]));
    ASSERT_LE(worst, 1e-9) << "step " << k;
    ASSERT_EQ(sparse.row_count(), dense.row_count()) << "step " << k;
    plant.advance(u1.data(), m.params.dt);
  }
  RecordProperty("worst_difference", std::to_string(worst));
}

TEST(HostRows, SmallTeamsKeepTheDenseRows) {
  HostRows<Eigen::Dynamic, Eigen::Dynamic> small, large;
  small.setup(2 * 39 + 3, 100, 0);
  large.setup(2 * 40 + 3, 100, 0);
  EXPECT_FALSE(small.sparse());
  EXPECT_TRUE(large.sparse());
  // The same row through both: entries merged, normalised alike.
  for (auto* rows : {&small, &large}) {
    rows->clear_rows(1);
    rows->add(0, 3, 1.0);
    rows->add(0, 3, 2.0);
    rows->set(0, 5, 4.0);
    EXPECT_DOUBLE_EQ(rows->norm(0, 80), 5.0);
    rows->divide(0, 80, 5.0);
    EXPECT_DOUBLE_EQ(rows->norm(0, 80), 1.0);
    // The executor finds non-finite rows through their norms.
    rows->set(0, 7, std::numeric_limits<double>::quiet_NaN());
    EXPECT_FALSE(std::isfinite(rows->norm(0, 80)));
    rows->set(0, 7, std::numeric_limits<double>::infinity());
    EXPECT_FALSE(std::isfinite(rows->norm(0, 80)));
  }
}

}  // namespace
}  // namespace ltl2cbf::sim
