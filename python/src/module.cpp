// The Python module's compiled part, ltl2cbf._ltl2cbf: a thin driver over the
// driver API (ltl2cbf/driver.hpp), the runtime's Executor over a host plan,
// the run monitor and the simulator. It converts between numpy arrays in the
// Robotarium's layout (2×N points and inputs, 3×N poses) and the stacked
// state, and turns diagnostics into exceptions; python/ltl2cbf/__init__.py
// adds the Pythonic surface (IntEnum statuses, keyword overrides).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/emit/plan_summary.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/sim/events.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/sim/run_monitor.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "ltl2cbf/sim/sweep.hpp"
#include "ltl2cbf_rt/executor.hpp"
#include "ltl2cbf_rt/host/to_string.hpp"
#include "plan_handle.hpp"

namespace py = pybind11;
using namespace ltl2cbf;

namespace {

/// A compilation error: carries the located diagnostics' text.
struct CompileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using python::PlanHandle;
using python::PlanPtr;

PlanPtr finish(driver::Compilation c) {
  if (!c.ok()) {
    std::string text = format_diagnostics(c.diagnostics);
    if (text.empty()) text = "error: the mission did not compile";
    throw CompileError(text);
  }
  if (!sim::HostPlan::fits(*c.mission, *c.plan))
    throw CompileError(
        "error: the plan does not fit the runtime (more than 65535 propositions, or a constraint "
        "longer than 256 instructions)");
  auto h = std::make_shared<PlanHandle>();
  h->c = std::move(c);
  for (const auto& d : h->c.diagnostics.all())
    if (d.severity == Severity::Warning) {
      std::ostringstream one;
      format_diagnostic(one, d);
      h->warnings.push_back(one.str());
    }
  h->host = std::make_unique<sim::HostPlan>(*h->c.mission, *h->c.plan, h->c.mission->params.dt);
  return h;
}

PlanPtr compile(const std::string& text_or_path, bool is_path, const std::string& name, bool robotarium,
                const std::map<std::string, std::string>& parameters) {
  driver::CompileOptions options;
  options.robotarium = robotarium;
  options.parameters = parameters;
  driver::Compilation c;
  {
    py::gil_scoped_release unlocked;
    c = is_path ? driver::compile_mission_file(text_or_path, options)
                : driver::compile_mission_text(name, text_or_path, options);
  }
  auto h = finish(std::move(c));
  h->options = options;
  return h;
}

PlanPtr load(const std::string& text_or_path, bool is_text, const std::string& name) {
  driver::Compilation c;
  {
    py::gil_scoped_release unlocked;
    c = is_text ? driver::load_plan_text(name, text_or_path) : driver::load_plan_file(text_or_path);
  }
  return finish(std::move(c));
}

using python::require_plan;

/// One home for the ranges (sim/simulate.hpp), as the CLI checks its options.
void check(const std::optional<std::string>& problem) {
  if (problem) throw py::value_error(*problem);
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A (rows × N) array, N the number of agents, into per-agent groups of `rows` values.
std::vector<double> columns(const Array& a, py::ssize_t rows, std::size_t agents, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != static_cast<py::ssize_t>(agents))
    throw py::value_error(std::string(what) + " must be a " + std::to_string(rows) + "×" + std::to_string(agents) +
                          " array (one column per agent, as rps's get_poses() gives), not of shape " + [&] {
                            std::string s = "(";
                            for (py::ssize_t k = 0; k < a.ndim(); ++k)
                              s += (k ? ", " : "") + std::to_string(a.shape(k));
                            return s + ")";
                          }());
  std::vector<double> out(static_cast<std::size_t>(rows) * agents);
  auto v = a.unchecked<2>();
  for (std::size_t i = 0; i < agents; ++i)
    for (py::ssize_t r = 0; r < rows; ++r)
      out[static_cast<std::size_t>(rows) * i + static_cast<std::size_t>(r)] = v(r, static_cast<py::ssize_t>(i));
  return out;
}

py::array_t<double> to_columns(const double* stacked, py::ssize_t rows, std::size_t agents) {
  py::array_t<double> out({rows, static_cast<py::ssize_t>(agents)});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < agents; ++i)
    for (py::ssize_t r = 0; r < rows; ++r)
      v(r, static_cast<py::ssize_t>(i)) = stacked[static_cast<std::size_t>(rows) * i + static_cast<std::size_t>(r)];
  return out;
}

std::size_t proposition_index(const PlanHandle& p, const std::string& name) {
  const auto& props = p.mission().propositions;
  for (std::size_t i = 0; i < props.size(); ++i)
    if (props[i].name == name) return i;
  std::string known;
  for (const auto& q : props) known += (known.empty() ? "" : ", ") + q.name;
  throw py::key_error("no proposition '" + name + "' in this plan; propositions: " + known);
}

py::list literals(const PlanHandle& p, const rt::Literal* l, std::size_t count) {
  py::list out;
  for (std::size_t k = 0; k < count; ++k) {
    py::dict d;
    d["proposition"] = p.mission().propositions[l[k].proposition].name;
    d["sense"] = l[k].sense > 0;
    d["implied"] = l[k].implied;
    out.append(d);
  }
  return out;
}

py::list problems(const PlanHandle& p) {
  py::list out;
  const auto& host = *p.host;
  for (std::size_t j = 0; j < host.num_problems(); ++j) {
    const auto& pr = host.problem(j);
    py::dict d;
    d["index"] = j;
    d["in_cycle"] = j >= host.first_cycle_problem();
    d["goal"] = literals(p, pr.goal, pr.goal_count);  // Γ_j
    d["safe"] = literals(p, pr.safe, pr.safe_count);  // Σ_j
    d["time_bound"] = pr.time_bound;
    d["reach_rate"] = pr.reach_rate;
    py::list routes;
    for (std::size_t k = 0; k < pr.route_count; ++k) {
      py::dict r;
      r["agent"] = p.mission().agents[pr.routes[k].agent].name;
      r["required"] = pr.routes[k].required;
      r["waypoints"] = to_columns(pr.routes[k].points, 2, pr.routes[k].count);
      routes.append(r);
    }
    d["routes"] = routes;
    out.append(d);
  }
  return out;
}

py::dict parameters(const mission::Mission& m) {
  py::dict d;
  const auto& p = m.params;
  d["gamma"] = p.gamma;
  d["rho"] = p.rho;
  d["epsilon"] = p.epsilon;
  d["alpha"] = p.alpha;
  d["dt"] = p.dt;
  d["formulation"] = p.formulation == mission::Formulation::Paper ? "paper" : "distance";
  d["visit_margin"] = p.visit_margin;
  d["collision_margin"] = p.collision_margin;
  d["collisions"] = p.collisions;
  d["routes"] = p.plans_routes();
  d["route_clearance"] = p.route_clearance;
  return d;
}

class Executor {
 public:
  Executor(PlanPtr plan, double stall_time, bool replan_on_stall)
      : compiled_(require_plan(plan, "Executor")),
        plan_(compiled_),
        exec_(std::make_unique<sim::HostExecutor>(*plan_->host, options(stall_time))),
        plant_(plan_->mission()),
        stall_time_(stall_time),
        replan_on_stall_(replan_on_stall) {
    u_.resize(plan_->host->state_dim());
  }
  py::tuple step(const Array& points, const std::optional<Array>& u_nom) {
    const std::size_t n = plan_->agents();
    const std::vector<double> x = columns(points, 2, n, "points");
    std::vector<double> nominal;
    if (u_nom) nominal = columns(*u_nom, 2, n, "u_nom");
    poses_.clear();
    for (std::size_t a = 0; a < n; ++a) poses_.insert(poses_.end(), {x[2 * a], x[2 * a + 1], 0.0});
    record_letter(x.data());
    if (holding_) return held(n);
    hold_lost();
    const rt::StepStatus s = exec_->step(x.data(), u_.data(), u_nom ? nominal.data() : nullptr);
    zero_lost();
    after_step(s);
    return py::make_tuple(to_columns(u_.data(), 2, n), static_cast<int>(s));
  }
  py::tuple step_unicycle(const Array& poses) {
    const std::size_t n = plan_->agents();
    const std::vector<double> x = columns(poses, 3, n, "poses");
    poses_ = x;
    plant_.set_poses(x.data());
    record_letter(plant_.points().data());
    if (holding_) return held(n);
    hold_lost();
    const rt::StepStatus s = exec_->step_unicycle(x.data(), u_.data());
    zero_lost();
    after_step(s);
    return py::make_tuple(to_columns(u_.data(), 2, n), static_cast<int>(s));
  }
  std::size_t problem() const { return exec_->problem(); }
  std::size_t cycles_completed() const { return cycles_before_ + exec_->cycles_completed(); }
  double time_in_problem() const { return exec_->time_in_problem(); }
  void reset() { exec_->reset(); }

  /// A change of the world (docs/replanning.md) and a plan from where the
  /// last step was: true when one was made (it runs from the next step),
  /// false when none exists (the robots are sent zero until a change brings one).
  bool change(sim::WorldEvent::Kind kind, const std::string& name) {
    const auto& m = compiled_->mission();
    std::optional<std::size_t> index;
    if (kind == sim::WorldEvent::Kind::Lose) {
      for (std::size_t a = 0; a < m.agents.size(); ++a)
        if (m.agents[a].name == name) index = a;
      if (!index) throw py::value_error("no agent named '" + name + "'");
    } else {
      for (std::size_t r = 0; r < m.regions.size(); ++r)
        if (m.regions[r].name == name) index = r;
      const auto& reported = changes_.obstacles;
      const bool obstacle =
          std::any_of(reported.begin(), reported.end(), [&](const mission::Region& r) { return r.name == name; });
      if (!index && obstacle && kind == sim::WorldEvent::Kind::Open) index = sim::WorldEvent::kObstacle;
      if (!index) throw py::value_error("no region named '" + name + "'");
    }
    sim::WorldEvent e;
    e.t = static_cast<double>(steps_) * compiled_->mission().params.dt;
    e.kind = kind;
    e.index = *index;
    e.obstacle.name = name;
    sim::apply_event(e, changes_);
    return replan();
  }
  /// A new obstacle, `NAME SHAPE CLAUSES` as a mission file's region
  /// (`Crate circle center (0.5, 0.2) radius 0.1`), blocked from now on; a
  /// plan from where the last step was, as change() makes it.
  bool add_obstacle(const std::string& region) {
    const SourceBuffer text("add_obstacle", "0 obstacle " + region + "\n");
    Diagnostics d;
    auto parsed = sim::parse_events(text, compiled_->mission(), d);
    if (!parsed || parsed->size() != 1 || parsed->front().kind != sim::WorldEvent::Kind::Obstacle)
      throw CompileError(d.has_errors() ? format_diagnostics(d) : "add_obstacle: expected NAME SHAPE CLAUSES");
    sim::apply_event(parsed->front(), changes_);
    return replan();
  }
  /// A plan from where the last step was, under the changes in force.
  bool replan() { return replan_from_here(true); }
  const PlanPtr& plan() const { return plan_; }
  const std::string& note() const { return note_; }
  bool holding() const { return holding_; }
  std::size_t replans() const { return replans_; }

 private:
  /// On failure the robots hold (`hold_on_failure`) or keep to the plan.
  bool replan_from_here(bool hold_on_failure) {
    if (trace_.empty()) throw py::value_error("replan() needs a step first: the trace starts with it");
    driver::Replanning r;
    {
      py::gil_scoped_release unlocked;
      r = driver::replan(compiled_->c, plan::ReplanRequest{trace_, poses_, changes_});
    }
    note_ = format_diagnostics(r.diagnostics);
    if (!r.replanned) {
      holding_ = holding_ || hold_on_failure;
      return false;
    }
    holding_ = false;
    ++replans_;
    auto h = std::make_shared<PlanHandle>();
    h->c.input = driver::Compilation::Input::Mission;
    h->c.mission = std::move(r.replanned->mission);
    h->c.plan = std::move(r.replanned->result.plan);
    h->host = std::make_unique<sim::HostPlan>(*h->c.mission, *h->c.plan, h->c.mission->params.dt);
    cycles_before_ += exec_->cycles_completed();
    plan_ = std::move(h);
    exec_ = std::make_unique<sim::HostExecutor>(*plan_->host, options(stall_time_));
    return true;
  }
  /// When the executor first reports a stall, the active problem's goal is
  /// set aside from here and a plan without it replaces the plan, if one is
  /// proved (sim::SimulationOptions::replan_on_stall, for a user's loop).
  void after_step(rt::StepStatus s) {
    ++steps_;
    const bool stalled = s == rt::StepStatus::kStalled;
    if (stalled && !stalled_before_ && replan_on_stall_) {
      changes_.set_aside.push_back(plan_->c.plan->problem(exec_->problem()).goal);
      replan_from_here(false);
    }
    stalled_before_ = stalled;
  }
  static rt::ExecutorOptions options(double stall_time) {
    check(sim::range_problem("stall_time", stall_time, sim::kStallTimeRange, "s"));
    rt::ExecutorOptions o;
    o.stall_time = stall_time;
    return o;
  }
  void record_letter(const double* points) {
    Bits letter;
    for (std::size_t i = 0; i < compiled_->mission().propositions.size(); ++i)
      if (compiled_->host->value(i, points) >= 0) letter.set(i);
    if (trace_.empty() || !(trace_.back() == letter)) {
      trace_.push_back(std::move(letter));
      changes_.set_aside.clear();  // (set aside from where the team was)
    }
  }
  void hold_lost() {
    for (std::size_t a : changes_.lost) exec_->set_held(static_cast<int>(a), true);
  }
  void zero_lost() {
    for (std::size_t a : changes_.lost) u_[2 * a] = u_[2 * a + 1] = 0;
  }
  py::tuple held(std::size_t n) {
    std::fill(u_.begin(), u_.end(), 0.0);
    return py::make_tuple(to_columns(u_.data(), 2, n), static_cast<int>(rt::StepStatus::kStalled));
  }
  PlanPtr compiled_, plan_;
  std::unique_ptr<sim::HostExecutor> exec_;
  sim::Plant plant_;  ///< the projection of unicycle poses to controlled points
  double stall_time_;
  bool replan_on_stall_;
  bool stalled_before_ = false;
  std::size_t steps_ = 0, replans_ = 0;
  std::vector<double> u_, poses_;
  std::vector<Bits> trace_;
  plan::WorldChanges changes_;
  bool holding_ = false;
  std::size_t cycles_before_ = 0;
  std::string note_;
};

/// Letters as Python ints (bit i: proposition i holds), any number of propositions.
py::list letters_to_ints(const std::vector<Bits>& letters) {
  const py::object to_int = py::module_::import("builtins").attr("int");
  py::list out;
  for (const Bits& l : letters) out.append(to_int(l.hex(), 16));
  return out;
}

class Monitor {
 public:
  explicit Monitor(PlanPtr plan)
      : plan_(require_plan(plan, "Monitor")),
        plant_(plan_->mission()),
        watch_(plan_->mission(), *plan_->host, plan_->c.automata) {}
  /// Poses 3×N (x, y, θ), or points 2×N when every agent is a single integrator.
  bool observe(double t, const Array& poses, std::size_t problem) {
    const std::size_t n = plan_->agents();
    if (!std::isfinite(t)) throw py::value_error("t must be a finite time in seconds, not " + std::to_string(t));
    if (problem >= plan_->host->num_problems())
      throw py::value_error("problem " + std::to_string(problem) + " does not exist; the plan has " +
                            std::to_string(plan_->host->num_problems()));
    std::vector<double> p(3 * n, 0.0);
    if (poses.ndim() == 2 && poses.shape(0) == 2) {
      for (const auto& a : plan_->mission().agents)
        if (a.dynamics == mission::Dynamics::Unicycle)
          throw py::value_error("agent " + a.name + " is a unicycle: observe poses (3×N), not points");
      const auto xy = columns(poses, 2, n, "points");
      for (std::size_t i = 0; i < n; ++i) p[3 * i] = xy[2 * i], p[3 * i + 1] = xy[2 * i + 1];
    } else {
      p = columns(poses, 3, n, "poses");
    }
    plant_.set_poses(p.data());
    const std::size_t before = watch_.violations().size();
    watch_.observe(t, plant_, problem);
    return watch_.violations().size() == before;
  }
  py::list violations() const {
    py::list out;
    for (const auto& v : watch_.violations()) out.append(py::make_tuple(v.t, v.what));
    return out;
  }
  bool ok() const { return watch_.violations().empty(); }
  bool trace_in_automaton() const { return watch_.trace_in_automaton(); }
  py::array_t<double> h() const { return py::array_t<double>(watch_.h().size(), watch_.h().data()); }
  py::array_t<double> min_h() const { return py::array_t<double>(watch_.min_h().size(), watch_.min_h().data()); }
  py::array_t<double> max_h() const { return py::array_t<double>(watch_.max_h().size(), watch_.max_h().data()); }
  double min_body_gap() const { return watch_.min_body_gap(); }
  py::list trace() const { return letters_to_ints(watch_.trace()); }

 private:
  PlanPtr plan_;
  sim::Plant plant_;
  sim::RunMonitor watch_;
};

/// simulate(robust=True): the plan's mission compiled again with the injected
/// bounds declared (sim::declared_bounds), as `simulate --robust` does.
PlanPtr with_declared_bounds(const PlanPtr& plan, const sim::FaultModel& faults) {
  if (plan->c.input != driver::Compilation::Input::Mission || !plan->c.source)
    throw py::value_error(
        "robust=True declares the injected bounds in the mission and compiles it again: give a plan from "
        "ltl2cbf.compile, or compile with position_error=..., heading_error=..., delay=..., disturbance=...");
  driver::CompileOptions options = plan->options;
  for (const auto& [name, value] : sim::declared_bounds(faults)) {
    if (options.parameters.count(name))
      throw py::value_error("robust=True declares " + name +
                            " from the injected faults, and the plan was compiled "
                            "with " +
                            name + " set: drop one");
    options.parameters[name] = value;
  }
  const std::string name(plan->c.source->name()), text(plan->c.source->text());
  driver::Compilation c;
  {
    py::gil_scoped_release unlocked;
    c = driver::compile_mission_text(name, text, options);
  }
  auto h = finish(std::move(c));
  h->options = options;
  return h;
}

/// Runs seeds first, first + 1, ... first + count − 1 of a sweep, as
/// `ltl2cbf sweep` runs each (sim/sweep.hpp), on one thread: its JSON
/// (sweep_json), which ltl2cbf.sweep merges over Dask's tasks.
std::string sweep_runs(const PlanPtr& plan, std::uint64_t first, std::size_t count, std::size_t cycles, double max_time,
                       const sim::FaultModel& faults) {
  require_plan(plan, "sweep");
  if (count == 0) throw py::value_error("a sweep needs at least one run");
  sim::SweepOptions o;
  o.runs = count;
  o.seed = first;
  o.jobs = 1;
  o.run.cycles = cycles;
  o.run.max_time = max_time;
  o.run.faults = faults;
  check(sim::check_options(o.run));
  py::gil_scoped_release unlocked;
  return sim::sweep_json(sim::sweep(plan->mission(), *plan->c.plan, plan->c.automata, o));
}

/// The parts' JSON (sweep_runs') merged in order: the sweep's JSON, its
/// summary and its HTML report, as `ltl2cbf sweep --json/--html` write them.
py::tuple sweep_merge(const std::vector<std::string>& parts, const std::string& title) {
  std::vector<sim::SweepResult> read;
  for (const auto& text : parts) {
    auto r = sim::read_sweep_json(text);
    if (!r) throw py::value_error("not a sweep's JSON (sweep_runs)");
    read.push_back(std::move(*r));
  }
  const sim::SweepResult r = sim::merge_sweeps(read);
  return py::make_tuple(sim::sweep_json(r), sim::sweep_summary(r), sim::sweep_html(r, title));
}

py::dict simulate(const PlanPtr& given, std::size_t cycles, double max_time, double dt, int substeps, double stall_time,
                  const std::string& events, const std::string& events_name, bool replan_on_stall,
                  const sim::FaultModel& faults, bool robust) {
  require_plan(given, "simulate");
  const PlanPtr plan = robust ? with_declared_bounds(given, faults) : given;
  sim::SimulationOptions o;
  o.cycles = cycles;
  o.max_time = max_time;
  o.dt = dt;
  o.substeps = substeps;
  o.executor.stall_time = stall_time;
  o.faults = faults;
  check(sim::check_options(o));
  if (plan->c.input == driver::Compilation::Input::Mission) o.source = plan->c.source.get();
  if (!events.empty()) {
    const SourceBuffer text(events_name, events);
    Diagnostics d;
    auto parsed = sim::parse_events(text, plan->mission(), d);
    if (!parsed) throw CompileError(format_diagnostics(d));
    o.events = std::move(*parsed);
  }
  o.replanner = driver::replanner(plan->c);
  o.replan_on_stall = replan_on_stall;
  sim::SimulationResult r;
  {
    py::gil_scoped_release unlocked;
    r = sim::simulate(plan->mission(), *plan->c.plan, plan->c.automata, o);
  }
  const std::size_t n = plan->agents(), k = r.samples.size(), np = plan->mission().propositions.size();
  py::array_t<double> t(static_cast<py::ssize_t>(k)),
      poses({static_cast<py::ssize_t>(k), py::ssize_t{3}, static_cast<py::ssize_t>(n)}),
      h({static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(np)});
  py::array_t<long> problem(static_cast<py::ssize_t>(k)), plan_of(static_cast<py::ssize_t>(k)),
      status(static_cast<py::ssize_t>(k));
  auto tv = t.mutable_unchecked<1>();
  auto pv = poses.mutable_unchecked<3>();
  auto hv = h.mutable_unchecked<2>();
  auto prv = problem.mutable_unchecked<1>();
  auto plv = plan_of.mutable_unchecked<1>();
  auto sv = status.mutable_unchecked<1>();
  for (std::size_t s = 0; s < k; ++s) {
    const auto& sample = r.samples[s];
    const auto ss = static_cast<py::ssize_t>(s);
    tv(ss) = sample.t;
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = static_cast<py::ssize_t>(i);
      pv(ss, 0, ii) = sample.pose[at++];
      pv(ss, 1, ii) = sample.pose[at++];
      pv(ss, 2, ii) = plan->mission().agents[i].dynamics == mission::Dynamics::Unicycle ? sample.pose[at++] : 0.0;
    }
    for (std::size_t i = 0; i < np; ++i) hv(ss, static_cast<py::ssize_t>(i)) = sample.h[i];
    prv(ss) = static_cast<long>(sample.problem);
    plv(ss) = static_cast<long>(sample.plan);
    sv(ss) = static_cast<long>(sample.status);
  }
  py::dict d;
  d["t"] = t;
  d["poses"] = poses;
  d["h"] = h;
  d["problem"] = problem;
  d["plan"] = plan_of;
  d["status"] = status;
  d["cycles"] = r.cycles;
  d["time"] = r.time;
  d["steps"] = r.steps;
  d["stop_reason"] = sim::to_string(r.stop_reason);
  py::list violations;
  for (const auto& v : r.violations) violations.append(py::make_tuple(v.t, v.what));
  d["violations"] = violations;
  d["ok"] = r.ok();
  d["stall_report"] = r.stall_report;
  d["dropped_steps"] = r.dropped_steps;
  py::list replans;
  for (const auto& rp : r.replans) {
    py::dict one;
    one["t"] = rp.t;
    one["event"] = rp.event;
    one["ok"] = rp.ok;
    one["note"] = rp.note;
    one["milliseconds"] = rp.milliseconds;
    one["from_lasso"] = rp.from_lasso;
    one["lasso"] = rp.lasso;
    replans.append(one);
  }
  d["replans"] = replans;
  d["min_h"] = py::array_t<double>(r.min_h.size(), r.min_h.data());
  d["max_h"] = py::array_t<double>(r.max_h.size(), r.max_h.data());
  d["min_body_gap"] = r.min_body_gap;
  d["actuator_exceedances"] = r.actuator_exceedances;
  d["trace"] = letters_to_ints(r.trace);
  d["trace_times"] = r.trace_times;
  return d;
}

template <class T>
std::vector<std::string> names(const std::vector<T>& items) {
  std::vector<std::string> out;
  for (const auto& i : items) out.push_back(i.name);
  return out;
}

}  // namespace

PYBIND11_MODULE(_ltl2cbf, m) {
  m.doc() = "ltl2cbf's compiled part (import ltl2cbf instead)";
  py::register_exception<CompileError>(m, "Error", PyExc_ValueError);
  m.def("compile", &compile, py::arg("text_or_path"), py::arg("is_path"), py::arg("name"), py::arg("robotarium"),
        py::arg("parameters"));
  m.def(
      "step_status_names",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& s : rt::kStepStatusNames) out.emplace_back(s.name, s.meaning);
        return out;
      },
      "the runtime's step statuses, in value order: (name, meaning)");
  m.def("load", &load, py::arg("text_or_path"), py::arg("is_text"), py::arg("name"));
  py::class_<PlanHandle, PlanPtr>(m, "Plan")
      .def_property_readonly("name", [](const PlanHandle& p) { return p.mission().name; })
      .def_property_readonly("formula", [](const PlanHandle& p) { return p.mission().formula_text; })
      .def_property_readonly("agents", [](const PlanHandle& p) { return names(p.mission().agents); })
      .def_property_readonly("regions", [](const PlanHandle& p) { return names(p.mission().regions); })
      .def_property_readonly("constraints", [](const PlanHandle& p) { return names(p.mission().constraints); })
      .def_property_readonly("propositions", [](const PlanHandle& p) { return p.c.proposition_names(); })
      .def_property_readonly("parameters", [](const PlanHandle& p) { return parameters(p.mission()); })
      .def_property_readonly("dt", [](const PlanHandle& p) { return p.mission().params.dt; })
      .def_property_readonly("problems", &problems)
      .def_property_readonly("first_cycle_problem", [](const PlanHandle& p) { return p.host->first_cycle_problem(); })
      .def_property_readonly("warnings", [](const PlanHandle& p) { return p.warnings; })
      .def_property_readonly(
          "dynamics",
          [](const PlanHandle& p) {
            std::vector<std::string> out;
            for (const auto& a : p.mission().agents)
              out.push_back(a.dynamics == mission::Dynamics::Unicycle ? "unicycle" : "single_integrator");
            return out;
          })
      .def(
          "value",
          [](const PlanHandle& p, const std::string& name, const Array& points) {
            const auto x = columns(points, 2, p.agents(), "points");
            return p.host->value(proposition_index(p, name), x.data());
          },
          py::arg("name"), py::arg("points"))
      .def("initial_poses",
           [](const PlanHandle& p) {
             std::vector<double> poses;
             for (const auto& a : p.mission().agents) {
               poses.push_back(a.start.x);
               poses.push_back(a.start.y);
               poses.push_back(a.dynamics == mission::Dynamics::Unicycle ? a.heading : 0.0);
             }
             return to_columns(poses.data(), 3, p.agents());
           })
      .def("to_json", [](const PlanHandle& p) { return plan::write_plan_json(p.mission(), *p.c.plan); })
      .def("summary", [](const PlanHandle& p) {
        std::ostringstream out;
        emit::write_plan_summary(out, p.mission(), *p.c.plan);
        return out.str();
      });
  py::class_<Executor>(m, "Executor")
      .def(py::init<PlanPtr, double, bool>(), py::arg("plan"), py::arg("stall_time") = 10.0,
           py::arg("replan_on_stall") = true)
      .def("step", &Executor::step, py::arg("points"), py::arg("u_nom") = py::none())
      .def("step_unicycle", &Executor::step_unicycle, py::arg("poses"))
      .def_property_readonly("problem", &Executor::problem)
      .def_property_readonly("cycles_completed", &Executor::cycles_completed)
      .def_property_readonly("time_in_problem", &Executor::time_in_problem)
      .def("reset", &Executor::reset)
      .def(
          "block", [](Executor& e, const std::string& r) { return e.change(sim::WorldEvent::Kind::Block, r); },
          py::arg("region"))
      .def(
          "open", [](Executor& e, const std::string& r) { return e.change(sim::WorldEvent::Kind::Open, r); },
          py::arg("region"))
      .def(
          "lose", [](Executor& e, const std::string& a) { return e.change(sim::WorldEvent::Kind::Lose, a); },
          py::arg("agent"))
      .def("add_obstacle", &Executor::add_obstacle, py::arg("region"))
      .def("replan", &Executor::replan)
      .def_property_readonly("plan", &Executor::plan)
      .def_property_readonly("replan_note", &Executor::note)
      .def_property_readonly("holding", &Executor::holding)
      .def_property_readonly("replans", &Executor::replans);
  py::class_<Monitor>(m, "Monitor")
      .def(py::init<PlanPtr>(), py::arg("plan"))
      .def("observe", &Monitor::observe, py::arg("t"), py::arg("poses"), py::arg("problem"))
      .def_property_readonly("violations", &Monitor::violations)
      .def_property_readonly("ok", &Monitor::ok)
      .def_property_readonly("trace_in_automaton", &Monitor::trace_in_automaton)
      .def_property_readonly("h", &Monitor::h)
      .def_property_readonly("min_h", &Monitor::min_h)
      .def_property_readonly("max_h", &Monitor::max_h)
      .def_property_readonly("min_body_gap", &Monitor::min_body_gap)
      .def_property_readonly("trace", &Monitor::trace);
  m.def("simulate", &simulate, py::arg("plan"), py::arg("cycles"), py::arg("max_time"), py::arg("dt"),
        py::arg("substeps"), py::arg("stall_time"), py::arg("events"), py::arg("events_name"),
        py::arg("replan_on_stall"), py::arg("faults"), py::arg("robust"));
  py::class_<sim::FaultModel>(m, "FaultModel")
      .def(py::init([](std::uint64_t seed, const std::string& noise, double position_noise, double heading_noise,
                       double delay, double disturbance, double drop_rate, double start_noise) {
             if (noise != "uniform" && noise != "gaussian")
               throw py::value_error("noise_kind must be 'uniform' or 'gaussian', not '" + noise + "'");
             return sim::FaultModel{
                 .seed = seed,
                 .noise = noise == "gaussian" ? sim::FaultModel::Noise::Gaussian : sim::FaultModel::Noise::Uniform,
                 .position_noise = position_noise,
                 .heading_noise = heading_noise,
                 .delay = delay,
                 .disturbance = disturbance,
                 .drop_rate = drop_rate,
                 .start_noise = start_noise};
           }),
           py::arg("seed"), py::arg("noise"), py::arg("position_noise"), py::arg("heading_noise"), py::arg("delay"),
           py::arg("disturbance"), py::arg("drop_rate"), py::arg("start_noise") = 0.0);
  m.attr("__version__") = LTL2CBF_VERSION;
  m.def("sweep_runs", &sweep_runs, py::arg("plan"), py::arg("first"), py::arg("count"), py::arg("cycles"),
        py::arg("max_time"), py::arg("faults"));
  m.def("with_declared_bounds", &with_declared_bounds, py::arg("plan"), py::arg("faults"));
  m.def("sweep_merge", &sweep_merge, py::arg("parts"), py::arg("title"));
  python::bind_dds(m);
}
