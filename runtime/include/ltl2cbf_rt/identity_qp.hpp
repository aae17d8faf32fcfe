// The control step's QP: strictly convex with an identity Hessian, which is
// the form of every CBF-QP of the paper (minimise ‖u − u_nom‖²):
//
//   minimise ½‖u‖² + fᵀu   subject to   A u ≥ b,   −umax ≤ u_k ≤ umax (optional)
//
// Solved exactly by the dual active-set method of Goldfarb & Idnani ("A
// numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983), specialised to H = I: the
// unconstrained optimum is −f, J starts as the identity, and the active
// normals are kept as N = J·[R; 0] with J orthogonal (Givens updates). A dual
// method suits the CBF-QP: it starts from the nominal input and only ever adds
// the few constraints that bind, and it proves infeasibility exactly.
//
// Memory: setup() sizes everything (allocating only when MaxN is Dynamic);
// solve() never allocates. Capacities: n ≤ MaxN variables, any number of
// general rows. C++17, Eigen only, no exceptions.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

template <int MaxN = Eigen::Dynamic>
class IdentityQp {
 public:
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxN, MaxN>;
  using IndexVector = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// Sizes the workspace for `n` variables. The only call that may allocate
  /// (and only when MaxN is Dynamic). Returns kInvalidInput when n exceeds MaxN.
  QpStatus setup(int n) {
    if (n <= 0 || (MaxN != Eigen::Dynamic && n > MaxN)) return QpStatus::kInvalidInput;
    n_ = n;
    J_.resize(n, n);
    R_.resize(n, n);
    u_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n);
    lambda_.resize(n);
    active_.resize(n);
    warm_.resize(n);
    q_ = 0;
    warm_count_ = 0;
    return QpStatus::kSolved;
  }

  /// Solves with `A` (m × n, row-major), `b` (m), `f` (n) and, when umax > 0
  /// and finite, the box |u_k| ≤ umax. With `warm_start`, the constraints
  /// active at the previous solve are tried first (the result is the same
  /// optimum; only the path changes). Preconditions: setup(n) was called
  /// with n = A.cols() = f.size(); b.size() = A.rows().
  QpStatus solve(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                 const Eigen::Ref<const Eigen::VectorXd>& f, double umax, bool warm_start) {
    if (A.cols() != n_ || f.size() != n_ || b.size() != A.rows()) return QpStatus::kInvalidInput;
    const int m = static_cast<int>(A.rows());
    const bool box = umax > 0 && std::isfinite(umax);
    const int total = m + (box ? 2 * n_ : 0);
    // Keep the previous active set for the warm start.
    warm_count_ = 0;
    if (warm_start)
      for (int j = 0; j < q_; ++j)
        if (active_(j) < total) warm_(warm_count_++) = active_(j);
    int warm_next = 0;
    // Unconstrained optimum, empty active set.
    u_ = -f;
    J_.setIdentity();
    q_ = 0;
    iterations_ = 0;
    for (;;) {
      // Step 1: a violated constraint p (warm candidates first, then the most violated).
      int p = -1;
      while (warm_next < warm_count_ && p < 0) {
        const int c = warm_(warm_next++);
        if (!is_active(c) && slack(A, b, umax, c) < -tolerance(b, umax, c)) p = c;
      }
      if (p < 0) {
        double worst = 0;
        for (int c = 0; c < total; ++c) {
          const double s = slack(A, b, umax, c);
          if (s < -tolerance(b, umax, c) && s < worst && !is_active(c)) {
            worst = s;
            p = c;
          }
        }
      }
      if (p < 0) return QpStatus::kSolved;
      double lambda_p = 0;
      // Step 2: move towards satisfying p, dropping constraints as needed.
      for (;;) {
        if (++iterations_ > max_iterations_) return QpStatus::kIterationLimit;
        times_jt(A, p, d_);
        // Primal direction z = J₂ d₂, dual direction r = R⁻¹ d₁.
        z_.setZero();
        for (int j = q_; j < n_; ++j) z_.noalias() += J_.col(j) * d_(j);
        for (int i = q_ - 1; i >= 0; --i) {
          double sum = d_(i);
          for (int j = i + 1; j < q_; ++j) sum -= R_(i, j) * r_(j);
          r_(i) = sum / R_(i, i);
        }
        double t1 = kInfinity;
        int drop = -1;
        for (int j = 0; j < q_; ++j)
          if (r_(j) > kEpsilon && lambda_(j) / r_(j) < t1) {
            t1 = lambda_(j) / r_(j);
            drop = j;
          }
        const double zn = normal_dot(A, p, z_);
        const double t2 = std::abs(zn) > kEpsilon ? -slack(A, b, umax, p) / zn : kInfinity;
        const double t = t1 < t2 ? t1 : t2;
        if (t == kInfinity) return QpStatus::kInfeasible;
        for (int j = 0; j < q_; ++j) lambda_(j) -= t * r_(j);
        lambda_p += t;
        if (t2 == kInfinity) {  // dual step only
          remove(drop);
          continue;
        }
        u_.noalias() += t * z_;
        if (t2 <= t1) {
          if (!add(p, lambda_p)) return QpStatus::kInfeasible;
          break;
        }
        remove(drop);
      }
    }
  }

  /// The optimum of the last solve (valid when it returned kSolved).
  const Vector& solution() const { return u_; }
  int active_count() const { return q_; }
  int iterations() const { return iterations_; }
  void set_max_iterations(int k) { max_iterations_ = k; }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr double kEpsilon = 1e-14;

  bool is_active(int c) const {
    for (int j = 0; j < q_; ++j)
      if (active_(j) == c) return true;
    return false;
  }

  // Constraint c: rows 0..m-1 of A u ≥ b, then u_k ≥ −umax (m + 2k) and
  // −u_k ≥ −umax (m + 2k + 1).
  double slack(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const Eigen::VectorXd>& b, double umax,
               int c) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) return A.row(c).dot(u_) - b(c);
    const int k = (c - m) / 2;
    return (c - m) % 2 == 0 ? u_(k) + umax : umax - u_(k);
  }
  double tolerance(const Eigen::Ref<const Eigen::VectorXd>& b, double umax, int c) const {
    return 1e-12 * (1 + std::abs(c < b.size() ? b(c) : umax));
  }
  void times_jt(const Eigen::Ref<const RowMatrix>& A, int c, Vector& out) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) {
      out.noalias() = J_.transpose() * A.row(c).transpose();
    } else {
      const int k = (c - m) / 2;
      out = J_.row(k).transpose();
      if ((c - m) % 2 == 1) out = -out;
    }
  }
  double normal_dot(const Eigen::Ref<const RowMatrix>& A, int c, const Vector& v) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) return A.row(c).dot(v);
    const int k = (c - m) / 2;
    return (c - m) % 2 == 0 ? v(k) : -v(k);
  }

  // Rotate columns (i, j) of J by (c, s): J' = J·G, G = [[c, −s], [s, c]].
  void rotate_j(int i, int j, double c, double s) {
    for (int row = 0; row < n_; ++row) {
      const double a = J_(row, i), bb = J_(row, j);
      J_(row, i) = c * a + s * bb;
      J_(row, j) = -s * a + c * bb;
    }
  }

  // Adds constraint p (d = Jᵀ n_p): zero d[q+1..] by rotations, then R's new
  // column is d[0..q]. Fails on a normal dependent on the active ones.
  bool add(int p, double lambda_p) {
    for (int j = n_ - 1; j > q_; --j) {
      if (d_(j) == 0) continue;
      const double h = std::hypot(d_(j - 1), d_(j));
      const double c = d_(j - 1) / h, s = d_(j) / h;
      d_(j - 1) = h;
      d_(j) = 0;
      rotate_j(j - 1, j, c, s);
    }
    if (std::abs(d_(q_)) <= kEpsilon) return false;
    for (int i = 0; i <= q_; ++i) R_(i, q_) = d_(i);
    active_(q_) = p;
    lambda_(q_) = lambda_p;
    ++q_;
    return true;
  }

  // Removes active constraint k and restores R to triangular form.
  void remove(int k) {
    for (int j = k; j + 1 < q_; ++j) {
      active_(j) = active_(j + 1);
      lambda_(j) = lambda_(j + 1);
      for (int i = 0; i <= j + 1; ++i) R_(i, j) = R_(i, j + 1);
    }
    --q_;
    for (int j = k; j < q_; ++j) {
      const double a = R_(j, j), bb = R_(j + 1, j);
      const double h = std::hypot(a, bb);
      if (h == 0) continue;
      const double c = a / h, s = bb / h;
      for (int l = j; l < q_; ++l) {
        const double x = R_(j, l), y = R_(j + 1, l);
        R_(j, l) = c * x + s * y;
        R_(j + 1, l) = -s * x + c * y;
      }
      rotate_j(j, j + 1, c, s);
    }
  }

  int n_ = 0;
  int q_ = 0;
  int iterations_ = 0;
  int max_iterations_ = 10000;
  int warm_count_ = 0;
  Square J_, R_;
  Vector u_, d_, z_, r_, lambda_;
  IndexVector active_, warm_;
};

}  // namespace ltl2cbf::rt
