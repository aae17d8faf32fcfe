// The executor's nominal controller: the input the QP stays closest to when
// the caller gives none (toward each unreached goal at the agent's speed,
// along routes, turned right near oncoming bodies).
// Member functions of rt::Executor (executor.hpp), which includes this file
// after the class: include executor.hpp, not this.
#pragma once

#include <cmath>
#include <cstddef>

#include "ltl2cbf_rt/executor.hpp"

namespace ltl2cbf::rt {

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::default_nominal(const Scalar* x) {
  f_.setZero();
  if (plan_.parameters().formulation != Formulation::kDistance) return;
  const auto& p = plan_.problem(problem_);
  for (std::size_t i = 0; i < p.goal_count; ++i) {
    const auto& l = p.goal[i];
    if (!plan_.is_region(l.proposition) || !has_row(l) || goal_gap(i) >= 0) continue;
    literal_gradient(l, x, true);
    const int a = static_cast<int>(plan_.agent_of(l.proposition));
    const Scalar norm = gradient_.template segment<2>(2 * a).norm();
    if (norm > 0) f_.template segment<2>(2 * a) += gradient_.template segment<2>(2 * a) / norm;
  }
  for (int a = 0; a < agents_; ++a) {
    const Scalar v = speed_(a) > 0 ? speed_(a) : num_.gamma;
    if (const Route* r = routing(a)) {
      // Toward the next waypoint, without overshooting it in one period.
      const double* w = r->points + 2 * waypoint_(a);
      const Scalar d = distance_to(x, a, w), speed = d / num_.dt < v ? d / num_.dt : v;
      f_(2 * a) = (Scalar(w[0]) - x[2 * a]) / d * speed;
      f_(2 * a + 1) = (Scalar(w[1]) - x[2 * a + 1]) / d * speed;
      continue;
    }
    const Scalar norm = f_.template segment<2>(2 * a).norm();
    if (norm > 0) f_.template segment<2>(2 * a) *= v / norm;
  }
  keep_right(x);
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::keep_right(const Scalar* x) {
  if (!plan_.parameters().collisions) return;
  for (int a = 0; a < agents_; ++a) {
    const Scalar fx = f_(2 * a), fy = f_(2 * a + 1), speed = std::sqrt(fx * fx + fy * fy);
    if (!(speed > 0)) continue;
    Scalar turn = 0;  // the largest over the bodies ahead (in any order)
    const auto consider = [&](int b) {
      const Scalar t = turn_for(x, a, b, fx, fy);
      turn = t > turn ? t : turn;
    };
    const auto everyone = [&] {
      for (int b = 0; b < agents_; ++b)
        if (b != a) consider(b);
    };
    if constexpr (kLargeTeams) {
      if (large_.grid_ready)  // built this step by add_collision_rows
        large_.grid.for_each_near(a, consider);
      else
        everyone();
    } else {
      everyone();
    }
    if (turn > 0) {
      const Scalar c = std::cos(turn), s = std::sin(turn);
      f_(2 * a) = c * fx + s * fy;  // clockwise
      f_(2 * a + 1) = -s * fx + c * fy;
    }
  }
}

template <class Plan, template <int, int> class Rows, class Scalar>
EIGEN_ALWAYS_INLINE Scalar Executor<Plan, Rows, Scalar>::turn_for(const Scalar* x, int a, int b, Scalar fx,
                                                                  Scalar fy) const {
  const Scalar dx = x[2 * b] - x[2 * a], dy = x[2 * b + 1] - x[2 * a + 1];
  if (dx * fx + dy * fy <= 0) return 0;  // behind
  const Scalar R = radius_(a) + radius_(b) + num_.collision_margin;
  const Scalar range = 2 * R + kKeepRightRange, gap = std::sqrt(dx * dx + dy * dy) - R;
  if (gap >= range) return 0;
  constexpr Scalar kMaxTurn = Scalar(0.78539816339744831);
  return kMaxTurn * (1 - (gap > 0 ? gap : Scalar(0)) / range);
}

}  // namespace ltl2cbf::rt
