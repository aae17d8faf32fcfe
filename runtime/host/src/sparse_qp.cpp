#include "ltl2cbf_rt/host/sparse_qp.hpp"

#include <cholmod.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>

#include "ltl2cbf_rt/host/admm_guess.hpp"
#include "ltl2cbf_rt/identity_qp.hpp"

namespace ltl2cbf::rt::host {
namespace {

// Active sets up to this size are factored densely (Eigen's LLT): below it
// CHOLMOD's analysis costs more than the dense flops.
constexpr int kDenseLimit = 160;
// Up to this size a Gram matrix CHOLMOD finds singular is factored densely.
constexpr int kDenseRescueLimit = 400;
constexpr int kMaxIterations = 12;
// Factorisations one start of the iteration may spend on naming dependent rows, beyond one an iteration.
constexpr int kMaxRefactorings = 24;

}  // namespace

struct SparseQp::Impl {
  cholmod_common cm;
  // The rows as used: normalised (‖a_i‖ = 1), zero rows dropped, box rows appended.
  int n = 0, rows = 0;
  std::vector<int> rowptr, colidx;
  std::vector<double> values, b;
  std::vector<int> active, next;            // W (row indices), sorted
  std::vector<int> guess;                   // the ADMM guess of this solve (empty: none)
  std::vector<int> position;                // row → its place in W, or −1
  std::vector<std::vector<int>> by_column;  // per variable: positions in W of the rows that touch it
  Eigen::VectorXd lambda, residual;
  Eigen::MatrixXd gram;
  int last_rows = -1, last_n = -1;
  // The exact fallback: the dense dual method, on a dense copy of A.
  rt::IdentityQp<> dual;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense;
  bool dual_ready = false;

  Impl() {
    cholmod_start(&cm);
    cm.print = 0;
    cm.error_handler = nullptr;
  }
  ~Impl() { cholmod_finish(&cm); }

  /// The primal-dual iteration from W = `active`: true when it settles on a
  /// certified optimum (u, active), false when it needs the dual method
  /// (stats.fallback_reason says why).
  bool iterate(const double* f, const Eigen::Map<const Eigen::VectorXd>& fv, double bscale, Eigen::VectorXd& u,
               SparseQpStats& stats) {
    bool settled = false;
    int refactorings = 0;
    for (int it = 0; it < kMaxIterations; ++it) {
      ++stats.iterations;
      // Rows of W that depend on others leave it (their multiplier is 0;
      // the certificate below still checks them). CHOLMOD names one a
      // factorisation: a W with more (a relaxed step's, whose rows the slack
      // columns barely tell apart) goes to the dual method sooner.
      int found = Impl::kFailed;
      for (;;) {
        found = multipliers(f);
        if (found != Impl::kDependent || ++refactorings > kMaxRefactorings) break;
        std::sort(dependent.begin(), dependent.end(), std::greater<>());
        for (const int p : dependent) active.erase(active.begin() + p);
      }
      if (found != Impl::kMultipliers) {  // the dual method
        stats.fallback_reason = 1;
        break;
      }
      u = -fv;
      for (std::size_t p = 0; p < active.size(); ++p) {
        const int i = active[p];
        for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e)
          u(colidx[static_cast<std::size_t>(e)]) +=
              lambda(static_cast<Eigen::Index>(p)) * values[static_cast<std::size_t>(e)];
      }
      // Tolerances in the units of u (rows are unit vectors).
      const double tol_p = 1e-10 * (bscale + u.lpNorm<Eigen::Infinity>());
      const double tol_d = 1e-12 * (1 + (lambda.size() ? lambda.lpNorm<Eigen::Infinity>() : 0.0));
      for (std::size_t p = 0; p < active.size(); ++p)
        position[static_cast<std::size_t>(active[p])] = static_cast<int>(p);
      next.clear();
      bool optimal = true;
      for (int i = 0; i < rows; ++i) {
        const int p = position[static_cast<std::size_t>(i)];
        if (p >= 0) {
          const double l = lambda(p);
          if (l < -tol_d) optimal = false;
          if (l > tol_d) next.push_back(i);
          continue;
        }
        double r = -b[static_cast<std::size_t>(i)];
        for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e)
          r += values[static_cast<std::size_t>(e)] * u(colidx[static_cast<std::size_t>(e)]);
        if (r < -tol_p) {
          optimal = false;
          next.push_back(i);
        }
      }
      for (int i : active) position[static_cast<std::size_t>(i)] = -1;
      if (optimal) {
        settled = true;
        break;
      }
      if (next == active) {  // no progress: the dual method
        stats.fallback_reason = 2;
        break;
      }
      active.swap(next);
    }
    return settled;
  }

  /// What multipliers() found: the multipliers, rows of W that depend on
  /// the others (their positions in `dependent`; dropped by the caller), or a failure.
  static constexpr int kMultipliers = -1, kFailed = -2, kDependent = -3;
  std::vector<int> dependent;
  int factorizations = 0;  // of this solve (stats)

  /// λ for the active set: (A_W A_Wᵀ) λ = b_W + A_W f.
  int multipliers(const double* f) {
    const int k = static_cast<int>(active.size());
    lambda.resize(k);
    if (k == 0) return kMultipliers;
    Eigen::VectorXd rhs(k);
    for (int p = 0; p < k; ++p) {
      const int i = active[static_cast<std::size_t>(p)];
      double s = b[static_cast<std::size_t>(i)];
      for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e)
        s += values[static_cast<std::size_t>(e)] * f[colidx[static_cast<std::size_t>(e)]];
      rhs(p) = s;
    }
    if (k <= kDenseLimit) return dense_solve(rhs);
    ++factorizations;
    const int found = cholmod_solve_gram(rhs);
    // A singular or nearly singular A_W A_Wᵀ: CHOLMOD names at most one
    // dependent row per factorisation (or none it can blame); the pivoted
    // dense LDLᵀ names every one at once (or solves).
    return found != kMultipliers && k <= kDenseRescueLimit ? dense_solve(rhs) : found;
  }

  int dense_solve(const Eigen::VectorXd& rhs) {
    const int k = static_cast<int>(active.size());
    gram.setZero(k, k);
    for (auto& c : by_column) c.clear();
    for (int p = 0; p < k; ++p) {
      const int i = active[static_cast<std::size_t>(p)];
      for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e)
        by_column[static_cast<std::size_t>(colidx[static_cast<std::size_t>(e)])].push_back(p);
    }
    // G_pq = Σ over shared variables of a_p·a_q: walk each row's variables' lists.
    std::vector<double> value_at(static_cast<std::size_t>(n), 0.0);
    for (int p = 0; p < k; ++p) {
      const int i = active[static_cast<std::size_t>(p)];
      for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e) {
        const int c = colidx[static_cast<std::size_t>(e)];
        const double v = values[static_cast<std::size_t>(e)];
        for (int q : by_column[static_cast<std::size_t>(c)]) {
          if (q > p) break;
          const int j = active[static_cast<std::size_t>(q)];
          for (int g = rowptr[static_cast<std::size_t>(j)]; g < rowptr[static_cast<std::size_t>(j) + 1]; ++g)
            if (colidx[static_cast<std::size_t>(g)] == c) gram(p, q) += v * values[static_cast<std::size_t>(g)];
        }
      }
    }
    // Unit rows give a unit diagonal: a tiny pivot means a dependent row.
    Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt(gram);
    if (llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 1e-6) {
      lambda = llt.solve(rhs);
      return lambda.allFinite() ? kMultipliers : kFailed;
    }
    // Which row: the pivoted LDLᵀ puts dependent rows last, with D ≈ 0.
    Eigen::LDLT<Eigen::MatrixXd, Eigen::Lower> ldlt(gram.selfadjointView<Eigen::Lower>());
    std::vector<int> order(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) order[static_cast<std::size_t>(i)] = i;
    const auto& t = ldlt.transpositionsP();
    for (int i = 0; i < k; ++i)
      std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(t.coeff(i))]);
    const Eigen::VectorXd d = ldlt.vectorD();
    dependent.clear();
    for (int i = k - 1; i >= 0; --i)
      if (!(d(i) > 1e-12)) dependent.push_back(order[static_cast<std::size_t>(i)]);
    if (!dependent.empty()) return kDependent;
    // Independent rows after all (the unpivoted LLT met a small pivot the
    // pivoted LDLT avoids): its solution.
    if (ldlt.info() != Eigen::Success) return kFailed;
    lambda = ldlt.solve(rhs);
    return lambda.allFinite() ? kMultipliers : kFailed;
  }

  int cholmod_solve_gram(const Eigen::VectorXd& rhs) {
    const int k = static_cast<int>(active.size());
    // A_W as a k × n matrix in compressed columns; CHOLMOD factors A_W A_Wᵀ.
    std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
    std::size_t nnz = 0;
    for (int i : active)
      for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e, ++nnz)
        ++count[static_cast<std::size_t>(colidx[static_cast<std::size_t>(e)]) + 1];
    cholmod_sparse* S = cholmod_allocate_sparse(static_cast<std::size_t>(k), static_cast<std::size_t>(n), nnz, 1, 1, 0,
                                                CHOLMOD_REAL, &cm);
    if (!S) return kFailed;
    int* Sp = static_cast<int*>(S->p);
    int* Si = static_cast<int*>(S->i);
    double* Sx = static_cast<double*>(S->x);
    for (int c = 0; c < n; ++c) count[static_cast<std::size_t>(c) + 1] += count[static_cast<std::size_t>(c)];
    for (int c = 0; c <= n; ++c) Sp[c] = count[static_cast<std::size_t>(c)];
    for (int p = 0; p < k; ++p) {
      const int i = active[static_cast<std::size_t>(p)];
      for (int e = rowptr[static_cast<std::size_t>(i)]; e < rowptr[static_cast<std::size_t>(i) + 1]; ++e) {
        const int c = colidx[static_cast<std::size_t>(e)];
        const int at = count[static_cast<std::size_t>(c)]++;
        Si[at] = p;
        Sx[at] = values[static_cast<std::size_t>(e)];
      }
    }
    int result = kFailed;
    cholmod_factor* L = cholmod_analyze(S, &cm);
    if (L && cholmod_factorize(S, L, &cm) && L->minor < static_cast<std::size_t>(k)) {
      // Not positive definite at pivot `minor` (in CHOLMOD's order): that row depends on earlier ones.
      dependent.assign(1, L->Perm ? static_cast<const int*>(L->Perm)[L->minor] : static_cast<int>(L->minor));
      result = kDependent;
    } else if (L && cm.status == CHOLMOD_OK && cholmod_rcond(L, &cm) > 1e-12) {
      cholmod_dense* B =
          cholmod_allocate_dense(static_cast<std::size_t>(k), 1, static_cast<std::size_t>(k), CHOLMOD_REAL, &cm);
      if (B) {
        std::copy(rhs.data(), rhs.data() + k, static_cast<double*>(B->x));
        cholmod_dense* X = cholmod_solve(CHOLMOD_A, L, B, &cm);
        if (X) {
          const double* x = static_cast<const double*>(X->x);
          lambda = Eigen::Map<const Eigen::VectorXd>(x, k);
          result = lambda.allFinite() ? kMultipliers : kFailed;
          cholmod_free_dense(&X, &cm);
        }
        cholmod_free_dense(&B, &cm);
      }
    }
    if (L) cholmod_free_factor(&L, &cm);
    cholmod_free_sparse(&S, &cm);
    return result;
  }
};

SparseQp::SparseQp() : impl_(std::make_unique<Impl>()) {}
SparseQp::~SparseQp() = default;

rt::QpStatus SparseQp::solve(const CsrView& A, const double* b, const double* f, double umax, bool warm) {
  Impl& s = *impl_;
  stats_ = {};
  active_rows_.clear();
  const int m = A.rows, n = A.cols;
  if (m < 0 || n <= 0 || std::isnan(umax)) return rt::QpStatus::kInvalidInput;
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(f[k])) return rt::QpStatus::kInvalidInput;
  for (int i = 0; i < m; ++i)
    if (!std::isfinite(b[i])) return rt::QpStatus::kInvalidInput;
  for (int e = 0; e < A.rowptr[m]; ++e)
    if (!std::isfinite(A.values[e])) return rt::QpStatus::kInvalidInput;
  const bool box = umax > 0 && std::isfinite(umax);
  // Rows as used: each normalised by its norm (computed without overflow).
  s.n = n;
  s.rowptr.assign(1, 0);
  s.colidx.clear();
  s.values.clear();
  s.b.clear();
  for (int i = 0; i < m; ++i) {
    double big = 0;
    for (int e = A.rowptr[i]; e < A.rowptr[i + 1]; ++e) big = std::max(big, std::abs(A.values[e]));
    double norm = 0;
    if (big > 0) {
      for (int e = A.rowptr[i]; e < A.rowptr[i + 1]; ++e) norm += (A.values[e] / big) * (A.values[e] / big);
      norm = big * std::sqrt(norm);
    }
    if (!(norm > 0)) {
      if (b[i] > 0) return rt::QpStatus::kInfeasible;  // 0 ≥ b fails
      s.b.push_back(-1e300);                           // keeps row numbering: a row that always holds
      s.rowptr.push_back(static_cast<int>(s.colidx.size()));
      continue;
    }
    for (int e = A.rowptr[i]; e < A.rowptr[i + 1]; ++e) {
      s.colidx.push_back(A.colidx[e]);
      s.values.push_back(A.values[e] / norm);
    }
    s.b.push_back(b[i] / norm);
    s.rowptr.push_back(static_cast<int>(s.colidx.size()));
  }
  if (box)
    for (int k = 0; k < n; ++k)
      for (double sign : {1.0, -1.0}) {
        s.colidx.push_back(k);
        s.values.push_back(sign);
        s.b.push_back(-umax);
        s.rowptr.push_back(static_cast<int>(s.colidx.size()));
      }
  s.rows = static_cast<int>(s.b.size());
  s.by_column.resize(static_cast<std::size_t>(n));
  if (!warm || s.last_rows != s.rows || s.last_n != n) s.active.clear();
  s.last_rows = s.rows;
  s.last_n = n;
  s.position.assign(static_cast<std::size_t>(s.rows), -1);

  const Eigen::Map<const Eigen::VectorXd> fv(f, n);
  double bscale = 1;
  for (double v : s.b) bscale = std::max(bscale, v > -1e299 ? std::abs(v) : 0.0);
  // From ADMM's guess on a cold start of a large problem, and once more from
  // it before the dual method when the iteration from the previous (or the
  // empty) set fails. From the empty set the first iterate takes every row
  // violated at u = −f and, on a crowd, oscillates or meets a singular W.
  const bool large = s.rows > kDenseLimit;
  s.guess.clear();
  s.factorizations = 0;
  const auto start_from_guess = [&] {
    s.active = admm_active_guess(CsrView{s.rows, n, s.rowptr.data(), s.colidx.data(), s.values.data()}, s.b.data(), f);
    s.guess = s.active;
    stats_.guessed = true;
    stats_.fallback_reason = 0;
  };
  if (!warm && large) start_from_guess();
  bool settled = s.iterate(f, fv, bscale, u_, stats_);
  if (!settled && large && !stats_.guessed) {
    start_from_guess();
    settled = s.iterate(f, fv, bscale, u_, stats_);
  }
  stats_.factorizations = s.factorizations;
  if (settled) {
    stats_.active = static_cast<int>(s.active.size());
    active_rows_.clear();
    for (int i : s.active)
      if (i < m) active_rows_.push_back(i);
    return rt::QpStatus::kSolved;
  }
  // The exact dual method (Goldfarb–Idnani) on the problem as given.
  stats_.fell_back = true;
  if (stats_.fallback_reason == 0) stats_.fallback_reason = 3;
  if (!s.dual_ready || s.dense.rows() != m || s.dense.cols() != n) {
    s.dual.setup(n, m, A.rowptr[m]);
    s.dual_ready = true;
  }
  s.dense.setZero(m, n);
  for (int i = 0; i < m; ++i)
    for (int e = A.rowptr[i]; e < A.rowptr[i + 1]; ++e) s.dense(i, A.colidx[e]) = A.values[e];
  // The guess's rows first (the same optimum; each found by one row's test
  // instead of a scan of every row). Its rows are numbered as the dual's
  // constraints: A's, then the box's (u_k ≥ −umax, −u_k ≥ −umax).
  s.dual.suggest_start(s.guess.data(), static_cast<int>(s.guess.size()));
  const rt::QpStatus status =
      s.dual.solve(s.dense, Eigen::Map<const Eigen::VectorXd>(b, m), fv, box ? umax : 0.0, true);
  s.active.clear();
  if (status == rt::QpStatus::kSolved) {
    u_ = s.dual.solution();
    // Its active general rows start the next step (box rows are found again).
    for (int j = 0; j < s.dual.active_count(); ++j)
      if (s.dual.active(j) < m) s.active.push_back(s.dual.active(j));
    std::sort(s.active.begin(), s.active.end());
    stats_.active = s.dual.active_count();
  }
  active_rows_ = s.active;
  return status;
}

}  // namespace ltl2cbf::rt::host
