// ltl2cbf sweep: many seeded runs of one plan under injected faults, with
// the rates of safe and completed runs and their Wilson intervals (sim/sweep.hpp).
#include <unistd.h>

#include <cstdio>
#include <thread>

#include "commands.hpp"
#include "ltl2cbf/sim/sweep.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, json, csv, html;
  int runs = 100, cycles = 1, jobs = 1;
  double time = 0;
  FaultOptions faults;
  driver::CompileOptions compile;
};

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
    const driver::Compilation c = driver::open_file(o->input, o->compile);
    if (!runnable(c, o->compile)) return 1;
    const mission::Mission& m = *c.mission;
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
    const sim::SweepResult r = sim::sweep(m, *c.plan, c.automata, options);
    if (options.progress) std::printf("\r%60s\r", "");
    if (!write_output("-", "faults: " + sim::faults_text(options.run.faults) + "; " + sim::declared_text(m) + "\n" +
                               sim::sweep_summary(r)))
      return 1;
    if (!o->json.empty() && !write_output(o->json, sim::sweep_json(r))) return 1;
    if (!o->csv.empty() && !write_output(o->csv, sim::sweep_csv(r))) return 1;
    if (!o->html.empty() && !write_output(o->html, sim::sweep_html(r, "ltl2cbf sweep of " + m.name))) return 1;
    return 0;
  };
}

}  // namespace ltl2cbf::cli
