// ltl2cbf simulate: run a mission's plan (or a plan file, as compiled) in closed loop and check the trace.
#include <unistd.h>

#include <cstdio>
#include <sstream>

#include "commands.hpp"
#include "ltl2cbf/figures/figures.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, csv, figures;
  int cycles = 3;
  double time = 0, dt = 0;
};

const char* status_name(rt::StepStatus s) {
  switch (s) {
    case rt::StepStatus::kTracking: return "tracking";
    case rt::StepStatus::kSwitched: return "switched";
    case rt::StepStatus::kReachRelaxed: return "reach_relaxed";
    case rt::StepStatus::kSafetyInfeasible: return "safety_infeasible";
    case rt::StepStatus::kStalled: return "stalled";
  }
  return "?";
}

std::string csv_text(const mission::Mission& m, const sim::SimulationResult& r) {
  std::ostringstream out;
  out << "t";
  for (const auto& a : m.agents) {
    out << ',' << a.name << ".x," << a.name << ".y";
    if (a.dynamics == mission::Dynamics::Unicycle) out << ',' << a.name << ".theta";
  }
  out << ",problem";
  for (const auto& p : m.propositions) out << ",h_" << p.name;
  out << ",status\n";
  char buf[64];
  for (const auto& s : r.samples) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    out << buf;
    for (double v : s.pose) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << s.problem + 1;
    for (double v : s.h) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << status_name(s.status) << '\n';
  }
  return out.str();
}

/// The run's report, as printed.
std::string report_text(const mission::Mission& m, const sim::SimulationResult& r, const sim::SimulationOptions& o) {
  std::string out;
  char line[512];
  auto add = [&](int n) { out.append(line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1))); };
  add(std::snprintf(line, sizeof line, "simulated %.2f s (%zu steps of %g s): %zu of %zu cycles completed\n", r.time,
                    r.steps, o.dt > 0 ? o.dt : m.params.dt, r.cycles, o.cycles));
  for (const auto& pr : r.problems) {
    if (pr.end < 0)
      add(std::snprintf(line, sizeof line, "  R%-3zu started at %8.2f s, still running (bound %.1f s)\n",
                        pr.problem + 1, pr.start, pr.bound));
    else
      add(std::snprintf(line, sizeof line, "  R%-3zu %8.2f s to %8.2f s: %7.2f s (bound %.1f s%s)\n", pr.problem + 1,
                        pr.start, pr.end, pr.end - pr.start, pr.bound,
                        pr.relaxed ? "; reach row relaxed, so it does not apply" : ""));
  }
  out += "barrier values over the run (min / max of h):\n";
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    add(std::snprintf(line, sizeof line, "  h_%-12s %10.4g / %-10.4g\n", m.propositions[i].name.c_str(), r.min_h[i],
                      r.max_h[i]));
  add(std::snprintf(line, sizeof line, "QP: %d steps with the reach row relaxed, %d infeasible, %d stalled\n",
                    r.relaxed_steps, r.infeasible_steps, r.stalled_steps));
  add(std::snprintf(line, sizeof line, "trace: %zu letters; %s; %s\n", r.trace.size(),
                    r.trace_in_automaton ? "every prefix agrees with the formula's automaton" : "LEFT the automaton",
                    r.lasso_satisfies ? "with its last cycle repeated it satisfies the formula"
                                      : "no completed cycle satisfies the formula when repeated"));
  for (const auto& v : r.violations) {
    add(std::snprintf(line, sizeof line, "violation at %.2f s: ", v.t));
    out += v.what + "\n";
  }
  return out;
}

}  // namespace

Command add_simulate(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "run a mission's plan in closed loop and check the trace");
  auto o = std::make_shared<Options>();
  cmd->add_option("INPUT", o->input, "a mission file (.ltl, compiled first) or a plan file (JSON, run as compiled)")
      ->required();
  cmd->add_option("--cycles", o->cycles, "stop after K completed cycles (default 3)")
      ->type_name("K")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--time", o->time, "stop after T seconds (default: from the plan's time bounds)")
      ->type_name("T")
      ->check(CLI::Range(1e-3, 1e7));
  cmd->add_option("--dt", o->dt, "control period in seconds (default: the mission's dt)")
      ->type_name("DT")
      ->check(CLI::Range(1e-5, 10.0));
  cmd->add_option("--csv", o->csv, "every step: time, poses, active problem, every h, QP status")->type_name("FILE");
  cmd->add_option("--figures", o->figures, "P_trajectories.{svg,png} (Fig. 1) and P_barriers.{svg,png} (Fig. 2)")
      ->type_name("P");
  return [o]() {
    const driver::Compilation c = driver::open_file(o->input);
    if (report(c.diagnostics) || !c.ok()) return 1;
    const mission::Mission& m = *c.mission;
    if (!sim::HostPlan::fits(m, *c.plan))
      return fail("the mission exceeds the simulator's capacities (16 agents, 16 goal and 48 safety literals per problem)");
    sim::SimulationOptions options;
    options.cycles = static_cast<std::size_t>(o->cycles);
    options.max_time = o->time;
    options.dt = o->dt;
    if (::isatty(STDOUT_FILENO)) {
      // A progress bar over the cycles asked for, redrawn in place.
      const std::size_t goal = options.cycles;
      options.progress = [goal](double t, std::size_t cycles) {
        const int width = 30,
                  done = static_cast<int>(width * static_cast<double>(std::min(cycles, goal)) / static_cast<double>(goal));
        std::printf("\r[%.*s%*s] %zu/%zu cycles, t = %.0f s", done, "##############################", width - done, "",
                    cycles, goal, t);
        std::fflush(stdout);
      };
    }
    const sim::SimulationResult r = sim::simulate(m, *c.plan, *c.automaton, options);
    if (options.progress) std::printf("\r%70s\r", "");
    if (!write_output("-", report_text(m, r, options))) return 1;
    if (!o->csv.empty() && !write_output(o->csv, csv_text(m, r))) return 1;
    if (!o->figures.empty()) {
      Diagnostics d;
      const auto files = figures::write_figures(m, *c.plan, r, o->figures, d);
      if (files.empty()) return report(d) | 1;
      std::string line = "figures:";
      for (const auto& f : files) line += " " + f;
      if (!write_output("-", line + "\n")) return 1;
    }
    return r.ok() ? 0 : 1;
  };
}

}  // namespace ltl2cbf::cli
