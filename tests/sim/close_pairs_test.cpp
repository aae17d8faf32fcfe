#include "ltl2cbf/sim/close_pairs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/run_monitor.hpp"
#include "team_missions.hpp"

namespace ltl2cbf::sim {
namespace {

// Every pair within reach, once, whatever the spread (clusters, a line, one
// far outlier that makes the grid's cells grow); the same buffers reused.
TEST(ClosePairs, EveryPairWithinReachOnce) {
  std::mt19937_64 rng(39);
  ClosePairs grid;
  for (int round = 0; round < 60; ++round) {
    const int n = 2 + static_cast<int>(rng() % 300);
    std::uniform_real_distribution<double> coordinate(-5, 5), offset(-0.2, 0.2);
    std::vector<mission::Vec2> points;
    for (int i = 0; i < n; ++i) {
      if (round % 3 == 0)
        points.push_back({coordinate(rng), coordinate(rng)});
      else if (round % 3 == 1)
        points.push_back({0.01 * i, 0.0});
      else
        points.push_back({offset(rng) + (i % 4), offset(rng)});
    }
    if (round % 5 == 0) points.push_back({1e4, -1e4});
    const double reach = 0.05 + 0.1 * (round % 7);
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    grid.for_each(points, reach, [&](std::uint32_t a, std::uint32_t b) {
      ASSERT_LT(a, b);
      ASSERT_TRUE(seen.insert({a, b}).second) << "pair " << a << ", " << b << " twice";
    });
    for (std::uint32_t a = 0; a < points.size(); ++a)
      for (std::uint32_t b = a + 1; b < points.size(); ++b)
        if (std::hypot(points[a].x - points[b].x, points[a].y - points[b].y) <= reach) {
          ASSERT_TRUE(seen.count({a, b})) << "round " << round << ": pair " << a << ", " << b << " missed";
        }
  }
  int calls = 0;
  grid.for_each({{0, 0}}, 1.0, [&](std::uint32_t, std::uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// The monitor's smallest gap between bodies is the smallest over all pairs,
// also when every robot is far from the others (the search widens).
TEST(ClosePairs, TheMonitorsSmallestGapIsExact) {
  const driver::Compilation c = driver::compile_mission_text("cover.ltl", testing::coverage_block(16));
  ASSERT_TRUE(c.ok());
  const auto& m = *c.mission;
  const HostPlan host(m, *c.plan, m.params.dt);
  Plant plant(m);
  std::mt19937_64 rng(7);
  for (double spread : {0.4, 2.0, 9.0}) {
    RunMonitor watch(m, host, c.automata);
    std::uniform_real_distribution<double> at(-spread / 2, spread / 2), heading(-3, 3);
    std::vector<double> poses;
    for (std::size_t a = 0; a < m.agents.size(); ++a) poses.insert(poses.end(), {at(rng), at(rng), heading(rng)});
    plant.set_poses(poses.data());
    watch.observe(0, plant, 0);
    double smallest = 1e300;
    for (std::size_t a = 0; a < m.agents.size(); ++a)
      for (std::size_t b = a + 1; b < m.agents.size(); ++b) {
        const auto ca = plant.body_centre(a), cb = plant.body_centre(b);
        smallest = std::min(smallest, std::hypot(ca.x - cb.x, ca.y - cb.y) - m.agents[a].radius - m.agents[b].radius);
      }
    EXPECT_DOUBLE_EQ(watch.min_body_gap(), smallest) << spread;
    EXPECT_EQ(watch.collision_steps(), smallest < 0 ? 1 : 0) << spread;
  }
}

}  // namespace
}  // namespace ltl2cbf::sim
