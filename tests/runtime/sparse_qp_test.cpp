#include "ltl2cbf_rt/host/sparse_qp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ltl2cbf_rt/host/admm_guess.hpp"
#include "ltl2cbf_rt/identity_qp.hpp"
#include "runtime/qp_data.hpp"

namespace ltl2cbf::rt::host {
namespace {

CsrView view(const testing::QpSequence& seq, std::size_t step) {
  return {seq.m, seq.n, seq.rowptr.data(), seq.colidx.data(), seq.values[step].data()};
}

// The shared CBF-QP sequences, every step, cold and warm: the files' exact optima.
TEST(SparseQp, SharedSequencesMatchTheirExactSolutions) {
  for (const char* file : {"S.bin", "Sb.bin", "M.bin", "L.bin"}) {
    const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + file, false);
    ASSERT_FALSE(seq.steps.empty()) << file;
    for (bool warm : {false, true}) {
      SparseQp qp;
      for (std::size_t k = 0; k < seq.steps.size(); ++k) {
        const auto& st = seq.steps[k];
        ASSERT_EQ(qp.solve(view(seq, k), st.b.data(), st.f.data(), seq.box ? seq.umax : 0.0, warm),
                  rt::QpStatus::kSolved)
            << file << " step " << k;
        EXPECT_LE((qp.solution() - st.xref).lpNorm<Eigen::Infinity>(), 1e-9)
            << file << " step " << k << " warm " << warm;
      }
    }
  }
}

// Cold starts of the 100-robot sequence begin from the ADMM guess: none needs
// the dual method (from the empty set, most did) and few iterations follow.
TEST(SparseQp, ColdStartsOfACrowdNeedNoDualMethod) {
  const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/L.bin", false);
  ASSERT_FALSE(seq.steps.empty());
  int iterations = 0;
  for (std::size_t k = 0; k < seq.steps.size(); ++k) {
    SparseQp qp;
    const auto& st = seq.steps[k];
    ASSERT_EQ(qp.solve(view(seq, k), st.b.data(), st.f.data(), seq.umax, false), rt::QpStatus::kSolved);
    EXPECT_FALSE(qp.stats().fell_back) << "step " << k << " reason " << qp.stats().fallback_reason;
    EXPECT_LE((qp.solution() - st.xref).lpNorm<Eigen::Infinity>(), 1e-9) << "step " << k;
    iterations += qp.stats().iterations;
  }
  EXPECT_LE(iterations, 3 * static_cast<int>(seq.steps.size()));
}

// The guess itself: on L's steps most of its rows are active at the exact
// optimum and most active rows are in it.
TEST(AdmmGuess, FindsMostOfTheActiveSet) {
  const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/L.bin", false);
  ASSERT_FALSE(seq.steps.empty());
  for (std::size_t k = 0; k < seq.steps.size(); k += 10) {
    const auto& st = seq.steps[k];
    SparseQp exact;  // warm-started afterwards from the exact set: its active rows
    ASSERT_EQ(exact.solve(view(seq, k), st.b.data(), st.f.data(), seq.umax, false), rt::QpStatus::kSolved);
    // The rows as SparseQp gives them to the guess: unit rows, then the box as rows.
    std::vector<int> rowptr{0}, colidx;
    std::vector<double> values, b;
    for (int i = 0; i < seq.m; ++i) {
      double norm = 0;
      for (int e = seq.rowptr[i]; e < seq.rowptr[i + 1]; ++e) norm += seq.values[k][e] * seq.values[k][e];
      norm = std::sqrt(norm);
      for (int e = seq.rowptr[i]; e < seq.rowptr[i + 1]; ++e) {
        colidx.push_back(seq.colidx[e]);
        values.push_back(seq.values[k][e] / norm);
      }
      rowptr.push_back(static_cast<int>(colidx.size()));
      b.push_back(st.b[i] / norm);
    }
    for (int c = 0; c < seq.n; ++c)
      for (const double sign : {1.0, -1.0}) {
        colidx.push_back(c);
        values.push_back(sign);
        rowptr.push_back(static_cast<int>(colidx.size()));
        b.push_back(-seq.umax);
      }
    const CsrView A{static_cast<int>(b.size()), seq.n, rowptr.data(), colidx.data(), values.data()};
    std::vector<int> guess = admm_active_guess(A, b.data(), st.f.data());
    guess.erase(std::remove_if(guess.begin(), guess.end(), [&](int i) { return i >= seq.m; }), guess.end());
    const auto& active = exact.active_rows();  // (general rows only)
    int shared = 0;
    for (const int i : guess) shared += std::binary_search(active.begin(), active.end(), i);
    ASSERT_FALSE(active.empty());
    EXPECT_GE(shared, 0.9 * static_cast<double>(active.size())) << "step " << k;
    EXPECT_GE(shared, 0.9 * static_cast<double>(guess.size())) << "step " << k;
  }
}

// Random sparse problems (robots on a line, rows over pairs and single
// robots, scaled by 10^±6), against the dense dual method.
TEST(SparseQp, RandomSparseProblemsAgreeWithTheDualMethod) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> scale(-6, 6);
  int solved = 0, infeasible = 0, fell_back = 0;
  SparseQp sparse;
  for (int trial = 0; trial < 300; ++trial) {
    const int robots = 2 + static_cast<int>(rng() % 120), n = 2 * robots;
    std::vector<int> rowptr{0}, colidx;
    std::vector<double> values, b;
    const int m = static_cast<int>(robots * (1 + rng() % 4));
    for (int i = 0; i < m; ++i) {
      const int a = static_cast<int>(rng() % robots), c = std::min(robots - 1, a + 1 + static_cast<int>(rng() % 3));
      const double s = std::pow(10.0, scale(rng));
      for (int v : {2 * a, 2 * a + 1}) colidx.push_back(v), values.push_back(s * g(rng));
      if (c != a && rng() % 2)
        for (int v : {2 * c, 2 * c + 1}) colidx.push_back(v), values.push_back(s * g(rng));
      rowptr.push_back(static_cast<int>(colidx.size()));
      b.push_back(s * (g(rng) - 1.5));
    }
    Eigen::VectorXd f(n);
    for (int k = 0; k < n; ++k) f(k) = g(rng);
    const double umax = rng() % 2 ? 0.0 : 2.0;
    const CsrView A{m, n, rowptr.data(), colidx.data(), values.data()};
    const auto s1 = sparse.solve(A, b.data(), f.data(), umax, trial % 2 == 1);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense = Eigen::MatrixXd::Zero(m, n);
    for (int i = 0; i < m; ++i)
      for (int e = rowptr[i]; e < rowptr[i + 1]; ++e) dense(i, colidx[e]) = values[e];
    rt::IdentityQp<> reference;
    reference.setup(n, m);
    const auto s2 = reference.solve(dense, Eigen::Map<Eigen::VectorXd>(b.data(), m), f, umax, false);
    ASSERT_EQ(s1, s2) << "trial " << trial;
    if (s1 == rt::QpStatus::kSolved) {
      ++solved;
      EXPECT_LE((sparse.solution() - reference.solution()).lpNorm<Eigen::Infinity>(),
                1e-8 * (1 + reference.solution().lpNorm<Eigen::Infinity>()))
          << "trial " << trial;
    } else {
      ++infeasible;
    }
    fell_back += sparse.stats().fell_back;
  }
  EXPECT_GT(solved, 100);
  EXPECT_GT(infeasible, 10);
  RecordProperty("fell_back", fell_back);
}

// `copies` (scaled) copies each of u_k ≥ 1 for 4 inputs, in turn.
struct CopiesOfFourRows {
  static constexpr int n = 4;
  std::vector<int> rowptr{0}, colidx;
  std::vector<double> values, b;
  explicit CopiesOfFourRows(int copies) {
    for (int i = 0; i < n * copies; ++i) {
      const double scale = 1 + (i % 7);
      colidx.push_back(i % n);
      values.push_back(scale);
      b.push_back(scale);
      rowptr.push_back(static_cast<int>(colidx.size()));
    }
  }
  CsrView view() const { return {static_cast<int>(b.size()), n, rowptr.data(), colidx.data(), values.data()}; }
};

// 300 rows, 75 copies of each: the first active set holds all of them, its
// Gram matrix has rank 4 and 296 rows must leave it — at once, not one
// factorisation per row and then the dual method.
TEST(SparseQp, ManyDependentActiveRowsLeaveTogether) {
  const CopiesOfFourRows p(75);
  const double f[4] = {0, 0, 0, 0};
  SparseQp qp;
  ASSERT_EQ(qp.solve(p.view(), p.b.data(), f, 0, false), rt::QpStatus::kSolved);
  EXPECT_FALSE(qp.stats().fell_back) << "reason " << qp.stats().fallback_reason;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(qp.solution()(k), 1.0, 1e-12);
}

// 600 rows: more than the dense factorisation takes, so CHOLMOD names the
// dependent rows, one a factorisation. After a bounded number the step goes
// on (from the guess, then to the dual method: the exact optimum either
// way), as a relaxed step of a large team does, instead of hundreds of
// factorisations first.
TEST(SparseQp, NamingDependentRowsOneAtATimeIsBounded) {
  const CopiesOfFourRows p(150);
  const double f[4] = {0, 0, 0, 0};
  SparseQp qp;
  ASSERT_EQ(qp.solve(p.view(), p.b.data(), f, 0, true), rt::QpStatus::kSolved);
  EXPECT_LE(qp.stats().factorizations, 60);  // two starts (the empty set, the guess), at most 25 each
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(qp.solution()(k), 1.0, 1e-12);
}

TEST(SparseQp, NonFiniteDataIsInvalidInput) {
  const std::vector<int> rowptr{0, 2}, colidx{0, 1};
  std::vector<double> values{1, 1}, b{0.5};
  double f[2] = {0, 0};
  SparseQp qp;
  const CsrView A{1, 2, rowptr.data(), colidx.data(), values.data()};
  EXPECT_EQ(qp.solve(A, b.data(), f, 0, false), rt::QpStatus::kSolved);
  EXPECT_NEAR(qp.solution()(0), 0.25, 1e-15);
  f[1] = std::nan("");
  EXPECT_EQ(qp.solve(A, b.data(), f, 0, false), rt::QpStatus::kInvalidInput);
  f[1] = 0;
  values[0] = INFINITY;
  EXPECT_EQ(qp.solve(A, b.data(), f, 0, false), rt::QpStatus::kInvalidInput);
}

}  // namespace
}  // namespace ltl2cbf::rt::host
