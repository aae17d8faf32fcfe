// The executor's QP rows and solver, dense: rows in a fixed-capacity
// row-major matrix, solved by IdentityQp. The default for every plan and the
// only one on firmware (no heap with fixed capacities). Host executors of
// large teams use a sparse backend with the same interface
// (ltl2cbf_rt/host/host_rows.hpp): rows are built through these calls only.
//
// Rows are written into cleared rows (clear_rows, then set/add); columns [0, n) are the
// inputs, [n, n + slacks) the relaxation slacks. `Scalar`: double, or float
// for single-precision FPUs (DenseRowsFloat). C++17, Eigen only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "ltl2cbf_rt/identity_qp.hpp"
#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

template <int MaxRows, int MaxVars, class ScalarType>
class BasicDenseRows {
 public:
  using Scalar = ScalarType;
  using RowMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, MaxRows, MaxVars>;
  using RowVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1>;
  using VarVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, MaxVars, 1>;

  /// `vars` columns, `capacity` rows; `nonzeros` > 0 lets the QP index A's
  /// non-zeros (host-sized teams). The only call that allocates (with Dynamic sizes).
  void setup(int vars, int capacity, int nonzeros) {
    if (nonzeros > 0)
      qp_.setup(vars, capacity, nonzeros);
    else
      qp_.setup(vars, capacity);
    A_.resize(capacity, vars);
  }
  /// Rows [0, count) to zero, every column: the executor clears the rows
  /// its last step wrote once, before writing new ones (one fill, not one
  /// per row).
  void clear_rows(int count) {
    // All bits zero is +0.0 in IEEE 754 float and double.
    if (count > 0) std::memset(A_.data(), 0, sizeof(Scalar) * static_cast<std::size_t>(count * A_.cols()));
  }
  void set(int r, int c, Scalar v) { A_(r, c) = v; }
  void add(int r, int c, Scalar v) { A_(r, c) += v; }
  /// Row r's columns [first, last) += scale · g[first .. last).
  void add_vector(int r, const Scalar* g, int first, int last, Scalar scale) {
    Scalar* row = row_data(r);
    for (int c = first; c < last; ++c) row[c] += scale * g[c];
  }
  /// ‖row r's first n columns‖ (a plain sum of squares: the executor's
  /// coefficients are gradients of barrier functions, far from overflow;
  /// an overflow gives inf, which the executor refuses).
  Scalar norm(int r, int n) const {
    const Scalar* row = A_.data() + static_cast<Eigen::Index>(r) * A_.cols();
    Scalar sum = 0;
    for (int c = 0; c < n; ++c) sum += row[c] * row[c];
    return std::sqrt(sum);
  }
  void divide(int r, int n, Scalar d) {
    Scalar* row = row_data(r);
    for (int c = 0; c < n; ++c) row[c] /= d;
  }
  /// Solves over the first `columns` columns (the others, zero in every
  /// row, are 0 in the solution: fewer dimensions, less work), with
  /// lower[k] ≤ u_k ≤ upper[k] when both are given (`columns` values each;
  /// the constraints after the rows: rows + 2k and rows + 2k + 1).
  QpStatus solve(int rows, int columns, const RowVector& b, const VarVector& f, const Scalar* lower,
                 const Scalar* upper, bool warm) {
    using Qp = IdentityQp<MaxVars, MaxRows, Scalar>;
    const Eigen::Ref<const typename Qp::RowMatrix> A = A_.topLeftCorner(rows, columns);
    const Eigen::Ref<const typename Qp::ScalarVector> bh = b.head(rows), fh = f.head(columns);
    return lower && upper ? qp_.solve(A, bh, fh, lower, upper, warm) : qp_.solve(A, bh, fh, Scalar(0), warm);
  }
  int active_count() const { return qp_.active_count(); }
  int active(int j) const { return qp_.active(j); }
  Scalar solution(int c) const { return qp_.solution()(c); }

 private:
  // Row r's address: plain loops over it (Eigen's row blocks cost a call each in -Os builds).
  Scalar* row_data(int r) { return A_.data() + static_cast<Eigen::Index>(r) * A_.cols(); }

  IdentityQp<MaxVars, MaxRows, Scalar> qp_;
  RowMatrix A_;
};

template <int MaxRows, int MaxVars>
using DenseRows = BasicDenseRows<MaxRows, MaxVars, double>;
template <int MaxRows, int MaxVars>
using DenseRowsFloat = BasicDenseRows<MaxRows, MaxVars, float>;

}  // namespace ltl2cbf::rt
