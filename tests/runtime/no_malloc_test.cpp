// The runtime allocates nothing after setup: every control-step solve runs
// with Eigen's allocation check armed (EIGEN_RUNTIME_NO_MALLOC) and with
// malloc itself wrapped (-Wl,--wrap=malloc) and operator new replaced, to
// count any allocation at all.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "ltl2cbf_rt/executor.hpp"
#include "ltl2cbf_rt/identity_qp.hpp"
#include "plan_data.hpp"
#include "runtime/qp_data.hpp"
#include "runtime/team_plan.hpp"

extern "C" void* __real_malloc(std::size_t size);
static std::atomic<long> g_mallocs{0};
extern "C" void* __wrap_malloc(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __real_malloc(size);
}

// operator new lives in libstdc++, whose own malloc calls the wrap does not
// see: replace it too.
void* operator new(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  void* p = __real_malloc(size == 0 ? 1 : size);
  if (!p) std::abort();
  return p;
}
// (new takes its memory from malloc itself, so free is its match; GCC cannot
// see through __real_malloc.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace ltl2cbf::rt {
namespace {

TEST(NoMalloc, SolveAllocatesNothingAfterSetup) {
  for (const char* file : {"S.bin", "Sb.bin", "M.bin", "L.bin"}) {
    const auto seq = testing::load_qp_sequence(std::string(LTL2CBF_TEST_DATA) + "/qp/" + file);
    ASSERT_FALSE(seq.steps.empty()) << file;
    IdentityQp<> qp;
    ASSERT_EQ(qp.setup(seq.n, seq.m, static_cast<int>(seq.colidx.size())), QpStatus::kSolved);  // sparse path too
    long solved = 0;
    const long before = g_mallocs.load();
    Eigen::internal::set_is_malloc_allowed(false);
    for (const auto& st : seq.steps)
      for (bool warm : {false, true})
        solved += qp.solve(st.A, st.b, st.f, seq.box ? seq.umax : 0.0, warm) == QpStatus::kSolved;
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(g_mallocs.load() - before, 0) << file;
    EXPECT_EQ(solved, 200) << file;
  }
}

TEST(NoMalloc, ExecutorStepsAllocateNothing) {
  using Paper = ltl2cbf::generated::paper::Plan;
  const long before = g_mallocs.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const Paper plan{};
  Executor<Paper> exec(plan);  // fixed capacities: even construction is heap-free
  double x[Paper::kStateDim], u[Paper::kStateDim];
  for (std::size_t i = 0; i < Paper::kNumAgents; ++i) {
    x[2 * i] = Paper::agent(i).x0;
    x[2 * i + 1] = Paper::agent(i).y0;
  }
  for (int k = 0; k < 20000; ++k) {
    exec.step(x, u);
    for (std::size_t c = 0; c < Paper::kStateDim; ++c) x[c] += Paper::parameters().dt * u[c];
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_mallocs.load() - before, 0);
  EXPECT_GT(exec.problem(), 0u);  // it got somewhere
}

TEST(NoMalloc, HostSizedExecutorAllocatesOnlyAtConstruction) {
  // Capacities 0 (host plans): the executor sizes itself once; then steps of
  // 12 unicycles with collision, workspace, speed and wheel rows allocate nothing.
  std::vector<double> starts;
  std::vector<testing::TeamPlan::Disc> goals;
  for (int i = 0; i < 12; ++i) {
    starts.insert(starts.end(), {-1.2 + 0.2 * i, -0.6});
    goals.push_back({1.2 - 0.2 * i, 0.6, 0.08});
  }
  const testing::TeamPlan plan(starts, goals, {0, 0, 0.2}, Dynamics::kUnicycle, 0.2, 0.033, {-1.6, 1.6, -1, 1});
  // Every pair scanned, and through the neighbour grid (from 2 agents on).
  for (const int grid_from : {1000, 2}) {
    ExecutorOptions options;
    options.neighbour_grid_from = grid_from;
    Executor<testing::TeamPlan> exec(plan, options);
    std::vector<double> poses, dxu(24);
    for (int i = 0; i < 12; ++i) poses.insert(poses.end(), {starts[2 * i], starts[2 * i + 1], 1.0});
    const long before = g_mallocs.load();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 300; ++k) {
      exec.step_unicycle(poses.data(), dxu.data());
      for (int i = 0; i < 12; ++i) {
        poses[3 * i] += 0.033 * dxu[2 * i] * std::cos(poses[3 * i + 2]);
        poses[3 * i + 1] += 0.033 * dxu[2 * i] * std::sin(poses[3 * i + 2]);
        poses[3 * i + 2] += 0.033 * dxu[2 * i + 1];
      }
    }
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(g_mallocs.load() - before, 0) << "grid from " << grid_from;
    EXPECT_GT(exec.row_count(), 12 * 4);  // speed and workspace rows at least
  }
}

TEST(NoMalloc, TheWrapCountsAllocations) {
  // The check itself works: a heap allocation is seen.
  void* (*volatile allocate)(std::size_t) = std::malloc;
  const long before = g_mallocs.load();
  void* p = allocate(64);
  std::free(p);
  void* q = ::operator new(16);  // a call, not a new-expression: not elided
  ::operator delete(q);
  EXPECT_EQ(g_mallocs.load() - before, 2);
}

TEST(NoMalloc, FixedCapacitySetupDoesNotAllocate) {
  const long before = g_mallocs.load();
  Eigen::internal::set_is_malloc_allowed(false);
  IdentityQp<8> qp;
  const QpStatus s = qp.setup(4);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(s, QpStatus::kSolved);
  EXPECT_EQ(g_mallocs.load() - before, 0);
}

}  // namespace
}  // namespace ltl2cbf::rt
