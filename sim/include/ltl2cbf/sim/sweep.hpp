// Many runs of one plan under injected faults (sim/faults.hpp), each with its
// own seed: how often the team keeps every safety literal and body gap, and
// how often it completes its cycles, with Wilson intervals. Runs are spread
// over threads; run k's seed is the sweep's seed + k, so the result is the
// same whatever the number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::sim {

struct SweepOptions {
  std::size_t runs = 100;
  std::uint64_t seed = 1;  ///< run k uses seed + k
  unsigned jobs = 1;       ///< threads (at least 1)
  SimulationOptions run;   ///< each run's options (its faults' seed is set per run)
  /// Called as runs finish with (finished, runs), from the thread that
  /// finished one (serialised); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// What one run of a sweep came to.
struct SweepRun {
  std::uint64_t seed = 0;
  bool safe = false;       ///< no safety literal, body gap, workspace bound or trace broken
  bool completed = false;  ///< the cycles asked for were completed
  double min_body_gap = 0;
  double time = 0;            ///< simulated s
  double cycle_time = 0;      ///< time / cycles completed (0: none completed)
  std::string stop_reason;    ///< run::to_string
  std::string stall_cause;    ///< a stalled run's first line of the stall report, else empty
  std::string first_problem;  ///< the first violation, if any
  /// Per must-false agent.region proposition (SweepResult::regions' order):
  /// the smallest avoid level − h while the plan kept it false, at the
  /// control steps (m in the distance formulation: room beyond body and ε);
  /// NaN if it was never required.
  std::vector<double> clearance;
};

/// k of n, with the Wilson score interval at z (1.96: 95 %).
struct Proportion {
  std::size_t k = 0, n = 0;
  double low = 0, high = 0;
};
Proportion wilson(std::size_t k, std::size_t n, double z = 1.959963984540054);

struct SweepResult {
  std::vector<SweepRun> runs;        ///< by run index
  std::vector<std::string> regions;  ///< the must-false propositions SweepRun::clearance follows ("r1.O")
  Proportion safe, completed;
};

/// The sweep. Preconditions as simulate's; options.runs ≥ 1.
SweepResult sweep(const mission::Mission& mission, const plan::Plan& plan,
                  const std::vector<automata::BuchiAutomaton>& automata, const SweepOptions& options);

/// The result as JSON ({"runs": [...], "safe": {...}, "completed": {...}}) and as CSV (a line per run).
std::string sweep_json(const SweepResult& result);
std::string sweep_csv(const SweepResult& result);
/// "200 runs: 200 safe (100 %, Wilson 95 % [98.1 %, 100 %]); 200 completed (...)",
/// then the distributions (smallest, 1st percentile, median) of the body gap
/// and each clearance, the time per cycle, and the stall causes.
std::string sweep_summary(const SweepResult& result);
/// A sweep's JSON back (sweep_json's), or nothing if it is not one: for
/// merging the parts of a sweep run elsewhere (ltl2cbf.sweep on Dask).
std::optional<SweepResult> read_sweep_json(const std::string& text);
/// The parts' runs in order, their rates recomputed.
SweepResult merge_sweeps(const std::vector<SweepResult>& parts);
/// A self-contained HTML page: the rates, and histograms (inline SVG) of
/// the smallest body gap, each must-false clearance and the time per cycle.
std::string sweep_html(const SweepResult& result, const std::string& title);
/// The same for several sweeps (a parameter grid's points), a section each
/// under its heading.
std::string sweep_html(const std::vector<std::pair<std::string, SweepResult>>& sections, const std::string& title);

}  // namespace ltl2cbf::sim
