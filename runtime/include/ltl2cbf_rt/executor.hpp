// Executes a compiled plan: holds the active reachability problem R_j =
// (Σ_j, Γ_j), switches when Γ_j holds, loops the cycle forever, and each
// control step solves the minimum-energy CBF-QP of the paper:
//
//   minimise ‖u‖²  subject to
//     Σ_i α ∇ℓ_i(x)ᵀ u ≥ −γ · sign(min_i ℓ_i(x) − δ)      composite reach row, Theorem 1 (goals of Γ_j)
//     ∇ℓ_k(x)ᵀ u ≥ −γ · sign(ℓ_k(x)) · |ℓ_k(x)|^ρ          finite-time invariance (19), for Σ_j
//                                                         (ℓ_k − δ/2 for literals that must stay true),
//                                                         for the workspace, and (with ℓ − δ) for goals
//                                                         whose h is unbounded (must become false, or
//                                                         global constraints)
//     |u_c| ≤ v_max                                       speed bounds, when every agent has one
//
// for single integrators ẋ_i = u_i, where ℓ = h for a literal that must be
// true and ℓ = −h − ε for one that must be false (Remark 2). δ is the
// switching margin: the goal counts as reached at min ℓ_i ≥ δ, so that noise
// at the boundary cannot bounce the executor between problems.
//
// When the QP is infeasible the safety rows stay hard and the reach row gets
// a slack of least violation (status kReachRelaxed); when even the safety
// rows conflict the input is zero (kSafetyInfeasible). Progress Σ α ℓ_i that
// does not rise for `stall_time` seconds is reported as kStalled.
//
// `Plan` provides the capacities kMaxStateDim, kMaxGoals, kMaxSafe and, at run
// time, state_dim(), num_agents(), num_problems(), first_cycle_problem(),
// parameters(), workspace(), agent(i), problem(j), is_region(i), agent_of(i), value(i, x),
// gradient(i, x, g): the
// generated `ltl2cbf::generated::<mission>::Plan` (all static, fixed sizes) or
// a host-side plan built from a mission. No heap, no exceptions.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "ltl2cbf_rt/identity_qp.hpp"
#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

enum class StepStatus : unsigned char {
  kTracking = 0,           ///< the QP was solved as stated
  kSwitched = 1,           ///< the previous problem's goal was reached; the next one is active
  kReachRelaxed = 2,       ///< the reach row was relaxed (safety kept)
  kSafetyInfeasible = 3,   ///< the safety rows have no common solution; u = 0
  kStalled = 4,            ///< no composite progress for stall_time
};

struct ExecutorOptions {
  double switch_margin = 1e-3;  ///< δ
  double stall_time = 10.0;     ///< s without progress before kStalled
};

template <class Plan>
class Executor {
 public:
  static constexpr int kMaxN = static_cast<int>(Plan::kMaxStateDim);
  static constexpr int kVariables = kMaxN + 1;  // u and the reach row's slack
  static constexpr int kRows =
      1 + static_cast<int>(Plan::kMaxGoals) + static_cast<int>(Plan::kMaxSafe) + 4 * kMaxN;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kRows, kVariables>;
  using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kRows, 1>;
  using VarVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kVariables, 1>;

  /// Precondition: `plan` outlives the executor; plan.state_dim() ≤ kMaxStateDim.
  explicit Executor(const Plan& plan, ExecutorOptions options = {}) : plan_(plan), options_(options) {
    n_ = static_cast<int>(plan.state_dim());
    qp_.setup(n_ + 1);
    A_.resize(kRows, n_ + 1);
    b_.resize(kRows);
    f_ = VarVector::Zero(n_ + 1);
    speed_ = -1;
    for (std::size_t i = 0; i < plan.num_agents(); ++i) {
      const double v = plan.agent(i).max_speed;
      if (v <= 0) {
        speed_ = -1;
        break;
      }
      speed_ = speed_ < 0 ? v : (v < speed_ ? v : speed_);
    }
  }

  /// One control period at the stacked state `x` (kStateDim values): switches
  /// problems whose goal holds, then writes the input into `u` (kStateDim).
  StepStatus step(const double* x, double* u) {
    StepStatus status = StepStatus::kTracking;
    for (std::size_t k = 0; k < plan_.num_problems() && goal_reached(x); ++k) {
      advance();
      status = StepStatus::kSwitched;
    }
    time_in_problem_ += plan_.parameters().dt;
    const auto& p = plan_.problem(problem_);
    const double gamma = plan_.parameters().gamma, rho = plan_.parameters().rho;
    int rows = 0;
    A_.setZero();
    // Composite reach row (Theorem 1) over the goals that must become true
    // in a region: their h is bounded on the workspace. Goals that must
    // become false (−h − ε grows without bound away from the region) and
    // global constraints get their own finite-time rows (19) instead.
    int reach_row = -1;
    double lowest = 1e300;
    for (std::size_t i = 0; i < p.goal_count; ++i) {
      if (!in_composite(p.goal[i])) continue;
      if (reach_row < 0) reach_row = rows++;
      add_gradient(p.goal[i], x, reach_row, plan_.parameters().alpha);
      const double l = literal(p.goal[i], x);
      lowest = l < lowest ? l : lowest;
    }
    if (reach_row >= 0) b_(reach_row) = -gamma * sign(lowest - options_.switch_margin);
    for (std::size_t i = 0; i < p.goal_count; ++i) {
      if (in_composite(p.goal[i])) continue;
      add_gradient(p.goal[i], x, rows, 1.0, /*break_symmetry=*/true);
      const double l = literal(p.goal[i], x) - options_.switch_margin;
      b_(rows++) = -gamma * sign(l) * std::pow(std::abs(l), rho);
    }
    const int goal_rows = rows;  // rows [0, goal_rows) are reach rows: relaxable
    // Finite-time invariance rows (19). Literals that must stay true are kept
    // with half the switching margin, so that sampling (x changes between
    // control steps) cannot take h below 0; those that must stay false have
    // Remark 2's ε already.
    for (std::size_t i = 0; i < p.safe_count; ++i) {
      add_gradient(p.safe[i], x, rows, 1.0);
      const double l = literal(p.safe[i], x) - (p.safe[i].sense > 0 ? 0.5 * options_.switch_margin : 0.0);
      b_(rows) = -gamma * sign(l) * std::pow(std::abs(l), rho);
      ++rows;
    }
    // The workspace (the paper's domain D) is kept invariant for every agent.
    const auto& w = plan_.workspace();
    for (int a = 0; a < n_ / 2; ++a)
      for (int side = 0; side < 4; ++side) {
        const int c = 2 * a + side / 2;
        const double sgn = side % 2 == 0 ? 1.0 : -1.0;  // x − min ≥ 0, max − x ≥ 0
        const double bound = side == 0 ? w.xmin : side == 1 ? w.xmax : side == 2 ? w.ymin : w.ymax;
        const double l = sgn * (x[c] - bound);
        A_(rows, c) = sgn;
        b_(rows++) = -gamma * sign(l) * std::pow(std::abs(l), rho);
      }
    // Speed bounds as rows, so that they never bind the slack.
    if (speed_ > 0)
      for (int c = 0; c < n_; ++c) {
        A_(rows, c) = 1;
        b_(rows++) = -speed_;
        A_(rows, c) = -1;
        b_(rows++) = -speed_;
      }
    const auto A = A_.topRows(rows);
    const auto b = b_.head(rows);
    qp_status_ = qp_.solve(A, b, f_, 0.0, true);
    if (qp_status_ != QpStatus::kSolved && goal_rows > 0) {
      // Relax the reach rows with one slack σ = s/√W costing ½Wσ² (W = 1e6).
      for (int r = 0; r < goal_rows; ++r) A_(r, n_) = 1e-3;
      qp_status_ = qp_.solve(A_.topRows(rows), b_.head(rows), f_, 0.0, false);
      for (int r = 0; r < goal_rows; ++r) A_(r, n_) = 0;
      if (qp_status_ == QpStatus::kSolved && status == StepStatus::kTracking) status = StepStatus::kReachRelaxed;
    }
    if (qp_status_ != QpStatus::kSolved) {
      for (int c = 0; c < n_; ++c) u[c] = 0;
      return StepStatus::kSafetyInfeasible;
    }
    for (int c = 0; c < n_; ++c) u[c] = qp_.solution()(c);
    // Progress: the composite barrier, which Theorem 1 makes rise, plus the
    // shortfall of the goals that have their own rows (each rises while short).
    const double now = progress(x);
    if (now > best_progress_ + 1e-9) {
      best_progress_ = now;
      last_progress_time_ = time_in_problem_;
    } else if (p.goal_count > 0 && time_in_problem_ - last_progress_time_ > options_.stall_time &&
               status != StepStatus::kSwitched) {
      status = StepStatus::kStalled;
    }
    return status;
  }

  /// The active problem's index into plan_.problem().
  std::size_t problem() const { return problem_; }
  /// How many times the cycle was completed.
  std::size_t cycles_completed() const { return cycles_; }
  /// Seconds spent in the active problem (control periods × dt).
  double time_in_problem() const { return time_in_problem_; }
  QpStatus qp_status() const { return qp_status_; }
  /// Progress of the active problem at x: Σ α ℓ_i over the composite row's
  /// goals plus Σ min(ℓ_k − δ, 0) over the goals with their own rows.
  double progress(const double* x) const {
    const auto& p = plan_.problem(problem_);
    double sum = 0;
    for (std::size_t i = 0; i < p.goal_count; ++i) {
      const double l = literal(p.goal[i], x);
      if (in_composite(p.goal[i])) sum += plan_.parameters().alpha * l;
      else sum += l - options_.switch_margin < 0 ? l - options_.switch_margin : 0.0;
    }
    return sum;
  }
  /// ℓ of a literal: h for "true", −h − ε for "false".
  template <class Literal>
  double literal(const Literal& l, const double* x) const {
    const double h = plan_.value(l.proposition, x);
    return l.sense > 0 ? h : -h - plan_.parameters().epsilon;
  }

 private:
  static double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

  template <class Literal>
  bool in_composite(const Literal& l) const {
    return l.sense > 0 && plan_.is_region(l.proposition);
  }

  bool goal_reached(const double* x) const {
    const auto& p = plan_.problem(problem_);
    for (std::size_t i = 0; i < p.goal_count; ++i)
      if (literal(p.goal[i], x) < options_.switch_margin) return false;
    return true;
  }

  void advance() {
    ++problem_;
    if (problem_ == plan_.num_problems()) {
      problem_ = plan_.first_cycle_problem();
      ++cycles_;
    }
    time_in_problem_ = 0;
    best_progress_ = -1e300;
    last_progress_time_ = 0;
  }

  /// Adds weight·∇ℓ to a row. With `break_symmetry`, a gradient that
  /// vanishes (an agent at the centre of a region it must leave) is replaced
  /// by a unit direction: any direction then increases ℓ, and a zero row
  /// could never be satisfied.
  template <class Literal>
  void add_gradient(const Literal& l, const double* x, int row, double weight, bool break_symmetry = false) {
    double g[kMaxN];
    plan_.gradient(l.proposition, x, g);
    const double s = l.sense > 0 ? weight : -weight;
    double norm = 0;
    for (int c = 0; c < n_; ++c) norm += g[c] * g[c];
    if (break_symmetry && norm < 1e-18 && plan_.is_region(l.proposition)) {
      for (int c = 0; c < n_; ++c) g[c] = 0;
      // Along the agent's x axis, with the sign that makes the coefficient +weight.
      g[2 * plan_.agent_of(l.proposition)] = l.sense > 0 ? 1.0 : -1.0;
    }
    for (int c = 0; c < n_; ++c) A_(row, c) += s * g[c];
  }

  const Plan& plan_;
  ExecutorOptions options_;
  int n_ = 0;
  IdentityQp<kVariables> qp_;
  RowMatrix A_;
  RowVector b_;
  VarVector f_;
  double speed_ = -1;
  std::size_t problem_ = 0;
  std::size_t cycles_ = 0;
  double time_in_problem_ = 0;
  double best_progress_ = -1e300;
  double last_progress_time_ = 0;
  QpStatus qp_status_ = QpStatus::kSolved;
};

}  // namespace ltl2cbf::rt
