// The executor's QP rows, one builder per kind (reach, invariance, workspace,
// collision, speed), and the row bookkeeping they share: begin_row and
// finish_row normalise each row by its gradient's norm and tag it for stall
// reports.
// Member functions of rt::Executor (executor.hpp), which includes this file
// after the class: include executor.hpp, not this.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "ltl2cbf_rt/executor.hpp"

namespace ltl2cbf::rt {

template <class Plan, template <int, int> class Rows, class Scalar>
inline int Executor<Plan, Rows, Scalar>::begin_row(RowKind kind, int index, int other, int level) {
  if (rows_ >= capacity_) return -1;
  const int r = rows_;
  if (r >= dirty_rows_) dirty_rows_ = r + 1;  // (cleared before the next step's rows)
  tags_(r, 0) = static_cast<unsigned short>(static_cast<int>(kind) | (level << 8));
  tags_(r, 1) = static_cast<unsigned short>(index);
  tags_(r, 2) = static_cast<unsigned short>(other);
  return r;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::finish_row(int r, Scalar bound) {
  const Scalar norm = A_.norm(r, n_);
  if (!std::isfinite(norm) || !std::isfinite(bound)) nonfinite_ = true;
  if (!(norm > 0)) {
    if (!(bound > 0)) return;  // 0 ≥ bound always holds: no row
    b_(r) = bound;
  } else {
    A_.divide(r, n_, norm);
    b_(r) = bound / norm;
  }
  ++rows_;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::finish_unit_row(int r, Scalar bound) {
  if (!std::isfinite(bound)) nonfinite_ = true;
  b_(r) = bound;
  ++rows_;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline RowTag Executor<Plan, Rows, Scalar>::tag(int r) const {
  return {static_cast<RowKind>(tags_(r, 0) & 0xff), tags_(r, 1), tags_(r, 2)};
}

template <class Plan, template <int, int> class Rows, class Scalar>
template <class L>
inline Scalar Executor<Plan, Rows, Scalar>::literal_gradient(const L& l, const Scalar* x, bool break_symmetry) {
  Scalar* g = gradient_.data();
  if constexpr (kLargeTeams) {
    const bool region = plan_.is_region(l.proposition);
    large_.support_first = region ? static_cast<int>(plan_.agent_of(l.proposition)) : 0;
    large_.support_last = region ? large_.support_first + 1 : agents_;
    if constexpr (has_region_gradient<Plan, Scalar>()) {
      // Only the agent's two partial derivatives; the rest of gradient_ is
      // kept zero (what the last literal wrote is cleared first).
      for (int c = 2 * large_.written_first; c < 2 * large_.written_last; ++c) g[c] = 0;
      large_.written_first = large_.support_first;
      large_.written_last = large_.support_last;
      if (region)
        plan_.region_gradient(l.proposition, x, g + 2 * large_.support_first);
      else
        plan_.gradient(l.proposition, x, g);
    } else {
      plan_.gradient(l.proposition, x, g);
    }
  } else {
    plan_.gradient(l.proposition, x, g);
  }
  const int first = support_first(), last = support_last();
  if (l.sense < 0)
    for (int c = 2 * first; c < 2 * last; ++c) g[c] = -g[c];
  if (break_symmetry && !(support_norm2() > 0) && plan_.is_region(l.proposition)) {
    // An agent at the centre of a region it must leave: any direction works.
    gradient_(2 * static_cast<int>(plan_.agent_of(l.proposition))) = Scalar(1);
  }
  Scalar wobble = 0;
  for (int a = first; a < last && wobbles_; ++a)
    if (wobble_(a) > 0) wobble += gradient_.template segment<2>(2 * a).norm() * wobble_(a);
  return wobble;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline Scalar Executor<Plan, Rows, Scalar>::literal_reach(std::size_t proposition) const {
  if (plan_.is_region(proposition)) return reach_(static_cast<int>(plan_.agent_of(proposition)));
  return reach_.maxCoeff();
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline Scalar Executor<Plan, Rows, Scalar>::margin_shift() const {
  Scalar shift = 0;
  if (kPoseMargins || robust())
    for (int a = support_first(); a < support_last(); ++a)
      if (margin(a) > 0) shift += gradient_.template segment<2>(2 * a).norm() * margin(a);
  return shift;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline Scalar Executor<Plan, Rows, Scalar>::rate_shift() const {
  Scalar shift = 0;
  if (robust())
    for (int a = support_first(); a < support_last(); ++a)
      if (reserve(a) > 0) shift += gradient_.template segment<2>(2 * a).norm() * reserve(a);
  return shift;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline Scalar Executor<Plan, Rows, Scalar>::literal_margin(std::size_t proposition) const {
  if (!kPoseMargins && !robust()) return 0;
  if (plan_.is_region(proposition)) return margin(static_cast<int>(plan_.agent_of(proposition)));
  Scalar most = 0;
  for (int a = 0; a < agents_; ++a) most = margin(a) > most ? margin(a) : most;
  return most;
}

template <class Plan, template <int, int> class Rows, class Scalar>
template <class L>
inline Scalar Executor<Plan, Rows, Scalar>::robust_shift(const L& l, const Scalar* x) {
  literal_gradient(l, x);
  const Scalar m = literal_margin(l.proposition);
  return margin_shift() + (m > 0 ? plan_.sampled_margin(l.proposition, l.sense > 0, x, m) : Scalar(0));
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline bool Executor<Plan, Rows, Scalar>::drop_held_columns() {
  bool held_agent_acts = false, free_agent_acts = false;
  if constexpr (kPoseMargins)
    for (int a = support_first(); a < support_last(); ++a) {
      auto g = gradient_.template segment<2>(2 * a);
      if (!(g.squaredNorm() > 0)) continue;
      if (held_(a) > 0) {
        held_agent_acts = true;
        g.setZero();
      } else {
        free_agent_acts = true;
      }
    }
  return free_agent_acts || !held_agent_acts;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_reach_rows(const Scalar* x) {
  const auto& p = plan_.problem(problem_);
  const Scalar alpha = num_.alpha, reach_rate = reach_rate_;
  int composite = -1;
  Scalar lowest = kHuge, reserve = 0;  // reserve: the velocity the errors may take from the row (robust() only)
  for (std::size_t i = 0; i < p.goal_count; ++i) {
    if (!in_composite(p.goal[i]) || !has_row(p.goal[i])) continue;
    if (composite < 0 && (composite = begin_row(RowKind::kReach, 0, 0, 3)) < 0) return;
    literal_gradient(p.goal[i], x);
    add_gradient(composite, alpha);
    if (robust()) reserve += alpha * rate_shift();
    const Scalar gap = goal_gap(i);
    lowest = gap < lowest ? gap : lowest;
  }
  // Agents on a route: toward the next waypoint, in the same row (the team
  // trades progress, as Theorem 1's sum allows).
  for (int a = 0; a < agents_ && routes_; ++a) {
    const Route* route = routing(a);
    if (!route || !route->required) continue;
    if (composite < 0 && (composite = begin_row(RowKind::kReach, 0, 0, 3)) < 0) return;
    const double* w = route->points + 2 * waypoint_(a);
    const Scalar d = distance_to(x, a, w);  // > tol > 0: update_waypoints moved on otherwise
    A_.add(composite, 2 * a, alpha * (Scalar(w[0]) - x[2 * a]) / d);
    A_.add(composite, 2 * a + 1, alpha * (Scalar(w[1]) - x[2 * a + 1]) / d);
    const Scalar gap = num_.waypoint_tolerance - d;
    lowest = gap < lowest ? gap : lowest;
    if (robust()) reserve += alpha * this->reserve(a);
  }
  // (Each robust term only when declared: x + 0 is not x in IEEE arithmetic,
  // so a firmware build would keep the additions.)
  if (composite >= 0)
    finish_row(composite, robust() ? -reach_rate * sign(lowest) + reserve : -reach_rate * sign(lowest));
  for (std::size_t i = 0; i < p.goal_count; ++i) {
    if (in_composite(p.goal[i]) || !has_row(p.goal[i])) continue;
    const int r = begin_row(RowKind::kGoal, static_cast<int>(i), 0, 3);
    if (r < 0) return;
    literal_gradient(p.goal[i], x, /*break_symmetry=*/true);
    add_gradient(r, Scalar(1));  // a fresh row
    const Scalar gap = goal_gap(i);
    Scalar bound = gap < 0 ? num_.gamma * power_rho(-gap) : -kappa(gap);
    if (gap < 0 && bound > reach_rate) bound = reach_rate;
    if (robust()) bound += rate_shift();
    finish_row(r, bound);
  }
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_invariance_rows(const Scalar* x) {
  const auto& p = plan_.problem(problem_);
  const Scalar dt = num_.dt;
  for (std::size_t i = 0; i < p.safe_count; ++i) {
    const auto& l = p.safe[i];
    // Must-false regions keep a body out: the last to be relaxed.
    const int body = l.sense < 0 && plan_.is_region(l.proposition);
    const Scalar wobble = literal_gradient(l, x);
    Scalar value = safe_value_(i);
    if (kPoseMargins || robust()) value -= margin_shift();
    if constexpr (kPoseMargins) {
      // A literal only held agents act on: nobody can keep it, and a row
      // no input can meet would relax every other row with it.
      if (!drop_held_columns()) continue;
    }
    const int r = begin_row(RowKind::kSafe, static_cast<int>(i), 0, body ? 1 : 2);
    if (r < 0) return;
    add_gradient(r, Scalar(1));  // a fresh row
    // The curvature over every point the true one may reach: the step's
    // travel from a measured point up to `margin` away.
    Scalar ball = literal_reach(l.proposition);
    if (kPoseMargins || robust()) ball += literal_margin(l.proposition);
    const Scalar c = plan_.sampled_margin(l.proposition, l.sense > 0, x, ball);
    Scalar bound = -kappa(value) + (c + wobble) / dt;
    if (robust()) bound += rate_shift();
    finish_row(r, bound);
    b_(r) += inset_rate_;  // (normalised: the literal kept `inset` inside, in metres along its gradient)
  }
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_workspace_bounds(const Scalar* x) {
  const Scalar* w = num_.workspace;  // xmin, xmax, ymin, ymax
  for (int a = 0; a < agents_; ++a) {
    Scalar R = radius_(a), wobble = wobble_(a) / num_.dt;
    if (kPoseMargins || robust()) R += margin(a);
    if (robust()) wobble += reserve(a);
    for (int axis = 0; axis < 2; ++axis) {
      const int c = 2 * a + axis;
      lower_(c) = -kappa(x[c] - (w[2 * axis] + R)) + wobble;
      upper_(c) = kappa((w[2 * axis + 1] - R) - x[c]) - wobble;
      if (!std::isfinite(lower_(c)) || !std::isfinite(upper_(c))) nonfinite_ = true;
      if constexpr (kPoseMargins)
        if (held_(a) > 0) lower_(c) = upper_(c) = 0;
    }
  }
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_workspace_rows() {
  for (int c = 0; c < n_; ++c)
    for (int k = 0; k < 2; ++k) {
      const int r = begin_row(RowKind::kWorkspace, c / 2, 2 * (c % 2) + k, 1);
      if (r < 0) return;
      A_.set(r, c, k == 0 ? Scalar(1) : Scalar(-1));
      finish_unit_row(r, k == 0 ? lower_(c) : -upper_(c));
    }
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_collision_rows(const Scalar* x) {
  const auto& prm = plan_.parameters();
  if (!prm.collisions) return;
  if constexpr (kLargeTeams) {
    if (build_neighbour_grid(x)) {
      // Each agent's nearby agents of higher index, in index order: the
      // rows, and which are dropped past the capacity, are every pair's.
      for (int i = 0; i < agents_; ++i) {
        int count = 0;
        large_.grid.for_each_near(i, [&](int j) {
          if (j > i) large_.near(count++) = j;
        });
        std::sort(large_.near.data(), large_.near.data() + count);
        for (int k = 0; k < count; ++k)
          if (!add_collision_row(x, i, large_.near(k))) return;
      }
      return;
    }
  }
  for (int i = 0; i < agents_; ++i)
    for (int j = i + 1; j < agents_; ++j)
      if (!add_collision_row(x, i, j)) return;
}

template <class Plan, template <int, int> class Rows, class Scalar>
EIGEN_ALWAYS_INLINE bool Executor<Plan, Rows, Scalar>::add_collision_row(const Scalar* x, int i, int j) {
  const Scalar dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
  const Scalar d = std::sqrt(dx * dx + dy * dy);
  Scalar l = d - (radius_(i) + radius_(j) + num_.collision_margin);
  if (kPoseMargins || robust()) l -= margin(i) + margin(j);
  if constexpr (kPoseMargins)
    if (held_(i) > 0 && held_(j) > 0) return true;  // neither can move: no row can help
  const Scalar V = speed_(i) + speed_(j);
  if (speed_(i) > 0 && speed_(j) > 0) {
    const Scalar range = 2 * finite_time_reach(V) + reach_(i) + reach_(j);
    if (l > range) return true;
  }
  if (collision_count_ >= max_collision_rows_) {
    collision_rows_dropped_ = true;
    return false;
  }
  const int r = begin_row(RowKind::kCollision, i, j, 1);
  if (r < 0) return false;
  ++collision_count_;
  const Scalar nx = d > 0 ? dx / d : Scalar(1), ny = d > 0 ? dy / d : Scalar(0);
  A_.set(r, 2 * i, nx);
  A_.set(r, 2 * i + 1, ny);
  A_.set(r, 2 * j, -nx);
  A_.set(r, 2 * j + 1, -ny);
  // ‖·‖ is convex: no curvature margin.
  Scalar bound = -kappa(l) + (wobble_(i) + wobble_(j)) / num_.dt;
  if (robust()) bound += reserve(i) + reserve(j);
  finish_row(r, bound);
  return true;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline bool Executor<Plan, Rows, Scalar>::build_neighbour_grid(const Scalar* x) {
  large_.grid_ready = false;
  if (agents_ < options_.neighbour_grid_from) return false;
  Scalar fastest = 0, widest = 0, farthest = 0, room = 0;
  for (int a = 0; a < agents_; ++a) {
    if (!(speed_(a) > 0)) return false;  // an unbounded agent: every pair of it gets a row
    fastest = speed_(a) > fastest ? speed_(a) : fastest;
    widest = radius_(a) > widest ? radius_(a) : widest;
    farthest = reach_(a) > farthest ? reach_(a) : farthest;
    if (kPoseMargins || robust()) room = margin(a) > room ? margin(a) : room;
  }
  // The farthest apart two bodies get a collision row (add_collision_row's
  // range, for the fastest pair) and another body turns an agent's nominal
  // input (keep_right's).
  const Scalar pair = 2 * finite_time_reach(2 * fastest) + 2 * farthest + 2 * widest + num_.collision_margin + 2 * room;
  const Scalar turn = 3 * (2 * widest + num_.collision_margin) + kKeepRightRange;
  const Scalar cell = (pair > turn ? pair : turn) * (1 + Scalar(1e-6));
  large_.grid_ready = large_.grid.build(x, agents_, cell);
  return large_.grid_ready;
}

template <class Plan, template <int, int> class Rows, class Scalar>
inline void Executor<Plan, Rows, Scalar>::add_speed_rows() {
  constexpr Scalar kCos8 = Scalar(0.92387953251128674);  // cos(π/8): the octagon's facets
  for (int a = 0; a < agents_; ++a) {
    const auto& ag = plan_.agent(static_cast<std::size_t>(a));
    Scalar octagon = max_speed_(a);
    if (has_unicycles<Plan>() && ag.dynamics == Dynamics::kUnicycle) {
      // |v| + |ω|·L/2 ≤ r·ω_max with v = u·e_θ, ω = u·e⊥/l: a diamond in
      // the robot's frame, exact; without the heading, the disc inside it.
      const Scalar w = wheels_.max_linear * (1 - Scalar(1e-9)), k = Scalar(0.5) * wheels_.base_length / projection_(a);
      if (headings_known_) {
        const Scalar c = std::cos(headings_(a)), s = std::sin(headings_(a));
        for (int q = 0; q < 4; ++q) {
          const Scalar s1 = q & 1 ? Scalar(-1) : Scalar(1), s2 = q & 2 ? -k : k;
          const int r = begin_row(RowKind::kSpeed, a, q, 0);
          if (r < 0) return;
          A_.set(r, 2 * a, -(s1 * c - s2 * s));
          A_.set(r, 2 * a + 1, -(s1 * s + s2 * c));
          finish_row(r, -w);
        }
        if (octagon >= w) octagon = 0;
      } else {
        const Scalar disc = w / std::sqrt(1 + k * k);
        octagon = octagon > 0 && octagon < disc ? octagon : disc;
      }
    }
    if (!(octagon > 0)) continue;
    for (int q = 0; q < 8; ++q) {
      const int r = begin_row(RowKind::kSpeed, a, 4 + q, 0);
      if (r < 0) return;
      A_.set(r, 2 * a, -kOctagonNormal[q][0]);
      A_.set(r, 2 * a + 1, -kOctagonNormal[q][1]);
      finish_row(r, -octagon * kCos8);
    }
  }
}

}  // namespace ltl2cbf::rt
