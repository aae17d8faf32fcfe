// The paper's plan, from the generated header, executed in closed loop with
// single integrators (x ← x + dt·u, exact for piecewise-constant inputs).
#include "ltl2cbf_rt/executor.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <type_traits>
#include <vector>

#include "plan_data.hpp"

namespace ltl2cbf::rt {
namespace {

using Paper = ltl2cbf::generated::paper::Plan;

struct ClosedLoop {
  std::size_t cycles = 0;
  double min_link = 1e300, max_in_obstacle = -1e300;
  std::vector<double> problem_times;  // seconds spent in each finished problem
  int relaxed = 0, infeasible = 0, stalled = 0;
  double t = 0;
};

// Executor<Paper> or FloatExecutor<Paper>; the safety literals are evaluated
// in double at the states the run reaches.
template <class Exec = Executor<Paper>, class S = double>
ClosedLoop simulate_paper(std::size_t cycles, double t_max) {
  const Paper plan{};
  Exec exec(plan);
  S x[Paper::kStateDim];
  for (std::size_t i = 0; i < Paper::kNumAgents; ++i) {
    x[2 * i] = Paper::agent(i).x0;
    x[2 * i + 1] = Paper::agent(i).y0;
  }
  const S dt = static_cast<S>(Paper::parameters().dt);
  ClosedLoop run;
  S u[Paper::kStateDim];
  while (exec.cycles_completed() < cycles && run.t < t_max) {
    const double before = exec.time_in_problem();
    const StepStatus s = exec.step(x, u);
    if (s == StepStatus::kSwitched) run.problem_times.push_back(before);
    run.relaxed += s == StepStatus::kReachRelaxed;
    run.infeasible += s == StepStatus::kSafetyInfeasible;
    run.stalled += s == StepStatus::kStalled;
    double xd[Paper::kStateDim];
    for (std::size_t k = 0; k < Paper::kStateDim; ++k) {
      x[k] += dt * u[k];
      xd[k] = x[k];
    }
    run.t += Paper::parameters().dt;
    run.min_link = std::min(run.min_link, Paper::value(4, xd));  // link
    run.max_in_obstacle =
        std::max({run.max_in_obstacle, Paper::value(5, xd), Paper::value(6, xd)});  // h_O(r1), h_O(r2)
  }
  run.cycles = exec.cycles_completed();
  return run;
}

TEST(Executor, PaperCompletesThreeCyclesSafely) {
  const ClosedLoop run = simulate_paper(3, 3000.0);
  EXPECT_EQ(run.cycles, 3u) << "after " << run.t << " s";
  EXPECT_GE(run.min_link, 0.0) << "connectivity lost";
  EXPECT_LT(run.max_in_obstacle, 0.0) << "a robot entered O";
  EXPECT_EQ(run.infeasible, 0);
  EXPECT_EQ(run.stalled, 0);
  // Every finished problem within Theorem 1's bound (from the worst start).
  for (std::size_t j = 0; j < run.problem_times.size(); ++j) {
    const std::size_t problem = j < Paper::kFirstCycleProblem
                                    ? j
                                    : Paper::kFirstCycleProblem + (j - Paper::kFirstCycleProblem) %
                                                                      (Paper::kNumProblems - Paper::kFirstCycleProblem);
    EXPECT_LE(run.problem_times[j], Paper::problem(problem).time_bound) << "problem " << problem;
  }
  std::printf("paper: 3 cycles in %.1f s simulated; min h_link %.3g; max h_O %.4f; relaxed steps %d\n", run.t,
              run.min_link, run.max_in_obstacle, run.relaxed);
}

// The same mission in single precision (the firmware's build): the cycles
// complete, the safety literals hold at every step (in double), no step
// needs relaxing, and the problems take as long as in double, to within 1 %.
TEST(Executor, PaperInSinglePrecisionKeepsItsGuarantees) {
  const ClosedLoop single = simulate_paper<FloatExecutor<Paper>, float>(3, 3000.0);
  const ClosedLoop twin = simulate_paper(3, 3000.0);
  EXPECT_EQ(single.cycles, 3u) << "after " << single.t << " s";
  EXPECT_GE(single.min_link, 0.0) << "connectivity lost";
  EXPECT_LT(single.max_in_obstacle, 0.0) << "a robot entered O";
  EXPECT_EQ(single.infeasible + single.stalled + single.relaxed, 0);
  ASSERT_EQ(single.problem_times.size(), twin.problem_times.size());
  for (std::size_t j = 0; j < twin.problem_times.size(); ++j)
    EXPECT_NEAR(single.problem_times[j], twin.problem_times[j], 0.01 * twin.problem_times[j]) << "problem " << j;
}

// A barrier function that is not finite where the robots are: the step is
// refused (kInvalidInput, u = 0), in double and in float, and the next step
// at a good state goes on.
template <class T>
T poisoned(T v, const T* x) {
  return x[0] > T(0.5) ? std::numeric_limits<T>::quiet_NaN() : v;
}
struct PoisonedValuePlan : Paper {
  template <class T>
  static T value(std::size_t i, const T* x) {
    return i == 4 ? poisoned(Paper::value(i, x), x) : Paper::value(i, x);
  }
};
struct PoisonedGradientPlan : Paper {
  template <class T>
  static void gradient(std::size_t i, const T* x, T* g) {
    Paper::gradient(i, x, g);
    if (i == 4) g[1] = poisoned(g[1], x);
  }
};
template <class Plan, class S>
void expect_refused_where_poisoned() {
  using Exec = std::conditional_t<std::is_same_v<S, float>, FloatExecutor<Plan>, Executor<Plan>>;
  const Plan plan{};
  Exec exec(plan);
  S x[Paper::kStateDim], u[Paper::kStateDim];
  for (std::size_t i = 0; i < Paper::kNumAgents; ++i) {
    x[2 * i] = static_cast<S>(Paper::agent(i).x0);
    x[2 * i + 1] = static_cast<S>(Paper::agent(i).y0);
  }
  EXPECT_EQ(exec.step(x, u), StepStatus::kTracking);
  const S good = x[0];
  x[0] = S(0.6);  // the poisoned side
  for (auto& v : u) v = S(7);
  EXPECT_EQ(exec.step(x, u), StepStatus::kInvalidInput);
  for (S v : u) EXPECT_EQ(v, S(0));
  x[0] = good;
  EXPECT_EQ(exec.step(x, u), StepStatus::kTracking);
}
TEST(Executor, NonFiniteBarrierOrGradientRefusesTheStep) {
  expect_refused_where_poisoned<PoisonedValuePlan, double>();
  expect_refused_where_poisoned<PoisonedGradientPlan, double>();
  expect_refused_where_poisoned<PoisonedValuePlan, float>();
  expect_refused_where_poisoned<PoisonedGradientPlan, float>();
}

}  // namespace
}  // namespace ltl2cbf::rt

#include "runtime/team_plan.hpp"

namespace ltl2cbf::rt {
namespace {

using testing::TeamPlan;

// Two robots swap the ends of a line, head on: without collision rows they
// pass through each other; with them the bodies never touch, and both arrive.
TEST(Executor, RobotsSwappingEndsNeverTouch) {
  for (Dynamics dynamics : {Dynamics::kSingleIntegrator, Dynamics::kUnicycle}) {
    const TeamPlan plan({-1.0, 0.0, 1.0, 0.0}, {{1.0, 0.0, 0.1}, {-1.0, 0.0, 0.1}}, {0, 0, 0}, dynamics, 0.2, 0.033,
                        {-1.6, 1.6, -1, 1});
    Executor<TeamPlan> exec(plan);
    double poses[6] = {-1.0, 0.0, 0.0, 1.0, 0.0, 3.14159265358979}, dxu[4];
    double closest = 1e300;
    bool arrived = false;
    int step = 0;
    for (; step < 4000 && !arrived; ++step) {
      const StepStatus s = exec.step_unicycle(poses, dxu);
      EXPECT_NE(s, StepStatus::kSafetyInfeasible);
      if (dynamics == Dynamics::kUnicycle) {
        for (int i = 0; i < 2; ++i)  // both wheels within 12.5 rad/s, as rps checks them (L = 0.11 m, r = 0.016 m)
          EXPECT_LE(std::abs(dxu[2 * i]) + 0.055 * std::abs(dxu[2 * i + 1]), 0.2 + 1e-12) << "step " << step;
      }
      // Ten substeps per period, exact arcs (or straight lines).
      for (int k = 0; k < 10; ++k) {
        for (int i = 0; i < 2; ++i) {
          double* p = poses + 3 * i;
          if (dynamics == Dynamics::kUnicycle) {
            p[0] += 0.0033 * dxu[2 * i] * std::cos(p[2] + 0.5 * 0.0033 * dxu[2 * i + 1]);
            p[1] += 0.0033 * dxu[2 * i] * std::sin(p[2] + 0.5 * 0.0033 * dxu[2 * i + 1]);
            p[2] += 0.0033 * dxu[2 * i + 1];
          } else {
            p[0] += 0.0033 * dxu[2 * i];
            p[1] += 0.0033 * dxu[2 * i + 1];
          }
        }
        const double o = dynamics == Dynamics::kUnicycle ? 0.025 : 0.0;  // the bodies' centres
        const double ax = poses[0] + o * std::cos(poses[2]), ay = poses[1] + o * std::sin(poses[2]);
        const double bx = poses[3] + o * std::cos(poses[5]), by = poses[4] + o * std::sin(poses[5]);
        closest = std::min(closest, std::hypot(ax - bx, ay - by) - plan.agent(0).radius - plan.agent(1).radius);
      }
      arrived = exec.cycles_completed() > 0;
    }
    EXPECT_TRUE(arrived) << "after " << step << " steps";
    std::printf("swap (%s): arrived after %d steps, closest gap between bodies %.4f m\n",
                dynamics == Dynamics::kUnicycle ? "unicycles" : "single integrators", step, closest);
    EXPECT_GT(closest, 0.0) << "the bodies touched";
  }
}

}  // namespace
}  // namespace ltl2cbf::rt

namespace ltl2cbf::rt {
namespace {

// The compile-time plan check sees what a plan lacks (a static_assert in
// Executor names it; here the detectors themselves).
struct NoMarginPlan {
  static constexpr std::size_t kMaxStateDim = 2, kMaxGoals = 1, kMaxSafe = 1;
  double value(std::size_t, const double*) const { return 0; }
  void gradient(std::size_t, const double*, double*) const {}
};
TEST(PlanInterface, DetectsWhatAPlanLacks) {
  using namespace plan_interface;
  using D = in<double>;
  using F = in<float>;
  static_assert(has<Paper, D::value_t>::value && has<Paper, D::margin_t>::value && has<Paper, problem_t>::value &&
                has<Paper, tables_t>::value && has<Paper, levels_t>::value && has<Paper, sizes_t>::value);
  // Generated plans are templates on the scalar: float too.
  static_assert(has<Paper, F::value_t>::value && has<Paper, F::gradient_t>::value && has<Paper, F::margin_t>::value);
  static_assert(has<TeamPlan, D::margin_t>::value && has<TeamPlan, capacities_t>::value);
  // A plan written in double only offers no float barrier functions.
  static_assert(!has<TeamPlan, F::value_t>::value && !has<TeamPlan, F::margin_t>::value);
  static_assert(has<NoMarginPlan, D::value_t>::value && has<NoMarginPlan, D::gradient_t>::value);
  static_assert(!has<NoMarginPlan, D::margin_t>::value && !has<NoMarginPlan, levels_t>::value &&
                !has<NoMarginPlan, problem_t>::value);
  SUCCEED();
}

}  // namespace
}  // namespace ltl2cbf::rt

namespace ltl2cbf::rt {
namespace {

using testing::TeamPlan;

// Every command path: a non-finite point or pose (x, y or heading, NaN or
// ±inf, of any agent) gives zero commands and kInvalidInput, never NaN (a
// NaN heading once turned the zero input into NaN wheel commands).
template <template <int, int> class Rows, class Scalar>
void expect_zero_commands_on_non_finite_input() {
  const Scalar bad[3] = {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::infinity(),
                         -std::numeric_limits<Scalar>::infinity()};
  for (Dynamics dynamics : {Dynamics::kSingleIntegrator, Dynamics::kUnicycle}) {
    const TeamPlan plan({-1.0, 0.0, 1.0, 0.0}, {{1.0, 0.0, 0.1}, {-1.0, 0.0, 0.1}}, {0, 0, 0}, dynamics, 0.2, 0.033,
                        {-1.6, 1.6, -1, 1});
    Executor<TeamPlan, Rows, Scalar> exec(plan);
    for (int field = 0; field < 6; ++field)
      for (Scalar b : bad) {
        Scalar poses[6] = {-1, 0, 0, 1, 0, Scalar(3.14159265)}, dxu[4] = {7, 7, 7, 7};
        poses[field] = b;
        EXPECT_EQ(exec.step_unicycle(poses, dxu), StepStatus::kInvalidInput) << field;
        for (Scalar v : dxu) EXPECT_EQ(v, Scalar(0)) << "pose field " << field << " = " << b;
        if (field % 3 == 2) continue;  // points have no heading
        Scalar x[4] = {-1, 0, 1, 0}, u[4] = {7, 7, 7, 7};
        x[field - field / 3] = b;
        EXPECT_EQ(exec.step(x, u), StepStatus::kInvalidInput);
        for (Scalar v : u) EXPECT_EQ(v, Scalar(0));
        Scalar ok[4] = {-1, 0, 1, 0}, nominal[4] = {0, 0, 0, 0};
        nominal[field - field / 3] = b;
        EXPECT_EQ(exec.step(ok, u, nominal), StepStatus::kInvalidInput);
        for (Scalar v : u) EXPECT_EQ(v, Scalar(0));
      }
  }
}

TEST(Executor, NonFiniteInputGivesZeroCommandsOnEveryPath) {
  expect_zero_commands_on_non_finite_input<DenseRows, double>();  // (TeamPlan is double only)
}

}  // namespace
}  // namespace ltl2cbf::rt
