// The plan types that generated plans (ltl2cbf compile --emit-cpp) and host
// plans (built at run time from a mission) share, and the interface the
// Executor needs from a plan, checked at compile time. C++17, no heap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace ltl2cbf::rt {

enum class Dynamics : unsigned char { kSingleIntegrator = 0, kUnicycle = 1 };

/// How region barrier functions are written: in metres (1-Lipschitz; rates
/// are speeds) or the paper's quadratic ellipses.
enum class Formulation : unsigned char { kDistance = 0, kPaper = 1 };

/// The mission's declared bounds on what the controller cannot see
/// (docs/uncertainty.md): each 0 by default. The executor's robust rows hold
/// for every error and disturbance within them (uncertainty.hpp).
struct Uncertainty {
  double position_error = 0;  ///< m: the measured position is within this distance of the true one
  double heading_error = 0;   ///< rad: the measured heading is within this angle of the true one
  double delay = 0;           ///< s: from measuring a pose to the input acting on the robot
  double disturbance = 0;     ///< m/s: an additive velocity of at most this norm (slip, a push)
  constexpr bool any() const { return position_error > 0 || heading_error > 0 || delay > 0 || disturbance > 0; }
};

struct Parameters {
  double gamma, rho, epsilon, alpha, dt;
  double visit_margin;      ///< m (already folded into each proposition's visit level)
  double collision_margin;  ///< m between bodies
  bool collisions;          ///< collision rows between agents
  Formulation formulation;
  double waypoint_tolerance;  ///< m: a route's waypoint counts as reached this close
  Uncertainty uncertainty{};
};

struct Workspace {
  double xmin, xmax, ymin, ymax;
};

struct Agent {
  Dynamics dynamics;
  double x0, y0, heading;
  double max_speed;  ///< m/s, a norm bound; ≤ 0: none declared
  double projection_distance;
  double radius, body_offset;
  double clearance_radius;  ///< a disc around the controlled point that holds the body
};

/// sense +1: h ≥ 0 must hold (or become true: h ≥ visit level); −1: h must
/// stay at or below the avoid level (or get there). `implied` (goals only):
/// the problem's other goals imply it, so it gets no row, only the wait.
struct Literal {
  std::uint16_t proposition;
  signed char sense;
  bool implied = false;
};

/// The path agent `agent` follows during a problem: `count` waypoints
/// (x, y) in `points`. Required routes (the agent has goals) get a reach row
/// per leg; the others are only a nominal input (the agent makes room).
struct Route {
  std::uint16_t agent;
  bool required;
  std::uint16_t count;
  const double* points;  ///< 2·count values
};

/// R_j = (Σ_j, Γ_j): reach every goal literal (Theorem 1's composite row, at
/// rate reach_rate) while keeping every safe literal (finite-time invariance),
/// agents with a route following it first.
/// time_bound: Theorem 1's bound from the worst start in the workspace (s).
template <std::size_t MaxGoals, std::size_t MaxSafe>
struct Problem {
  std::size_t goal_count;
  Literal goal[MaxGoals];
  std::size_t safe_count;
  Literal safe[MaxSafe];
  double time_bound;
  double reach_rate;
  std::size_t route_count;
  const Route* routes;
};

/// The same problem over literal arrays held elsewhere: for plans sized at
/// run time (host plans, tests), whose capacities are 0.
struct ProblemView {
  std::size_t goal_count = 0;
  const Literal* goal = nullptr;
  std::size_t safe_count = 0;
  const Literal* safe = nullptr;
  double time_bound = 0;
  double reach_rate = 0;
  std::size_t route_count = 0;
  const Route* routes = nullptr;
};

/// Robotarium GRITSbot actuator limits (rps robotarium_abc.py): the wheels
/// turn at most max_linear / wheel_radius rad/s.
struct UnicycleLimits {
  double max_linear = 0.2, wheel_radius = 0.016, base_length = 0.11;
  double max_wheel() const { return max_linear / wheel_radius; }
};

// --- The interface the Executor reads --------------------------------------
// The barrier functions are read in the executor's scalar type S (double, or
// float on single-precision FPUs: generated plans make them templates on it);
// the tables (parameters, agents, levels, problems) are double in every build.
namespace plan_interface {
template <class S>
struct in {
  template <class P>
  using value_t = decltype(S{std::declval<const P&>().value(std::size_t{}, static_cast<const S*>(nullptr))});
  template <class P>
  using gradient_t = decltype(std::declval<const P&>().gradient(std::size_t{}, static_cast<const S*>(nullptr),
                                                                static_cast<S*>(nullptr)));
  template <class P>
  using margin_t = decltype(S{
      std::declval<const P&>().sampled_margin(std::size_t{}, bool{}, static_cast<const S*>(nullptr), S{})});
};
template <class P>
using levels_t = decltype(double{std::declval<const P&>().visit_level(std::size_t{})} +
                          double{std::declval<const P&>().avoid_level(std::size_t{})});
template <class P>
using problem_t = decltype(double{std::declval<const P&>().problem(std::size_t{}).reach_rate} +
                           double{std::declval<const P&>().problem(std::size_t{}).time_bound} +
                           std::size_t{std::declval<const P&>().problem(std::size_t{}).goal_count} +
                           std::size_t{std::declval<const P&>().problem(std::size_t{}).safe_count} +
                           std::size_t{std::declval<const P&>().problem(std::size_t{}).route_count} +
                           std::size_t{std::declval<const P&>().problem(std::size_t{}).routes[0].count} +
                           bool{std::declval<const P&>().problem(std::size_t{}).goal[0].implied});
template <class P>
using sizes_t = decltype(std::size_t{std::declval<const P&>().state_dim()} +
                         std::size_t{std::declval<const P&>().num_agents()} +
                         std::size_t{std::declval<const P&>().num_problems()} +
                         std::size_t{std::declval<const P&>().first_cycle_problem()});
template <class P>
using tables_t = decltype(std::declval<const P&>().parameters().gamma + std::declval<const P&>().workspace().xmin +
                          std::declval<const P&>().agent(std::size_t{}).clearance_radius +
                          std::size_t{std::declval<const P&>().agent_of(std::size_t{})} +
                          bool{std::declval<const P&>().is_region(std::size_t{})});
template <class P>
using capacities_t = decltype(std::size_t{P::kMaxStateDim} + std::size_t{P::kMaxGoals} + std::size_t{P::kMaxSafe});

template <class P, template <class> class Op, class = void>
struct has : std::false_type {};
template <class P, template <class> class Op>
struct has<P, Op, std::void_t<Op<P>>> : std::true_type {};
}  // namespace plan_interface

/// Whether a plan may have unicycle agents: false only for plans that say so
/// (generated plans' constexpr kHasUnicycles), so that a firmware build
/// without unicycles links no trigonometry.
template <class Plan, class = void>
struct unicycles_declared : std::false_type {};
template <class Plan>
struct unicycles_declared<Plan, std::void_t<decltype(bool{Plan::kHasUnicycles})>> : std::true_type {};
template <class Plan>
constexpr bool has_unicycles() {
  if constexpr (unicycles_declared<Plan>::value)
    return Plan::kHasUnicycles;
  else
    return true;
}

/// Whether a plan may declare uncertainty (Parameters::uncertainty): false
/// only for plans that say so (generated plans' constexpr kRobust), so that
/// a firmware build without it carries none of the robust rows' code.
template <class Plan, class = void>
struct robust_declared : std::false_type {};
template <class Plan>
struct robust_declared<Plan, std::void_t<decltype(bool{Plan::kRobust})>> : std::true_type {};
template <class Plan>
constexpr bool may_be_robust() {
  if constexpr (robust_declared<Plan>::value)
    return Plan::kRobust;
  else
    return true;
}

/// Whether the executor keeps per-agent pose margins and held agents
/// (Executor::set_pose_margin, set_held): only for plans that say so (host
/// plans' kPoseMargins, for controllers fed by a network), so that firmware
/// builds carry none of it.
template <class Plan, class = void>
struct pose_margins_declared : std::false_type {};
template <class Plan>
struct pose_margins_declared<Plan, std::void_t<decltype(bool{Plan::kPoseMargins})>> : std::true_type {};
template <class Plan>
constexpr bool has_pose_margins() {
  if constexpr (pose_margins_declared<Plan>::value)
    return Plan::kPoseMargins;
  else
    return false;
}

/// Whether a plan offers region_gradient(i, x, g): ∇h of region proposition
/// i with respect to its agent's point alone (2 values into g), optional
/// (host plans): a large team's step then writes no state-sized gradient
/// per goal.
template <class Plan, class S, class = void>
struct region_gradient_declared : std::false_type {};
template <class Plan, class S>
struct region_gradient_declared<Plan, S,
                                std::void_t<decltype(std::declval<const Plan&>().region_gradient(
                                    std::size_t{}, static_cast<const S*>(nullptr), static_cast<S*>(nullptr)))>>
    : std::true_type {};
template <class Plan, class S>
constexpr bool has_region_gradient() {
  return region_gradient_declared<Plan, S>::value;
}

/// Fails to compile, naming what is missing, unless `Plan` offers what the
/// Executor reads in scalar type `S`. Capacities of 0 mean "sized at
/// construction" (host plans).
template <class Plan, class S = double>
constexpr bool check_plan_interface() {
  using namespace plan_interface;
  static_assert(has<Plan, capacities_t>::value, "Plan needs static constexpr kMaxStateDim, kMaxGoals, kMaxSafe");
  static_assert(has<Plan, sizes_t>::value,
                "Plan needs state_dim(), num_agents(), num_problems(), first_cycle_problem()");
  static_assert(
      has<Plan, tables_t>::value,
      "Plan needs parameters() (rt::Parameters), workspace(), agent(i) (rt::Agent), agent_of(i), is_region(i)");
  static_assert(
      has<Plan, problem_t>::value,
      "Plan needs problem(j) with goal_count, goal[] (rt::Literal), safe_count, safe[], time_bound, reach_rate, "
      "route_count, routes (rt::Route)");
  static_assert(has<Plan, in<S>::template value_t>::value,
                "Plan needs S value(std::size_t proposition, const S* x) for the executor's scalar S");
  static_assert(has<Plan, in<S>::template gradient_t>::value,
                "Plan needs gradient(std::size_t proposition, const S* x, S* g) for the executor's scalar S");
  static_assert(has<Plan, levels_t>::value, "Plan needs double visit_level(i) and avoid_level(i)");
  static_assert(has<Plan, in<S>::template margin_t>::value,
                "Plan needs S sampled_margin(std::size_t proposition, bool inside, const S* x, S reach)");
  return true;
}

}  // namespace ltl2cbf::rt
