// The executor's QP rows and solver, dense: rows in a fixed-capacity
// row-major matrix, solved by IdentityQp. The default for every plan and the
// only one on firmware (no heap with fixed capacities). Host executors of
// large teams use a sparse backend with the same interface
// (ltl2cbf/sim/host_rows.hpp): rows are built through these calls only.
//
// Rows are written fresh (clear_row, then set/add); columns [0, n) are the
// inputs, [n, n + slacks) the relaxation slacks. `Scalar`: double, or float
// for single-precision FPUs (DenseRowsFloat). C++17, Eigen only.
#pragma once

#include <Eigen/Core>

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
    if (nonzeros > 0) qp_.setup(vars, capacity, nonzeros);
    else qp_.setup(vars, capacity);
    A_.resize(capacity, vars);
  }
  void clear_row(int r) { A_.row(r).setZero(); }
  void set(int r, int c, Scalar v) { A_(r, c) = v; }
  void add(int r, int c, Scalar v) { A_(r, c) += v; }
  /// Row r's first g.size() columns += scale · g.
  template <class V>
  void add_vector(int r, const V& g, Scalar scale) {
    A_.row(r).head(g.size()) += scale * g.transpose();
  }
  Scalar norm(int r, int n) const { return A_.row(r).head(n).norm(); }
  void divide(int r, int n, Scalar d) { A_.row(r).head(n) /= d; }
  /// Solves over the first `columns` columns (the others, zero in every
  /// row, are 0 in the solution: fewer dimensions, less work).
  QpStatus solve(int rows, int columns, const RowVector& b, const VarVector& f, bool warm) {
    return qp_.solve(A_.topLeftCorner(rows, columns), b.head(rows), f.head(columns), Scalar(0), warm);
  }
  int active_count() const { return qp_.active_count(); }
  int active(int j) const { return qp_.active(j); }
  Scalar solution(int c) const { return qp_.solution()(c); }

 private:
  IdentityQp<MaxVars, MaxRows, Scalar> qp_;
  RowMatrix A_;
};

template <int MaxRows, int MaxVars>
using DenseRows = BasicDenseRows<MaxRows, MaxVars, double>;
template <int MaxRows, int MaxVars>
using DenseRowsFloat = BasicDenseRows<MaxRows, MaxVars, float>;

}  // namespace ltl2cbf::rt
