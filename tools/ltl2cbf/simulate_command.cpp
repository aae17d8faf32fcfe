// ltl2cbf simulate: run a mission's plan (or a plan file, as compiled) in closed loop and check the trace.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "commands.hpp"
#include "ltl2cbf/figures/figures.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/report.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, csv, figures, html, events;
  int cycles = 3, substeps = 10;
  double time = 0, dt = 0;
  bool no_replan_on_stall = false;
  FaultOptions faults;
  driver::CompileOptions compile;
};

}  // namespace

// "3", not "3.5", "1e3" or "0x3": what a user means by a count.
const CLI::Validator kWholeNumber(
    [](std::string& s) {
      const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "expected a whole number, not '" + s + "'";
    },
    "");
const CLI::Validator kNumber(
    [](std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size()) return "expected a number, not '" + s + "'";
      return std::isfinite(v) ? std::string() : "expected a finite number, not '" + s + "'";
    },
    "");

bool runnable(const driver::Compilation& c, const driver::CompileOptions& compile) {
  if (report(c.diagnostics) || !c.ok()) return false;
  if ((compile.robotarium || !compile.parameters.empty()) && c.input == driver::Compilation::Input::PlanFile)
    return !fail(
        "--robotarium, --param and --robust change the mission: give it the mission file, not a compiled plan");
  if (!sim::HostPlan::fits(*c.mission, *c.plan))
    return !fail(
        "the mission exceeds the simulator's capacities (65535 propositions; 256 instructions per constraint)");
  return true;
}

void FaultOptions::apply(sim::SimulationOptions& options) const {
  options.faults = model;
  options.faults.noise = kind == "gaussian" ? sim::FaultModel::Noise::Gaussian : sim::FaultModel::Noise::Uniform;
}

bool FaultOptions::declare(driver::CompileOptions& compile) const {
  if (!robust) return true;
  for (const auto& [name, value] : sim::declared_bounds(model)) {
    if (compile.parameters.count(name))
      return !fail("--robust declares " + name + " from the injected faults, and --param sets it too: drop one");
    compile.parameters[name] = value;
  }
  return true;
}

void add_fault_options(CLI::App* cmd, FaultOptions& options) {
  FaultOptions* f = &options;
  // Faults and noise (sim/faults.hpp); check_options states the ranges.
  cmd->add_option("--seed", f->model.seed, "the faults' random seed (default 1): the same seed, the same run")
      ->type_name("N");
  cmd->add_option("--noise", f->model.position_noise,
                  "error of each measured x and y (m: the bound, or σ; as fleet --noise)")
      ->type_name("M")
      ->check(kNumber);
  cmd->add_option("--noise-kind", f->kind, "uniform (bounded, default) or gaussian")
      ->type_name("KIND")
      ->check(CLI::IsMember({"uniform", "gaussian"}));
  cmd->add_option("--heading-noise", f->model.heading_noise, "error of each measured heading (rad; 0.0175 is 1°)")
      ->type_name("RAD")
      ->check(kNumber);
  cmd->add_option("--delay", f->model.delay, "seconds from measurement to actuation (to the plant's substep)")
      ->type_name("S")
      ->check(kNumber);
  cmd->add_option("--disturbance", f->model.disturbance,
                  "an additive velocity on every robot, uniform in the disc of this radius, drawn each period (m/s)")
      ->type_name("V")
      ->check(kNumber);
  cmd->add_option("--drop", f->model.drop_rate, "the chance that a control step is lost (the last input is held)")
      ->type_name("P")
      ->check(kNumber);
  cmd->add_option("--start-noise", f->model.start_noise,
                  "each robot starts displaced uniformly within this much on each axis (m), drawn from the seed")
      ->type_name("M")
      ->check(kNumber);
  cmd->add_flag("--robust", f->robust,
                "declare the injected bounds in the mission (param position_error, heading_error, delay, "
                "disturbance), so that its rows are robust to them");
}

Command add_simulate(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "run a mission's plan in closed loop and check the trace");
  auto o = std::make_shared<Options>();
  cmd->add_option("INPUT", o->input, "a mission file (.ltl, compiled first) or a plan file (JSON, run as compiled)")
      ->required();
  cmd->add_option("--cycles", o->cycles, "stop after K completed cycles (default 3)")
      ->type_name("K")
      ->check(kWholeNumber)
      ->check(CLI::Range(sim::kCyclesRange.min, sim::kCyclesRange.max));
  cmd->add_option("--time", o->time, "stop after T seconds (default: from the plan's time bounds)")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::Range(sim::kMaxTimeRange.min, sim::kMaxTimeRange.max));
  cmd->add_option("--dt", o->dt, "control period in seconds (default: the mission's dt)")
      ->type_name("DT")
      ->check(kNumber)
      ->check(CLI::Range(sim::kDtRange.min, sim::kDtRange.max));
  add_compile_options(cmd, o->compile);
  cmd->add_option("--substeps", o->substeps, "plant steps per control period, each checked (default 10)")
      ->type_name("K")
      ->check(kWholeNumber)
      ->check(CLI::Range(sim::kSubstepsRange.min, sim::kSubstepsRange.max));
  cmd->add_option("--events", o->events,
                  "changes of the world while running, a line each: TIME block|open REGION, TIME lose AGENT; "
                  "the team replans from where it is")
      ->type_name("FILE");
  cmd->add_flag("--no-replan-on-stall", o->no_replan_on_stall,
                "on a stall, keep trying the stalled goal (by default the team sets it aside and replans from here)");
  add_fault_options(cmd, o->faults);
  cmd->add_option("--csv", o->csv, "every step: time, poses, active problem, every h, QP status")->type_name("FILE");
  cmd->add_option("--figures", o->figures, "P_trajectories.{svg,png} (Fig. 1) and P_barriers.{svg,png} (Fig. 2)")
      ->type_name("P");
  cmd->add_option("--html", o->html, "the plan viewer with this run (ltl2cbf view): one self-contained page")
      ->type_name("FILE");
  return [o]() {
    if (!o->faults.declare(o->compile)) return 1;
    const driver::Compilation c = driver::open_file(o->input, o->compile);
    if (!runnable(c, o->compile)) return 1;
    const mission::Mission& m = *c.mission;
    sim::SimulationOptions options;
    options.cycles = static_cast<std::size_t>(o->cycles);
    options.max_time = o->time;
    options.dt = o->dt;
    options.substeps = o->substeps;
    o->faults.apply(options);
    if (auto problem = sim::check_options(options)) return fail(*problem);
    if (c.input == driver::Compilation::Input::Mission) options.source = c.source.get();
    if (!o->events.empty()) {
      auto events = read_events(o->events, m);
      if (!events) return 1;
      options.events = std::move(*events);
    }
    options.replan_on_stall = !o->no_replan_on_stall;
    options.replanner = driver::replanner(c);
    if (::isatty(STDOUT_FILENO)) {
      // A progress bar over the cycles asked for, redrawn in place.
      const std::size_t goal = options.cycles;
      options.progress = [goal](double t, std::size_t cycles) {
        const int width = 30, done = static_cast<int>(width * static_cast<double>(std::min(cycles, goal)) /
                                                      static_cast<double>(goal));
        std::printf("\r[%.*s%*s] %zu/%zu cycles, t = %.0f s", done, "##############################", width - done, "",
                    cycles, goal, t);
        std::fflush(stdout);
      };
    }
    const sim::SimulationResult r = sim::simulate(m, *c.plan, c.automata, options);
    if (options.progress) std::printf("\r%70s\r", "");
    if (!write_output("-", sim::report_text(m, r, options))) return 1;
    if (!o->csv.empty() && !write_output(o->csv, sim::csv_text(m, r))) return 1;
    if (!o->figures.empty()) {
      Diagnostics d;
      const auto files = figures::write_figures(m, *c.plan, r, o->figures, d);
      if (files.empty()) return report(d) | 1;
      std::string line = "figures:";
      for (const auto& f : files) line += " " + f;
      if (!write_output("-", line + "\n")) return 1;
    }
    if (!o->html.empty()) {
      if (!write_output(o->html, viewer_page(c, m, &r.samples, &r.replans))) return 1;
    }
    return r.ok() ? 0 : 1;
  };
}

}  // namespace ltl2cbf::cli
