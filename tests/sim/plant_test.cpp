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
  plant.advance(u, 0.1);
  EXPECT_NEAR(plant.points()[0], -1.2, 1e-15);
  EXPECT_NEAR(plant.points()[3], -0.8, 1e-15);
  EXPECT_EQ(plant.pose_sample().size(), 4u);
  EXPECT_TRUE(plant.within_limits(u));  // no wheels
}

TEST(Plant, UnicyclesMoveOnArcs) {
  auto m = testing::load_spec("paper_unicycles.ltl");
  ASSERT_TRUE(m.mission);
  Plant plant(*m.mission);
  const auto& a = m.mission->agents[0];
  const std::vector<double> p0 = plant.points();
  EXPECT_NEAR(p0[0], a.start.x + a.projection_distance * std::cos(a.heading), 1e-15);
  // v = 0.1, ω = 1 for π/2 s: a quarter circle of radius 0.1.
  std::vector<double> dxu(p0.size(), 0.0);
  dxu[0] = 0.1;
  dxu[1] = 1.0;
  const auto before = plant.poses();
  const double quarter = std::acos(-1.0) / 2;
  for (int k = 0; k < 10; ++k) plant.advance(dxu.data(), quarter / 10);
  const auto after = plant.poses();
  const double th = before[2];
  EXPECT_NEAR(after[0], before[0] + 0.1 * (std::sin(th + quarter) - std::sin(th)), 1e-12);
  EXPECT_NEAR(after[1], before[1] - 0.1 * (std::cos(th + quarter) - std::cos(th)), 1e-12);
  EXPECT_NEAR(after[2], th + quarter, 1e-12);
  EXPECT_EQ(plant.pose_sample().size(), 3 * m.mission->agents.size());
  // The body is ahead of the pose by its offset.
  const auto c = plant.body_centre(0);
  EXPECT_NEAR(std::hypot(c.x - after[0], c.y - after[1]), a.body_offset, 1e-12);
}

TEST(Plant, CountsWheelCommandsBeyondTheRobotariumLimits) {
  auto m = testing::load_spec("paper_unicycles.ltl");
  ASSERT_TRUE(m.mission);
  Plant plant(*m.mission);
  // |v| + |ω|·L/2 ≤ 0.2 keeps both wheels at most 12.5 rad/s (L = 0.11).
  const double ok[] = {0.1, 0.1 / 0.055, 0.0, 0.0};
  const double fast[] = {0.2, 0.1, 0.0, 0.0};
  const double spin[] = {0.0, 4.0, 0.0, 0.0};
  EXPECT_TRUE(plant.within_limits(ok));
  EXPECT_FALSE(plant.within_limits(fast));
  EXPECT_FALSE(plant.within_limits(spin));
}

}  // namespace
}  // namespace ltl2cbf::sim
