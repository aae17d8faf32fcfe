// IdentityQp against an independent reference: brute-force enumeration of
// the KKT conditions in long double for small n (every active set of at most
// n rows: u = −f + A_Sᵀλ, A_S u = b_S, λ ≥ 0, every row feasible). Random
// problems are generated well scaled, with a strictly feasible point (or a
// clear contradiction), then each row and its bound is multiplied by
// 10^U(−10, 10): the same problem, which the solver must answer the same.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "ltl2cbf_rt/identity_qp.hpp"

namespace ltl2cbf::rt {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;
using Long = long double;

struct Problem {
  Matrix A;
  Vector b, f;
  double umax = 0;  // > 0: the box |u_k| ≤ umax
  // Per-variable bounds lower ≤ u ≤ upper (±inf: that side free), in place
  // of the box when not empty.
  Vector lower, upper;
};

// Solves M y = r (k × k) by Gaussian elimination with partial pivoting;
// nothing when M is singular to long-double precision.
std::optional<std::vector<Long>> solve_dense(std::vector<std::vector<Long>> M, std::vector<Long> r) {
  const std::size_t k = r.size();
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t piv = c;
    for (std::size_t i = c + 1; i < k; ++i)
      if (std::fabs(M[i][c]) > std::fabs(M[piv][c])) piv = i;
    Long scale = 0;
    for (std::size_t j = 0; j < k; ++j) scale = std::max(scale, std::fabs(M[c][j]));
    if (!(std::fabs(M[piv][c]) > 1e-14L * (scale + 1e-300L))) return std::nullopt;
    std::swap(M[c], M[piv]);
    std::swap(r[c], r[piv]);
    for (std::size_t i = c + 1; i < k; ++i) {
      const Long q = M[i][c] / M[c][c];
      for (std::size_t j = c; j < k; ++j) M[i][j] -= q * M[c][j];
      r[i] -= q * r[c];
    }
  }
  std::vector<Long> y(k);
  for (std::size_t i = k; i-- > 0;) {
    Long s = r[i];
    for (std::size_t j = i + 1; j < k; ++j) s -= M[i][j] * y[j];
    y[i] = s / M[i][i];
  }
  return y;
}

// The optimum, or nothing when the constraints (rows, then the box) have no
// common point. Rows are normalised first (the reference's own choice).
std::optional<std::vector<Long>> reference(const Problem& p) {
  const int n = static_cast<int>(p.f.size());
  std::vector<std::vector<Long>> rows;
  std::vector<Long> bounds;
  for (int i = 0; i < p.A.rows(); ++i) {
    Long norm = 0;
    for (int j = 0; j < n; ++j) norm += static_cast<Long>(p.A(i, j)) * p.A(i, j);
    norm = std::sqrt(norm);
    if (norm == 0) {
      if (p.b(i) > 0) return std::nullopt;
      continue;
    }
    std::vector<Long> r(n);
    for (int j = 0; j < n; ++j) r[j] = p.A(i, j) / norm;
    rows.push_back(r);
    bounds.push_back(p.b(i) / norm);
  }
  if (p.umax > 0)
    for (int k = 0; k < n; ++k)
      for (int s : {1, -1}) {
        std::vector<Long> r(n, 0);
        r[k] = s;
        rows.push_back(r);
        bounds.push_back(-p.umax);
      }
  for (int k = 0; k < p.lower.size(); ++k)
    for (int s : {1, -1}) {
      const double bound = s > 0 ? p.lower(k) : -p.upper(k);
      if (std::isinf(bound)) continue;  // that side is free
      std::vector<Long> r(n, 0);
      r[k] = s;
      rows.push_back(r);
      bounds.push_back(bound);
    }
  const int m = static_cast<int>(rows.size());
  std::vector<int> set;
  std::optional<std::vector<Long>> found;
  // Every subset of at most n rows, by recursion.
  auto feasible = [&](const std::vector<Long>& u) {
    for (int i = 0; i < m; ++i) {
      Long s = -bounds[i];
      for (int j = 0; j < n; ++j) s += rows[i][j] * u[j];
      if (s < -1e-12L * (1 + std::fabs(bounds[i]))) return false;
    }
    return true;
  };
  std::function<void(int)> visit = [&](int next) {
    if (found) return;
    // Try the current set.
    const std::size_t k = set.size();
    std::vector<std::vector<Long>> M(k, std::vector<Long>(k));
    std::vector<Long> r(k);
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t c = 0; c < k; ++c)
        for (int j = 0; j < n; ++j) M[a][c] += rows[set[a]][j] * rows[set[c]][j];
      r[a] = bounds[set[a]];
      for (int j = 0; j < n; ++j) r[a] += rows[set[a]][j] * p.f(j);
    }
    if (auto lambda = k ? solve_dense(M, r) : std::optional<std::vector<Long>>(std::vector<Long>{})) {
      bool dual = true;
      for (Long l : *lambda) dual = dual && l >= -1e-12L;
      if (dual) {
        std::vector<Long> u(n);
        for (int j = 0; j < n; ++j) {
          u[j] = -static_cast<Long>(p.f(j));
          for (std::size_t a = 0; a < k; ++a) u[j] += rows[set[a]][j] * (*lambda)[a];
        }
        if (feasible(u)) {
          found = u;
          return;
        }
      }
    }
    if (static_cast<int>(k) == n) return;
    for (int i = next; i < m && !found; ++i) {
      set.push_back(i);
      visit(i + 1);
      set.pop_back();
    }
  };
  visit(0);
  return found;
}

struct Tally {
  int problems = 0, wrong = 0, false_infeasible = 0, false_feasible = 0, other = 0;
};

// One solve of p by `qp` (set up for p's n), compared with the reference.
void check_solve(IdentityQp<>& qp, const Problem& p, const std::optional<std::vector<Long>>& ref, bool warm, Tally& t,
                 const char* what) {
  ++t.problems;
  const QpStatus s = p.lower.size() ? qp.solve(p.A, p.b, p.f, p.lower.data(), p.upper.data(), warm)
                                    : qp.solve(p.A, p.b, p.f, p.umax, warm);
  if (!ref) {
    if (s == QpStatus::kSolved) {
      ++t.false_feasible;
      ADD_FAILURE() << what << ": solved an infeasible problem";
    } else if (s != QpStatus::kInfeasible) {
      ++t.other;
    }
    return;
  }
  if (s == QpStatus::kInfeasible) {
    ++t.false_infeasible;
    ADD_FAILURE() << what << ": called a feasible problem infeasible";
    return;
  }
  if (s != QpStatus::kSolved) {
    ++t.other;
    ADD_FAILURE() << what << ": status " << static_cast<int>(s);
    return;
  }
  Long err = 0, size = 1;
  for (int j = 0; j < p.f.size(); ++j) {
    err = std::max(err, std::fabs(static_cast<Long>(qp.solution()(j)) - (*ref)[j]));
    size = std::max(size, std::fabs((*ref)[j]));
  }
  if (err > 1e-8L * size) {
    ++t.wrong;
    ADD_FAILURE() << what << ": error " << static_cast<double>(err) << " (size " << static_cast<double>(size) << ")";
  }
}

// Solves p (cold, then warm from the cold solve's active set) and compares.
void check(const Problem& p, const std::optional<std::vector<Long>>& ref, Tally& t, const char* what) {
  IdentityQp<> qp;
  qp.setup(static_cast<int>(p.f.size()), static_cast<int>(p.A.rows()));
  for (bool warm : {false, true}) check_solve(qp, p, ref, warm, t, what);
}

Problem random_problem(std::mt19937_64& rng, bool infeasible) {
  std::uniform_int_distribution<int> nd(2, 4), md(1, 8);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> margin(0.01, 1.0), unit(0, 1);
  const int n = nd(rng), m = md(rng);
  Problem p;
  p.A.resize(m, n);
  p.b.resize(m);
  p.f.resize(n);
  Vector x0(n);
  for (int j = 0; j < n; ++j) x0(j) = g(rng);
  const double box = unit(rng);
  if (box < 0.3) {
    p.umax = x0.cwiseAbs().maxCoeff() + margin(rng);  // x0 inside the box too
  } else if (box < 0.6) {
    // Bounds around x0, some sides free (the executor's workspace bounds).
    p.lower.resize(n);
    p.upper.resize(n);
    const double inf = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      p.lower(j) = unit(rng) < 0.2 ? -inf : x0(j) - margin(rng);
      p.upper(j) = unit(rng) < 0.2 ? inf : x0(j) + margin(rng);
    }
  }
  for (int i = 0; i < m; ++i) {
    const double kind = unit(rng);
    if (i > 0 && kind < 0.1) {  // a duplicate
      p.A.row(i) = p.A.row(i - 1);
      p.b(i) = p.b(i - 1);
    } else if (i > 0 && kind < 0.2) {  // with the previous row, an equality through x0
      p.A.row(i) = -p.A.row(i - 1);
      p.b(i - 1) = p.A.row(i - 1).dot(x0);
      p.b(i) = -p.b(i - 1);
    } else if (kind < 0.25) {  // a zero row that holds
      p.A.row(i).setZero();
      p.b(i) = -margin(rng);
    } else {
      for (int j = 0; j < n; ++j) p.A(i, j) = g(rng);
      p.b(i) = p.A.row(i).dot(x0) - margin(rng);
    }
  }
  if (infeasible && p.lower.size() && unit(rng) < 0.3) {  // crossed bounds
    const int j = static_cast<int>(unit(rng) * n);
    if (std::isinf(p.lower(j))) p.lower(j) = x0(j);
    p.upper(j) = p.lower(j) - margin(rng);
  } else if (infeasible) {  // a row that contradicts row 0 (or the box)
    const int i = static_cast<int>(unit(rng) * m);
    if (p.A.row(i).norm() == 0) p.A.row(i) = Eigen::RowVectorXd::Unit(n, 0);
    p.A.conservativeResize(m + 1, n);
    p.b.conservativeResize(m + 1);
    p.A.row(m) = -p.A.row(i);
    p.b(m) = -p.b(i) + margin(rng);
  }
  for (int j = 0; j < n; ++j) p.f(j) = 3 * g(rng);
  return p;
}

Problem scaled(const Problem& p, std::mt19937_64& rng, double k) {
  std::uniform_real_distribution<double> e(-k, k);
  Problem q = p;
  for (int i = 0; i < q.A.rows(); ++i) {
    const double s = std::pow(10.0, e(rng));
    q.A.row(i) *= s;
    q.b(i) *= s;
  }
  return q;
}

TEST(QpProperty, RandomProblemsAtEveryRowScale) {
  std::mt19937_64 rng(20261215);
  Tally t;
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const bool contradict = trial % 4 == 3;
    const Problem p = random_problem(rng, contradict);
    const auto ref = reference(p);
    (ref ? feasible : infeasible) += 1;
    check(p, ref, t, "unscaled");
    for (double k : {6.0, 10.0}) check(scaled(p, rng, k), ref, t, k == 6 ? "scaled 1e±6" : "scaled 1e±10");
  }
  EXPECT_EQ(t.wrong, 0);
  EXPECT_EQ(t.false_infeasible, 0);
  EXPECT_EQ(t.false_feasible, 0);
  EXPECT_EQ(t.other, 0);
  EXPECT_GT(feasible, 2000);
  EXPECT_GT(infeasible, 800);
  std::printf("%d solves: %d feasible and %d infeasible problems, each unscaled and at 1e±6 and 1e±10, cold and warm\n",
              t.problems, feasible, infeasible);
}

// A control loop keeps one solver and hands it a new problem every step: the
// row scales kept for one solve must not leak into the next (rows change), nor
// must the previous active set (tried first when warm) change the answer.
TEST(QpProperty, OneSolverAcrossChangingProblems) {
  std::mt19937_64 rng(20261219);
  IdentityQp<> solvers[3];  // for n = 2, 3, 4
  for (int n = 2; n <= 4; ++n) solvers[n - 2].setup(n, 9);
  Tally t;
  for (int trial = 0; trial < 3000; ++trial) {
    const Problem p = scaled(random_problem(rng, trial % 5 == 4), rng, 10.0);
    check_solve(solvers[p.f.size() - 2], p, reference(p), trial % 3 != 0, t, "one solver, scaled 1e±10");
  }
  EXPECT_EQ(t.wrong + t.false_infeasible + t.false_feasible + t.other, 0);
}

// The float build (for single-precision FPUs) on the same random problems,
// their data rounded to float and the reference computed on the rounded data:
// answers within 1e-3 (relative to the solution's size) and no false verdict,
// unscaled and with rows scaled by powers of two up to 2^±20. (Scales that
// round differ: opposite rows, scaled apart and rounded to float, are rows
// 1e-8 apart in angle, which meet far away: a problem single precision
// cannot resolve, and the double test covers such scales.)
TEST(QpProperty, SinglePrecision) {
  using FloatQp = IdentityQp<Eigen::Dynamic, Eigen::Dynamic, float>;
  using FloatMatrix = FloatQp::RowMatrix;
  using FloatVector = FloatQp::ScalarVector;
  std::mt19937_64 rng(20261219);
  int problems = 0, wrong = 0, false_verdicts = 0, other = 0, feasible = 0;
  Long worst = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Problem p = random_problem(rng, trial % 4 == 3);
    if (trial % 2) {  // rows scaled by 2^k, |k| ≤ 20: exact, so opposite rows stay opposite after rounding
      std::uniform_int_distribution<int> k(-20, 20);
      for (int i = 0; i < p.A.rows(); ++i) {
        const double s = std::ldexp(1.0, k(rng));
        p.A.row(i) *= s;
        p.b(i) *= s;
      }
    }
    // Round to float; the reference solves the rounded problem exactly.
    const FloatMatrix A = p.A.cast<float>();
    const FloatVector b = p.b.cast<float>(), f = p.f.cast<float>();
    p.A = A.cast<double>();
    p.b = b.cast<double>();
    p.f = f.cast<double>();
    p.umax = static_cast<float>(p.umax);
    const Eigen::VectorXf lower = p.lower.cast<float>(), upper = p.upper.cast<float>();
    p.lower = lower.cast<double>();
    p.upper = upper.cast<double>();
    const auto ref = reference(p);
    FloatQp qp;
    qp.setup(static_cast<int>(f.size()), static_cast<int>(A.rows()));
    for (bool warm : {false, true}) {
      ++problems;
      const QpStatus s = lower.size() ? qp.solve(A, b, f, lower.data(), upper.data(), warm)
                                      : qp.solve(A, b, f, static_cast<float>(p.umax), warm);
      if (s != QpStatus::kSolved && s != QpStatus::kInfeasible) {
        ++other;
        continue;
      }
      if ((s == QpStatus::kSolved) != ref.has_value()) {
        ++false_verdicts;
        ADD_FAILURE() << "trial " << trial << ": " << (ref ? "feasible called infeasible" : "infeasible solved");
        continue;
      }
      if (!ref) continue;
      ++feasible;
      Long err = 0, size = 1;
      for (int j = 0; j < f.size(); ++j) {
        err = std::max(err, std::fabs(static_cast<Long>(qp.solution()(j)) - (*ref)[static_cast<std::size_t>(j)]));
        size = std::max(size, std::fabs((*ref)[static_cast<std::size_t>(j)]));
      }
      worst = std::max(worst, err / size);
      if (err > 1e-3L * size) {
        ++wrong;
        ADD_FAILURE() << "trial " << trial << ": error " << static_cast<double>(err);
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(false_verdicts, 0);
  EXPECT_EQ(other, 0);
  EXPECT_GT(feasible, 3000);
  std::printf("float: %d solves, %d of them feasible; worst relative error %.3g\n", problems, feasible,
              static_cast<double>(worst));
}

TEST(QpProperty, TinyAndHugeRows) {
  // One feasible row g·u ≥ 1e-3·‖g‖ with u_nom = 0: the answer is 1e-3 along g, whatever ‖g‖.
  for (double norm : {1e-300, 1e-12, 1e-7, 5e-8, 1e-3, 1.0, 1e8, 1e200, 1e300}) {
    Matrix A(1, 3);
    A << 0.6 * norm, 0.8 * norm, 0.0;
    Vector b(1), f = Vector::Zero(3);
    b << 1e-3 * norm;
    IdentityQp<3> qp;
    qp.setup(3, 1);
    ASSERT_EQ(qp.solve(A, b, f, 0, false), QpStatus::kSolved) << norm;
    EXPECT_NEAR(qp.solution()(0), 0.6e-3, 1e-15) << norm;
    EXPECT_NEAR(qp.solution()(1), 0.8e-3, 1e-15) << norm;
  }
}

TEST(QpProperty, NearlyParallelRows) {
  // u₁ ≥ 1 and cos θ u₁ + sin θ u₂ ≥ 1 from u_nom = 0: the vertex (1, tan(θ/2)).
  for (double theta : {1e-4, 1e-8, 1e-12}) {
    for (double scale : {1.0, 1e-8, 1e8}) {
      Matrix A(2, 2);
      A << scale, 0, scale * std::cos(theta), scale * std::sin(theta);
      Vector b(2), f = Vector::Zero(2);
      b << scale, scale;
      IdentityQp<2> qp;
      qp.setup(2, 2);
      ASSERT_EQ(qp.solve(A, b, f, 0, false), QpStatus::kSolved) << theta << " " << scale;
      // Optimal to tolerance: both rows hold to 1e-12 (normalised) and the
      // cost is the optimum's. (u itself is determined only to 1e-12/θ: at
      // θ = 1e-8, u = (1, 0) violates row 2 by 5e-17.)
      const Eigen::Vector2d u = qp.solution();
      EXPECT_GE(u(0), 1.0 - 1e-12) << theta;
      EXPECT_GE(std::cos(theta) * u(0) + std::sin(theta) * u(1), 1.0 - 1e-12) << theta;
      const double optimum = 0.5 * (1 + std::pow(std::tan(theta / 2), 2));
      EXPECT_NEAR(0.5 * u.squaredNorm(), optimum, 1e-12) << theta;
    }
  }
}

TEST(QpProperty, NonFiniteDataIsInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto status = [](Matrix A, Vector b, Vector f, double umax) {
    IdentityQp<> qp;
    qp.setup(static_cast<int>(f.size()), static_cast<int>(A.rows()));
    return qp.solve(A, b, f, umax, false);
  };
  Matrix A(2, 2);
  A << 1, 0, 0, 1;
  Vector b(2), f(2);
  b << -1, -1;
  f << 0.5, 0.5;
  EXPECT_EQ(status(A, b, f, 0), QpStatus::kSolved);
  Vector fn = f;
  fn(0) = nan;
  EXPECT_EQ(status(A, b, fn, 0), QpStatus::kInvalidInput);
  Vector bi = b;
  bi(1) = inf;
  EXPECT_EQ(status(A, bi, f, 0), QpStatus::kInvalidInput);
  bi(1) = -inf;
  EXPECT_EQ(status(A, bi, f, 0), QpStatus::kInvalidInput);
  bi(1) = nan;
  EXPECT_EQ(status(A, bi, f, 0), QpStatus::kInvalidInput);
  for (const double bad : {nan, inf, -inf}) {  // on a zero row, with the sparse row index, beyond the stored rows
    Matrix Z2 = Matrix::Zero(2, 2);
    Vector bz = b;
    bz(1) = bad;
    EXPECT_EQ(status(Z2, bz, f, 0), QpStatus::kInvalidInput) << bad;
    IdentityQp<> sparse;
    sparse.setup(2, 2, 4);
    EXPECT_EQ(sparse.solve(A, bz, f, 0, false), QpStatus::kInvalidInput) << bad;
    IdentityQp<> unstored;
    unstored.setup(2);
    EXPECT_EQ(unstored.solve(A, bz, f, 0, true), QpStatus::kInvalidInput) << bad;
  }
  Matrix An = A;
  An(1, 0) = nan;  // a row that holds at u = −f would have been dropped silently
  EXPECT_EQ(status(An, b, f, 0), QpStatus::kInvalidInput);
  An(1, 0) = inf;
  EXPECT_EQ(status(An, b, f, 0), QpStatus::kInvalidInput);
  EXPECT_EQ(status(A, b, f, nan), QpStatus::kInvalidInput);
  EXPECT_EQ(status(A, b, f, inf), QpStatus::kSolved);  // +inf: no box
  // A zero row: dropped when 0 ≥ b holds, infeasible when not.
  Matrix Z = Matrix::Zero(1, 2);
  Vector bz(1);
  bz << -1;
  EXPECT_EQ(status(Z, bz, f, 0), QpStatus::kSolved);
  bz << 1;
  EXPECT_EQ(status(Z, bz, f, 0), QpStatus::kInfeasible);
}

}  // namespace
}  // namespace ltl2cbf::rt
