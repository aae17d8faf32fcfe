#include "ltl2cbf/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "ltl2cbf/support/number_text.hpp"

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/sim/events.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/run_monitor.hpp"
#include "ltl2cbf/sim/stall_report.hpp"

namespace ltl2cbf::sim {

std::optional<std::string> range_problem(const char* name, double value, OptionRange range, const char* unit,
                                         bool zero_is_default) {
  if ((zero_is_default && value == 0) || (value >= range.min && value <= range.max)) return std::nullopt;
  std::string text = std::string(name) + " must be in [" + short_text(range.min) + ", " + short_text(range.max) + "]";
  if (*unit) text += std::string(" ") + unit;
  if (zero_is_default) text += " (or 0 for the default)";
  return text + ", not " + short_text(value);
}

std::optional<std::string> check_options(const SimulationOptions& o) {
  if (auto p = range_problem("cycles", static_cast<double>(o.cycles), kCyclesRange, "")) return p;
  if (auto p = range_problem("max_time", o.max_time, kMaxTimeRange, "s", true)) return p;
  if (auto p = range_problem("dt", o.dt, kDtRange, "s", true)) return p;
  if (auto p = range_problem("substeps", o.substeps, kSubstepsRange, "")) return p;
  if (auto p = range_problem("stall_time", o.executor.stall_time, kStallTimeRange, "s")) return p;
  return check_faults(o.faults);
}

namespace {

/// The default time limit: the plan's time bounds for the cycles asked,
/// with slack (the bounds hold without input limits), and a floor for
/// speed-limited robots whose reach rows get relaxed.
double default_max_time(const HostPlan& host, std::size_t cycles) {
  double prefix = 0, cycle = 0;
  for (std::size_t j = 0; j < host.num_problems(); ++j)
    (j < host.first_cycle_problem() ? prefix : cycle) += host.problem(j).time_bound;
  return std::max(1.5 * (prefix + static_cast<double>(cycles) * cycle), 300.0 * static_cast<double>(cycles + 1));
}

void count_status(rt::StepStatus status, SimulationResult& r) {
  r.relaxed_steps += status == rt::StepStatus::kReachRelaxed;
  r.safety_relaxed_steps += status == rt::StepStatus::kSafetyRelaxed;
  r.stalled_steps += status == rt::StepStatus::kStalled;
  r.infeasible_steps += status == rt::StepStatus::kSafetyInfeasible;
  r.frozen_steps += status == rt::StepStatus::kSafetyInfeasible || status == rt::StepStatus::kInvalidInput;
}

/// After the run: why it stopped, Theorem 1's bounds, and the observed trace
/// (with its last cycle repeated) against the formula, as violations.
void check_run(const mission::Mission& m, const SimulationOptions& options, double dt, double t,
               const std::vector<std::size_t>& cycle_start_trace, bool started_at_swap, SimulationResult& r) {
  if (r.cycles >= options.cycles)
    r.stop_reason = StopReason::kCyclesCompleted;
  else if (r.stop_reason == StopReason::kTimeLimit && r.steps >= options.max_steps) {
    r.stop_reason = StopReason::kStepLimit;
    r.violations.push_back({t, "only " + std::to_string(r.cycles) + " of " + std::to_string(options.cycles) +
                                   " cycles were completed within the step limit (" +
                                   std::to_string(options.max_steps) + " steps)"});
  }
  if (r.stop_reason == StopReason::kTimeLimit)
    r.violations.push_back({t, "only " + std::to_string(r.cycles) + " of " + std::to_string(options.cycles) +
                                   " cycles were completed by the time limit"});
  // Theorem 1's bound holds when the QP was solved as stated throughout.
  for (const auto& pr : r.problems)
    if (pr.end >= 0 && !pr.relaxed && pr.end - pr.start > pr.bound + dt + 1e-9)  // switches happen on samples
      r.violations.push_back({pr.end, "problem R" + std::to_string(pr.problem + 1) + " took " +
                                          std::to_string(pr.end - pr.start) + " s, over its bound"});
  // The observed behaviour as a lasso: the trace up to the last completed
  // cycle's start, then that cycle's letters forever.
  if (r.cycles >= 1 && cycle_start_trace.size() < 2)
    r.violations.push_back({t, "no complete cycle was observed in the trace"});
  if (r.cycles >= 1 && cycle_start_trace.size() >= 2) {
    const std::size_t a = cycle_start_trace[cycle_start_trace.size() - 2];
    // A cycle counted from a swap starts at the letter that held then, not at
    // the letter that ended a cycle: it runs through the letter of its own end.
    const std::size_t b = cycle_start_trace.back() + (started_at_swap && cycle_start_trace.size() == 2 ? 1 : 0);
    ltl::LassoWord w;
    w.prefix.assign(r.trace.begin(), r.trace.begin() + static_cast<std::ptrdiff_t>(a));
    w.cycle.assign(r.trace.begin() + static_cast<std::ptrdiff_t>(a), r.trace.begin() + static_cast<std::ptrdiff_t>(b));
    // A cycle during which no proposition changed: its one letter, forever.
    if (w.cycle.empty()) w.cycle.push_back(r.trace[a]);
    std::vector<std::string> names;
    for (const auto& prop : m.propositions) names.push_back(prop.name);
    r.lasso_satisfies = ltl::evaluate(m.formula, w, names);
    if (!r.lasso_satisfies)
      r.violations.push_back({t, "the observed trace, with its last cycle repeated, does not satisfy the formula"});
  }
}

}  // namespace

namespace {

/// The plan the team runs: the compiled one, or one made while running.
struct ActivePlan {
  std::unique_ptr<plan::Replanned> owned;  ///< null for the compiled plan
  const mission::Mission* mission = nullptr;
  const plan::Plan* plan = nullptr;
  std::unique_ptr<HostPlan> host;
  std::unique_ptr<HostExecutor> exec;
  std::size_t index = 0;  ///< 0: the compiled plan; k: the k-th made while running
};

/// What the events due so far have changed, and the goals set aside.
struct World {
  plan::WorldChanges changes;
  std::size_t next_event = 0;
  std::size_t set_aside_at = 0;  ///< the trace's length when changes.set_aside was last added to
};

/// A plan from here under world.changes, for `why` (the events or the
/// stall): swapped into `active` when made; false when none could be made
/// (recorded in r.replans either way).
bool replan(const SimulationOptions& o, double t, std::string why, const RunMonitor& watch, const Plant& plant,
            const World& world, ActivePlan& active, double dt, SimulationResult& r) {
  run::Replan record;
  record.t = t;
  record.event = std::move(why);
  const auto start = std::chrono::steady_clock::now();
  plan::ReplanRequest request{watch.trace(), plant.poses(), world.changes};
  std::optional<plan::Replanned> swap;
  if (o.replanner)
    swap = o.replanner(request, record.note);
  else
    record.note = "no replanner was given";
  record.ok = swap.has_value();
  record.from_lasso = plan::lasso_text(*active.mission, *active.plan);
  if (swap) {
    ActivePlan next;
    next.owned = std::make_unique<plan::Replanned>(std::move(*swap));
    next.mission = &next.owned->mission;
    next.plan = &next.owned->result.plan;
    next.host = std::make_unique<HostPlan>(next.owned->mission, next.owned->result.plan, dt);
    next.exec = std::make_unique<HostExecutor>(*next.host, o.executor);
    next.index = active.index + 1;
    record.note = plan::problems_text(*next.plan);
    record.lasso = plan::lasso_text(*next.mission, *next.plan);
    active = std::move(next);
  }
  // Until the new plan can take its first step: the executor built too.
  record.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  r.replans.push_back(std::move(record));
  return r.replans.back().ok;
}

/// The events due at `t` applied, and a plan from here made for them
/// (replan); true when none were due.
bool replan_for_events(const SimulationOptions& o, double t, const RunMonitor& watch, const Plant& plant, World& world,
                       ActivePlan& active, double dt, SimulationResult& r) {
  std::string events;
  while (world.next_event < o.events.size() && o.events[world.next_event].t <= t + 1e-12) {
    const WorldEvent& e = o.events[world.next_event++];
    apply_event(e, world.changes);
    events += (events.empty() ? "" : "; ") + e.text;
  }
  return events.empty() || replan(o, t, events, watch, plant, world, active, dt, r);
}

/// After the executor reported kStalled: the active problem's goal set aside
/// from where the team is, and a plan from here without it (replan). When
/// none can be made the team keeps to its plan, trying that goal again.
bool replan_for_stall(const SimulationOptions& o, double t, const RunMonitor& watch, const Plant& plant, World& world,
                      ActivePlan& active, double dt, SimulationResult& r) {
  const std::size_t j = active.exec->problem();
  const plan::Letter& goal = active.plan->problem(j).goal;
  world.changes.set_aside.push_back(goal);
  world.set_aside_at = watch.trace().size();
  std::string why = "stall in R" + std::to_string(j + 1) + " (";
  for (const plan::Literal& l : goal.literals())
    why += std::string(why.back() == '(' ? "" : ", ") + (l.positive ? "" : "!") +
           active.mission->propositions[l.proposition].name;
  why += " set aside)";
  return replan(o, t, why, watch, plant, world, active, dt, r);
}

}  // namespace

SimulationResult simulate(const mission::Mission& m, const plan::Plan& plan,
                          const std::vector<automata::BuchiAutomaton>& automata, const SimulationOptions& options) {
  SimulationResult r;
  const double dt = options.dt > 0 ? options.dt : m.params.dt;
  ActivePlan active;
  active.mission = &m;
  active.plan = &plan;
  active.host = std::make_unique<HostPlan>(m, plan, dt);
  active.exec = std::make_unique<HostExecutor>(*active.host, options.executor);
  World world;
  Plant plant(m, options.executor.unicycle);
  // What the controller is given: the true poses, or with faults the poses
  // measured (noise, delay) as a plant of their own, for the points.
  const bool faulty = options.faults.any();
  Plant sensed(m, options.executor.unicycle);
  FaultInjector faults(m, options.faults, options.dt > 0 ? options.dt : m.params.dt, std::max(1, options.substeps));
  if (options.faults.start_noise > 0) {
    std::vector<double> start = plant.poses();
    faults.perturb_start(start);
    plant.set_poses(start.data());
  }
  faults.record(plant.poses());
  bool unicycles = false;
  for (const auto& a : m.agents) unicycles = unicycles || a.dynamics == mission::Dynamics::Unicycle;
  std::vector<double> dxu(active.host->state_dim());
  const double max_time = options.max_time > 0 ? options.max_time : default_max_time(*active.host, options.cycles);
  const int substeps = std::max(1, options.substeps);
  std::vector<std::size_t> cycle_start_trace;  // trace index when each cycle begins
  std::size_t cycles_done = 0;                 // cycles of the plans before the active one
  auto cycles = [&] { return cycles_done + active.exec->cycles_completed(); };
  std::size_t last_problem = active.exec->problem();
  for (std::size_t j = 0; j < plan.num_problems(); ++j) r.first_pass_shortest += plan.problem(j).shortest_time;
  r.problems.push_back({last_problem, 0, 0, -1, active.host->problem(last_problem).time_bound});
  bool in_cycle = active.exec->problem() >= active.host->first_cycle_problem();
  if (in_cycle) cycle_start_trace.push_back(0);
  double stalled_for = 0;
  double t = 0;
  RunMonitor watch(m, *active.host, automata);
  auto observe = [&](double now) {
    watch.observe(now, plant, active.exec->problem());
    r.trace_in_automaton = watch.trace_in_automaton();
  };
  observe(0);
  // The step's sample, then the plant over the period, checked at each substep.
  auto record_and_advance = [&](rt::StepStatus status) {
    Sample s;
    s.t = t;
    s.pose = plant.pose_sample();
    s.problem = active.exec->problem();
    s.plan = active.index;
    s.h.assign(watch.h().begin(), watch.h().begin() + static_cast<std::ptrdiff_t>(m.propositions.size()));
    s.status = status;
    r.samples.push_back(std::move(s));
    const double* drift = options.faults.disturbance > 0 ? faults.draw_disturbance().data() : nullptr;
    for (int k = 1; k <= substeps; ++k) {
      plant.advance(dxu.data(), dt / substeps, drift);
      if (faulty) faults.record(plant.poses());
      observe(t + dt * k / substeps);
    }
    t += dt;
    ++r.steps;
    if (options.progress && r.steps % 2000 == 0) options.progress(t, cycles());
  };
  bool holding = false;          // no plan under the facts now
  bool started_at_swap = false;  // the first cycle start recorded is a swap's
  bool stall_replan_due = false;
  rt::StepStatus last_status = rt::StepStatus::kTracking;  // (what a lost step repeats)
  // The new plan from here on: its problems, its cycles, its safety rows.
  auto swapped = [&](std::size_t cycles_of_old_plan) {
    cycles_done += cycles_of_old_plan;  // (the new executor counts its own)
    watch.set_plan(*active.mission, *active.host);
    last_problem = active.exec->problem();
    r.problems.push_back({last_problem, active.index, t, -1, active.host->problem(last_problem).time_bound});
    // The observed lasso (check_run) is the new plan's: its cycles start afresh.
    cycle_start_trace.clear();
    in_cycle = started_at_swap = last_problem >= active.host->first_cycle_problem();
    if (in_cycle) cycle_start_trace.push_back(watch.trace().size() - 1);
  };
  r.stop_reason = StopReason::kTimeLimit;
  while (cycles() < options.cycles && t < max_time && r.steps < options.max_steps) {
    // Goals set aside on a stall are set aside from where the team was.
    if (!world.changes.set_aside.empty() && watch.trace().size() != world.set_aside_at) world.changes.set_aside.clear();
    if (world.next_event < options.events.size() && options.events[world.next_event].t <= t + 1e-12) {
      const std::size_t before = active.index, cycles_of_this_plan = active.exec->cycles_completed();
      const bool was_holding = holding;
      holding = !replan_for_events(options, t, watch, plant, world, active, dt, r);
      if (!was_holding && (holding || active.index != before)) r.problems.back().end = t;  // (interrupted)
      if (holding && world.next_event >= options.events.size()) break;  // nothing left that could change it
      if (!holding && active.index != before) swapped(cycles_of_this_plan);
    } else if (stall_replan_due && !holding) {
      const std::size_t cycles_of_this_plan = active.exec->cycles_completed();
      if (replan_for_stall(options, t, watch, plant, world, active, dt, r)) {
        r.problems.back().end = t;  // (interrupted)
        swapped(cycles_of_this_plan);
      }
    }
    stall_replan_due = false;
    if (holding) {
      // No plan under the facts now: the team stands still (every literal
      // keeps its value) until the next event changes them.
      std::fill(dxu.begin(), dxu.end(), 0.0);
      record_and_advance(rt::StepStatus::kStalled);
      continue;
    }
    HostExecutor& exec = *active.exec;
    const HostPlan& host = *active.host;
    for (std::size_t a : world.changes.lost) exec.set_held(static_cast<int>(a), true);
    const std::size_t cycles_before = exec.cycles_completed();
    rt::StepStatus status = last_status;
    if (faulty && faults.drop_step()) {
      ++r.dropped_steps;  // (the robots keep the last input)
    } else if (faulty) {
      sensed.set_poses(faults.measure().data());
      status = unicycles ? exec.step_unicycle(sensed.poses().data(), dxu.data())
                         : exec.step(sensed.points().data(), dxu.data());
    } else {
      status = unicycles ? exec.step_unicycle(plant.poses().data(), dxu.data())
                         : exec.step(plant.points().data(), dxu.data());
    }
    last_status = status;
    for (std::size_t a : world.changes.lost) dxu[2 * a] = dxu[2 * a + 1] = 0;  // (lost: it does not move)
    if (status == rt::StepStatus::kReachRelaxed || status == rt::StepStatus::kSafetyRelaxed)
      r.problems.back().relaxed = true;
    if (exec.problem() != last_problem || exec.cycles_completed() != cycles_before) {
      r.problems.back().end = t;
      if (cycles() > 0 && r.first_pass_time < 0) r.first_pass_time = t;
      // A cycle starts when execution first enters the cycle's problems and
      // each time it wraps (a step may pass several problems whose goals
      // already hold).
      std::size_t starts = exec.cycles_completed() - cycles_before;
      if (!in_cycle && (exec.problem() >= host.first_cycle_problem() || starts > 0)) ++starts;
      for (std::size_t k = 0; k < std::min<std::size_t>(starts, 2); ++k)
        cycle_start_trace.push_back(watch.trace().size() - 1);
      in_cycle = in_cycle || starts > 0 || exec.problem() >= host.first_cycle_problem();
      last_problem = exec.problem();
      r.problems.push_back({last_problem, active.index, t, -1, host.problem(last_problem).time_bound});
    }
    count_status(status, r);
    r.actuator_exceedances += !plant.within_limits(dxu.data());
    // A stall is replanned once, when it is first reported; a plan made
    // then that stalls too is replanned in its turn.
    stall_replan_due =
        options.replan_on_stall && options.replanner && status == rt::StepStatus::kStalled && stalled_for == 0;
    stalled_for = status == rt::StepStatus::kStalled ? stalled_for + dt : 0;
    if (stalled_for > options.give_up_after_stall) {
      r.problems.back().end = -1;
      r.stop_reason = StopReason::kStalled;
      r.stall_report = stall_report(*active.mission, host, exec, plant, options.source);
      r.violations.push_back({t, "stalled: the composite progress has not risen for " +
                                     short_text(options.give_up_after_stall + options.executor.stall_time) + " s; " +
                                     r.stall_report});
      break;
    }
    record_and_advance(status);
  }
  if (holding) {
    r.problems.back().end = -1;
    r.stop_reason = StopReason::kNoPlan;
  }
  r.time = t;
  r.cycles = cycles();
  const auto first = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m.propositions.size()));
  };
  r.min_h = first(watch.min_h());
  r.max_h = first(watch.max_h());
  r.trace = watch.trace();
  r.trace_times = watch.trace_times();
  r.min_body_gap = watch.min_body_gap();
  r.min_body_gap_time = watch.min_body_gap_time();
  r.body_overlap_steps = watch.body_overlap_steps();
  r.collision_steps = watch.collision_steps();
  r.violations.insert(r.violations.begin(), watch.violations().begin(), watch.violations().end());
  r.safety_violations = watch.violations().size();
  check_run(m, options, dt, t, cycle_start_trace, started_at_swap, r);
  return r;
}

}  // namespace ltl2cbf::sim
