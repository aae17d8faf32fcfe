// The control-step QP for large teams, on the host: the same problem as the
// runtime's IdentityQp,
//
//   minimise ½‖u‖² + fᵀu   subject to   A u ≥ b,   −umax ≤ u_k ≤ umax (optional),
//
// with A sparse (CSR: collision, speed and workspace rows touch 2–4 inputs).
// With H = I the optimum for an active set W is u = −f + A_Wᵀλ with
// (A_W A_Wᵀ) λ = b_W + A_W f; the method is a primal-dual active-set
// iteration (Hintermüller, Ito & Kunisch, "The primal-dual active set
// strategy as a semismooth Newton method", SIAM J. Optim. 13, 2003) started
// from the previous step's active set (on a cold start of a problem of more
// than a few hundred rows, and again before giving up, from an ADMM guess:
// admm_guess.hpp), each iteration one sparse Cholesky
// factorisation of A_W A_Wᵀ by CHOLMOD (SuiteSparse; AMD ordering), or a
// dense one for small W and for a nearly singular one CHOLMOD cannot factor
// (a pivoted LDLᵀ, which names every dependent row at once). A solution is returned only with its KKT
// certificate (λ ≥ 0, A u ≥ b within tolerance): exact like IdentityQp.
// When the iteration does not settle (it may cycle on degenerate steps) or
// the active rows are linearly dependent beyond what a few factorisations
// name (a relaxed step's: its slack columns barely tell them apart), the
// exact dual method (IdentityQp, Goldfarb–Idnani) solves the step, trying
// the ADMM guess's rows first. Host only: allocates, links CHOLMOD; the firmware keeps
// the dense IdentityQp.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt::host {

/// A sparse matrix in compressed rows: row i's entries are
/// colidx/values[rowptr[i] .. rowptr[i+1]).
struct CsrView {
  int rows = 0, cols = 0;
  const int* rowptr = nullptr;
  const int* colidx = nullptr;
  const double* values = nullptr;
};

struct SparseQpStats {
  int iterations = 0;      ///< active-set iterations of the last solve
  int factorizations = 0;  ///< sparse factorisations (CHOLMOD's) of active rows' Gram matrices
  bool guessed = false;    ///< the iteration started from the ADMM guess (admm_guess.hpp): cold, or after failing
  bool fell_back = false;  ///< the last solve needed the dual method
  /// Why: 1 the active rows' Gram matrix could not be factored, 2 the
  /// active set stopped changing short of optimal, 3 the iteration limit.
  int fallback_reason = 0;
  int active = 0;  ///< rows active at the solution (box rows included)
};

class SparseQp {
 public:
  SparseQp();
  ~SparseQp();
  SparseQp(const SparseQp&) = delete;
  SparseQp& operator=(const SparseQp&) = delete;

  /// Solves. `b` has A.rows values, `f` A.cols; umax > 0 adds the box. With
  /// `warm`, the previous solve's active set starts the iteration (same
  /// optimum; fewer iterations when few rows change between control steps).
  /// Non-finite data gives kInvalidInput; infeasible rows kInfeasible.
  rt::QpStatus solve(const CsrView& A, const double* b, const double* f, double umax, bool warm);
  const Eigen::VectorXd& solution() const { return u_; }
  const SparseQpStats& stats() const { return stats_; }
  /// The general rows (indices into A) active at the last solution, sorted; box rows not included.
  const std::vector<int>& active_rows() const { return active_rows_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::VectorXd u_;
  SparseQpStats stats_;
  std::vector<int> active_rows_;
};

}  // namespace ltl2cbf::rt::host
