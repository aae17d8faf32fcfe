// The pairs of points closer than a distance, for the monitor's checks of
// bodies against each other: each point against those of the cells around
// it, by the runtime's neighbour grid (rt::NeighbourGrid, the executor's
// collision rows use the same), so that the checks cost what the
// neighbourhoods hold rather than the team's size squared.
#pragma once

#include <cstdint>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf_rt/neighbour_grid.hpp"

namespace ltl2cbf::sim {

/// The grid's buffers, kept across calls (no allocation once grown).
class ClosePairs {
 public:
  /// Calls f(a, b) for every pair a < b of `points` at most `reach` apart,
  /// and for some pairs farther apart (those in neighbouring cells), each pair
  /// once. Precondition: reach > 0. With fewer than two points nothing is
  /// called; points the grid cannot number (non-finite, or beyond 2³⁰ cells)
  /// make it every pair.
  template <class F>
  void for_each(const std::vector<mission::Vec2>& points, double reach, F&& f) {
    const int n = static_cast<int>(points.size());
    if (n < 2) return;
    if (!bin(points, reach)) {
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) f(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
      return;
    }
    grid_.for_each_pair([&](int a, int b) {
      if (a < b)
        f(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
      else
        f(static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(a));
    });
  }

 private:
  /// Buckets the points by cells `reach` wide (wider when those cannot be
  /// numbered); false when no width can.
  bool bin(const std::vector<mission::Vec2>& points, double reach);

  rt::NeighbourGrid<Eigen::Dynamic, double> grid_;
  std::vector<double> xy_;
  int capacity_ = 0;
};

}  // namespace ltl2cbf::sim
