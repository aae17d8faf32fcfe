// Watching a live team on DDS (`ltl2cbf monitor`, subscribing only): the
// robots' poses and the controller's state, checked with simulate's checks
// (sim/run_monitor.hpp) — the trace through the formula's automaton, every
// safety literal of the active problem, bodies against what they must
// avoid and the workspace, the gaps between bodies — and reported.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/dds/node.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/sim/run_monitor.hpp"

namespace ltl2cbf::dds {

struct MonitorOptions {
  /// The poses checked: the fleet's exact ones by default (what a motion
  /// capture system gives); "/{agent}/pose" checks what the controller sees.
  std::string pose_topic = "/{agent}/ground_truth/pose";
  PoseType pose_type = PoseType::kPoseStamped;
  std::string state_topic = "/ltl2cbf/state";
  /// The plans the controller makes while running (ControllerOptions::plan_topic):
  /// each step is checked against its own plan's problems. Empty: not read.
  std::string plan_topic = kPlanTopic;
  double sim_wait = 0.05;  ///< wall s to wait for every robot's pose of a step with simulated time
  /// Wall s without the controller's state after which poses alone are
  /// checked (against the last active problem): a dead controller is watched too.
  double silence = 0.2;
};

class LiveMonitor {
 public:
  /// `mission`, `plan`, `automata` (the formula's, driver::Compilation::automata)
  /// and `node` outlive the monitor. Check ok().
  LiveMonitor(const mission::Mission& mission, const plan::Plan& plan,
              const std::vector<automata::BuchiAutomaton>& automata, Node& node, const MonitorOptions& options);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  /// Watches until `stop`, `duration` s of node time (0: none) or, if
  /// `cycles` > 0, until the controller reports that many (over restarts).
  void run(const std::atomic<bool>& stop, double duration = 0, std::size_t cycles = 0);

  /// The report: observations, cycles, the controller's restarts and stale
  /// robots, the closest body gap, the trace's verdict and every violation.
  std::string report() const;
  /// No violation, and the trace can still be extended to a model.
  bool clean() const { return watch_.violations().empty() && watch_.trace_in_automaton(); }
  const sim::RunMonitor& checks() const { return watch_; }
  std::size_t cycles() const { return cycles_before_ + cycles_; }
  std::size_t observations() const { return observations_; }
  std::size_t controller_starts() const { return starts_; }
  const std::vector<std::string>& stale_seen() const { return stale_seen_; }
  const std::vector<std::size_t>& resumed_at() const { return resumed_at_; }  ///< 1-based, per restart

 private:
  /// A controller's step to check: its time, its problem and the robots it
  /// named stale (their poses are not waited for).
  struct StepToCheck {
    double t = 0;
    std::size_t problem = 0;
    std::size_t plan = 0;  ///< 0: the compiled plan; k: the k-th made while running
    std::vector<bool> stale;
    std::chrono::steady_clock::time_point arrived;
  };
  void take();
  void read_state(const std::string& text);
  void read_plan(const std::string& text);
  /// The monitor's checks follow plan k (0: the compiled one); a plan not
  /// received leaves the problems unchecked (the formula, bodies and
  /// workspace still are).
  void check_with_plan(std::size_t k);
  /// Checks the controller's steps in order, each once its non-stale robots'
  /// poses of that instant have come (or, if `wait`, sim_wait has passed).
  void check_steps(bool wait);
  /// Checks the team as it was at `t`: each robot's newest pose measured by then.
  void observe(double t);

  const mission::Mission& mission_;
  Node& node_;
  MonitorOptions options_;
  std::string error_;
  sim::HostPlan plan_;
  sim::Plant plant_;
  sim::RunMonitor watch_;
  std::vector<int> pose_readers_;
  int state_reader_ = -1, clock_reader_ = -1, plan_reader_ = -1;
  /// The plans made while running, as received, by index.
  struct MadePlan {
    plan::PlanFile file;
    std::unique_ptr<sim::HostPlan> host;
  };
  std::unique_ptr<ltl::FormulaFactory> factory_ = std::make_unique<ltl::FormulaFactory>();
  std::map<std::size_t, MadePlan> made_;
  std::size_t checking_plan_ = 0, unchecked_plans_ = 0;
  std::vector<std::string> bad_plans_;           ///< why a plan received could not be read
  std::vector<std::vector<PoseSample>> recent_;  ///< per agent, the last few by stamp
  std::size_t problem_ = 0, cycles_ = 0, cycles_before_ = 0, last_steps_ = 0, observations_ = 0, starts_ = 0;
  double observed_t_ = -1e300;
  std::deque<StepToCheck> steps_;
  std::chrono::steady_clock::time_point last_state_;
  std::vector<std::string> stale_seen_, statuses_;
  std::vector<std::size_t> resumed_at_;
  std::string last_stall_;
};

}  // namespace ltl2cbf::dds
