// A guess of the active set of the control-step QP
//
//   minimise ½‖u‖² + fᵀu   subject to   A u ≥ b
//
// for SparseQp's cold starts (no previous step to start from): the
// alternating direction method of multipliers as OSQP runs it (Stellato,
// Banjac, Goulart, Bemporad & Boyd, "OSQP: an operator splitting solver for
// quadratic programs", Math. Prog. Comp. 12, 2020), to a loose tolerance,
// with one sparse Cholesky factorisation of (1 + σ)I + ρAᵀA by CHOLMOD. The
// primal-dual active-set iteration from the empty set takes every row
// violated at u = −f at once, overshoots and, on a crowd, oscillates; from
// this guess it needs a few iterations, as from the previous step's set.
// The guess need not be right: SparseQp certifies whatever it returns.
#pragma once

#include <vector>

#include "ltl2cbf_rt/host/sparse_qp.hpp"

namespace ltl2cbf::rt::host {

struct AdmmGuessOptions {
  int max_iterations = 400;
  int settle = 40;          ///< stop once the guess has not changed for this many iterations
  double tolerance = 1e-5;  ///< on the primal and dual residuals (∞-norms, units of u: rows are unit vectors)
  double rho = 1.0, sigma = 1e-6, relaxation = 1.6;  ///< OSQP's ρ, σ and α
  /// Rows of more non-zeros stay out of the iteration (each would fill AᵀA);
  /// those violated at its u are in the guess.
  int max_row_width = 16;
};

/// Preconditions: A's rows are unit vectors or empty (an empty row always
/// holds: b = −∞ in effect), b and f finite, with A.rows and A.cols values.
/// Returns the rows guessed active, sorted; empty when CHOLMOD cannot
/// factor (the caller starts from the empty set as before).
std::vector<int> admm_active_guess(const CsrView& A, const double* b, const double* f,
                                   const AdmmGuessOptions& options = {});

}  // namespace ltl2cbf::rt::host
