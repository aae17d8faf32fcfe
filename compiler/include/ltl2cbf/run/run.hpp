// A run of a plan, whoever made it — the simulator, a CSV read back
// (ltl2cbf view --run), a monitor of a real team: its samples, its problems
// and what was found wrong. Drawing (figures, view) reads runs through this
// module alone, without depending on the simulator that makes them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ltl2cbf/support/bits.hpp"
#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::run {

/// Something the monitor found wrong, and when (s).
struct Violation {
  double t = 0;
  std::string what;
};

struct Sample {
  double t = 0;
  std::vector<double> pose;  ///< x, y per agent (and θ for unicycles)
  std::size_t problem = 0;
  std::size_t plan = 0;   ///< the plan `problem` is of (ProblemRun::plan)
  std::vector<double> h;  ///< every proposition's h at the controlled points
  rt::StepStatus status = rt::StepStatus::kTracking;
};

struct ProblemRun {
  std::size_t problem = 0;     ///< index into prefix then cycle problems (of plan `plan`)
  std::size_t plan = 0;        ///< 0: the compiled plan; k: the k-th plan made while running (RunResult::replans)
  double start = 0, end = -1;  ///< end < 0: still running
  double bound = 0;            ///< Theorem 1's bound (worst start)
  bool relaxed = false;        ///< the reach row was relaxed at some step (input bounds): the bound does not apply
};

/// Why a simulation ended.
enum class StopReason {
  kCyclesCompleted,  ///< options.cycles cycles were completed
  kTimeLimit,        ///< the time limit passed first
  kStepLimit,        ///< options.max_steps control steps were taken first
  kStalled,          ///< the robots made no progress for executor.stall_time + give_up_after_stall
  kNoPlan,  ///< after a change of the world no plan from where the team was could be proved, and no later event
};

/// One replanning while running: the change that asked for it, and what came of it.
struct Replan {
  double t = 0;
  std::string event;        ///< as written ("40 block Door")
  bool ok = false;          ///< a new plan was proved and runs from here
  std::string note;         ///< the new lasso's size, or why there is none
  double milliseconds = 0;  ///< from the event to the new plan, proof included
  std::string from_lasso;   ///< the plan running before (plan::lasso_text)
  std::string lasso;        ///< the new plan's, when ok
};
const char* to_string(StopReason reason);

/// What a run made: its samples and problems, and what its monitor found.
struct RunResult {
  StopReason stop_reason = StopReason::kTimeLimit;
  std::vector<Sample> samples;
  std::vector<ProblemRun> problems;
  std::size_t cycles = 0;
  double time = 0;
  std::size_t steps = 0;
  /// Per proposition: min and max of h over the run.
  std::vector<double> min_h, max_h;
  /// The trace: letters (bit i = proposition i) where they change, with times.
  std::vector<Bits> trace;
  std::vector<double> trace_times;
  bool trace_in_automaton = true;  ///< every trace prefix can still be extended to a model
  bool lasso_satisfies = false;    ///< prefix · (last completed cycle)^ω satisfies the formula
  std::vector<Violation> violations;
  /// The first this many of `violations` are the monitor's: a safety
  /// literal, a body, the workspace, a collision or the trace broken.
  std::size_t safety_violations = 0;
  int relaxed_steps = 0, stalled_steps = 0, infeasible_steps = 0;
  int safety_relaxed_steps = 0;  ///< least-violation recovery steps
  int frozen_steps = 0;          ///< steps whose input was forced to zero (infeasible or invalid)
  int dropped_steps = 0;         ///< control steps lost to an injected fault (sim/faults.hpp)
  int actuator_exceedances = 0;  ///< steps with a wheel command beyond the limits (the Robotarium's count)
  /// The smallest gap between two bodies over the run, checked between
  /// samples (m; +inf with one agent), and when it happened.
  double min_body_gap = 1e300, min_body_gap_time = 0;
  int body_overlap_steps = 0;   ///< substeps where a body overlapped a region it must avoid, or left the workspace
  int collision_steps = 0;      ///< substeps where two bodies overlapped
  std::string stall_report;     ///< who is blocked, where, by which rows (empty unless stalled)
  std::vector<Replan> replans;  ///< in order; those that made a plan made plans 1, 2, ... (ProblemRun::plan)
  /// The prefix and the first cycle: when they were done (s; < 0: not done)
  /// and the sum of the problems' shortest-path times (plan::ReachProblem::shortest_time).
  double first_pass_time = -1, first_pass_shortest = 0;
  bool ok() const { return violations.empty() && trace_in_automaton && lasso_satisfies; }
};

}  // namespace ltl2cbf::run
