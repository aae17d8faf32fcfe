// The mission controller on DDS (`ltl2cbf run`): per agent it reads the
// newest pose and writes a velocity command each control period, with the
// runtime's Executor between, and publishes the mission's state. Poses come
// late, noisy or not at all: each step keeps every safety row robust to how
// far each robot can have moved since its pose was measured, holds a robot
// whose pose is stale (a zero command, the others keep clear of it as of an
// obstacle grown by how far it can have moved), and never writes a
// non-finite command. A controller started mid-run resumes from the mission
// state it recovers from the poses it sees (docs/ros2.md says what it can
// and cannot recover).
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/dds/node.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/plan/replan.hpp"
#include "ltl2cbf/run/run.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::dds {

struct ControllerOptions {
  std::string pose_topic = "/{agent}/pose";        ///< ROS 2 name pattern; {agent} is the agent's name
  std::string command_topic = "/{agent}/cmd_vel";  ///< ROS 2 name pattern
  std::string state_topic = "/ltl2cbf/state";      ///< std_msgs/String, JSON (state_json)
  PoseType pose_type = PoseType::kPoseStamped;
  CommandType command_type = CommandType::kTwist;
  QosProfile pose_qos = sensor_data_qos();
  QosProfile command_qos = default_qos();
  std::string frame = "world";  ///< frame_id of stamped commands (and the poses' frame, not checked)
  /// A pose older than this (s) is stale; 0: 5 control periods.
  double stale_after = 0;
  /// How long (s) a robot takes to stop once it is sent zero commands. A
  /// link that can fail both ways (commands lost with the poses) needs the
  /// robot driver's own timeout here (diff_drive_controller's cmd_vel_timeout, 0.5 s).
  double stop_within = 0.1;
  /// A bound (m) on the error of a measured controlled point (noise; for
  /// unicycles include projection × heading error): added to every margin.
  double pose_error = 0;
  /// Resume from the observed state (true) or start at the plan's first problem.
  bool resume = true;
  /// With simulated time: how long (wall s) a step waits for every fresh
  /// robot's pose of the current /clock tick before it goes on without.
  double sim_wait = 0.2;
  /// On the real clock: step as soon as every robot's pose newer than the
  /// last step's has come, instead of at a fixed rate (a pose stream, e.g. a
  /// motion-capture system, sets the rate; the plan's dt is still the maths').
  bool step_on_poses = false;
  /// Changes of the world, one per std_msgs/String sample: `block REGION`,
  /// `open REGION`, `lose AGENT`, `obstacle NAME SHAPE ...`
  /// (docs/replanning.md); the team replans from where it is. Empty: no such topic.
  std::string events_topic = "/ltl2cbf/events";
  /// Each plan made while running, std_msgs/String with JSON
  /// {"plan_index": k, "plan": <the plan file>}, reliable and transient-local
  /// (keep last 1): what a monitor checks the steps of plan k against (the
  /// state's plan_index). Empty: not published.
  std::string plan_topic = kPlanTopic;
  /// Makes the plans from here (driver::replanner); without one, events are
  /// refused (said in the state).
  plan::Replanner replanner;
  /// When the executor first reports kStalled, set the stalled problem's
  /// goal aside from where the team is and replan (sim::SimulationOptions::replan_on_stall).
  bool replan_on_stall = true;
  rt::ExecutorOptions executor;
  const SourceBuffer* source = nullptr;  ///< the mission's text, for the stall report (may be null)
};

/// What the controller has done so far.
struct ControllerStats {
  std::size_t steps = 0;             ///< control steps taken
  std::size_t missed_deadlines = 0;  ///< steps whose commands went out after the period's end
  std::size_t stale_steps = 0;       ///< steps with at least one robot stale
  std::size_t waiting_steps = 0;     ///< periods before every robot was seen once (zero commands)
  std::vector<float> step_cpu;       ///< CPU seconds of each step (read, QP, write), up to 10⁶
  std::vector<float> jitter;         ///< wall seconds each step started after its schedule (real time), up to 10⁶
};

/// The value below which a fraction `q` (0–1) of `values` lie (0 when empty).
double percentile(std::vector<float> values, double q);

class Controller {
 public:
  /// `mission` and `plan` outlive the controller; `node` too (its readers
  /// and writers are made here). Check ok() before use.
  Controller(const mission::Mission& mission, const plan::Plan& plan, Node& node, const ControllerOptions& options);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  /// Takes what arrived and makes one control step at node.now(): commands
  /// to every robot, then the state. Before every robot has been seen once
  /// it only writes zero commands.
  void step();
  /// Steps at the plan's dt until `stop` is set or `duration` seconds (node
  /// time; 0: no limit) pass: on a monotonic clock at a fixed rate, or on
  /// each /clock tick with simulated time.
  void run(const std::atomic<bool>& stop, double duration = 0);

  /// The state as published: t, problem (1-based), status, cycles, each
  /// proposition's truth, stale robots, missed deadlines, the stall report.
  std::string state_json() const;
  /// What `ltl2cbf run` prints when it ends: steps, stale and waiting
  /// periods, missed deadlines, the problem and cycles, CPU per step, jitter.
  std::string summary() const;
  const ControllerStats& stats() const { return stats_; }
  std::size_t problem() const { return exec_->problem(); }
  std::size_t cycles() const { return exec_->cycles_completed(); }
  /// The problem observation gave at start (resume), if it resumed.
  std::optional<std::size_t> resumed_at() const { return resumed_at_; }
  /// The steps so far as `ltl2cbf simulate --csv` writes them (sim/report.hpp).
  const std::vector<::ltl2cbf::run::Sample>& samples() const { return samples_; }
  /// Each replanning for an event, in order.
  const std::vector<::ltl2cbf::run::Replan>& replans() const { return replans_; }

 private:
  void take_poses();
  /// Applies the events that came and replans for them (at a step boundary).
  void take_events();
  void record_letter();
  bool all_seen() const;
  void resume_from_observation();
  bool replan_from_here(::ltl2cbf::run::Replan& record, bool hold_on_failure);
  void replan_for_stall();
  void publish(const std::vector<double>& dxu);
  void wait_for_tick_poses(double t);
  double speed_bound(std::size_t agent) const;

  const mission::Mission& mission_;
  Node& node_;
  ControllerOptions options_;
  std::string error_;
  std::unique_ptr<sim::HostPlan> plan_;  ///< the plan running: the compiled one, or one made while running
  std::unique_ptr<sim::HostExecutor> exec_;
  std::unique_ptr<plan::Replanned> replanned_;       ///< owns the plan made while running, and its mission
  const mission::Mission* mission_now_ = &mission_;  ///< the running plan's mission
  const plan::Plan* plan_now_ = nullptr;             ///< the running plan (problems' goals, for a stall)
  std::size_t set_aside_at_ = 0;                     ///< trace_'s length when changes_.set_aside was added to
  bool stall_replan_due_ = false;
  std::size_t plan_index_ = 0;  ///< 0: the compiled plan; k: the k-th made while running
  int event_reader_ = -1, plan_writer_ = -1;
  std::vector<automata::Letter> trace_;  ///< the letters observed since the start (the first mission's propositions)
  plan::WorldChanges changes_;
  bool holding_ = false;  ///< no plan under the changes in force: every robot is sent zero
  std::vector<::ltl2cbf::run::Replan> replans_;
  sim::Plant plant_;  ///< the newest poses, for the truth of propositions and the stall report
  bool unicycles_ = false;
  std::vector<int> pose_readers_, command_writers_;
  int state_writer_ = -1, clock_reader_ = -1;
  std::vector<std::optional<PoseSample>> newest_;  ///< per agent
  std::vector<bool> stale_;
  std::vector<double> max_commanded_;    ///< per agent: the fastest command sent (speed bound of agents without one)
  std::vector<double> poses_, dxu_, h_;  ///< this step's poses, inputs and every proposition's h
  double stale_after_ = 0, t_ = 0;
  rt::StepStatus status_ = rt::StepStatus::kTracking;
  std::string stall_report_;
  double stall_report_time_ = 0;
  std::optional<std::size_t> resumed_at_;
  ControllerStats stats_;
  std::vector<::ltl2cbf::run::Sample> samples_;
};

}  // namespace ltl2cbf::dds
