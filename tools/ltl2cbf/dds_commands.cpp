// ltl2cbf run / fleet / monitor: the mission controller, simulated robots
// and a monitor on ROS 2's DDS (dds/), with the options they share.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "commands.hpp"
#include "ltl2cbf/dds/controller.hpp"
#include "ltl2cbf/dds/fleet.hpp"
#include "ltl2cbf/dds/monitor.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/report.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

void stop_on_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

struct DdsOptions {
  std::string input;
  driver::CompileOptions compile;
  int domain = -1;
  bool sim_time = false, loopback = false, odometry = false;
  double duration = 0;
};

void add_dds_options(CLI::App* cmd, DdsOptions& o) {
  cmd->add_option("INPUT", o.input, "a mission file (.ltl, compiled first) or a plan file (JSON)")->required();
  add_compile_options(cmd, o.compile);
  cmd->add_option("--domain", o.domain, "the DDS domain id (default: ROS_DOMAIN_ID, else 0)")
      ->type_name("ID")
      ->check(CLI::Range(0, 232));
  cmd->add_flag("--use-sim-time", o.sim_time, "time is ROS 2's /clock (rosgraph_msgs/Clock), as use_sim_time");
  cmd->add_flag("--loopback", o.loopback,
                "keep DDS on 127.0.0.1: loopback interface, no multicast, 127.0.0.1 the only peer "
                "(otherwise CYCLONEDDS_URI or Cyclone's defaults)");
  cmd->add_flag("--odometry", o.odometry, "poses are nav_msgs/Odometry (default geometry_msgs/PoseStamped)");
  cmd->add_option("--duration", o.duration, "stop after T seconds (default: until interrupted)")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::PositiveNumber);
}

dds::NodeOptions node_options(const DdsOptions& o) {
  dds::NodeOptions n;
  n.domain = o.domain;
  if (n.domain < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    n.domain = env && *env ? std::atoi(env) : 0;
  }
  n.sim_time = o.sim_time;
  if (o.loopback) n.config = dds::loopback_config();
  return n;
}

/// The compiled mission, or nothing (its errors reported).
std::optional<driver::Compilation> open_mission(const DdsOptions& o) {
  driver::Compilation c = driver::open_file(o.input, o.compile);
  if (report(c.diagnostics) || !c.ok()) return std::nullopt;
  if (!sim::HostPlan::fits(*c.mission, *c.plan)) {
    fail("the mission exceeds the runtime's host capacities (65535 propositions; 256 instructions per constraint)");
    return std::nullopt;
  }
  return c;
}

// "r1:10:20" (down from 10 s to 20 s) or "r1:10" (from 10 s on).
const CLI::Validator kOutage(
    [](std::string& s) {
      const auto a = s.find(':');
      if (a == std::string::npos || a == 0) return std::string("expected AGENT:FROM[:TO], not '" + s + "'");
      return std::string();
    },
    "AGENT:FROM[:TO]");

}  // namespace

Command add_run(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "control a team over ROS 2's DDS: poses in, velocity commands out");
  struct Options : DdsOptions {
    dds::ControllerOptions c;
    bool twist_stamped = false, restart_fresh = false;
    std::string pose_qos = "sensor_data", cmd_qos = "default";
    std::string csv;
  };
  auto o = std::make_shared<Options>();
  add_dds_options(cmd, *o);
  cmd->add_option("--pose-topic", o->c.pose_topic, "pose topic pattern (default /{agent}/pose)")->type_name("PATTERN");
  cmd->add_option("--cmd-topic", o->c.command_topic, "command topic pattern (default /{agent}/cmd_vel)")
      ->type_name("PATTERN");
  cmd->add_option("--state-topic", o->c.state_topic,
                  "the mission's state, std_msgs/String JSON (default /ltl2cbf/state)")
      ->type_name("TOPIC");
  cmd->add_option("--pose-qos", o->pose_qos, "the poses' QoS profile: sensor_data (default) or default")
      ->type_name("PROFILE")
      ->check(CLI::IsMember({"sensor_data", "default"}));
  cmd->add_option("--cmd-qos", o->cmd_qos, "the commands' QoS profile: default (default) or sensor_data")
      ->type_name("PROFILE")
      ->check(CLI::IsMember({"sensor_data", "default"}));
  cmd->add_flag("--twist-stamped", o->twist_stamped,
                "commands are geometry_msgs/TwistStamped (ROS 2 Jazzy's diff_drive_controller) instead of Twist");
  cmd->add_option("--stale-after", o->c.stale_after, "a pose older than T s is stale (default 5 control periods)")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stop-within", o->c.stop_within,
                  "a robot stops within T s of zero commands (default 0.1; a link that can fail both ways: "
                  "the driver's cmd_vel_timeout)")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pose-error", o->c.pose_error, "a bound on pose measurement error, m (default 0)")
      ->type_name("M")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sim-wait", o->c.sim_wait,
                  "with --use-sim-time: wall seconds a step waits for the tick's poses (default 0.2)")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--step-on-poses", o->c.step_on_poses,
                "step when every robot's next pose has come instead of at a fixed rate (the poses set the rate)");
  cmd->add_flag("--from-start", o->restart_fresh,
                "start at the plan's first problem instead of the state observed in the poses");
  cmd->add_option("--events-topic", o->c.events_topic,
                  "changes of the world, std_msgs/String 'block REGION', 'open REGION', 'lose AGENT': the team "
                  "replans from where it is (default /ltl2cbf/events; empty: none)")
      ->type_name("TOPIC");
  cmd->add_flag_callback(
      "--no-replan-on-stall", [o] { o->c.replan_on_stall = false; },
      "on a stall, keep trying the stalled goal (by default the team sets it aside and replans from here)");
  cmd->add_option("--csv", o->csv, "every step, as simulate --csv writes it")->type_name("FILE");
  return [o]() {
    const auto c = open_mission(*o);
    if (!c) return 1;
    o->c.pose_type = o->odometry ? dds::PoseType::kOdometry : dds::PoseType::kPoseStamped;
    o->c.command_type = o->twist_stamped ? dds::CommandType::kTwistStamped : dds::CommandType::kTwist;
    o->c.resume = !o->restart_fresh;
    auto profile = [](const std::string& name) {
      return name == "default" ? dds::default_qos() : dds::sensor_data_qos();
    };
    o->c.pose_qos = profile(o->pose_qos);
    o->c.command_qos = profile(o->cmd_qos);
    if (c->input == driver::Compilation::Input::Mission) o->c.source = c->source.get();
    o->c.replanner = driver::replanner(*c);
    dds::Node node(node_options(*o));
    dds::Controller controller(*c->mission, *c->plan, node, o->c);
    if (!controller.ok()) return fail(controller.error());
    stop_on_signals();
    controller.run(g_stop, o->duration);
    if (!write_output("-", controller.summary())) return 1;
    if (!o->csv.empty()) {
      sim::SimulationResult r;
      r.samples = controller.samples();
      r.replans = controller.replans();
      if (!write_output(o->csv, sim::csv_text(*c->mission, r))) return 1;
    }
    return 0;
  };
}

Command add_fleet(CLI::App& app) {
  auto* cmd = app.add_subcommand("fleet", "simulated robots on ROS 2's DDS: commands in, poses out, with faults");
  struct Options : DdsOptions {
    dds::FleetOptions f;
    std::vector<std::string> outages;
    bool clock_only = false;
    std::string events_file;
  };
  auto o = std::make_shared<Options>();
  add_dds_options(cmd, *o);
  cmd->add_option("--agents", o->f.agents, "the robots this process runs (default: all)")
      ->type_name("NAME,...")
      ->delimiter(',');
  cmd->add_flag("--clock-only", o->clock_only, "run no robot (with --publish-clock: a process that keeps the clock)");
  cmd->add_flag("--publish-clock", o->f.publish_clock,
                "with --use-sim-time: publish /clock, a tick once the controller has stepped on the last");
  cmd->add_option("--pose-topic", o->f.pose_topic, "pose topic pattern (default /{agent}/pose)")->type_name("PATTERN");
  cmd->add_option("--truth-topic", o->f.truth_topic,
                  "exact poses for monitors (default /{agent}/ground_truth/pose; empty: none)")
      ->type_name("PATTERN");
  cmd->add_option("--cmd-topic", o->f.command_topic, "command topic pattern (default /{agent}/cmd_vel)")
      ->type_name("PATTERN");
  cmd->add_option("--noise", o->f.noise, "pose noise: uniform in [-M, M] m on x and y")
      ->type_name("M")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--yaw-noise", o->f.yaw_noise, "heading noise: uniform in [-R, R] rad")
      ->type_name("R")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--delay", o->f.delay, "poses go out T s after they are measured")
      ->type_name("T")
      ->check(kNumber)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--drop", o->f.drop, "the fraction of poses dropped at random")
      ->type_name("P")
      ->check(kNumber)
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--outage", o->outages, "a robot silent and still from FROM to TO s (repeatable)")
      ->type_name("AGENT:FROM[:TO]")
      ->check(kOutage);
  cmd->add_option("--seed", o->f.seed, "the faults' random seed (default 1)")->type_name("N");
  cmd->add_option("--events", o->events_file,
                  "announce changes of the world on /ltl2cbf/events when their time comes (the events file of "
                  "simulate --events)")
      ->type_name("FILE");
  return [o]() {
    const auto c = open_mission(*o);
    if (!c) return 1;
    o->f.robots = !o->clock_only;
    o->f.pose_type = o->odometry ? dds::PoseType::kOdometry : dds::PoseType::kPoseStamped;
    for (const auto& s : o->outages) {
      dds::Outage out;
      const auto a = s.find(':'), b = s.find(':', a + 1);
      out.agent = s.substr(0, a);
      char* end = nullptr;
      const std::string from = s.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
      out.from = std::strtod(from.c_str(), &end);
      if (from.empty() || *end) return fail("--outage " + s + ": FROM must be a number of seconds");
      if (b != std::string::npos) {
        const std::string to = s.substr(b + 1);
        out.to = std::strtod(to.c_str(), &end);
        if (to.empty() || *end || !(out.to > out.from))
          return fail("--outage " + s + ": TO must be a number after FROM");
      }
      o->f.outages.push_back(out);
    }
    if (o->f.publish_clock && !o->sim_time) return fail("--publish-clock needs --use-sim-time");
    if (!o->events_file.empty()) {
      auto events = read_events(o->events_file, *c->mission);
      if (!events) return 1;
      o->f.events = std::move(*events);
    }
    dds::Node node(node_options(*o));
    dds::Fleet fleet(*c->mission, node, o->f);
    if (!fleet.ok()) return fail(fleet.error());
    stop_on_signals();
    fleet.run(g_stop, o->duration);
    return write_output("-", "fleet: " + std::to_string(fleet.poses_published()) + " poses published, " +
                                 std::to_string(fleet.poses_dropped()) + " dropped\n")
               ? 0
               : 1;
  };
}

Command add_monitor(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("monitor", "check a live team on ROS 2's DDS with simulate's checks (subscribes only)");
  struct Options : DdsOptions {
    dds::MonitorOptions m;
    std::size_t cycles = 0;
  };
  auto o = std::make_shared<Options>();
  add_dds_options(cmd, *o);
  cmd->add_option("--pose-topic", o->m.pose_topic, "poses checked (default /{agent}/ground_truth/pose)")
      ->type_name("PATTERN");
  cmd->add_option("--state-topic", o->m.state_topic, "the controller's state (default /ltl2cbf/state)")
      ->type_name("TOPIC");
  cmd->add_option("--cycles", o->cycles, "stop once the controller reports K cycles (over restarts)")
      ->type_name("K")
      ->check(kWholeNumber)
      ->check(CLI::PositiveNumber);
  return [o]() {
    const auto c = open_mission(*o);
    if (!c) return 1;
    o->m.pose_type = o->odometry ? dds::PoseType::kOdometry : dds::PoseType::kPoseStamped;
    dds::Node node(node_options(*o));
    dds::LiveMonitor monitor(*c->mission, *c->plan, c->automata, node, o->m);
    if (!monitor.ok()) return fail(monitor.error());
    stop_on_signals();
    monitor.run(g_stop, o->duration, o->cycles);
    if (!write_output("-", monitor.report())) return 1;
    return monitor.clean() && (o->cycles == 0 || monitor.cycles() >= o->cycles) ? 0 : 1;
  };
}

}  // namespace ltl2cbf::cli
