// ltl2cbf sweep: many seeded runs of one plan under injected faults, with
// the rates of safe and completed runs and their Wilson intervals (sim/sweep.hpp).
#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "ltl2cbf/sim/sweep.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, json, csv, html;
  int runs = 100, cycles = 1, jobs = 1;
  double time = 0;
  std::vector<std::string> grid;
  FaultOptions faults;
  driver::CompileOptions compile;
};

/// A grid's points: every combination of the `--grid NAME=V1,V2,...` values,
/// the first name varying slowest; one empty point without a grid.
std::optional<std::vector<mission::ParameterOverrides>> grid_points(const std::vector<std::string>& grid,
                                                                    const driver::CompileOptions& compile) {
  std::vector<mission::ParameterOverrides> points{{}};
  for (const std::string& axis : grid) {
    const auto eq = axis.find('=');
    const std::string name = axis.substr(0, eq);
    if (eq == std::string::npos || name.empty() || eq + 1 == axis.size()) {
      fail("--grid expects NAME=V1,V2,..., not '" + axis + "'");
      return std::nullopt;
    }
    if (compile.parameters.count(name)) {
      fail("--grid varies " + name + ", and --param or --robust sets it too: drop one");
      return std::nullopt;
    }
    std::vector<std::string> values;
    for (std::size_t at = eq + 1;;) {
      const auto comma = axis.find(',', at);
      values.push_back(axis.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    std::vector<mission::ParameterOverrides> next;
    for (const auto& point : points)
      for (const auto& v : values) {
        auto p = point;
        if (!p.emplace(name, v).second) {
          fail("--grid gives " + name + " twice");
          return std::nullopt;
        }
        next.push_back(std::move(p));
      }
    points = std::move(next);
  }
  return points;
}

std::string point_text(const mission::ParameterOverrides& point) {
  std::string out;
  for (const auto& [name, value] : point) out += (out.empty() ? "" : ", ") + name + "=" + value;
  return out;
}

}  // namespace

Command add_sweep(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("sweep", "many seeded runs under injected faults: how often the team is safe and done");
  auto o = std::make_shared<Options>();
  cmd->add_option("INPUT", o->input, "a mission file (.ltl, compiled first) or a plan file (JSON)")->required();
  cmd->add_option("--runs", o->runs, "how many runs (default 100); run k's seed is --seed + k")
      ->type_name("N")
      ->check(CLI::Range(1, 10'000'000));
  cmd->add_option("--jobs", o->jobs, "threads (default 1; 0: every core); the result does not depend on it")
      ->type_name("J")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--cycles", o->cycles, "cycles each run must complete (default 1)")
      ->type_name("K")
      ->check(CLI::Range(sim::kCyclesRange.min, sim::kCyclesRange.max));
  cmd->add_option("--time", o->time, "each run's time limit in seconds (default: from the plan's time bounds)")
      ->type_name("T")
      ->check(CLI::Range(sim::kMaxTimeRange.min, sim::kMaxTimeRange.max));
  cmd->add_option("--grid", o->grid,
                  "a parameter grid, NAME=V1,V2,... (repeatable: every combination): the sweep for each point")
      ->type_name("NAME=VALUES");
  add_compile_options(cmd, o->compile);
  add_fault_options(cmd, o->faults);
  cmd->add_option("--json", o->json, "every run and the rates, as JSON")->type_name("FILE");
  cmd->add_option("--csv", o->csv,
                  "a line per run: seed, safe, completed, smallest body gap, time, per cycle, stop, stall, problem, "
                  "clearances")
      ->type_name("FILE");
  cmd->add_option("--html", o->html, "a self-contained report: the rates and histograms of the gaps and clearances")
      ->type_name("FILE");
  return [o]() {
    if (!o->faults.declare(o->compile)) return 1;
    const auto points = grid_points(o->grid, o->compile);
    if (!points) return 1;
    sim::SweepOptions options;
    options.runs = static_cast<std::size_t>(o->runs);
    options.seed = o->faults.model.seed;
    options.jobs = o->jobs > 0 ? static_cast<unsigned>(o->jobs) : std::max(1u, std::thread::hardware_concurrency());
    options.run.cycles = static_cast<std::size_t>(o->cycles);
    options.run.max_time = o->time;
    o->faults.apply(options.run);
    if (auto problem = sim::check_options(options.run)) return fail(*problem);
    if (::isatty(STDOUT_FILENO))
      options.progress = [](std::size_t done, std::size_t runs) {
        const int width = 30, bar = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(runs));
        std::printf("\r[%.*s%*s] %zu/%zu runs", bar, "##############################", width - bar, "", done, runs);
        std::fflush(stdout);
      };
    const bool grid = !o->grid.empty();
    std::vector<std::pair<std::string, sim::SweepResult>> results;
    std::string text, csv, name;
    nlohmann::json json = nlohmann::json::array();
    for (const auto& point : *points) {
      driver::CompileOptions compile = o->compile;
      for (const auto& [key, value] : point) compile.parameters[key] = value;
      const driver::Compilation c = driver::open_file(o->input, compile);
      if (!runnable(c, compile)) return 1;
      const mission::Mission& m = *c.mission;
      name = m.name;
      sim::SweepResult r = sim::sweep(m, *c.plan, c.automata, options);
      if (options.progress) std::printf("\r%60s\r", "");
      const std::string heading = point_text(point);
      if (grid) text += "grid point " + heading + ":\n";
      text += "faults: " + sim::faults_text(options.run.faults) + "; " + sim::declared_text(m) + "\n" +
              sim::sweep_summary(r);
      const std::string rows = sim::sweep_csv(r);
      if (!grid) {
        csv = rows;
      } else {
        // A first column naming the point.
        std::size_t at = 0;
        for (std::size_t line = 0; at < rows.size(); ++line) {
          const auto end = rows.find('\n', at);
          if (line > 0 || csv.empty())
            csv += (line == 0 ? "grid," : "\"" + heading + "\",") + rows.substr(at, end - at) + "\n";
          at = end + 1;
        }
      }
      if (grid) {
        nlohmann::json parameters = nlohmann::json::object();
        for (const auto& [key, value] : point) parameters[key] = value;
        json.push_back({{"parameters", parameters}, {"sweep", nlohmann::json::parse(sim::sweep_json(r))}});
      }
      results.emplace_back(grid ? heading : "", std::move(r));
    }
    if (!write_output("-", text)) return 1;
    const std::string json_text =
        grid ? nlohmann::json{{"grid", json}}.dump(1) + "\n" : sim::sweep_json(results[0].second);
    if (!o->json.empty() && !write_output(o->json, json_text)) return 1;
    if (!o->csv.empty() && !write_output(o->csv, csv)) return 1;
    const std::string title = "ltl2cbf sweep of " + name;
    if (!o->html.empty() &&
        !write_output(o->html, grid ? sim::sweep_html(results, title) : sim::sweep_html(results[0].second, title)))
      return 1;
    return 0;
  };
}

}  // namespace ltl2cbf::cli
