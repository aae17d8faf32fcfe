// The control step's QP: strictly convex with an identity Hessian, which is
// the form of every CBF-QP of the paper (minimise ‖u − u_nom‖²):
//
//   minimise ½‖u‖² + fᵀu   subject to   A u ≥ b,   −umax ≤ u_k ≤ umax (optional)
//                                            or lower_k ≤ u_k ≤ upper_k (optional)
//
// Solved exactly by the dual active-set method of Goldfarb & Idnani ("A
// numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983), specialised to H = I: the
// unconstrained optimum is −f, and the active normals are kept as N = Q₁R
// with Q₁ (n × q, orthonormal columns) grown by Gram–Schmidt when a
// constraint is added and updated by Givens rotations when one is dropped, so
// that each step costs O(n·q) instead of O(n²). A dual
// method suits the CBF-QP: it starts from the nominal input and only ever adds
// the few constraints that bind, and it proves infeasibility exactly.
//
// Decisions do not depend on how a row is scaled: violations, tolerances,
// the choice of the most violated row and the linear-dependence tests are
// those of the normalised row (a/‖a‖)ᵀu ≥ b/‖a‖, in the units of u whatever
// the row's magnitude (tested across 10^±10). They are made from ‖a‖²,
// compared squared, without a root: a row whose ‖a‖² is safely in range is
// used as given (the method is invariant to scaling a normal, up to
// rounding: Q₁ stays orthonormal and R's columns carry the scales), others
// are normalised without overflow or underflow. Neither 1/‖a‖ nor a branch on
// the sign of a rounding error is on the step's path (measured on the shared
// 2-robot sequence: each cost a twentieth to a tenth of a solve's time).
// Bounds cost no row: their slacks are differences, their normals ±e_k.
// Non-finite data (NaN or ±inf in A, b or f, NaN for umax or a bound, a
// lower bound of +inf or an upper one of −inf) is kInvalidInput;
// a zero row is dropped when 0 ≥ b holds and proves infeasibility when not.
//
// Memory: setup() sizes everything (allocating only when MaxN or MaxRows is
// Dynamic); solve() never allocates. Capacities: n ≤ MaxN variables; any
// number of general rows (the first max_rows given to setup() keep their
// squared norms, the others recompute them when used). Scalar: double (the
// default) or float, for single-precision FPUs (QpThresholds gives each its
// thresholds; the data are in that type). C++17, Eigen only,
// no exceptions.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

/// The solver's thresholds per scalar type. double: a linear-dependence
/// threshold of 1e-14 (about 45 ε) and a slack tolerance of 1e-12 (in the
/// units of u, relative to 1 + |b̂| + ‖u‖∞); float: 1e-5 for both (about 84 ε:
/// a dot product of a few terms rounds to a few ε, and single precision cannot
/// resolve rows closer than that). kSquaresLow/High: the range of ‖a‖² in
/// which a row is used as given (its plain sum of squares, and the squared
/// tolerance tests, neither overflow nor underflow); kHuge: the largest slack
/// those tests square.
template <class Scalar>
struct QpThresholds;
template <>
struct QpThresholds<double> {
  static constexpr double kDependence = 1e-14, kTolerance = 1e-12, kSquaresLow = 1e-200, kSquaresHigh = 1e200,
                          kHuge = 1e150;
};
template <>
struct QpThresholds<float> {
  static constexpr float kDependence = 1e-5f, kTolerance = 1e-5f, kSquaresLow = 1e-20f, kSquaresHigh = 1e20f,
                         kHuge = 1e15f;
};

template <int MaxN = Eigen::Dynamic, int MaxRows = Eigen::Dynamic, class Scalar = double>
class IdentityQp {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  using ScalarVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Square = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxN, MaxN>;
  using IndexVector = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  using RowMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// Sizes the workspace for `n` variables. The only call that may allocate
  /// (and only when MaxN is Dynamic). Returns kInvalidInput when n exceeds MaxN.
  /// With `max_rows` and `max_nonzeros` (> 0), solve() also finds A's
  /// non-zeros once per call and evaluates constraints sparsely: large teams'
  /// CBF rows touch 2–4 of the n inputs.
  QpStatus setup(int n, int max_rows = 0, int max_nonzeros = 0) {
    if (n <= 0 || (MaxN != Eigen::Dynamic && n > MaxN) || max_rows < 0 || max_nonzeros < 0 ||
        (MaxRows != Eigen::Dynamic && max_rows > MaxRows))
      return QpStatus::kInvalidInput;
    n_ = capacity_ = n;
    squared_norm_.setConstant(max_rows, Scalar(-1));
    scaled_rows_.resize(max_rows);
    scaled_count_ = 0;
    row_start_.resize(max_rows > 0 && max_nonzeros > 0 ? max_rows + 1 : 0);
    columns_.resize(max_rows > 0 && max_nonzeros > 0 ? max_nonzeros : 0);
    values_.resize(columns_.size());
    J_.resize(n, n);
    R_.resize(n, n);
    u_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n);
    lambda_.resize(n);
    active_norm_.resize(n);
    diagonal_inverse_.resize(n);
    active_.resize(n);
    warm_.resize(n);
    q_ = 0;
    warm_count_ = 0;
    return QpStatus::kSolved;
  }

  /// Solves with `A` (m × k, row-major, k ≤ the n of setup), `b` (m), `f` (k)
  /// over the first k variables, the others held at 0 in solution() (a caller
  /// whose last columns are zero solves in fewer dimensions). When umax > 0
  /// and finite, the box |u_k| ≤ umax. With `warm_start`, the constraints
  /// active at the previous solve are tried first (the result is the same
  /// optimum; only the path changes). Preconditions: setup(n) was called
  /// with n = A.cols() = f.size(); b.size() = A.rows().
  QpStatus solve(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b,
                 const Eigen::Ref<const ScalarVector>& f, Scalar umax, bool warm_start) {
    if (std::isnan(umax)) return QpStatus::kInvalidInput;
    lower_ = upper_ = nullptr;
    return solve_bounded(A, b, f, umax, umax > 0 && std::isfinite(umax), warm_start);
  }
  /// The same with per-variable bounds lower[k] ≤ u_k ≤ upper[k] for the k =
  /// A.cols() variables (−inf or +inf: that side unbounded), in place of the
  /// symmetric box; the bounds are the constraints after A's rows (m + 2k:
  /// the lower bound of u_k, m + 2k + 1 the upper one, as for the box).
  /// Both arrays, k values each, stay valid during the call.
  QpStatus solve(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b,
                 const Eigen::Ref<const ScalarVector>& f, const Scalar* lower, const Scalar* upper, bool warm_start) {
    if (!lower || !upper || A.cols() < 1 || A.cols() > capacity_) return QpStatus::kInvalidInput;
    for (Eigen::Index k = 0; k < A.cols(); ++k)  // (false for NaN too)
      if (!(lower[k] < kInfinity) || !(upper[k] > -kInfinity)) return QpStatus::kInvalidInput;
    lower_ = lower;
    upper_ = upper;
    const QpStatus status = solve_bounded(A, b, f, Scalar(0), true, warm_start);
    lower_ = upper_ = nullptr;
    return status;
  }

  /// Names the constraints the next solve with `warm_start` tries first, in
  /// place of the last solve's active set (at most n of them; indices as
  /// active() gives them; others are ignored): a caller with a guess of the active set, such as
  /// the sparse solver's, spares the scans that would find them one by one.
  /// The optimum is the same. Until that solve, active_count() and active()
  /// report the suggestion.
  void suggest_start(const int* constraints, int count) {
    q_ = 0;
    for (int j = 0; j < count && q_ < active_.size(); ++j)
      if (constraints[j] >= 0) active_(q_++) = constraints[j];  // (the solve ignores those past its constraints)
  }

  /// The optimum of the last solve (valid when it returned kSolved).
  const Vector& solution() const { return u_; }
  int active_count() const { return q_; }
  /// The j-th active constraint (j < active_count()): rows of A first, then the box or bounds.
  int active(int j) const { return active_(j); }
  int iterations() const { return iterations_; }
  void set_max_iterations(int k) { max_iterations_ = k; }

 private:
  // `box`: the constraints after A's rows, from umax (lower_ null) or lower_/upper_.
  QpStatus solve_bounded(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b,
                         const Eigen::Ref<const ScalarVector>& f, Scalar umax, bool box, bool warm_start) {
    if (A.cols() < 1 || A.cols() > capacity_ || f.size() != A.cols() || b.size() != A.rows())
      return QpStatus::kInvalidInput;
    if (A.cols() != n_) {
      // Another dimension than the last solve's (its active rows still serve
      // as the warm start: row indices do not depend on it).
      n_ = static_cast<int>(A.cols());
      for (int i = n_; i < capacity_; ++i) u_(i) = Scalar(0);
    }
    const int m = static_cast<int>(A.rows());
    const int total = m + (box ? 2 * n_ : 0);
    // Rows and their bounds are checked as the scans meet them (every row is
    // met before kSolved is returned: a non-finite a_i or b_i makes its slack
    // non-finite); ‖a‖² waits until a row may be violated. Only the rows
    // whose ‖a‖² the last solve computed are reset.
    for (int k = 0; k < scaled_count_; ++k) squared_norm_(scaled_rows_(k)) = Scalar(-1);
    scaled_count_ = 0;
    stored_rows_ = m <= squared_norm_.size() ? m : 0;
    invalid_ = false;
    index_rows(A);
    // Keep the previous active set for the warm start.
    warm_count_ = 0;
    if (warm_start)
      for (int j = 0; j < q_; ++j)
        if (active_(j) < total) warm_(warm_count_++) = active_(j);
    int warm_next = 0;
    runner_up_ = -1;
    // Unconstrained optimum, empty active set; f's finiteness checked on the
    // way (x·0 is 0 for a finite x and NaN for ±inf or NaN, and a sum of
    // zeros never overflows).
    Scalar zero = 0;
    for (int i = 0; i < n_; ++i) {
      u_(i) = -f(i);
      zero += f(i) * Scalar(0);
    }
    if (zero != 0) return QpStatus::kInvalidInput;
    u_scale_ = -1;
    q_ = 0;
    iterations_ = 0;
    for (;;) {
      // Step 1: a violated constraint p: warm candidates first, then the last
      // scan's runner-up if it is still violated (a cold start meets its
      // violated rows in one scan, not one scan per row; docs/benchmarks.md
      // has the cold-solve figures), then the most violated.
      int p = -1;
      while (warm_next < warm_count_ && p < 0) {
        const int c = warm_(warm_next++);
        if (can_add(A, b, umax, c)) p = c;
      }
      if (p < 0 && runner_up_ >= 0) {
        if (can_add(A, b, umax, runner_up_)) p = runner_up_;
        runner_up_ = -1;
      }
      if (p < 0) p = most_violated(A, b, umax, total);
      if (invalid_) return QpStatus::kInvalidInput;
      if (p < 0) return QpStatus::kSolved;
      choose_normal(A, p);
      Scalar lambda_p = 0;
      // Step 2: move towards satisfying p, dropping constraints as needed.
      for (;;) {
        if (++iterations_ > max_iterations_) return QpStatus::kIterationLimit;
        // Primal direction z = (I − Q₁Q₁ᵀ) n_p, dual direction r = R⁻¹ d₁, d₁ = Q₁ᵀ n_p.
        project(A, p);
        for (int i = q_ - 1; i >= 0; --i) {
          Scalar sum = d_(i);
          for (int j = i + 1; j < q_; ++j) sum -= R_(i, j) * r_(j);
          r_(i) = sum * diagonal_inverse_(i);
        }
        Scalar t1 = kInfinity;
        int drop = -1;
        // r̂_j = r_j·‖n_j‖/‖n_p‖: the coefficient of the unit normals.
        const Scalar r_threshold = kEpsilon * p_norm_;
        for (int j = 0; j < q_; ++j)
          if (r_(j) * active_norm_(j) > r_threshold && lambda_(j) / r_(j) < t1) {
            t1 = lambda_(j) / r_(j);
            drop = j;
          }
        const Scalar zn = normal_dot(A, p, z_);
        // zn = ‖z‖²: a primal step exists unless n_p depends on the active normals.
        const Scalar t2 = zn > kEpsilon * kEpsilon * p_squared_norm_ ? -normal_slack(A, b, umax, p) / zn : kInfinity;
        const Scalar t = t1 < t2 ? t1 : t2;
        if (t == kInfinity) return QpStatus::kInfeasible;
        for (int j = 0; j < q_; ++j) lambda_(j) -= t * r_(j);
        lambda_p += t;
        if (t2 == kInfinity) {  // dual step only
          remove(drop);
          continue;
        }
        axpy(t, z_.data(), u_.data(), n_);
        u_scale_ = -1;
        if (t2 <= t1) {
          if (!add(p, lambda_p)) return QpStatus::kInfeasible;
          break;
        }
        remove(drop);
      }
    }
  }

  static constexpr Scalar kInfinity = std::numeric_limits<Scalar>::infinity();
  static constexpr Scalar kEpsilon = QpThresholds<Scalar>::kDependence;
  static constexpr Scalar kSquaresLow = QpThresholds<Scalar>::kSquaresLow;
  static constexpr Scalar kSquaresHigh = QpThresholds<Scalar>::kSquaresHigh;
  static constexpr Scalar kTolerance = QpThresholds<Scalar>::kTolerance;
  static constexpr Scalar kHuge = QpThresholds<Scalar>::kHuge;

  // Plain loops for the short vectors of a control step: Eigen's dynamic-size
  // reductions peel for alignment, which costs more than the work at n = 4.
  // double: four partial sums, which the compiler pairs into vector
  // operations; float (single-precision FPUs such as the M4F's, without
  // vector units): one running sum, the fewest instructions.
  // (inline_dot is forced into the scan's loop; dot leaves inlining to the compiler.)
  EIGEN_ALWAYS_INLINE static Scalar inline_dot(const Scalar* x, const Scalar* y, int n) {
    if constexpr (std::is_same_v<Scalar, float>) {
      Scalar sum = 0;
      for (int i = 0; i < n; ++i) sum += x[i] * y[i];
      return sum;
    } else {
      // n = 4 (two planar agents) in straight code, in the loop's order.
      if (n == 4) return (x[0] * y[0] + x[2] * y[2]) + (x[1] * y[1] + x[3] * y[3]);
      Scalar s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      int i = 0;
      for (; i + 3 < n; i += 4) {
        s0 += x[i] * y[i];
        s1 += x[i + 1] * y[i + 1];
        s2 += x[i + 2] * y[i + 2];
        s3 += x[i + 3] * y[i + 3];
      }
      for (; i < n; ++i) s0 += x[i] * y[i];
      return (s0 + s2) + (s1 + s3);
    }
  }
  static Scalar dot(const Scalar* x, const Scalar* y, int n) { return inline_dot(x, y, n); }
  // y += a·x and out = x·a on distinct arrays (restrict lets the compiler use
  // vector operations without an overlap check).
  static void axpy(Scalar a, const Scalar* __restrict x, Scalar* __restrict y, int n) {
    for (int i = 0; i < n; ++i) y[i] += a * x[i];
  }
  static void scaled(const Scalar* __restrict x, Scalar a, Scalar* __restrict out, int n) {
    for (int i = 0; i < n; ++i) out[i] = x[i] * a;
  }

  // Row c of A (row-major): an address, not an Eigen block (whose
  // construction an -Os build calls out of line at every scan).
  static const Scalar* row_data(const Eigen::Ref<const RowMatrix>& A, int c) {
    return A.data() + static_cast<Eigen::Index>(c) * A.outerStride();
  }

  // A's non-zeros by row, when the capacity from setup() allows.
  void index_rows(const Eigen::Ref<const RowMatrix>& A) {
    const int m = static_cast<int>(A.rows());
    sparse_ = m + 1 <= row_start_.size();
    int k = 0;
    for (int i = 0; i < m && sparse_; ++i) {
      row_start_(i) = k;
      for (int j = 0; j < n_; ++j)
        if (A(i, j) != 0) {
          if (k == columns_.size()) {
            sparse_ = false;
            break;
          }
          columns_(k) = j;
          values_(k++) = A(i, j);
        }
    }
    if (sparse_) row_start_(m) = k;
  }

  bool is_active(int c) const {
    for (int j = 0; j < q_; ++j)
      if (active_(j) == c) return true;
    return false;
  }

  // ‖a_c‖² as given (a plain sum of squares), kept for the solve; 0 when it
  // is not safely in (kSquaresLow, kSquaresHigh) (zero, tiny, huge and
  // non-finite rows, whose decisions take the careful path).
  Scalar squared_norm(const Eigen::Ref<const RowMatrix>& A, int c) const {
    if (c < stored_rows_ && squared_norm_(c) >= 0) return squared_norm_(c);
    const Scalar* row = row_data(A, c);
    Scalar sq = dot(row, row, n_);
    if (!(sq > kSquaresLow && sq < kSquaresHigh)) sq = 0;
    if (c < stored_rows_) remember_squared_norm(c, sq);
    return sq;
  }
  // Called once per row and solve at most (only while squared_norm_(c) is
  // unknown), so the list cannot overflow; the guard keeps memory safe regardless.
  void remember_squared_norm(int c, Scalar sq) const {
    if (scaled_count_ == scaled_rows_.size()) return;
    squared_norm_(c) = sq;
    scaled_rows_(scaled_count_++) = c;
  }
  // Row c's scale 1/‖a_c‖ (0 for a zero row), without overflow or underflow:
  // outside the plain sum's range, rescaled by the largest entry. A row with
  // NaN or ±inf sets invalid_.
  Scalar row_scale(const Eigen::Ref<const RowMatrix>& A, int c) const {
    const Scalar sq = squared_norm(A, c);
    if (sq > 0) return 1 / std::sqrt(sq);
    if (!A.row(c).allFinite()) {
      invalid_ = true;
      return Scalar(0);
    }
    const Scalar big = A.row(c).cwiseAbs().maxCoeff();
    if (!(big > 0)) return Scalar(0);
    const Scalar norm = big * (A.row(c) / big).norm();
    return norm > 0 && norm < kInfinity ? 1 / norm : Scalar(0);
  }

  // ‖u‖∞, computed when a tolerance first needs it after u changed.
  Scalar u_scale() const {
    if (u_scale_ < 0) {
      u_scale_ = 0;
      for (int i = 0; i < n_; ++i) {
        const Scalar a = std::abs(u_(i));
        u_scale_ = a > u_scale_ ? a : u_scale_;  // maxsd, not std::max's reference and branch
      }
    }
    return u_scale_;
  }

  // The most violated inactive constraint beyond its rounding tolerance
  // (−1: none), by normalised slack; the second most violated is kept in
  // runner_up_. The scan of every iteration: one predictable branch per
  // satisfied row (see row_violated), dot inlined here alone.
  int most_violated(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax,
                    int total) const {
    int p = -1, second = -1;
    Scalar best = -1, second_best = -1;  // locals: members would be reloaded at every row
    const auto offer = [&](int c, Scalar key) {
      if (key > second_best && !is_active(c)) {
        if (key > best) {
          second = p;
          second_best = best;
          best = key;
          p = c;
        } else {
          second = c;
          second_best = key;
        }
      }
    };
    const int m = static_cast<int>(A.rows());
    int c = 0;
    if (!sparse_) {
      // Dense rows: the row pointer and sizes in registers.
      const Scalar* row = A.data();
      const Scalar* bound = b.data();
      const Scalar* u = u_.data();
      const Eigen::Index stride = A.outerStride();
      const int n = n_;
      Scalar zero = 0;  // raw·0 summed: 0 while every raw is finite
      for (; c < m; ++c, row += stride) {
        const Scalar raw = inline_dot(row, u, n) - bound[c];
        zero += raw * Scalar(0);
        if (raw + kTolerance * std::abs(bound[c]) >= 0) continue;
        Scalar key;
        if (row_violated(A, b, umax, c, raw, key)) offer(c, key);
      }
      if (zero != 0) {  // a non-finite slack (skipped when +inf): the rows again, each checked
        c = 0;
        p = second = -1;
        best = second_best = -1;
      }
    }
    for (; c < m; ++c) {
      Scalar key;
      if (violated(A, b, umax, c, key)) offer(c, key);
    }
    // The bounds: only a slack below −τ(1 + |bound|) (not an active side's,
    // nor a free one's) is compared with its tolerance.
    for (int k = 0; c < total; ++k)
      for (int side = 0; side < 2; ++side, ++c) {
        const Scalar bound = lower_ ? (side ? upper_[k] : lower_[k]) : (side ? umax : -umax);
        const Scalar s = side ? bound - u_(k) : u_(k) - bound;
        const Scalar margin = kTolerance * (1 + std::abs(bound));
        if (s + margin >= 0) continue;
        if (s < -(margin + kTolerance * u_scale())) offer(c, s * s);
      }
    runner_up_ = second;
    return p;
  }

  // Constraint c: rows 0..m-1 of A u ≥ b, then u_k ≥ −umax (m + 2k) and
  // −u_k ≥ −umax (m + 2k + 1), or u_k ≥ lower_k and −u_k ≥ −upper_k.
  // Whether it is violated beyond its rounding tolerance, and then in `key`
  // its normalised slack squared (the larger, the more violated).
  // A candidate of step 1 (warm or runner-up): inactive and violated.
  bool can_add(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax,
               int c) const {
    Scalar key;
    return !is_active(c) && violated(A, b, umax, c, key);
  }
  bool violated(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax, int c,
                Scalar& key) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) return row_violated(A, b, umax, c, raw_slack(A, b, c), key);
    const Scalar s = bound_slack(umax, m, c);
    if (!(s < 0 && s < -tolerance(A, b, umax, c))) return false;
    key = s * s;
    return true;
  }
  // a_cᵀu − b_c.
  Scalar raw_slack(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, int c) const {
    Scalar sum = 0;
    if (!sparse_)
      sum = dot(row_data(A, c), u_.data(), n_);
    else
      for (int k = row_start_(c); k < row_start_(c + 1); ++k) sum += values_(k) * u_(columns_(k));
    return sum - b(c);
  }
  Scalar bound_slack(Scalar umax, int m, int c) const {
    const Scalar bound = bound_value(umax, m, c);
    return (c - m) % 2 == 0 ? u_((c - m) / 2) - bound : bound - u_((c - m) / 2);
  }
  // The bound of constraint c ≥ m: lower_k (or −umax), then upper_k (or umax).
  Scalar bound_value(Scalar umax, int m, int c) const {
    const int k = (c - m) / 2;
    if (lower_) return (c - m) % 2 == 0 ? lower_[k] : upper_[k];
    return (c - m) % 2 == 0 ? -umax : umax;
  }
  // Row c, with raw = a_cᵀu − b_c: violated beyond the tolerance
  // τ(1 + |b̂| + ‖u‖∞) of its normalised form (b̂ = b/‖a‖), that is
  //   excess = −raw − τ|b| > τ‖a‖(1 + ‖u‖∞),
  // compared squared (no root; a division only for a violated row). A row
  // within τ|b| of its bound — every active one — is decided without ‖a‖,
  // and the decision does not depend on the sign of a slack's rounding (a
  // branch on it, unpredictable, costs more than the arithmetic). Data that
  // would leave the squares' range, non-finite data and zero rows take
  // careful_violated().
  bool row_violated(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax, int c,
                    Scalar raw, Scalar& key) const {
    const Scalar excess = -raw - kTolerance * std::abs(b(c));
    if (excess <= 0 && excess > -kInfinity) return false;
    if (excess > 0 && excess < kHuge && raw > -kHuge) {
      const Scalar sq = squared_norm(A, c);
      const Scalar t = kTolerance * (1 + u_scale());
      const Scalar threshold = t * t * sq;
      if (sq > 0 && threshold < kInfinity) {
        if (!(excess * excess > threshold)) return false;
        key = raw * raw / sq;
        return true;
      }
    }
    return careful_violated(A, b, umax, c, raw, key);
  }
  EIGEN_DONT_INLINE bool careful_violated(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b,
                                          Scalar umax, int c, Scalar raw, Scalar& key) const {
    const Scalar s = unit_row_slack(A, b, c, raw, row_scale(A, c));
    if (invalid_ || !(s < 0 && s < -tolerance(A, b, umax, c))) return false;
    key = s * s;
    return true;
  }
  // The slack of row c's normalised form, from raw = a_cᵀu − b_c and scale =
  // 1/‖a_c‖ (0 for a zero row: then raw, −b, stays; violated, it is refused
  // as dependent, which proves infeasibility). When raw is not finite, the
  // product is formed scaled; a non-finite b_c sets invalid_.
  Scalar unit_row_slack(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, int c,
                        Scalar raw, Scalar scale) const {
    if (raw > -kInfinity && raw < kInfinity) return scale > 0 ? raw * scale : raw;
    if (!std::isfinite(b(c))) invalid_ = true;
    if (invalid_ || !(scale > 0)) return Scalar(0);
    return (A.row(c) * scale).dot(u_) - b(c) * scale;
  }
  // The slack of n_pᵀu ≥ p_scale_·b_p, the constraint being added (any sign).
  Scalar normal_slack(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax,
                      int c) const {
    const int m = static_cast<int>(A.rows());
    if (c >= m) return bound_slack(umax, m, c);
    return unit_row_slack(A, b, c, raw_slack(A, b, c), p_scale_);
  }

  // Rounding in a normalised slack is about ε·(|b̂| + ‖u‖).
  Scalar tolerance(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const ScalarVector>& b, Scalar umax,
                   int c) const {
    Scalar bound;
    if (c < b.size()) {
      const Scalar scale = row_scale(A, c);
      bound = scale > 0 ? b(c) * scale : Scalar(0);
    } else {
      bound = bound_value(umax, static_cast<int>(b.size()), c);
    }
    return kTolerance * (1 + std::abs(bound) + u_scale());
  }
  // The normal n_p of the constraint p being added: its row as given when
  // ‖a_p‖² is in (kSquaresLow, kSquaresHigh) (every product of the step
  // stays in range; the step's decisions take ‖n_p‖ into account), else
  // a_p/‖a_p‖ (0 for a zero row). Not dividing by ‖a_p‖ keeps a square root
  // and a division off the step's critical path (u waits on z, not on the
  // comparisons that use ‖n_p‖).
  void choose_normal(const Eigen::Ref<const RowMatrix>& A, int p) {
    p_scale_ = p_squared_norm_ = p_norm_ = Scalar(1);
    if (p >= A.rows()) return;
    const Scalar sq = squared_norm(A, p);
    if (sq > 0) {
      p_squared_norm_ = sq;
      p_norm_ = std::sqrt(sq);
      return;
    }
    p_scale_ = row_scale(A, p);
    if (p_scale_ == 0) p_squared_norm_ = p_norm_ = Scalar(0);
  }
  // The normal n_p of constraint c (the chosen p) into `out`.
  void normal(const Eigen::Ref<const RowMatrix>& A, int c, Vector& out) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) {
      const Scalar* row = row_data(A, c);
      scaled(row, p_scale_, out.data(), n_);
    } else {
      for (int i = 0; i < n_; ++i) out(i) = Scalar(0);
      out((c - m) / 2) = (c - m) % 2 == 0 ? Scalar(1) : Scalar(-1);
    }
  }
  // d₁ = Q₁ᵀ n_p and z = n_p − Q₁ d₁ by classical Gram–Schmidt, repeated once
  // (CGS2, Giraud et al. 2005) unless the first pass kept ‖z‖ ≥ ‖n_p‖/√2:
  // then z is already orthogonal to Q₁ to rounding (Kahan's criterion, "twice
  // is enough": Parlett, The Symmetric Eigenvalue Problem, §6.9). n_p is a row as
  // given or a unit vector (or zero).
  void project(const Eigen::Ref<const RowMatrix>& A, int p) {
    normal(A, p, z_);
    if (q_ == 0) return;
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < q_; ++j) {
        const Scalar* q = J_.col(j).data();
        const Scalar c = dot(q, z_.data(), n_);
        d_(j) = pass == 0 ? c : d_(j) + c;
        axpy(-c, q, z_.data(), n_);
      }
      if (pass == 0 && dot(z_.data(), z_.data(), n_) >= Scalar(0.5) * p_squared_norm_) return;
    }
  }
  Scalar normal_dot(const Eigen::Ref<const RowMatrix>& A, int c, const Vector& v) const {
    const int m = static_cast<int>(A.rows());
    if (c < m) return dot(row_data(A, c), v.data(), n_) * p_scale_;
    const int k = (c - m) / 2;
    return (c - m) % 2 == 0 ? v(k) : -v(k);
  }

  // Rotate columns (i, j) of Q₁ by (c, s): Q' = Q·G, G = [[c, −s], [s, c]].
  void rotate_j(int i, int j, Scalar c, Scalar s) {
    for (int row = 0; row < n_; ++row) {
      const Scalar a = J_(row, i), bb = J_(row, j);
      J_(row, i) = c * a + s * bb;
      J_(row, j) = -s * a + c * bb;
    }
  }

  // Adds constraint p: Q₁ gains z/‖z‖ (z from project()), R the column
  // [d₁; ‖z‖]. Fails on a normal dependent on the active ones.
  bool add(int p, Scalar lambda_p) {
    const Scalar norm = std::sqrt(dot(z_.data(), z_.data(), n_));
    // q = n normals span the space: a further one depends on them whatever
    // rounding left in z (and Q₁ has no column for it: memory stays safe).
    if (norm <= kEpsilon * p_norm_ || q_ == n_) return false;
    const Scalar inverse = 1 / norm;
    for (int i = 0; i < n_; ++i) J_(i, q_) = z_(i) * inverse;
    for (int i = 0; i < q_; ++i) R_(i, q_) = d_(i);
    R_(q_, q_) = norm;
    diagonal_inverse_(q_) = inverse;
    active_(q_) = p;
    active_norm_(q_) = p_norm_;
    lambda_(q_) = lambda_p;
    ++q_;
    return true;
  }

  // Removes active constraint k and restores R to triangular form.
  void remove(int k) {
    for (int j = k; j + 1 < q_; ++j) {
      active_(j) = active_(j + 1);
      active_norm_(j) = active_norm_(j + 1);
      lambda_(j) = lambda_(j + 1);
      for (int i = 0; i <= j + 1; ++i) R_(i, j) = R_(i, j + 1);
    }
    --q_;
    for (int j = k; j < q_; ++j) {
      const Scalar a = R_(j, j), bb = R_(j + 1, j);
      const Scalar h = std::hypot(a, bb);
      if (h == 0) continue;
      const Scalar c = a / h, s = bb / h;
      for (int l = j; l < q_; ++l) {
        const Scalar x = R_(j, l), y = R_(j + 1, l);
        R_(j, l) = c * x + s * y;
        R_(j + 1, l) = -s * x + c * y;
      }
      rotate_j(j, j + 1, c, s);
    }
    for (int j = k; j < q_; ++j) diagonal_inverse_(j) = 1 / R_(j, j);
  }

  int n_ = 0;         // variables of the current solve
  int capacity_ = 0;  // variables of setup()
  int q_ = 0;
  int iterations_ = 0;
  int max_iterations_ = 10000;
  int warm_count_ = 0;
  Square J_, R_;
  Vector u_, d_, z_, r_, lambda_;
  Vector active_norm_;       // ‖n_j‖ of each active normal (the step's thresholds are relative to it)
  Vector diagonal_inverse_;  // 1 / R_(j, j): back substitution by multiplications
  IndexVector active_, warm_;
  // Sparse row index (empty unless setup() was given capacities).
  Eigen::Matrix<int, Eigen::Dynamic, 1> row_start_, columns_;
  ScalarVector values_;
  bool sparse_ = false;
  // Per-row squared norms of the current solve, and the rows that have one.
  mutable Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1> squared_norm_;  // −1: not computed
  mutable Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1> scaled_rows_;
  mutable int scaled_count_ = 0;
  mutable int runner_up_ = -1;    // the last scan's second most violated constraint (−1: none)
  mutable bool invalid_ = false;  // a row met so far had NaN or ±inf
  int stored_rows_ = 0;
  mutable Scalar u_scale_ = -1;  // ‖u‖∞ when known, −1 after u changed (tolerances need it rarely)
  // The constraint being added: n_p = p_scale_·a_p, ‖n_p‖² and ‖n_p‖ (all 1 for a bound).
  Scalar p_scale_ = 1, p_squared_norm_ = 1, p_norm_ = 1;
  const Scalar* lower_ = nullptr;  // per-variable bounds of the current solve, or null
  const Scalar* upper_ = nullptr;
};

}  // namespace ltl2cbf::rt
