#include "ltl2cbf/sim/close_pairs.hpp"

#include <cmath>

namespace ltl2cbf::sim {

bool ClosePairs::bin(const std::vector<mission::Vec2>& points, double reach) {
  const int n = static_cast<int>(points.size());
  if (n > capacity_) {
    grid_.setup(n);
    capacity_ = n;
  }
  xy_.resize(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    xy_[2 * i] = points[i].x;
    xy_[2 * i + 1] = points[i].y;
  }
  // A wider cell only adds pairs to look at, never loses one.
  for (double cell = reach; std::isfinite(cell); cell *= 2)
    if (grid_.build(xy_.data(), n, cell)) return true;
  return false;
}

}  // namespace ltl2cbf::sim
