// The team's points by spatial hashing, for neighbour queries in a control
// step (Teschner et al., "Optimized spatial hashing for collision detection
// of deformable objects", VMV 2003): each point goes to the bucket of its
// square cell, and a query visits the buckets of the 3 × 3 cells around a
// point, so that points more than a cell apart cost nothing. The points are
// sorted by bucket (a counting sort), each bucket a range of one array:
// fixed storage, sized once, no heap after setup (none at all with a fixed
// capacity). C++17, Eigen only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace ltl2cbf::rt {

/// `MaxPoints`: a fixed capacity, or Eigen::Dynamic (sized by setup).
template <int MaxPoints, class Scalar>
class NeighbourGrid {
  static constexpr int kMaxStarts = MaxPoints == Eigen::Dynamic ? Eigen::Dynamic : 4 * MaxPoints + 1;
  using Index = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, MaxPoints, 1>;
  using Starts = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStarts, 1>;
  using Cells = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 2, Eigen::RowMajor, MaxPoints, 2>;
  using Keys = Eigen::Matrix<std::uint64_t, Eigen::Dynamic, 1, Eigen::ColMajor, MaxPoints, 1>;

 public:
  /// Room for `points` points (≤ MaxPoints). The only call that allocates.
  void setup(int points) {
    int buckets = 1;
    while (buckets < 2 * points) buckets *= 2;  // a power of two, at most 4·points
    start_.resize(buckets + 1);
    order_.resize(points);
    key_.resize(points);
    cell_.resize(points, 2);
    points_ = 0;
  }

  /// Buckets points (x, y) = (xy[2k], xy[2k + 1]), k < points, by cells of
  /// side `cell`. False (nothing bucketed) when the cells cannot be numbered:
  /// `cell` not positive and finite, or a point beyond 2³⁰ cells from the
  /// origin; the caller then scans every pair.
  bool build(const Scalar* xy, int points, Scalar cell) {
    points_ = 0;
    if (!(cell > 0) || !std::isfinite(cell)) return false;
    constexpr Scalar kMaxCell = Scalar(1 << 30);
    for (int k = 0; k < points; ++k)
      for (int axis = 0; axis < 2; ++axis) {
        const Scalar c = std::floor(xy[2 * k + axis] / cell);
        if (!(c > -kMaxCell && c < kMaxCell)) return false;
        cell_(k, axis) = static_cast<std::int32_t>(c);
      }
    // A counting sort by bucket: bucket b's points are order_[start_(b)] ..
    // order_[start_(b + 1) − 1], in increasing order.
    const int buckets = static_cast<int>(start_.size()) - 1;
    start_.setZero();
    for (int k = 0; k < points; ++k) ++start_(bucket(cell_(k, 0), cell_(k, 1)) + 1);
    for (int b = 0; b < buckets; ++b) start_(b + 1) += start_(b);
    for (int k = 0; k < points; ++k) order_(start_(bucket(cell_(k, 0), cell_(k, 1)))++) = k;
    for (int b = buckets; b > 0; --b) start_(b) = start_(b - 1);  // (each start had moved to its end)
    start_(0) = 0;
    for (int p = 0; p < points; ++p) key_(p) = key(cell_(order_(p), 0), cell_(order_(p), 1));
    points_ = points;
    return true;
  }

  /// Calls f(j) for every point j ≠ i within one cell of point i's (so for
  /// every j at most `cell` from it on each axis), and for some farther ones
  /// (other cells of the same buckets), each once. Precondition: build
  /// returned true, i < points.
  template <class F>
  void for_each_near(int i, F&& f) const {
    int seen[9];
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int b = bucket(cell_(i, 0) + dx, cell_(i, 1) + dy);
        bool repeated = false;
        for (int k = 0; k < count; ++k) repeated = repeated || seen[k] == b;
        if (repeated) continue;  // two of the nine cells share a bucket
        seen[count++] = b;
        for (int p = start_(b); p < start_(b + 1); ++p)
          if (order_(p) != i) f(order_(p));
      }
  }

  /// Calls f(i, j) for every pair of points i ≠ j in the same or
  /// neighbouring cells (so for every pair at most `cell` apart on each
  /// axis), each pair once, in no particular order of i and j: each point
  /// against the later points of its own cell and the points of four of its
  /// neighbours (right, and the three above). Precondition: build returned true.
  template <class F>
  void for_each_pair(F&& f) const {
    static constexpr int kForward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    const int buckets = static_cast<int>(start_.size()) - 1;
    for (int b = 0; b < buckets; ++b)
      for (int p = start_(b); p < start_(b + 1); ++p) {
        const int i = order_(p);
        const std::int32_t cx = cell_(i, 0), cy = cell_(i, 1);
        for (int q = p + 1; q < start_(b + 1); ++q)
          if (key_(q) == key_(p)) f(i, order_(q));
        for (const auto& o : kForward) {
          const std::int32_t nx = cx + o[0], ny = cy + o[1];
          const int c = bucket(nx, ny);
          const std::uint64_t k = key(nx, ny);
          for (int q = start_(c); q < start_(c + 1); ++q)
            if (key_(q) == k) f(i, order_(q));  // (not another cell of the same bucket)
        }
      }
  }

 private:
  int bucket(std::int32_t cx, std::int32_t cy) const {
    // Teschner et al.'s primes, in unsigned arithmetic (wraps, no overflow).
    const std::uint32_t h = static_cast<std::uint32_t>(cx) * 73856093u ^ static_cast<std::uint32_t>(cy) * 19349663u;
    return static_cast<int>(h & static_cast<std::uint32_t>(start_.size() - 2));
  }

  static std::uint64_t key(std::int32_t cx, std::int32_t cy) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32 | static_cast<std::uint32_t>(cy);
  }

  Starts start_;  // per bucket: where its points start in order_ (and one past the last bucket)
  Index order_;   // the points by bucket
  Keys key_;      // per place in order_: its point's cell, as one number
  Cells cell_;    // per point: its cell
  int points_ = 0;
};

}  // namespace ltl2cbf::rt
