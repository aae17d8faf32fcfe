#include "ltl2cbf_rt/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ltl2cbf::rt {
namespace {

// Round `round`'s points: clusters (many points per bucket), a line, spread
// points (buckets shared by far cells), negative coordinates.
std::vector<double> points_of_round(int round, std::mt19937& rng) {
  std::uniform_real_distribution<double> spread(-5, 5), jitter(-0.05, 0.05);
  std::vector<double> xy;
  for (int k = 0; k < 2 + round * 7; ++k) {
    if (round % 3 == 0) xy.insert(xy.end(), {spread(rng), spread(rng)});
    if (round % 3 == 1) xy.insert(xy.end(), {0.01 * k - 1, 0.0});
    if (round % 3 == 2) xy.insert(xy.end(), {(k % 4) + jitter(rng), jitter(rng) - 2});
  }
  return xy;
}

bool within_a_cell(const std::vector<double>& xy, int i, int j, double cell) {
  return std::abs(xy[2 * i] - xy[2 * j]) <= cell && std::abs(xy[2 * i + 1] - xy[2 * j + 1]) <= cell;
}

// check(grid, xy, n, cell, round) for 30 rounds of points, each bucketed.
template <class F>
void for_each_round(unsigned seed, F&& check) {
  std::mt19937 rng(seed);
  NeighbourGrid<Eigen::Dynamic, double> grid;
  for (int round = 0; round < 30; ++round) {
    const std::vector<double> xy = points_of_round(round, rng);
    const int n = static_cast<int>(xy.size() / 2);
    const double cell = 0.05 + 0.2 * (round % 5);
    grid.setup(n);
    ASSERT_TRUE(grid.build(xy.data(), n, cell));
    check(grid, xy, n, cell, round);
  }
}

// Every point within a cell on both axes is visited, each once, never the
// point itself.
TEST(NeighbourGrid, VisitsEveryPointWithinACellOnce) {
  for_each_round(7, [](const auto& grid, const std::vector<double>& xy, int n, double cell, int round) {
    for (int i = 0; i < n; ++i) {
      std::vector<int> seen(static_cast<std::size_t>(n), 0);
      grid.for_each_near(i, [&](int j) { ++seen[static_cast<std::size_t>(j)]; });
      EXPECT_EQ(seen[static_cast<std::size_t>(i)], 0);
      for (int j = 0; j < n; ++j) {
        ASSERT_LE(seen[static_cast<std::size_t>(j)], 1) << "round " << round << ": " << j << " twice";
        if (j != i && within_a_cell(xy, i, j, cell)) {
          ASSERT_EQ(seen[static_cast<std::size_t>(j)], 1) << "round " << round << ": " << i << " missed " << j;
        }
      }
    }
  });
}

// Every pair within a cell on both axes, once (either way round), never a
// point with itself; the monitor's close pairs are these (sim::ClosePairs).
TEST(NeighbourGrid, VisitsEveryPairWithinACellOnce) {
  for_each_round(8, [](const auto& grid, const std::vector<double>& xy, int n, double cell, int round) {
    std::vector<int> seen(static_cast<std::size_t>(n * n), 0);
    grid.for_each_pair([&](int i, int j) {
      ASSERT_NE(i, j);
      ++seen[static_cast<std::size_t>(std::min(i, j) * n + std::max(i, j))];
    });
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const int count = seen[static_cast<std::size_t>(i * n + j)];
        ASSERT_LE(count, 1) << "round " << round << ": " << i << ", " << j << " twice";
        if (within_a_cell(xy, i, j, cell))
          ASSERT_EQ(count, 1) << "round " << round << ": " << i << ", " << j << " missed";
      }
  });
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
