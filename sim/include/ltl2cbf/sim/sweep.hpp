// Many runs of one plan under injected faults (sim/faults.hpp), each with its
// own seed: how often the team keeps every safety literal and body gap, and
// how often it completes its cycles, with Wilson intervals. Runs are spread
// over threads; run k's seed is the sweep's seed + k, so the result is the
// same whatever the number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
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
  std::string stop_reason;    ///< run::to_string
  std::string first_problem;  ///< the first violation, if any
};

/// k of n, with the Wilson score interval at z (1.96: 95 %).
struct Proportion {
  std::size_t k = 0, n = 0;
  double low = 0, high = 0;
};
Proportion wilson(std::size_t k, std::size_t n, double z = 1.959963984540054);

struct SweepResult {
  std::vector<SweepRun> runs;  ///< by run index
  Proportion safe, completed;
};

/// The sweep. Preconditions as simulate's; options.runs ≥ 1.
SweepResult sweep(const mission::Mission& mission, const plan::Plan& plan,
                  const std::vector<automata::BuchiAutomaton>& automata, const SweepOptions& options);

/// The result as JSON ({"runs": [...], "safe": {...}, "completed": {...}}) and as CSV (a line per run).
std::string sweep_json(const SweepResult& result);
std::string sweep_csv(const SweepResult& result);
/// "200 runs: 200 safe (100 %, Wilson 95 % [98.1 %, 100 %]); 200 completed (...)".
std::string sweep_summary(const SweepResult& result);

}  // namespace ltl2cbf::sim
