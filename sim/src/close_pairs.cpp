#include "ltl2cbf/sim/close_pairs.hpp"

#include <algorithm>
#include <cmath>

namespace ltl2cbf::sim {

void ClosePairs::bin(const std::vector<mission::Vec2>& points, double reach) {
  double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
  for (const mission::Vec2& p : points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  // At most about as many cells as points: a cell wider than `reach` only
  // adds pairs to look at, never loses one.
  double cell = reach;
  const double limit = 4.0 * static_cast<double>(points.size()) + 16;
  while ((std::floor((xmax - xmin) / cell) + 1) * (std::floor((ymax - ymin) / cell) + 1) > limit) cell *= 2;
  columns_ = static_cast<std::int64_t>(std::floor((xmax - xmin) / cell)) + 1;
  rows_ = static_cast<std::int64_t>(std::floor((ymax - ymin) / cell)) + 1;
  const std::size_t cells = static_cast<std::size_t>(columns_ * rows_);
  start_.assign(cells + 1, 0);
  cell_of_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto cx = std::min<std::int64_t>(columns_ - 1, static_cast<std::int64_t>((points[i].x - xmin) / cell));
    const auto cy = std::min<std::int64_t>(rows_ - 1, static_cast<std::int64_t>((points[i].y - ymin) / cell));
    cell_of_[i] = static_cast<std::uint32_t>(cy * columns_ + cx);
    ++start_[cell_of_[i] + 1];
  }
  for (std::size_t k = 0; k < cells; ++k) start_[k + 1] += start_[k];
  order_.resize(points.size());
  std::vector<std::uint32_t>& fill = scratch_;
  fill.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace ltl2cbf::sim
