// The pairs of points closer than a distance, by a uniform grid: each point
// against those of its own and the neighbouring cells, so that checking a
// team's bodies against each other costs what its neighbourhoods hold rather
// than the team's size squared.
#pragma once

#include <cstdint>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::sim {

/// The grid's buffers, kept across calls (no allocation once grown).
class ClosePairs {
 public:
  /// Calls f(a, b) for every pair a < b of `points` at most `reach` apart,
  /// and for some pairs farther apart (those in neighbouring cells), each
  /// pair once. Precondition: reach > 0. With fewer than two points nothing
  /// is called.
  template <class F>
  void for_each(const std::vector<mission::Vec2>& points, double reach, F&& f) {
    if (points.size() < 2) return;
    bin(points, reach);
    // Each cell against itself and four of its neighbours (right, and the
    // three above): every neighbouring pair of cells once.
    static constexpr int kOffsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (std::int64_t cy = 0; cy < rows_; ++cy)
      for (std::int64_t cx = 0; cx < columns_; ++cx) {
        const std::uint32_t* begin = cell_begin(cx, cy);
        const std::uint32_t* end = cell_end(cx, cy);
        for (const std::uint32_t* i = begin; i < end; ++i)
          for (const std::uint32_t* j = i + 1; j < end; ++j) pair(*i, *j, f);
        for (const auto& o : kOffsets) {
          const std::int64_t nx = cx + o[0], ny = cy + o[1];
          if (nx < 0 || nx >= columns_ || ny >= rows_) continue;
          for (const std::uint32_t* i = begin; i < end; ++i)
            for (const std::uint32_t* j = cell_begin(nx, ny); j < cell_end(nx, ny); ++j) pair(*i, *j, f);
        }
      }
  }

 private:
  template <class F>
  static void pair(std::uint32_t i, std::uint32_t j, F& f) {
    if (i < j)
      f(i, j);
    else
      f(j, i);
  }
  /// Sorts the points into cells at least `reach` wide (wider when the
  /// points' extent would need more cells than points).
  void bin(const std::vector<mission::Vec2>& points, double reach);
  const std::uint32_t* cell_begin(std::int64_t x, std::int64_t y) const {
    return order_.data() + start_[static_cast<std::size_t>(y * columns_ + x)];
  }
  const std::uint32_t* cell_end(std::int64_t x, std::int64_t y) const {
    return order_.data() + start_[static_cast<std::size_t>(y * columns_ + x) + 1];
  }

  std::int64_t columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;  ///< cell k's points: order_[start_[k]] ... order_[start_[k + 1]]
  std::vector<std::uint32_t> order_, cell_of_, scratch_;
};

}  // namespace ltl2cbf::sim
