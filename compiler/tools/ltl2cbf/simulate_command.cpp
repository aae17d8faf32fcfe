// ltl2cbf simulate: compile a mission, run its plan in closed loop, report.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/mission/resolve.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/sim/figures.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/load_plan.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "ltl2cbf_rt/host/to_string.hpp"

namespace ltl2cbf::cli {
namespace {

int fail(const std::string& message) {
  std::cerr << "ltl2cbf: error: " << message << "\n";
  return 1;
}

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

void write_csv(std::ostream& out, const mission::Mission& m, const sim::SimulationResult& r) {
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
}

}  // namespace

int simulate_command(const std::vector<std::string>& args) {
  std::string input, csv, figures;
  sim::SimulationOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    if (a == "--cycles" || a == "--time" || a == "--dt" || a == "--csv" || a == "--figures") {
      const std::string* v = value();
      if (!v) return fail("option '" + a + "' needs a value");
      try {
        if (a == "--cycles") options.cycles = static_cast<std::size_t>(std::stoul(*v));
        else if (a == "--time") options.max_time = std::stod(*v);
        else if (a == "--dt") options.dt = std::stod(*v);
        else if (a == "--csv") csv = *v;
        else figures = *v;
      } catch (const std::exception&) {
        return fail("option '" + a + "' needs a number, not '" + *v + "'");
      }
      if ((a == "--dt" && !(options.dt > 0)) || (a == "--time" && !(options.max_time > 0)))
        return fail("option '" + a + "' needs a positive value");
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "'");
    } else if (input.empty()) {
      input = a;
    } else {
      return fail("more than one mission file");
    }
  }
  if (input.empty())
    return fail("usage: ltl2cbf simulate MISSION.ltl [--cycles K] [--time T] [--dt DT] [--csv FILE] [--figures PREFIX]");
  std::ifstream in(input, std::ios::binary);
  if (!in) return fail("cannot read '" + input + "'");
  std::string text(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>{});
  SourceBuffer source(input, text);
  ltl::FormulaFactory factory;
  Diagnostics diagnostics;
  std::optional<mission::Mission> mission;
  std::optional<plan::Plan> plan;
  std::optional<sim::LoadedPlan> loaded;
  if (input.size() > 5 && input.substr(input.size() - 5) == ".json") {
    loaded = sim::load_plan_json(factory, input, text, diagnostics);  // a compiled plan, run as compiled
    if (loaded) {
      mission = std::move(loaded->mission);
      plan = std::move(loaded->plan);
    }
  } else {
    mission = mission::parse_mission(factory, source, diagnostics);
    if (mission) plan = plan::build_plan(factory, *mission, source, diagnostics);
  }
  format_diagnostics(std::cerr, diagnostics);
  if (!plan) return 1;
  if (!sim::HostPlan::fits(*mission, *plan)) return fail("the mission exceeds the simulator's capacities (16 agents, 16 goal and 48 safety literals per problem)");
  std::vector<std::string> names;
  for (const auto& p : mission->propositions) names.push_back(p.name);
  const auto automaton = automata::translate(factory, mission->formula, names);
  if (::isatty(STDOUT_FILENO)) {
    // A progress bar over the cycles asked for, redrawn in place.
    const std::size_t goal = options.cycles;
    options.progress = [goal](double t, std::size_t cycles) {
      const int width = 30, done = static_cast<int>(width * static_cast<double>(std::min(cycles, goal)) / static_cast<double>(goal));
      std::printf("\r[%.*s%*s] %zu/%zu cycles, t = %.0f s", done, "##############################", width - done, "",
                  cycles, goal, t);
      std::fflush(stdout);
    };
  }
  const sim::SimulationResult r = sim::simulate(*mission, *plan, *automaton.automaton, options);
  if (options.progress) std::printf("\r%70s\r", "");
  std::printf("simulated %.2f s (%zu steps of %g s): %zu of %zu cycles completed\n", r.time, r.steps,
              options.dt > 0 ? options.dt : mission->params.dt, r.cycles, options.cycles);
  for (const auto& pr : r.problems) {
    if (pr.end < 0) std::printf("  R%-3zu started at %8.2f s, still running (bound %.1f s)\n", pr.problem + 1, pr.start, pr.bound);
    else std::printf("  R%-3zu %8.2f s to %8.2f s: %7.2f s (bound %.1f s%s)\n", pr.problem + 1, pr.start, pr.end,
                     pr.end - pr.start, pr.bound, pr.relaxed ? "; reach row relaxed, so it does not apply" : "");
  }
  std::printf("barrier values over the run (min / max of h):\n");
  for (std::size_t i = 0; i < mission->propositions.size(); ++i)
    std::printf("  h_%-12s %10.4g / %-10.4g\n", mission->propositions[i].name.c_str(), r.min_h[i], r.max_h[i]);
  std::printf("QP: %d steps with the reach row relaxed, %d infeasible, %d stalled\n", r.relaxed_steps,
              r.infeasible_steps, r.stalled_steps);
  std::printf("trace: %zu letters; %s; %s\n", r.trace.size(),
              r.trace_in_automaton ? "every prefix agrees with the formula's automaton" : "LEFT the automaton",
              r.lasso_satisfies ? "with its last cycle repeated it satisfies the formula"
                                : "no completed cycle satisfies the formula when repeated");
  for (const auto& v : r.violations) std::printf("violation at %.2f s: %s\n", v.t, v.what.c_str());
  if (!csv.empty()) {
    std::ofstream f(csv, std::ios::binary);
    write_csv(f, *mission, r);
    if (!f) return fail("cannot write '" + csv + "'");
  }
  if (!figures.empty()) {
    std::string error;
    const auto files = sim::write_figures(*mission, *plan, r, figures, error);
    if (files.empty()) return fail(error);
    std::printf("figures:");
    for (const auto& f : files) std::printf(" %s", f.c_str());
    std::printf("\n");
  }
  return r.ok() ? 0 : 1;
}

}  // namespace ltl2cbf::cli
