// Closed-loop simulation of a compiled plan: the runtime's Executor drives
// the agents (single integrators integrated exactly; unicycles through the
// Robotarium's near-identity projection, integrated with RK4), and a monitor
// follows the trace of proposition sets (Definition 2) through the formula's
// automaton and checks every safety literal of the active problem.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/plan/replan.hpp"
#include "ltl2cbf/run/run.hpp"
#include "ltl2cbf/sim/faults.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/sim/run_monitor.hpp"
#include "ltl2cbf/support/diagnostic.hpp"
#include "ltl2cbf_rt/executor.hpp"

namespace ltl2cbf::sim {

/// The values a run option accepts, inclusive: one statement for the CLI's
/// options and the Python module's arguments (checked by check_options).
struct OptionRange {
  double min, max;
};
inline constexpr OptionRange kCyclesRange{1, 100000};
inline constexpr OptionRange kMaxTimeRange{1e-3, 1e7};  ///< s; 0 also, for the default
inline constexpr OptionRange kDtRange{1e-5, 10};        ///< s; 0 also, for the mission's dt
inline constexpr OptionRange kSubstepsRange{1, 1000};
inline constexpr OptionRange kStallTimeRange{1e-3, 1e7};  ///< s, the executor's stall_time

/// "NAME must be in [min, max] UNIT, not VALUE" when `value` is outside
/// `range` (NaN always is), or nothing. `zero_is_default`: 0 is accepted too.
std::optional<std::string> range_problem(const char* name, double value, OptionRange range, const char* unit,
                                         bool zero_is_default = false);

/// A change of the world while the team runs (`simulate --events`).
struct WorldEvent {
  enum class Kind { Block, Open, Lose, Obstacle };
  /// For an Open of an obstacle reported earlier (not a mission region).
  static constexpr std::size_t kObstacle = static_cast<std::size_t>(-1);
  double t = 0;  ///< s
  Kind kind = Kind::Block;
  std::size_t index = 0;     ///< the region (block, open; kObstacle: obstacle.name's) or the agent (lose)
  mission::Region obstacle;  ///< Obstacle: the region reported; Open of one: its name
  std::string text;          ///< as written, for the report ("40 block DoorB")
};

/// Makes the plan from where the team is (driver::replanner): the request
/// has the trace so far, the poses now and every change in force. Nothing,
/// with `why` set, when no plan can be proved from here.
using Replanner = plan::Replanner;

struct SimulationOptions {
  std::size_t cycles = 3;  ///< stop after this many completed cycles
  double max_time = 0;     ///< s; 0: 1.5 × the plan's time bounds for those cycles
  double dt = 0;           ///< s; 0: the mission's control period
  /// Plant integration steps per control period: safety literals, bodies and
  /// the trace are checked at each, so between samples as well as at them.
  int substeps = 10;
  rt::ExecutorOptions executor;  ///< switching margin, and the time without progress before kStalled
  /// The run stops when the executor has reported kStalled for this long
  /// (after its own executor.stall_time without progress).
  double give_up_after_stall = 20.0;
  /// A cap on control steps whatever the time limit: each step keeps a sample
  /// (about 200 bytes for two robots), so this bounds memory and the CSV.
  std::size_t max_steps = 2'000'000;
  /// Called now and then with (simulated time, cycles completed), for a
  /// progress display; may be empty.
  std::function<void(double, std::size_t)> progress;
  /// The mission's text, for the mission lines a stall report names (may be null).
  const SourceBuffer* source = nullptr;
  /// Changes of the world, by time: at the first step boundary at or after
  /// each, the team swaps to a plan made by `replanner` from where it is
  /// (the monitor checks the whole trace across the swap). A lost agent is
  /// held still from then on. When no plan can be made the team stops and
  /// the run ends with StopReason::kNoPlan.
  std::vector<WorldEvent> events;
  Replanner replanner;  ///< needed when there are events
  /// When the executor first reports kStalled (and a replanner is given),
  /// the stalled problem's goal is set aside from where the team is and the
  /// team swaps to a plan from here without it, if one is proved; otherwise
  /// it keeps trying that goal.
  bool replan_on_stall = true;
  /// Noise, delay, lost steps and disturbance (sim/faults.hpp); none by
  /// default. The rows are robust to what the mission declares
  /// (param position_error, ...), not to what is injected here.
  FaultModel faults;
};

// The run's types (run/run.hpp), under their simulator names.
using run::ProblemRun;
using run::Sample;
using run::StopReason;
using run::to_string;
using SimulationResult = run::RunResult;

/// The first option of `options` outside its range, as range_problem says it
/// (cycles, max_time, dt, substeps, executor.stall_time, the faults).
std::optional<std::string> check_options(const SimulationOptions& options);

/// Runs the plan from the mission's start until `options.cycles` cycles are
/// completed or the time limit passes. `automata` are the formula's Büchi
/// automata over mission.propositions (driver::Compilation::automata).
SimulationResult simulate(const mission::Mission& mission, const plan::Plan& plan,
                          const std::vector<automata::BuchiAutomaton>& automata, const SimulationOptions& options = {});

}  // namespace ltl2cbf::sim
