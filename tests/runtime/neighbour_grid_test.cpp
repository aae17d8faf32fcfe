#include "ltl2cbf_rt/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ltl2cbf::rt {
namespace {

// Every point within a cell on both axes is visited, each once, never the
// point itself: clusters (many points per bucket), a line, spread points
// (buckets shared by far cells), negative coordinates.
TEST(NeighbourGrid, VisitsEveryPointWithinACellOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> spread(-5, 5), jitter(-0.05, 0.05);
  NeighbourGrid<Eigen::Dynamic, double> grid;
  for (int round = 0; round < 30; ++round) {
    const int n = 2 + round * 7;
    std::vector<double> xy;
    for (int k = 0; k < n; ++k) {
      if (round % 3 == 0) xy.insert(xy.end(), {spread(rng), spread(rng)});
      if (round % 3 == 1) xy.insert(xy.end(), {0.01 * k - 1, 0.0});
      if (round % 3 == 2) xy.insert(xy.end(), {(k % 4) + jitter(rng), jitter(rng) - 2});
    }
    const double cell = 0.05 + 0.2 * (round % 5);
    grid.setup(n);
    ASSERT_TRUE(grid.build(xy.data(), n, cell));
    for (int i = 0; i < n; ++i) {
      std::vector<int> seen(static_cast<std::size_t>(n), 0);
      grid.for_each_near(i, [&](int j) { ++seen[static_cast<std::size_t>(j)]; });
      EXPECT_EQ(seen[static_cast<std::size_t>(i)], 0);
      for (int j = 0; j < n; ++j) {
        ASSERT_LE(seen[static_cast<std::size_t>(j)], 1) << "round " << round << ": " << j << " twice";
        if (j != i && std::abs(xy[2 * i] - xy[2 * j]) <= cell && std::abs(xy[2 * i + 1] - xy[2 * j + 1]) <= cell) {
          ASSERT_EQ(seen[static_cast<std::size_t>(j)], 1) << "round " << round << ": " << i << " missed " << j;
        }
      }
    }
  }
}

TEST(NeighbourGrid, RefusesCellsItCannotNumber) {
  NeighbourGrid<4, float> grid;  // fixed capacity, as firmware would size it
  grid.setup(2);
  const float near[4] = {0, 0, 0.1f, 0}, far[4] = {0, 0, 1e30f, 0};
  EXPECT_FALSE(grid.build(near, 2, 0.0f));
  EXPECT_FALSE(grid.build(near, 2, -1.0f));
  EXPECT_FALSE(grid.build(near, 2, std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(grid.build(far, 2, 0.5f));
  ASSERT_TRUE(grid.build(near, 2, 0.5f));
  int calls = 0;
  grid.for_each_near(0, [&](int j) { calls += j == 1; });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace ltl2cbf::rt
