// The CLI's commands: each registers its options on a CLI11 subcommand and
// returns the function that runs it (exit status 0 or 1).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::run {
struct Sample;
}

namespace ltl2cbf::cli {

using Command = std::function<int()>;

Command add_translate(CLI::App& app);
Command add_check(CLI::App& app);
Command add_compile(CLI::App& app);
Command add_inspect(CLI::App& app);
Command add_simulate(CLI::App& app);
Command add_sweep(CLI::App& app);
Command add_view(CLI::App& app);
Command add_run(CLI::App& app);
Command add_fleet(CLI::App& app);
Command add_monitor(CLI::App& app);

/// Prints the diagnostics to standard error; returns 1 if any is an error, else 0.
int report(const Diagnostics& diagnostics);
/// Writes `text` to `path` ("-" or empty: standard output); a failed write or
/// close is reported. Returns false on failure.
bool write_output(const std::string& path, const std::string& text);
/// An error without a location, as "ltl2cbf: error: ..."; returns 1.
int fail(const std::string& message);

/// The viewer page of a compilation (its mission `m`: compiled, or the plan
/// file's), with `run` and its `replans` if not null. One home for what view
/// and simulate --html show.
std::string viewer_page(const driver::Compilation& c, const mission::Mission& m, const std::vector<run::Sample>* run,
                        const std::vector<run::Replan>* replans);
/// The events file at `path` (sim/events.hpp), its errors reported; nothing on error.
std::optional<std::vector<sim::WorldEvent>> read_events(const std::string& path, const mission::Mission& m);
/// Option checks: "3", not "3.5", "1e3" or "0x3" (a count); a finite number (NaN and infinities are numbers to strtod).
extern const CLI::Validator kWholeNumber;
extern const CLI::Validator kNumber;
/// A bar on standard error for compiles that take seconds (driver::CompileOptions::progress),
/// when it is a terminal; empty otherwise (pipes and logs get none). Each stage's bar is erased when it ends.
Progress terminal_progress();
/// Registers `--robotarium` and `--param NAME=VALUE` (repeatable) into `options`, and terminal_progress.
void add_compile_options(CLI::App* command, driver::CompileOptions& options);

/// Whether simulate and sweep can run what `c` compiled or loaded with
/// `compile`: its errors, options that a plan file cannot take, and the
/// simulator's capacities are reported otherwise.
bool runnable(const driver::Compilation& c, const driver::CompileOptions& compile);

/// The faults of simulate and sweep (sim/faults.hpp): --seed, --noise,
/// --noise-kind, --heading-noise, --delay, --disturbance, --drop, --robust.
struct FaultOptions {
  sim::FaultModel model;
  std::string kind = "uniform";
  bool robust = false;
  void apply(sim::SimulationOptions& options) const;
  /// With --robust, declares the injected bounds in the mission
  /// (sim::declared_bounds) as parameter overrides; false, reported, when
  /// --param sets one of them too.
  bool declare(driver::CompileOptions& compile) const;
};
void add_fault_options(CLI::App* command, FaultOptions& options);

}  // namespace ltl2cbf::cli
