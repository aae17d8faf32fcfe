// The executor's QP rows and solver, dense: rows in a fixed-capacity
// row-major matrix, solved by IdentityQp. The default for every plan and the
// only one on firmware (no heap with fixed capacities). Host executors of
// large teams use a sparse backend with the same interface
// (ltl2cbf/sim/host_rows.hpp): rows are built through these calls only.
//
// Rows are written fresh (clear_row, then set/add); columns [0, n) are the
// inputs, [n, n + slacks) the relaxation slacks. C++17, Eigen only.
#pragma once

#include <Eigen/Core>

#include "ltl2cbf_rt/identity_qp.hpp"
#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

template <int MaxRows, int MaxVars>
class DenseRows {
 public:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, MaxRows, MaxVars>;
  using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1>;
  using VarVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxVars, 1>;

  /// `vars` columns, `capacity` rows; `nonzeros` > 0 lets the QP index A's
  /// non-zeros (host-sized teams). The only call that allocates (with Dynamic sizes).
  void setup(int vars, int capacity, int nonzeros) {
    if (nonzeros > 0) qp_.setup(vars, capacity, nonzeros);
    else qp_.setup(vars, capacity);
    A_.resize(capacity, vars);
  }
  void clear_row(int r) { A_.row(r).setZero(); }
  void set(int r, int c, double v) { A_(r, c) = v; }
  void add(int r, int c, double v) { A_(r, c) += v; }
  /// Row r's first g.size() columns += scale · g.
  template <class V>
  void add_vector(int r, const V& g, double scale) {
    A_.row(r).head(g.size()) += scale * g.transpose();
  }
  double norm(int r, int n) const { return A_.row(r).head(n).norm(); }
  void divide(int r, int n, double d) { A_.row(r).head(n) /= d; }
  bool finite(int rows) const { return A_.topRows(rows).allFinite(); }
  QpStatus solve(int rows, const RowVector& b, const VarVector& f, bool warm) {
    return qp_.solve(A_.topRows(rows), b.head(rows), f, 0.0, warm);
  }
  int active_count() const { return qp_.active_count(); }
  int active(int j) const { return qp_.active(j); }
  double solution(int c) const { return qp_.solution()(c); }

 private:
  IdentityQp<MaxVars, MaxRows> qp_;
  RowMatrix A_;
};

}  // namespace ltl2cbf::rt
