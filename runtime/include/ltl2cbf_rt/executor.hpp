// Executes a compiled plan: holds the active reachability problem R_j =
// (Σ_j, Γ_j), switches when Γ_j holds, loops the cycle forever, and each
// control step solves the CBF-QP
//
//   minimise ½‖u − u_nom‖²  subject to rows built by one function per kind:
//     reach        Σ_i α ∇ℓ_i(x)ᵀu ≥ γ_j · sign(min_i (ℓ_i − v_i))   composite row, Theorem 1 (goals of Γ_j in regions;
//                                                                      an agent on a route contributes ℓ = tol − |p −
//                                                                      w| toward its next waypoint w instead,
//                                                                      plan/routes.hpp)
//                  ∇ℓ_k(x)ᵀu ≥ min(γ|ℓ_k − v_k|^ρ, γ_j)               other goals, own rows (unbounded h)
//     invariance   ∇ℓ_k(x)ᵀu ≥ −κ(ℓ_k) + (c_k + e_k)/dt                (19) for Σ_j, sampled-data tightened
//     workspace    the body inside the workspace, as invariance conditions on each input:
//                  bounds lower_c ≤ u_c ≤ upper_c, no rows (rows only when relaxation needs them)
//     collision    ‖p_i − p_j‖ − (R_i + R_j + margin) as invariance rows, for pairs that can bind
//     speed        each agent's speed norm (an inscribed octagon); unicycles' wheel limits (exact, a diamond)
//
// with ℓ = h for "true" literals and ℓ = avoid_level − h for "false" ones,
// v_k the visit level (the goal counts once min_i (ℓ_i − v_i) ≥ 0) and
//   κ(ℓ) = min(γ ℓ^ρ, ℓ/dt) for ℓ ≥ 0, −γ|ℓ|^ρ below:
// the finite-time rate of (19), never asking a sample to overshoot past 0
// (with ρ < 1, γℓ^ρ·dt > ℓ near the boundary: the chatter it prevents).
//
// Sampled-data safety (the input is held for dt): for a displacement Δ with
// |Δ| ≤ D per agent, ℓ(x + Δ) ≥ ℓ(x) + ∇ℓᵀΔ − c (c = plan.sampled_margin:
// curvature of concave h, see region_barrier.hpp), and Δ = s·u exactly for
// single integrators, s·u + e with |e| ≤ ½|u|²s²/l for a unicycle's
// projected point (the heading turns by ω·s; 0.55 covers rps's Euler step). With the row above,
// ℓ(x(s)) ≥ ℓ − s·κ(ℓ) ≥ 0 for every s ∈ [0, dt]: the sign holds between
// samples, not only at them. D needs a speed bound: agents without one use
// twice their previous input's displacement, at least 2γ·dt (a heuristic, not a guarantee).
//
// When the QP is infeasible, rows are relaxed in a fixed priority, each
// level with its own slack of least violation: reach rows first
// (kReachRelaxed), then safety literals that must stay true and constraints,
// then bodies (collisions, must-false regions, the workspace) — kSafetyRelaxed.
// Speed and wheel limits are never relaxed (u = 0 satisfies them), so every
// step has an input and the team resumes as soon as the conflict clears.
// Non-finite x gives u = 0 and kInvalidInput. Goals marked implied get no
// row (the others imply them); the problem still waits for them.
//
// `Plan` must pass rt::check_plan_interface (plan_types.hpp). No heap after
// construction (and none at all for fixed capacities), no exceptions.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "ltl2cbf_rt/dense_rows.hpp"
#include "ltl2cbf_rt/identity_qp.hpp"
#include "ltl2cbf_rt/neighbour_grid.hpp"
#include "ltl2cbf_rt/plan_types.hpp"
#include "ltl2cbf_rt/status.hpp"
#include "ltl2cbf_rt/uncertainty.hpp"

namespace ltl2cbf::rt {

/// What a QP row is, for stall reports: `index` is the literal's position in
/// the problem's goal or safe list, or the agent; `other` the second agent of
/// a collision row, the side of a workspace row.
enum class RowKind : unsigned char { kReach, kGoal, kSafe, kWorkspace, kCollision, kSpeed };
struct RowTag {
  RowKind kind;
  unsigned short index, other;
};

struct ExecutorOptions {
  double stall_time = 10.0;  ///< s without progress before kStalled
  UnicycleLimits unicycle;   ///< GRITSbot
  /// Host-sized plans: teams of at least this many agents pair bodies
  /// through a neighbour grid (the same rows as scanning every pair).
  int neighbour_grid_from = 16;
};

/// `Rows`: the QP's rows and solver (dense_rows.hpp's interface); DenseRows
/// unless a host executor of a large team brings a sparse one.
/// `Scalar`: the arithmetic of every step, double by default; float for
/// single-precision FPUs (FloatExecutor below, with DenseRowsFloat). The
/// plan's tables stay double and are converted once, at construction.
template <class Plan, template <int, int> class Rows = DenseRows, class Scalar = double>
class Executor {
  static_assert(std::is_floating_point_v<Scalar>, "Scalar is float or double");
  static_assert(check_plan_interface<Plan, Scalar>(), "");
  static constexpr int cap(std::size_t v) { return v == 0 ? Eigen::Dynamic : static_cast<int>(v); }

 public:
  static constexpr int kMaxN = cap(Plan::kMaxStateDim);
  static constexpr int kMaxAgents = kMaxN == Eigen::Dynamic ? Eigen::Dynamic : kMaxN / 2;
  static constexpr int kSlacks = 3;  // reach, safety, bodies
  static constexpr int kVariables = kMaxN == Eigen::Dynamic ? Eigen::Dynamic : kMaxN + kSlacks;
  // The octagon, and the diamond of a unicycle's wheel limits (plans that
  // declare no unicycles need no room for it).
  static constexpr int kSpeedRowsPerAgent = has_unicycles<Plan>() ? 12 : 8;
  /// Collision rows: every pair, at most 8 per agent for large teams.
  static constexpr int collision_capacity(int agents) {
    const int pairs = agents * (agents - 1) / 2;
    return pairs < 8 * agents ? pairs : 8 * agents;
  }
  /// Reach, goal and safe rows, then workspace, speed and collision rows per agent.
  static constexpr int capacity_rows(int agents, int goals, int safe) {
    return 1 + goals + safe + (4 + kSpeedRowsPerAgent) * agents + collision_capacity(agents);
  }
  static constexpr int kRows = kMaxN == Eigen::Dynamic ? Eigen::Dynamic
                                                       : capacity_rows(kMaxN / 2, static_cast<int>(Plan::kMaxGoals),
                                                                       static_cast<int>(Plan::kMaxSafe));
  using RowMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kRows, kVariables>;
  using RowVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kRows, 1>;
  using VarVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kVariables, 1>;
  using StateVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxN, 1>;
  using AgentVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxAgents, 1>;
  using TagVector = Eigen::Matrix<unsigned short, Eigen::Dynamic, 3, Eigen::RowMajor, kRows, 3>;

  /// Precondition: `plan` outlives the executor; with fixed capacities,
  /// plan.state_dim() ≤ kMaxStateDim and problems within kMaxGoals/kMaxSafe.
  /// With capacities 0 (host plans) this is the only call that allocates.
  explicit Executor(const Plan& plan, ExecutorOptions options = {}) : plan_(plan), options_(options) {
    n_ = static_cast<int>(plan.state_dim());
    agents_ = static_cast<int>(plan.num_agents());
    const int goals = Plan::kMaxGoals == 0 ? max_literals(true) : static_cast<int>(Plan::kMaxGoals);
    const int safe = Plan::kMaxSafe == 0 ? max_literals(false) : static_cast<int>(Plan::kMaxSafe);
    max_collision_rows_ = collision_capacity(agents_);
    capacity_ = capacity_rows(agents_, goals, safe);
    if (kRows != Eigen::Dynamic && capacity_ > kRows) capacity_ = kRows;
    if (kMaxN == Eigen::Dynamic) {
      // Host-sized plans may be large teams: let the QP index A's non-zeros
      // (collision, speed and workspace rows touch 2–4 inputs and the slacks).
      const int per_agent_rows = capacity_ - (1 + goals + safe);
      A_.setup(n_ + kSlacks, capacity_, per_agent_rows * 7 + (1 + goals + safe) * (n_ + kSlacks));
    } else {
      A_.setup(n_ + kSlacks, capacity_, 0);  // fixed capacities: no heap at all
    }
    dirty_rows_ = capacity_;  // setup leaves the rows unset
    b_.resize(capacity_);
    tags_.resize(capacity_, 3);
    f_ = VarVector::Zero(n_ + kSlacks);
    points_.resize(n_);
    u_.resize(n_);
    if constexpr (kLargeTeams)
      gradient_ = StateVector::Zero(n_);  // (kept zero outside each literal's support)
    else
      gradient_.resize(n_);
    lower_.resize(n_);
    upper_.resize(n_);
    headings_.resize(agents_);
    speed_.resize(agents_);
    reach_.resize(agents_);
    wobble_.resize(agents_);
    if constexpr (kMayBeRobust) {
      robust_.margin = AgentVector::Zero(agents_);
      robust_.rate = AgentVector::Zero(agents_);
      robust_.goal_shift = GoalVector::Zero(goals);
    }
    if constexpr (kPoseMargins) {
      pose_margin_ = AgentVector::Zero(agents_);
      held_ = AgentVector::Zero(agents_);
    }
    route_of_.resize(agents_);
    waypoint_.resize(agents_);
    if constexpr (kLargeTeams) {
      large_.grid.setup(agents_);
      large_.near.resize(agents_);
    }
    radius_.resize(agents_);
    max_speed_.resize(agents_);
    projection_.resize(agents_);
    goal_value_.resize(goals);
    goal_level_.resize(goals);
    safe_value_.resize(safe);
    safe_avoid_.resize(safe);
    const auto& prm = plan.parameters();
    const auto& ws = plan.workspace();
    // What the runtime keeps — the workspace, the gaps between bodies and
    // every safety literal — it keeps `inset` inside, so that neither the QP's feasibility tolerance
    // (τ(1 + |b| + ‖u‖∞) on a bound of u, at most τ·(dt + scale + reach) in
    // position) nor rounding the position can carry a body across.
    const Scalar scale = rounding_scale(Scalar(ws.xmin), Scalar(ws.xmax), Scalar(ws.ymin), Scalar(ws.ymax));
    const Scalar inset = 4 * QpThresholds<Scalar>::kTolerance * (4 + scale);
    num_ =
        Numbers{Scalar(prm.gamma),
                Scalar(prm.rho),
                Scalar(prm.alpha),
                Scalar(prm.dt),
                Scalar(prm.collision_margin) + inset,
                Scalar(prm.waypoint_tolerance),
                {Scalar(ws.xmin) + inset, Scalar(ws.xmax) - inset, Scalar(ws.ymin) + inset, Scalar(ws.ymax) - inset}};
    inset_rate_ = inset / num_.dt;
    const auto& lim = options_.unicycle;
    wheels_ = Wheels{Scalar(lim.max_linear), Scalar(lim.wheel_radius), Scalar(lim.base_length)};
    stall_time_ = Scalar(options_.stall_time);
    const Scalar dt = num_.dt;
    for (int a = 0; a < agents_; ++a) {
      const auto& ag = plan.agent(static_cast<std::size_t>(a));
      const Scalar l = Scalar(ag.projection_distance);
      const Scalar declared = Scalar(ag.max_speed);  // compared in Scalar: a float build links no double compare
      Scalar v = declared > 0 ? declared : Scalar(0), wobble = 0;
      if (ag.dynamics == Dynamics::kUnicycle) {
        v = unicycle_speed_bound(v, l, wheels_.max_linear, wheels_.base_length);
        // |e| ≤ ½·|u|²·dt²/l on the exact arc; 0.55 also covers the
        // Robotarium's Euler step (the turn ω·dt stays below 1 rad).
        wobble = Scalar(0.55) * v * v * dt * dt / l;
      }
      if (robust()) {
        const auto cost = uncertainty_cost<Scalar>(prm.uncertainty, v, ag.dynamics == Dynamics::kUnicycle ? l : 0);
        robust_.margin(a) = cost.margin;
        robust_.rate(a) = cost.rate;
      }
      wobble_(a) = wobble;
      wobbles_ = wobbles_ || wobble > 0;
      speed_(a) = v;                // 0: unbounded
      reach_(a) = v * dt + wobble;  // per-period displacement bound D
      radius_(a) = Scalar(ag.clearance_radius);
      max_speed_(a) = declared > 0 ? declared : Scalar(0);
      projection_(a) = ag.dynamics == Dynamics::kUnicycle ? l : Scalar(0);
    }
    reset();
  }

  /// Back to the first problem, as constructed.
  void reset() {
    for (int a = 0; a < agents_; ++a)
      if (!(speed_(a) > 0)) reach_(a) = 2 * num_.gamma * num_.dt;
    problem_ = 0;
    cycles_ = 0;
    steps_in_problem_ = 0;
    best_progress_ = -kHuge;
    last_progress_step_ = 0;
    qp_status_ = QpStatus::kSolved;
    rows_ = 0;
    blocking_ = 0;
    collision_rows_dropped_ = false;
    enter_problem();
  }

  /// Resumes at problem `problem` (< plan.num_problems()) with `cycles`
  /// completed, as if just switched to it: a controller restarted mid-run
  /// picks up where observation says the mission is.
  void resume(std::size_t problem, std::size_t cycles) {
    reset();
    problem_ = problem < plan_.num_problems() ? problem : 0;
    cycles_ = cycles;
    enter_problem();
  }

  static constexpr bool kPoseMargins = has_pose_margins<Plan>();
  /// Host plans only (kPoseMargins): agent a's measured position may be up
  /// to `metres` from its true one (a late or noisy pose), so each safety
  /// literal, the workspace and every body gap involving it keep that much
  /// more room (ℓ − ‖∇ₐℓ‖·metres is kept instead of ℓ). Until the next call.
  void set_pose_margin(int a, Scalar metres) {
    static_assert(kPoseMargins, "the plan does not declare kPoseMargins");
    pose_margin_(a) = metres > 0 ? metres : Scalar(0);
  }
  /// Host plans only: holds agent a still — its input is fixed at zero, so
  /// the others' collision rows take the whole gap and they keep clear of
  /// it as of an obstacle (a robot whose pose is stale). Literals and body
  /// gaps that only held agents act on get no row (no input can keep them).
  void set_held(int a, bool held) {
    static_assert(kPoseMargins, "the plan does not declare kPoseMargins");
    held_(a) = held ? Scalar(1) : Scalar(0);
  }

  /// One control period at the stacked controlled points `x` (state_dim
  /// values): switches problems whose goal holds, then writes the input into
  /// `u` (state_dim). `u_nom`: the input to stay close to (state_dim), or
  /// nullptr for the default — in the distance formulation each agent heads
  /// for its unreached goals at its speed; in the paper's, zero (the
  /// minimum-energy QP). Unicycle agents stepped here get a heading-free
  /// speed set (the disc inside their wheel limits); step_unicycle uses the heading.
  StepStatus step(const Scalar* x, Scalar* u, const Scalar* u_nom = nullptr) {
    headings_known_ = false;
    return step_points(x, u, u_nom);
  }

  /// One control period from poses (x, y, θ per agent, 3·num_agents values):
  /// the controlled points are the near-identity projections, and `dxu`
  /// (2·num_agents) receives (v, ω) per unicycle — within the wheel limits,
  /// never scaled afterwards — and (u_x, u_y) per single integrator. A
  /// non-finite pose gives dxu = 0 and kInvalidInput.
  StepStatus step_unicycle(const Scalar* poses, Scalar* dxu) {
    for (int a = 0; a < agents_; ++a) {
      const Scalar th = poses[3 * a + 2], l = projection_(a);
      headings_(a) = th;
      points_(2 * a) = poses[3 * a] + l * std::cos(th);
      points_(2 * a + 1) = poses[3 * a + 1] + l * std::sin(th);
    }
    headings_known_ = true;
    const StepStatus status = step_points(points_.data(), u_.data(), nullptr);
    if (status == StepStatus::kInvalidInput) {
      // A non-finite heading would turn the zero input into NaN commands.
      for (int k = 0; k < 2 * agents_; ++k) dxu[k] = 0;
      return status;
    }
    const Scalar max_wheel = wheels_.max_linear / wheels_.wheel_radius;
    for (int a = 0; a < agents_; ++a) {
      const Scalar ux = u_(2 * a), uy = u_(2 * a + 1);
      if (!(projection_(a) > 0)) {
        dxu[2 * a] = ux;
        dxu[2 * a + 1] = uy;
        continue;
      }
      const Scalar c = std::cos(headings_(a)), s = std::sin(headings_(a));
      Scalar v = c * ux + s * uy, w = (-s * ux + c * uy) / projection_(a);
      // The diamond rows keep the wheels within limits; this only removes rounding.
      const Scalar wheel = (std::abs(v) + std::abs(w) * Scalar(0.5) * wheels_.base_length) / wheels_.wheel_radius;
      if (wheel > max_wheel) {
        v *= max_wheel / wheel;
        w *= max_wheel / wheel;
      }
      dxu[2 * a] = v;
      dxu[2 * a + 1] = w;
    }
    return status;
  }

  /// Agent a's controlled point's speed bound (m/s): its declared speed, for
  /// unicycles at most what the wheel limits allow; 0 when none is known.
  Scalar speed_bound(int a) const { return speed_(a); }
  /// What the plan's declared uncertainty costs agent a (uncertainty.hpp):
  /// the room its rows keep (m) and the velocity they reserve (m/s); 0
  /// without declared uncertainty.
  Scalar robust_margin(int a) const { return robust() ? robust_.margin(a) : Scalar(0); }
  Scalar robust_rate(int a) const { return reserve(a); }
  /// The active problem's index into plan_.problem().
  std::size_t problem() const { return problem_; }
  /// How many times the cycle was completed.
  std::size_t cycles_completed() const { return cycles_; }
  /// Seconds spent in the active problem (control periods × dt).
  Scalar time_in_problem() const { return static_cast<Scalar>(steps_in_problem_) * num_.dt; }
  QpStatus qp_status() const { return qp_status_; }
  /// Rows of the last QP and those active at its solution (what blocks the robots).
  /// (The workspace is bounds on the inputs, not rows, unless the step was relaxed.)
  int row_count() const { return rows_; }
  /// What row r (< row_count()) of the last QP is.
  RowTag row_tag(int r) const { return tag(r); }
  int blocking_count() const { return blocking_; }
  RowTag blocking(int k) const {
    const int c = blocking_rows_[k];
    if (c < rows_) return tag(c);
    // A workspace bound: u_v ≥ lower_v (rows_ + 2v), u_v ≤ upper_v (rows_ + 2v + 1).
    const int v = (c - rows_) / 2;
    return {RowKind::kWorkspace, static_cast<unsigned short>(v / 2),
            static_cast<unsigned short>(2 * (v % 2) + (c - rows_) % 2)};
  }
  /// The active problem's route of agent `a`, or nullptr; and the index of
  /// the waypoint it is heading for (route->count once it has arrived).
  const Route* route(int a) const { return route_of_(a) < 0 ? nullptr : &plan_.problem(problem_).routes[route_of_(a)]; }
  int waypoint(int a) const { return waypoint_(a); }
  /// Whether a step had more pairs in range than the collision-row capacity
  /// (8 per agent for large teams); the closest pairs first is not guaranteed.
  bool collision_rows_dropped() const { return collision_rows_dropped_; }

  /// ℓ of a literal: h for "true", avoid_level − h for "false".
  template <class L>
  Scalar literal(const L& l, const Scalar* x) const {
    return cached_literal(l, Scalar(plan_.avoid_level(l.proposition)), x);
  }
  /// The value of ℓ at which a goal literal counts as reached.
  template <class L>
  Scalar target(const L& l) const {
    // Problems only move forward, so the margin is not hysteresis: it is
    // what a visit means (visit_margin inside), as realizability assumed.
    return l.sense < 0 ? Scalar(0) : Scalar(plan_.visit_level(l.proposition));
  }

 private:
  static constexpr Scalar kHuge = std::numeric_limits<Scalar>::max();
  static Scalar sign(Scalar v) { return v > 0 ? Scalar(1) : (v < 0 ? Scalar(-1) : Scalar(0)); }

  int max_literals(bool goals) const {
    std::size_t most = 0;
    for (std::size_t j = 0; j < plan_.num_problems(); ++j) {
      const std::size_t k = goals ? plan_.problem(j).goal_count : plan_.problem(j).safe_count;
      most = k > most ? k : most;
    }
    return static_cast<int>(most);
  }

  template <class L>
  bool in_composite(const L& l) const {
    return l.sense > 0 && plan_.is_region(l.proposition);
  }
  // Whether a goal literal gets a row (and nominal input): not implied, and
  // its agent is not still on a required route (a route that is only a
  // nominal input leaves the agent's goals in the composite row).
  template <class L>
  bool has_row(const L& l) const {
    if (l.implied) return false;
    if (!routes_ || !plan_.is_region(l.proposition)) return true;
    const Route* r = routing(static_cast<int>(plan_.agent_of(l.proposition)));
    return !r || !r->required;
  }
  // The route agent a is following, while it has waypoints ahead.
  const Route* routing(int a) const {
    if (!routes_) return nullptr;
    const Route* r = route(a);
    return r && waypoint_(a) < r->count ? r : nullptr;
  }
  // w: a route's waypoint (the plan's table, double).
  static Scalar distance_to(const Scalar* x, int a, const double* w) {
    const Scalar dx = Scalar(w[0]) - x[2 * a], dy = Scalar(w[1]) - x[2 * a + 1];
    return std::sqrt(dx * dx + dy * dy);
  }
  void enter_problem() {
    for (int a = 0; a < agents_; ++a) {
      route_of_(a) = -1;
      waypoint_(a) = 0;
    }
    const auto& p = plan_.problem(problem_);
    for (std::size_t k = 0; k < p.route_count; ++k) route_of_(p.routes[k].agent) = static_cast<int>(k);
    routes_ = p.route_count > 0;
    // The problem's levels in Scalar, converted once (not per step).
    for (std::size_t i = 0; i < p.goal_count; ++i) {
      const auto& l = p.goal[i];
      goal_level_(i) = l.sense > 0 ? target(l) : Scalar(plan_.avoid_level(l.proposition));
    }
    for (std::size_t i = 0; i < p.safe_count; ++i) safe_avoid_(i) = Scalar(plan_.avoid_level(p.safe[i].proposition));
    reach_rate_ = Scalar(p.reach_rate);
  }
  // Waypoints reached move each route on; progress restarts with the next
  // leg. A waypoint another body stands on counts as reached once the agent
  // is as close as the bodies allow: robots whose routes share a corner (a
  // passage) would otherwise wait for each other there forever.
  void update_waypoints(const Scalar* x) {
    const Scalar tol = num_.waypoint_tolerance;
    for (int a = 0; a < agents_ && routes_; ++a) {
      const Route* r = route(a);
      if (!r) continue;
      const int before = waypoint_(a);
      while (waypoint_(a) < r->count && (distance_to(x, a, r->points + 2 * waypoint_(a)) <= tol ||
                                         occupied(x, a, r->points + 2 * waypoint_(a), tol)))
        ++waypoint_(a);
      if (waypoint_(a) != before) best_progress_ = -kHuge;
    }
  }
  bool occupied(const Scalar* x, int a, const double* w, Scalar tol) const {
    const Scalar mine = distance_to(x, a, w);
    for (int b = 0; b < agents_; ++b) {
      if (b == a) continue;
      const Scalar gap = radius_(a) + radius_(b) + num_.collision_margin;
      if (distance_to(x, b, w) < gap && mine <= gap + tol) return true;
    }
    return false;
  }

  // Progress of the active problem at x (its literals evaluated there): Σ α ℓ_i over the composite row's
  // goals plus Σ min(ℓ_k − v_k, 0) over the goals with their own rows.
  Scalar progress(const Scalar* x) const {
    const auto& p = plan_.problem(problem_);
    Scalar sum = 0;
    for (std::size_t i = 0; i < p.goal_count; ++i) {
      if (!has_row(p.goal[i])) continue;
      const Scalar l = goal_value_(i), gap = goal_gap(i);
      if (in_composite(p.goal[i]))
        sum += num_.alpha * l;
      else
        sum += gap < 0 ? gap : Scalar(0);
    }
    // Agents on a route: minus the length still to go.
    for (int a = 0; a < agents_ && routes_; ++a) {
      const Route* r = routing(a);
      if (!r || !r->required) continue;
      Scalar ahead = distance_to(x, a, r->points + 2 * waypoint_(a));
      for (int k = waypoint_(a) + 1; k < r->count; ++k) {
        const Scalar dx = Scalar(r->points[2 * k]) - Scalar(r->points[2 * k - 2]),
                     dy = Scalar(r->points[2 * k + 1]) - Scalar(r->points[2 * k - 1]);
        ahead += std::sqrt(dx * dx + dy * dy);
      }
      sum -= num_.alpha * ahead;
    }
    return sum;
  }
  // The active problem's literals at x, once per step (rows, the switch and
  // progress all read them): ℓ per goal and safe literal.
  void evaluate_literals(const Scalar* x) {
    const auto& p = plan_.problem(problem_);
    for (std::size_t i = 0; i < p.goal_count; ++i) goal_value_(i) = cached_literal(p.goal[i], goal_level_(i), x);
    for (std::size_t i = 0; i < p.safe_count; ++i) safe_value_(i) = cached_literal(p.safe[i], safe_avoid_(i), x);
    if (robust())
      for (std::size_t i = 0; i < p.goal_count; ++i) robust_.goal_shift(i) = robust_shift(p.goal[i], x);
  }
  // ℓ with the avoid level given (the active problem's, converted once).
  template <class L>
  Scalar cached_literal(const L& l, Scalar avoid, const Scalar* x) const {
    const Scalar h = plan_.value(l.proposition, x);
    return l.sense > 0 ? h : avoid - h;
  }
  // ℓ − target of goal i at this step's x (target: the visit level for
  // "true" goals, 0 for "false" ones).
  // With declared uncertainty, the gap the measured point must close is
  // larger by what the true point may lag behind (robust_.goal_shift).
  EIGEN_ALWAYS_INLINE Scalar goal_gap(std::size_t i) const {
    const Scalar gap = plan_.problem(problem_).goal[i].sense > 0 ? goal_value_(i) - goal_level_(i) : goal_value_(i);
    return robust() ? gap - robust_.goal_shift(i) : gap;
  }
  bool goal_reached() const {
    const auto& p = plan_.problem(problem_);
    for (std::size_t i = 0; i < p.goal_count; ++i)
      if (goal_gap(i) < 0) return false;
    return true;
  }

  void advance() {
    ++problem_;
    if (problem_ == plan_.num_problems()) {
      problem_ = plan_.first_cycle_problem();
      ++cycles_;
    }
    steps_in_problem_ = 0;
    best_progress_ = -kHuge;
    last_progress_step_ = 0;
    enter_problem();
  }

  // v^ρ and v^(1/ρ) for v ≥ 0. The paper's ρ = ½ is a square root (one
  // instruction on an FPU, where powf costs hundreds) and a square. ρ is read
  // from the plan: generated plans' parameters are constexpr, so the compiler
  // keeps only the branch taken (and no powf at all for ρ = ½).
  Scalar power_rho(Scalar v) const {
    if (plan_.parameters().rho == 0.5) return std::sqrt(v);
    if (plan_.parameters().rho == 1.0) return v;
    return std::pow(v, num_.rho);
  }
  Scalar power_inverse_rho(Scalar v) const {
    if (plan_.parameters().rho == 0.5) return v * v;
    if (plan_.parameters().rho == 1.0) return v;
    return std::pow(v, 1 / num_.rho);
  }
  // κ(ℓ) of the invariance rows.
  EIGEN_ALWAYS_INLINE Scalar kappa(Scalar l) const {
    if (l < 0) return -num_.gamma * power_rho(-l);
    const Scalar rate = num_.gamma * power_rho(l), step = l / num_.dt;
    return rate < step ? rate : step;
  }

  // --- Rows (executor_rows.hpp) ----------------------------------------------
  // Each builder appends rows through begin_row/finish_row; a row's
  // coefficients and bound are normalised by its gradient's norm so that
  // relaxation slacks compare like with like (m/s).
  EIGEN_ALWAYS_INLINE int begin_row(RowKind kind, int index, int other, int level);
  // A non-finite coefficient makes the norm non-finite (so does a norm that
  // overflows: a gradient beyond 1e154 in double, 1e19 in float, is no
  // number to steer by either); the step then refuses (kInvalidInput).
  void finish_row(int r, Scalar bound);
  // A row whose normal is a unit vector already (one ±1 entry): no norm to divide by.
  void finish_unit_row(int r, Scalar bound);
  int level(int r) const { return tags_(r, 0) >> 8; }
  RowTag tag(int r) const;

  // ∇ℓ into gradient_; returns Σ_a |∇_a ℓ|·e_a (the unicycle term).
  // Outside the agents support_first() .. support_last() − 1 it is zero.
  template <class L>
  Scalar literal_gradient(const L& l, const Scalar* x, bool break_symmetry = false);
  // Host-sized plans may be large teams: a literal's gradient is kept to the
  // agents it depends on (a region literal's one agent: rows per agent, not
  // per team) and bodies are paired through a neighbour grid. Fixed-capacity
  // (firmware) plans are small teams: they keep the plain loops over the
  // team, the smaller code.
  static constexpr bool kLargeTeams = kMaxN == Eigen::Dynamic;
  int support_first() const {
    if constexpr (kLargeTeams) return large_.support_first;
    return 0;
  }
  int support_last() const {
    if constexpr (kLargeTeams) return large_.support_last;
    return agents_;
  }
  Scalar support_norm2() const {
    if constexpr (kLargeTeams)
      return gradient_.segment(2 * large_.support_first, 2 * (large_.support_last - large_.support_first))
          .squaredNorm();
    return gradient_.squaredNorm();
  }
  // Row r += scale · gradient_ (over its support).
  void add_gradient(int r, Scalar scale) {
    A_.add_vector(r, gradient_.data(), 2 * support_first(), 2 * support_last(), scale);
  }
  Scalar literal_reach(std::size_t proposition) const;
  /// Whether the plan declares uncertainty (a constant false for generated
  /// plans without it: none of the robust terms is compiled in).
  static constexpr bool kMayBeRobust = may_be_robust<Plan>();
  bool robust() const {
    if constexpr (kMayBeRobust)
      return plan_.parameters().uncertainty.any();
    else
      return false;
  }
  /// The room agent a's rows keep: its declared margin and, host plans
  /// only, the pose margin of this step.
  Scalar margin(int a) const {
    if constexpr (kPoseMargins) return robust_.margin(a) + pose_margin_(a);
    return robust() ? robust_.margin(a) : Scalar(0);
  }
  /// The velocity agent a's rows reserve for the errors (0 without declared uncertainty).
  Scalar reserve(int a) const { return robust() ? robust_.rate(a) : Scalar(0); }
  /// Σₐ ‖∇ₐℓ‖·margin(a) for the gradient in gradient_.
  Scalar margin_shift() const;
  /// Σₐ ‖∇ₐℓ‖·robust_rate(a): the velocity the row reserves for the errors.
  Scalar rate_shift() const;
  /// The largest margin(a) of the agents ℓ depends on (the curvature term's ball).
  Scalar literal_margin(std::size_t proposition) const;
  /// What goal literal l's measured value must exceed its true one by:
  /// Σₐ ‖∇ₐℓ‖·marginₐ plus the curvature over that ball. Uses gradient_.
  template <class L>
  Scalar robust_shift(const L& l, const Scalar* x);
  /// Zeroes held agents' parts of gradient_ (their input is fixed at 0);
  /// false when only held agents had a part (a row no input can act on).
  bool drop_held_columns();

  void add_reach_rows(const Scalar* x);

  void add_invariance_rows(const Scalar* x);

  // The workspace as bounds on each input (side 2·axis: x − (min + R) ≥ 0,
  // side 2·axis + 1: (max − R) − x ≥ 0, each an invariance condition on one
  // coordinate): −κ(ℓ_min) + e/dt ≤ u_c ≤ κ(ℓ_max) − e/dt.
  void add_workspace_bounds(const Scalar* x);
  // The same as rows, when the step is relaxed (bodies' rows, relaxed last).
  void add_workspace_rows();

  // Rows only for pairs whose row can bind this step: the approach speed
  // (at most V_i + V_j) exceeds min(γℓ^ρ, ℓ/dt) only for
  // ℓ < max((V/γ)^(1/ρ), V·dt); beyond, the row holds for every admissible u.
  // Pairs in index order (i, then j > i), from the neighbour grid when one is built.
  void add_collision_rows(const Scalar* x);
  // Pair (i, j)'s row if it can bind; false once no more rows fit.
  bool add_collision_row(const Scalar* x, int i, int j);
  // max((V/γ)^(1/ρ), V·dt): the gap below which a pair approaching at V can bind.
  Scalar finite_time_reach(Scalar V) const {
    // (ρ read from the plan: constexpr in generated plans, so one branch is compiled.)
    const Scalar finite =
        plan_.parameters().rho > 0 ? power_inverse_rho(V / num_.gamma) : (V >= num_.gamma ? kHuge : Scalar(0));
    return finite > V * num_.dt ? finite : V * num_.dt;
  }
  // kLargeTeams: buckets the agents by cells as wide as the farthest pair a
  // collision row or keep_right can involve (large_.grid_ready); false when the
  // team is smaller than options_.neighbour_grid_from or some agent has no
  // speed bound (its pairs all get rows): every pair is scanned.
  bool build_neighbour_grid(const Scalar* x);

  // cos and sin of q·fl(π/4) as double rounds them (the tiny values are the
  // cosines of the doubles nearest π/2 and 3π/2): a table in Scalar, no
  // trigonometry and no conversion per step.
  static constexpr Scalar kOctagonNormal[8][2] = {{Scalar(1.0), Scalar(0.0)},
                                                  {Scalar(0.7071067811865476), Scalar(0.7071067811865475)},
                                                  {Scalar(6.123233995736766e-17), Scalar(1.0)},
                                                  {Scalar(-0.7071067811865475), Scalar(0.7071067811865476)},
                                                  {Scalar(-1.0), Scalar(1.2246467991473532e-16)},
                                                  {Scalar(-0.7071067811865477), Scalar(-0.7071067811865475)},
                                                  {Scalar(-1.8369701987210297e-16), Scalar(-1.0)},
                                                  {Scalar(0.7071067811865474), Scalar(-0.7071067811865477)}};
  void add_speed_rows();

  // --- The nominal controller (executor_nominal.hpp) ------------------------
  // The default nominal input: toward each unreached goal at the agent's speed.
  void default_nominal(const Scalar* x);

  // Robots heading for each other through a passage would stop face to face
  // (the symmetric deadlock of collision CBFs); a right-hand rule breaks the
  // symmetry: each agent's nominal input turns right, up to 45°, as another
  // body comes within a body's length ahead of it (Wang, Ames & Egerstedt,
  // "Safety barrier certificates for collisions-free multirobot systems",
  // IEEE T-RO 2017, perturb the nominal input for the same reason).
  void keep_right(const Scalar* x);
  // How far agent a's nominal input (fx, fy) turns for body b ahead of it (0: none).
  Scalar turn_for(const Scalar* x, int a, int b, Scalar fx, Scalar fy) const;
  static constexpr Scalar kKeepRightRange = Scalar(0.1);  // m beyond the body's length ahead

  QpStatus solve_with_slacks(int levels) {
    // Slack s_k relaxes every row of priority ≥ 4 − k by σ = w_k·s_k at cost ½s_k².
    constexpr Scalar kWeight[kSlacks] = {Scalar(1e-3), Scalar(1e-5), Scalar(1e-7)};
    if (levels == 0) return A_.solve(rows_, n_, b_, f_, lower_.data(), upper_.data(), true);
    // Relaxed: the workspace bounds become rows (before the slack columns are set), once.
    if (levels == 1) add_workspace_rows();
    // (The slack columns start each step cleared; level 0 does not read them.)
    for (int r = 0; r < rows_; ++r)
      for (int k = 0; k < kSlacks; ++k) A_.set(r, n_ + k, k < levels && level(r) == 3 - k ? kWeight[k] : Scalar(0));
    return A_.solve(rows_, n_ + kSlacks, b_, f_, nullptr, nullptr, false);
  }

  StepStatus step_points(const Scalar* x, Scalar* u, const Scalar* u_nom) {
    for (int c = 0; c < n_; ++c)
      if (!std::isfinite(x[c]) || (u_nom && !std::isfinite(u_nom[c]))) {
        for (int k = 0; k < n_; ++k) u[k] = 0;
        rows_ = blocking_ = 0;
        return StepStatus::kInvalidInput;
      }
    StepStatus status = StepStatus::kTracking;
    evaluate_literals(x);
    for (std::size_t k = 0; k < plan_.num_problems() && goal_reached(); ++k) {
      advance();
      evaluate_literals(x);
      status = StepStatus::kSwitched;
    }
    ++steps_in_problem_;
    update_waypoints(x);
    A_.clear_rows(dirty_rows_);
    dirty_rows_ = 0;
    rows_ = 0;
    collision_count_ = 0;
    nonfinite_ = false;
    add_reach_rows(x);
    add_invariance_rows(x);
    add_workspace_bounds(x);
    add_collision_rows(x);
    add_speed_rows();
    if (nonfinite_) {
      // A barrier function or its gradient is not finite here.
      for (int k = 0; k < n_; ++k) u[k] = 0;
      blocking_ = 0;
      return StepStatus::kInvalidInput;
    }
    if (u_nom) {
      f_.setZero();
      for (int c = 0; c < n_; ++c) f_(c) = -u_nom[c];
    } else {
      default_nominal(x);
      f_.head(n_) = -f_.head(n_);
    }
    int levels = 0;
    qp_status_ = solve_with_slacks(0);
    while (qp_status_ != QpStatus::kSolved && levels < kSlacks) qp_status_ = solve_with_slacks(++levels);
    blocking_ = 0;
    for (int j = 0; j < A_.active_count() && blocking_ < kMaxBlocking; ++j)
      if (A_.active(j) < rows_ + (levels == 0 ? 2 * n_ : 0))  // rows, and the workspace bounds
        blocking_rows_[blocking_++] = static_cast<unsigned short>(A_.active(j));
    if (qp_status_ != QpStatus::kSolved) {
      for (int c = 0; c < n_; ++c) u[c] = 0;
      return StepStatus::kSafetyInfeasible;
    }
    for (int c = 0; c < n_; ++c) u[c] = A_.solution(c);
    // Agents without a speed bound: the next step's displacement bound is
    // twice this step's, and at least twice the default nominal speed γ's (a
    // heuristic; declare `speed` for the guarantee).
    for (int a = 0; a < agents_; ++a)
      if (!(speed_(a) > 0)) {
        const Scalar v = std::sqrt(u[2 * a] * u[2 * a] + u[2 * a + 1] * u[2 * a + 1]), g = num_.gamma;
        reach_(a) = 2 * (v > g ? v : g) * num_.dt;
      }
    if (levels >= 2)
      status = StepStatus::kSafetyRelaxed;
    else if (levels == 1 && status == StepStatus::kTracking)
      status = StepStatus::kReachRelaxed;
    // Progress: the composite barrier, which Theorem 1 makes rise, plus the
    // shortfall of the goals that have their own rows (each rises while short).
    const auto& p = plan_.problem(problem_);
    const Scalar now = progress(x);
    if (now > best_progress_ + Scalar(1e-9)) {
      best_progress_ = now;
      last_progress_step_ = steps_in_problem_;
    } else if (p.goal_count > 0 &&
               static_cast<Scalar>(steps_in_problem_ - last_progress_step_) * num_.dt > stall_time_ &&
               status != StepStatus::kSwitched && status != StepStatus::kSafetyRelaxed) {
      status = StepStatus::kStalled;
    }
    return status;
  }

  static constexpr int kMaxBlocking = 16;

  const Plan& plan_;
  ExecutorOptions options_;
  int n_ = 0, agents_ = 0, capacity_ = 0, rows_ = 0, max_collision_rows_ = 0, collision_count_ = 0;
  int dirty_rows_ = 0;         // rows written since they were last cleared (begun, kept or not)
  Rows<kRows, kVariables> A_;  // the QP's rows and its solver
  RowVector b_;
  TagVector tags_;
  VarVector f_;
  StateVector points_, u_, gradient_;
  StateVector lower_, upper_;  // the workspace bounds on the inputs, this step
  AgentVector headings_, speed_, reach_, wobble_;
  using AgentIndex = Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxAgents, 1>;
  AgentIndex route_of_, waypoint_;  // per agent: its route in the active problem (−1: none), the next waypoint
  // kLargeTeams only (firmware plans keep none of it): the neighbour grid
  // of this step's points, an agent's neighbours, and which agents
  // gradient_ depends on and may be non-zero for.
  struct LargeTeam {
    NeighbourGrid<kMaxAgents, Scalar> grid;
    AgentIndex near;
    bool grid_ready = false;
    int support_first = 0, support_last = 0;  // the agents the literal in gradient_ depends on
    int written_first = 0, written_last = 0;  // the agents whose parts of gradient_ may be non-zero
  };
  struct SmallTeam {};
  std::conditional_t<kLargeTeams, LargeTeam, SmallTeam> large_;
  // The active problem's literals: ℓ at this step's x, and in Scalar from
  // enter_problem each goal's level (the visit level of a "true" goal, the
  // avoid level of a "false" one) and each safe literal's avoid level.
  using GoalVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, cap(Plan::kMaxGoals), 1>;
  using SafeVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, cap(Plan::kMaxSafe), 1>;
  GoalVector goal_value_, goal_level_;
  SafeVector safe_value_, safe_avoid_;
  Scalar reach_rate_ = 0;
  bool routes_ = false;   // the active problem has routes
  bool wobbles_ = false;  // some agent has a unicycle's wobble
  bool headings_known_ = false;
  bool nonfinite_ = false;  // a row of this step had a non-finite coefficient or bound
  unsigned short blocking_rows_[kMaxBlocking] = {};
  int blocking_ = 0;
  bool collision_rows_dropped_ = false;
  std::size_t problem_ = 0;
  std::size_t cycles_ = 0;
  // Control periods: counted, not summed in Scalar (a float sum of dt drifts).
  unsigned long steps_in_problem_ = 0, last_progress_step_ = 0;
  Scalar best_progress_ = -kHuge;
  QpStatus qp_status_ = QpStatus::kSolved;
  // The largest coordinate magnitude of the workspace, at least 1 m (in
  // Scalar: a float build links no double arithmetic).
  static Scalar rounding_scale(Scalar x0, Scalar x1, Scalar y0, Scalar y1) {
    Scalar s = 1;
    for (const Scalar v : {x0, x1, y0, y1}) s = std::abs(v) > s ? std::abs(v) : s;
    return s;
  }
  // The plan's parameters and agents in Scalar, converted once.
  struct Numbers {
    Scalar gamma, rho, alpha, dt, collision_margin, waypoint_tolerance;
    Scalar workspace[4];  // xmin, xmax, ymin, ymax
  } num_{};
  struct Wheels {
    Scalar max_linear, wheel_radius, base_length;
  } wheels_{};                       // options_.unicycle
  Scalar stall_time_ = 0;            // options_.stall_time
  Scalar inset_rate_ = 0;            // the rounding inset per period, added to every normalised safety row
  AgentVector radius_, projection_;  // clearance radius; projection distance (0: single integrator)
  AgentVector pose_margin_, held_;   // kPoseMargins only: metres of pose uncertainty; 1 for a held agent
  AgentVector max_speed_;            // the declared speed bound (0: none)
  // The declared uncertainty's cost per agent (uncertainty.hpp) and
  // robust_shift per goal; plans that cannot declare it (kRobust false)
  // keep none of it.
  struct RobustCosts {
    AgentVector margin, rate;
    GoalVector goal_shift;
  };
  struct NoCosts {
    struct Zero {  // reads 0, drops writes (only reached when robust(): never)
      struct Sink {
        void operator=(Scalar) {}
      };
      template <class I>
      Sink operator()(I) {
        return {};
      }
      template <class I>
      Scalar operator()(I) const {
        return 0;
      }
    } margin, rate, goal_shift;
  };
  std::conditional_t<may_be_robust<Plan>(), RobustCosts, NoCosts> robust_;
};

/// The executor in single precision, for FPUs without double (Cortex-M4F):
/// the same rows and QP in float. Needs a plan whose barrier functions are
/// templates on the scalar (generated plans).
template <class Plan>
using FloatExecutor = Executor<Plan, DenseRowsFloat, float>;

}  // namespace ltl2cbf::rt

// The row builders and the nominal controller, in files of their own.
#include "ltl2cbf_rt/executor_nominal.hpp"
#include "ltl2cbf_rt/executor_rows.hpp"
