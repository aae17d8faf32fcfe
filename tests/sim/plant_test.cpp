#include "ltl2cbf/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

TEST(Plant, SingleIntegratorsMoveExactly) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission);
  Plant plant(*m.mission);
  EXPECT_EQ(plant.points(), (std::vector<double>{-1.3, -0.5, -1.0, -0.6}));
  const double u[] = {1, 0, 0, -2};
  plant.step(u, 0.1);
  EXPECT_NEAR(plant.points()[0], -1.2, 1e-15);
  EXPECT_NEAR(plant.points()[3], -0.8, 1e-15);
  EXPECT_EQ(plant.pose_sample().size(), 4u);
}

TEST(Plant, UnicyclesFollowTheProjectionWithinTheirLimits) {
  auto m = testing::load_spec("paper_unicycles.ltl");
  ASSERT_TRUE(m.mission);
  Plant plant(*m.mission);
  const auto& a = m.mission->agents[0];
  const std::vector<double> p0 = plant.points();
  EXPECT_NEAR(p0[0], a.start.x + a.projection_distance * std::cos(a.heading), 1e-15);
  // A small input along the heading moves the point by u·dt (near-identity).
  std::vector<double> u(p0.size(), 0.0);
  u[0] = 0.05 * std::cos(a.heading);
  u[1] = 0.05 * std::sin(a.heading);
  plant.step(u.data(), 0.01);
  EXPECT_NEAR(plant.points()[0] - p0[0], 0.0005 * std::cos(a.heading), 1e-9);
  EXPECT_EQ(plant.pose_sample().size(), 3 * m.mission->agents.size());
  // A huge input is cut to the linear limit: at most 0.2 m/s · dt.
  Plant fast(*m.mission);
  std::vector<double> big(p0.size(), 0.0);
  big[0] = 100 * std::cos(a.heading);
  big[1] = 100 * std::sin(a.heading);
  const auto before = fast.pose_sample();
  fast.step(big.data(), 0.01);
  const auto after = fast.pose_sample();
  EXPECT_LE(std::hypot(after[0] - before[0], after[1] - before[1]), 0.2 * 0.01 + 1e-12);
}

}  // namespace
}  // namespace ltl2cbf::sim
