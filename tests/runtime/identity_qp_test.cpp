// The QP solver against the exact optima of real CBF-QP sequences (2, 10 and
// 100 robots), cold and warm started.
#include "ltl2cbf_rt/identity_qp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "ltl2cbf_rt/host/to_string.hpp"
#include "runtime/qp_data.hpp"

namespace ltl2cbf::rt {
namespace {

void check_sequence(const char* file) {
  const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + file);
  ASSERT_EQ(seq.steps.size(), 100u) << file;
  for (int mode = 0; mode < 4; ++mode) {
    const bool warm = mode % 2 == 1, sparse = mode >= 2;
    IdentityQp<> qp;
    ASSERT_EQ(sparse ? qp.setup(seq.n, seq.m, static_cast<int>(seq.colidx.size())) : qp.setup(seq.n),
              QpStatus::kSolved);
    double worst = 0;
    for (std::size_t k = 0; k < seq.steps.size(); ++k) {
      const auto& st = seq.steps[k];
      const QpStatus status = qp.solve(st.A, st.b, st.f, seq.box ? seq.umax : 0.0, warm);
      ASSERT_EQ(status, QpStatus::kSolved) << file << " step " << k << ": " << to_string(status);
      worst = std::max(worst, (qp.solution() - st.xref).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9) << file << (warm ? " warm" : " cold") << (sparse ? " sparse" : " dense");
  }
}

TEST(IdentityQp, SmallSequence) { check_sequence("S.bin"); }
TEST(IdentityQp, SmallWithBoxSequence) { check_sequence("Sb.bin"); }
TEST(IdentityQp, TenRobots) { check_sequence("M.bin"); }
TEST(IdentityQp, HundredRobots) { check_sequence("L.bin"); }

// A suggested start (the sparse solver's guess) changes the path, not the
// optimum: the right active set, rows that are not active, and indices that
// name no constraint (ignored).
TEST(IdentityQp, ASuggestedStartGivesTheSameOptimum) {
  const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/L.bin");
  ASSERT_FALSE(seq.steps.empty());
  for (std::size_t k = 0; k < seq.steps.size(); k += 9) {
    const auto& st = seq.steps[k];
    IdentityQp<> cold, suggested;
    ASSERT_EQ(cold.setup(seq.n), QpStatus::kSolved);
    ASSERT_EQ(suggested.setup(seq.n), QpStatus::kSolved);
    const double umax = seq.box ? seq.umax : 0.0;
    ASSERT_EQ(cold.solve(st.A, st.b, st.f, umax, false), QpStatus::kSolved);
    std::vector<int> right, wrong{-5, seq.m + 2 * seq.n + 7, 1 << 30};
    for (int j = 0; j < cold.active_count(); ++j) right.push_back(cold.active(j));
    for (int i = 0; i < seq.m && static_cast<int>(wrong.size()) < seq.n; i += 3)
      if (std::find(right.begin(), right.end(), i) == right.end()) wrong.push_back(i);
    for (const auto* start : {&right, &wrong}) {
      suggested.suggest_start(start->data(), static_cast<int>(start->size()));
      ASSERT_EQ(suggested.solve(st.A, st.b, st.f, umax, true), QpStatus::kSolved) << "step " << k;
      EXPECT_LE((suggested.solution() - cold.solution()).lpNorm<Eigen::Infinity>(), 1e-9) << "step " << k;
    }
  }
}

TEST(IdentityQp, UnconstrainedOptimumIsMinusF) {
  IdentityQp<4> qp;
  ASSERT_EQ(qp.setup(2), QpStatus::kSolved);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(1, 2);
  A << 1, 0;
  Eigen::VectorXd b(1), f(2);
  b << -10;
  f << 1, -2;
  ASSERT_EQ(qp.solve(A, b, f, 0, false), QpStatus::kSolved);
  EXPECT_NEAR(qp.solution()(0), -1, 1e-15);
  EXPECT_NEAR(qp.solution()(1), 2, 1e-15);
  EXPECT_EQ(qp.active_count(), 0);
}

TEST(IdentityQp, ProjectionOntoAHalfPlaneAndABox) {
  IdentityQp<3> qp;
  ASSERT_EQ(qp.setup(2), QpStatus::kSolved);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(1, 2);
  A << 1, 1;  // u0 + u1 >= 2
  Eigen::VectorXd b(1), f = Eigen::VectorXd::Zero(2);
  b << 2;
  ASSERT_EQ(qp.solve(A, b, f, 0, false), QpStatus::kSolved);
  EXPECT_NEAR(qp.solution()(0), 1, 1e-14);
  EXPECT_NEAR(qp.solution()(1), 1, 1e-14);
  // With |u_k| <= 0.8 the half-plane cannot be reached.
  EXPECT_EQ(qp.solve(A, b, f, 0.8, false), QpStatus::kInfeasible);
  // Contradictory rows: u0 >= 1 and -u0 >= 0.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C(2, 2);
  C << 1, 0, -1, 0;
  Eigen::VectorXd c(2);
  c << 1, 0;
  EXPECT_EQ(qp.solve(C, c, f, 0, false), QpStatus::kInfeasible);
}

// Per-variable bounds (the executor's workspace): the optimum clipped to
// them, one side free with ±inf, crossed bounds infeasible, the active bound
// reported as constraint m + 2k (lower) or m + 2k + 1 (upper), bad bounds refused.
TEST(IdentityQp, PerVariableBounds) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  IdentityQp<3> qp;
  ASSERT_EQ(qp.setup(2), QpStatus::kSolved);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(1, 2);
  A << 1, 1;  // u0 + u1 ≥ −10: inactive
  Eigen::VectorXd b(1), f(2);
  b << -10;
  f << -3, 2;  // unconstrained optimum (3, −2)
  for (bool warm : {false, true}) {
    const double lower[2] = {-1, -inf}, upper[2] = {1, inf};
    ASSERT_EQ(qp.solve(A, b, f, lower, upper, warm), QpStatus::kSolved);
    EXPECT_DOUBLE_EQ(qp.solution()(0), 1);   // clipped at its upper bound
    EXPECT_DOUBLE_EQ(qp.solution()(1), -2);  // free below
    ASSERT_EQ(qp.active_count(), 1);
    EXPECT_EQ(qp.active(0), 1 + 2 * 0 + 1);
  }
  // A bound and a row together: u0 ≤ 1 and u0 + u1 ≥ 2 from f = 0: (1, 1).
  b << 2;
  f.setZero();
  const double lower[2] = {-inf, -inf}, upper[2] = {1, inf};
  ASSERT_EQ(qp.solve(A, b, f, lower, upper, false), QpStatus::kSolved);
  EXPECT_NEAR(qp.solution()(0), 1, 1e-14);
  EXPECT_NEAR(qp.solution()(1), 1, 1e-14);
  // Crossed bounds: no point.
  const double low[2] = {0.5, -inf}, high[2] = {0.25, inf};
  EXPECT_EQ(qp.solve(A, b, f, low, high, false), QpStatus::kInfeasible);
  // NaN, a lower bound of +inf or an upper one of −inf: not numbers to bound by.
  for (const double bad_lower : {nan, inf}) {
    const double l[2] = {0, bad_lower}, u[2] = {1, 1};
    EXPECT_EQ(qp.solve(A, b, f, l, u, false), QpStatus::kInvalidInput) << bad_lower;
  }
  for (const double bad_upper : {nan, -inf}) {
    const double l[2] = {0, 0}, u[2] = {bad_upper, 1};
    EXPECT_EQ(qp.solve(A, b, f, l, u, false), QpStatus::kInvalidInput) << bad_upper;
  }
  EXPECT_EQ(qp.solve(A, b, f, nullptr, upper, false), QpStatus::kInvalidInput);
}

TEST(IdentityQp, CapacityIsChecked) {
  IdentityQp<2> qp;
  EXPECT_EQ(qp.setup(3), QpStatus::kInvalidInput);
  ASSERT_EQ(qp.setup(2), QpStatus::kSolved);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(1, 3);
  A.setOnes();
  Eigen::VectorXd b(1), f(3);
  b.setZero();
  f.setZero();
  EXPECT_EQ(qp.solve(A, b, f, 0, false), QpStatus::kInvalidInput);
}

// The executor solves over its inputs alone when the slack columns are zero:
// fewer columns than setup()'s give the same optimum as zero columns, with
// the missing variables 0, and a full solve afterwards is unaffected.
TEST(IdentityQp, FewerColumnsSolveTheLeadingVariables) {
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  IdentityQp<4> narrow, wide;
  ASSERT_EQ(narrow.setup(4), QpStatus::kSolved);
  ASSERT_EQ(wide.setup(4), QpStatus::kSolved);
  Rows A4(2, 4);
  A4 << 1, 2, 0, 0, -1, 1, 0, 0;  // u0 + 2u1 ≥ 1, u1 − u0 ≥ 0.5
  Eigen::VectorXd b(2), f4(4);
  b << 1, 0.5;
  f4 << 0.3, -0.2, 0, 0;
  const Rows A2 = A4.leftCols(2);
  const Eigen::VectorXd f2 = f4.head(2);
  for (bool warm : {false, true}) {
    ASSERT_EQ(wide.solve(A4, b, f4, 0, warm), QpStatus::kSolved);
    ASSERT_EQ(narrow.solve(A2, b, f2, 0, warm), QpStatus::kSolved);
    EXPECT_NEAR(narrow.solution()(0), wide.solution()(0), 1e-14);
    EXPECT_NEAR(narrow.solution()(1), wide.solution()(1), 1e-14);
    EXPECT_EQ(narrow.solution()(2), 0.0);
    EXPECT_EQ(narrow.solution()(3), 0.0);
    EXPECT_EQ(narrow.active_count(), wide.active_count());
  }
  // Back to four variables, with a row on u3: the narrow solves left no trace.
  A4(1, 3) = 1;  // u1 − u0 + u3 ≥ 2: u3 takes part
  b(1) = 2;
  IdentityQp<4> fresh;
  ASSERT_EQ(fresh.setup(4), QpStatus::kSolved);
  ASSERT_EQ(narrow.solve(A4, b, f4, 0, true), QpStatus::kSolved);
  ASSERT_EQ(fresh.solve(A4, b, f4, 0, false), QpStatus::kSolved);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(narrow.solution()(k), fresh.solution()(k), 1e-14) << k;
  EXPECT_GT(std::abs(narrow.solution()(3)), 1e-3);
  // And narrow again: the dropped variables read 0, not the last full solve's values.
  ASSERT_EQ(narrow.solve(A2, b, f2, 0, true), QpStatus::kSolved);
  EXPECT_EQ(narrow.solution()(3), 0.0);
  // f must have A's columns.
  EXPECT_EQ(narrow.solve(A2, b, f4, 0, false), QpStatus::kInvalidInput);
}

}  // namespace
}  // namespace ltl2cbf::rt
