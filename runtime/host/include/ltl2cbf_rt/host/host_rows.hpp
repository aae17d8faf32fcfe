// The executor's rows and solver on the host (rt::Executor's Rows backend,
// runtime/include/ltl2cbf_rt/dense_rows.hpp's interface), chosen by size:
// small teams keep the dense rows and IdentityQp (the firmware's, so host
// runs match them); from kSparseFromAgents agents on, rows are kept sparse
// (per-row entries, compressed into CSR for each solve) and solved by
// SparseQp (CHOLMOD). A dense matrix for 1000 robots would be 384 MB;
// the sparse rows are ~25 non-zeros per agent.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "ltl2cbf_rt/dense_rows.hpp"
#include "ltl2cbf_rt/host/sparse_qp.hpp"

namespace ltl2cbf::rt::host {

/// Teams of at least this many agents get the sparse path.
inline constexpr int kSparseFromAgents = 40;

template <int MaxRows, int MaxVars>
class HostRows {
  static_assert(MaxRows == Eigen::Dynamic && MaxVars == Eigen::Dynamic, "host plans are sized at run time");

 public:
  using Scalar = double;
  using RowVector = Eigen::VectorXd;
  using VarVector = Eigen::VectorXd;

  void setup(int vars, int capacity, int nonzeros) {
    sparse_ = vars - 3 >= 2 * kSparseFromAgents;  // state dim = 2 · agents; 3 slack columns
    vars_ = vars;
    if (!sparse_) {
      dense_.setup(vars, capacity, nonzeros);
      return;
    }
    rows_.assign(static_cast<std::size_t>(capacity), {});
    slot_.assign(static_cast<std::size_t>(vars), -1);
    slot_row_ = -1;
    qp_ = std::make_unique<SparseQp>();
  }
  bool sparse() const { return sparse_; }

  void clear_rows(int count) {
    if (!sparse_) return dense_.clear_rows(count);
    forget_slots();
    for (int r = 0; r < count; ++r) rows_[static_cast<std::size_t>(r)].clear();
  }
  void set(int r, int c, double v) {
    if (!sparse_) return dense_.set(r, c, v);
    entry(r, c) = v;
  }
  void add(int r, int c, double v) {
    if (!sparse_) return dense_.add(r, c, v);
    entry(r, c) += v;
  }
  /// Row r's columns [first, last) += scale · g[first .. last).
  void add_vector(int r, const double* g, int first, int last, double scale) {
    if (!sparse_) return dense_.add_vector(r, g, first, last, scale);
    for (int c = first; c < last; ++c)
      if (g[c] != 0) add(r, c, scale * g[c]);
  }
  double norm(int r, int n) const {
    if (!sparse_) return dense_.norm(r, n);
    double sum = 0;
    for (const auto& e : rows_[static_cast<std::size_t>(r)])
      if (e.first < n) sum += e.second * e.second;
    return std::sqrt(sum);
  }
  void divide(int r, int n, double d) {
    if (!sparse_) return dense_.divide(r, n, d);
    for (auto& e : rows_[static_cast<std::size_t>(r)])
      if (e.first < n) e.second /= d;
  }
  /// `columns`: the leading columns in use (the others are zero); the sparse
  /// solver skips zeros anyway and solves over all of them. `lower`, `upper`
  /// (`columns` values, or null): bounds on the variables, constraints
  /// rows + 2k and rows + 2k + 1 (dense_rows.hpp); the sparse solver gets them
  /// as rows after A's, their active ones reported under those indices.
  rt::QpStatus solve(int rows, int columns, const RowVector& b, const VarVector& f, const double* lower,
                     const double* upper, bool warm) {
    if (!sparse_) return dense_.solve(rows, columns, b, f, lower, upper, warm);
    forget_slots();  // (the rows are sorted below)
    rowptr_.assign(1, 0);
    colidx_.clear();
    values_.clear();
    for (int r = 0; r < rows; ++r) {
      auto& row = rows_[static_cast<std::size_t>(r)];
      std::sort(row.begin(), row.end());
      for (const auto& e : row)
        if (e.second != 0) {
          colidx_.push_back(e.first);
          values_.push_back(e.second);
        }
      rowptr_.push_back(static_cast<int>(colidx_.size()));
    }
    bounds_b_.assign(b.data(), b.data() + rows);
    bound_index_.clear();
    for (int c = 0; lower && upper && c < columns; ++c)
      for (int k = 0; k < 2; ++k) {
        const double bound = k == 0 ? lower[c] : -upper[c];               // u_c ≥ lower, −u_c ≥ −upper
        if (bound == -std::numeric_limits<double>::infinity()) continue;  // that side is unbounded
        colidx_.push_back(c);
        values_.push_back(k == 0 ? 1.0 : -1.0);
        rowptr_.push_back(static_cast<int>(colidx_.size()));
        bounds_b_.push_back(bound);
        bound_index_.push_back(rows + 2 * c + k);
      }
    const int total = rows + static_cast<int>(bound_index_.size());
    const CsrView A{total, vars_, rowptr_.data(), colidx_.data(), values_.data()};
    const rt::QpStatus status = qp_->solve(A, bounds_b_.data(), f.data(), 0.0, warm);
    active_.clear();
    for (const int r : qp_->active_rows())
      active_.push_back(r < rows ? r : bound_index_[static_cast<std::size_t>(r - rows)]);
    return status;
  }
  int active_count() const { return sparse_ ? static_cast<int>(active_.size()) : dense_.active_count(); }
  int active(int j) const { return sparse_ ? active_[static_cast<std::size_t>(j)] : dense_.active(j); }
  double solution(int c) const { return sparse_ ? qp_->solution()(c) : dense_.solution(c); }

 private:
  // Row r's entry for column c, made (0) when missing. The rows are written
  // one after another, so the columns of the row written last are indexed
  // (slot_): finding an entry costs O(1), not a scan of the row (a composite
  // reach row has an entry per goal's agent).
  double& entry(int r, int c) {
    auto& row = rows_[static_cast<std::size_t>(r)];
    if (r != slot_row_) {
      forget_slots();
      slot_row_ = r;
      for (std::size_t k = 0; k < row.size(); ++k) slot_[static_cast<std::size_t>(row[k].first)] = static_cast<int>(k);
    }
    int& k = slot_[static_cast<std::size_t>(c)];
    if (k < 0) {
      k = static_cast<int>(row.size());
      row.emplace_back(c, 0.0);
    }
    return row[static_cast<std::size_t>(k)].second;
  }
  void forget_slots() {
    if (slot_row_ < 0) return;
    for (const auto& e : rows_[static_cast<std::size_t>(slot_row_)]) slot_[static_cast<std::size_t>(e.first)] = -1;
    slot_row_ = -1;
  }

  bool sparse_ = false;
  int vars_ = 0;
  rt::DenseRows<Eigen::Dynamic, Eigen::Dynamic> dense_;
  std::vector<std::vector<std::pair<int, double>>> rows_;
  std::vector<int> slot_;  // per column: its entry's place in row slot_row_, or −1
  int slot_row_ = -1;
  std::vector<int> rowptr_, colidx_;
  std::vector<double> values_;
  std::vector<double> bounds_b_;  // b, then the bounds as rows' bounds
  std::vector<int> bound_index_;  // each bound row's constraint index (rows + 2k + side)
  std::vector<int> active_;       // active constraints of the last sparse solve
  std::unique_ptr<SparseQp> qp_;
};

}  // namespace ltl2cbf::rt::host
