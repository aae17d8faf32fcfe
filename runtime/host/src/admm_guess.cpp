#include "ltl2cbf_rt/host/admm_guess.hpp"

#include <cholmod.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace ltl2cbf::rt::host {
namespace {

// CHOLMOD's workspace and what it allocated, freed on every path.
struct Cholmod {
  cholmod_common cm;
  cholmod_sparse* At = nullptr;
  cholmod_factor* L = nullptr;
  cholmod_dense *B = nullptr, *X = nullptr, *Y = nullptr, *E = nullptr;
  Cholmod() {
    cholmod_start(&cm);
    cm.print = 0;
    cm.error_handler = nullptr;
    cm.supernodal = CHOLMOD_SIMPLICIAL;  // small factors, solved many times: no supernodal overhead
  }
  ~Cholmod() {
    for (cholmod_dense** d : {&B, &X, &Y, &E})
      if (*d) cholmod_free_dense(d, &cm);
    if (L) cholmod_free_factor(&L, &cm);
    if (At) cholmod_free_sparse(&At, &cm);
    cholmod_finish(&cm);
  }
};

// The iteration's state over the taken rows (the columns of Aᵀ, CHOLMOD's
// matrix) in OSQP's signs: z = Au projected on z ≥ b, y ≤ 0 on active rows.
class Admm {
 public:
  Admm(const CsrView& A, const double* b, const double* f, const AdmmGuessOptions& options)
      : A_(A), b_(b), f_(f, A.cols), options_(options) {
    for (int i = 0; i < A.rows; ++i) {
      const int width = A.rowptr[i + 1] - A.rowptr[i];
      if (width > 0 && width <= options.max_row_width) taken_.push_back(i);
    }
    m_ = static_cast<int>(taken_.size());
    lo_.resize(m_);
    for (int j = 0; j < m_; ++j) lo_(j) = b[taken_[static_cast<std::size_t>(j)]];
    u_ = Eigen::VectorXd::Zero(A.cols);
    z_ = y_ = Eigen::VectorXd::Zero(m_);
    active_.assign(static_cast<std::size_t>(m_), 0);
  }

  /// Factors (1 + σ)I + ρAᵀA = ρ(AᵀA + βI) (CHOLMOD factors Aᵀ(Aᵀ)ᵀ + βI).
  bool factor() {
    const int n = A_.cols;
    std::size_t nnz = 0;
    for (const int i : taken_) nnz += static_cast<std::size_t>(A_.rowptr[i + 1] - A_.rowptr[i]);
    c_.At = cholmod_allocate_sparse(static_cast<std::size_t>(n), static_cast<std::size_t>(m_), nnz, 0, 1, 0,
                                    CHOLMOD_REAL, &c_.cm);
    c_.B = cholmod_allocate_dense(static_cast<std::size_t>(n), 1, static_cast<std::size_t>(n), CHOLMOD_REAL, &c_.cm);
    if (!c_.At || !c_.B) return false;
    p_ = static_cast<int*>(c_.At->p);
    rows_ = static_cast<int*>(c_.At->i);
    x_ = static_cast<double*>(c_.At->x);
    p_[0] = 0;
    for (int j = 0; j < m_; ++j) {
      const int i = taken_[static_cast<std::size_t>(j)];
      int at = p_[j];
      for (int e = A_.rowptr[i]; e < A_.rowptr[i + 1]; ++e, ++at) {
        rows_[at] = A_.colidx[e];
        x_[at] = A_.values[e];
      }
      p_[j + 1] = at;
    }
    double beta[2] = {(1 + options_.sigma) / options_.rho, 0};
    c_.L = cholmod_analyze(c_.At, &c_.cm);
    return c_.L && cholmod_factorize_p(c_.At, beta, nullptr, 0, c_.L, &c_.cm) && c_.cm.status == CHOLMOD_OK;
  }

  /// One iteration; false when CHOLMOD fails. `settled`: the residuals are
  /// within tolerance or the guess has not changed for `settle` iterations.
  bool iterate(bool& settled) {
    const double rho = options_.rho, sigma = options_.sigma, alpha = options_.relaxation;
    // ((1 + σ)I + ρAᵀA) ũ = σu − f + Aᵀ(ρz − y), solved as (AᵀA + βI) ũ = (…)/ρ.
    Eigen::Map<Eigen::VectorXd> rhs(static_cast<double*>(c_.B->x), A_.cols);
    rhs = sigma * u_ - f_;
    for (int j = 0; j < m_; ++j) add_row(rhs, j, rho * z_(j) - y_(j));
    rhs /= rho;
    if (!cholmod_solve2(CHOLMOD_A, c_.L, c_.B, nullptr, &c_.X, nullptr, &c_.Y, &c_.E, &c_.cm)) return false;
    const Eigen::Map<const Eigen::VectorXd> tilde(static_cast<const double*>(c_.X->x), A_.cols);
    bool changed = false;
    for (int j = 0; j < m_; ++j) {
      const double relaxed = alpha * row_times(tilde, j) + (1 - alpha) * z_(j);
      const double next = std::max(lo_(j), relaxed + y_(j) / rho);
      y_(j) += rho * (relaxed - next);
      z_(j) = next;
      // Active when the slack is below the multiplier: OSQP's polishing
      // rule, which also takes rows active with a multiplier still small.
      const char now = z_(j) - lo_(j) < -y_(j);
      changed = changed || now != active_[static_cast<std::size_t>(j)];
      active_[static_cast<std::size_t>(j)] = now;
    }
    unchanged_ = changed ? 0 : unchanged_ + 1;
    u_ = alpha * tilde + (1 - alpha) * u_;
    settled = unchanged_ >= options_.settle || residuals_within_tolerance();
    return true;
  }

  /// The rows guessed active (sorted), with the wide rows violated at u.
  std::vector<int> guess() const {
    std::vector<int> rows;
    for (int j = 0; j < m_; ++j)
      if (active_[static_cast<std::size_t>(j)]) rows.push_back(taken_[static_cast<std::size_t>(j)]);
    for (int i = 0; i < A_.rows; ++i) {
      if (A_.rowptr[i + 1] - A_.rowptr[i] <= options_.max_row_width) continue;
      double s = 0;
      for (int e = A_.rowptr[i]; e < A_.rowptr[i + 1]; ++e) s += A_.values[e] * u_(A_.colidx[e]);
      if (s < b_[i]) rows.push_back(i);
    }
    std::sort(rows.begin(), rows.end());
    return rows;
  }

 private:
  template <class V>
  double row_times(const V& v, int j) const {
    double s = 0;
    for (int e = p_[j]; e < p_[j + 1]; ++e) s += x_[e] * v(rows_[e]);
    return s;
  }
  void add_row(Eigen::Map<Eigen::VectorXd>& v, int j, double scale) const {
    for (int e = p_[j]; e < p_[j + 1]; ++e) v(rows_[e]) += x_[e] * scale;
  }
  // ‖Au − z‖∞ and ‖u + f + Aᵀy‖∞ within tolerance.
  bool residuals_within_tolerance() {
    dual_ = u_ + f_;
    double primal = 0;
    for (int j = 0; j < m_; ++j) {
      primal = std::max(primal, std::abs(row_times(u_, j) - z_(j)));
      for (int e = p_[j]; e < p_[j + 1]; ++e) dual_(rows_[e]) += x_[e] * y_(j);
    }
    return primal < options_.tolerance && dual_.lpNorm<Eigen::Infinity>() < options_.tolerance;
  }

  const CsrView& A_;
  const double* b_;
  const Eigen::Map<const Eigen::VectorXd> f_;
  const AdmmGuessOptions& options_;
  std::vector<int> taken_;
  int m_ = 0, unchanged_ = 0;
  Eigen::VectorXd lo_, u_, z_, y_, dual_;
  std::vector<char> active_;
  Cholmod c_;
  int *p_ = nullptr, *rows_ = nullptr;
  double* x_ = nullptr;
};

}  // namespace

std::vector<int> admm_active_guess(const CsrView& A, const double* b, const double* f,
                                   const AdmmGuessOptions& options) {
  Admm admm(A, b, f, options);
  if (!admm.factor()) return {};
  bool settled = false;
  for (int it = 0; it < options.max_iterations && !settled; ++it)
    if (!admm.iterate(settled)) return {};
  return admm.guess();
}

}  // namespace ltl2cbf::rt::host
