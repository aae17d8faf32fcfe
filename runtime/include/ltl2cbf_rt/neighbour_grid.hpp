// The team's points by spatial hashing, for neighbour queries in a control
// step (Teschner et al., "Optimized spatial hashing for collision detection
// of deformable objects", VMV 2003): each point goes to the bucket of its
// square cell, and a query visits the buckets of the 3 × 3 cells around a
// point, so that points more than a cell apart cost nothing. Buckets are
// lists linked through per-point arrays: fixed storage, sized once, no heap
// after setup (none at all with a fixed capacity). C++17, Eigen only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace ltl2cbf::rt {

/// `MaxPoints`: a fixed capacity, or Eigen::Dynamic (sized by setup).
template <int MaxPoints, class Scalar>
class NeighbourGrid {
  static constexpr int kMaxBuckets = MaxPoints == Eigen::Dynamic ? Eigen::Dynamic : 4 * MaxPoints;
  using Index = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, MaxPoints, 1>;
  using Buckets = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxBuckets, 1>;
  using Cells = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 2, Eigen::RowMajor, MaxPoints, 2>;

 public:
  /// Room for `points` points (≤ MaxPoints). The only call that allocates.
  void setup(int points) {
    int buckets = 1;
    while (buckets < 2 * points) buckets *= 2;  // a power of two, at most 4·points
    head_.resize(buckets);
    next_.resize(points);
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
    head_.setConstant(-1);
    for (int k = 0; k < points; ++k) {
      int& h = head_(bucket(cell_(k, 0), cell_(k, 1)));
      next_(k) = h;
      h = k;
    }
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
        for (int j = head_(b); j >= 0; j = next_(j))
          if (j != i) f(j);
      }
  }

 private:
  int bucket(std::int32_t cx, std::int32_t cy) const {
    // Teschner et al.'s primes, in unsigned arithmetic (wraps, no overflow).
    const std::uint32_t h = static_cast<std::uint32_t>(cx) * 73856093u ^ static_cast<std::uint32_t>(cy) * 19349663u;
    return static_cast<int>(h & static_cast<std::uint32_t>(head_.size() - 1));
  }

  Buckets head_;  // per bucket: its first point, or −1
  Index next_;    // per point: the next point of its bucket, or −1
  Cells cell_;    // per point: its cell
  int points_ = 0;
};

}  // namespace ltl2cbf::rt
