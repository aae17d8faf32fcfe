// Simulated robots on DDS (`ltl2cbf fleet`): each integrates its dynamics
// from the commands it reads and publishes its pose, as a ROS 2 robot's
// driver does, with faults to inject: pose noise, delay, dropped poses, a
// robot that dies or comes back. A fleet may hold every robot or some (one
// process per robot), and one fleet may own ROS 2's simulated /clock.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ltl2cbf/dds/node.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::dds {

/// A robot silent and still from `from` to `to` (s): no pose, no motion.
struct Outage {
  std::string agent;
  double from = 0, to = std::numeric_limits<double>::infinity();
};

struct FleetOptions {
  std::vector<std::string> agents;  ///< which robots this fleet runs; empty: all (if `robots`)
  bool robots = true;               ///< false: none (a fleet process that only keeps the clock)
  std::string pose_topic = "/{agent}/pose";
  std::string truth_topic = "/{agent}/ground_truth/pose";  ///< the exact pose (for monitors), PoseStamped; empty: none
  std::string command_topic = "/{agent}/cmd_vel";
  PoseType pose_type = PoseType::kPoseStamped;
  CommandType command_type = CommandType::kTwist;
  std::string frame = "world";
  double period = 0;  ///< s between poses (and /clock ticks); 0: the mission's dt
  /// With simulated time, this fleet publishes /clock, a tick per period,
  /// each once the controller has stepped on the last (or `clock_wait` wall s).
  bool publish_clock = false;
  std::string state_topic = "/ltl2cbf/state";
  double clock_wait = 0.5;       ///< wall s a tick waits for the controller's step, then time goes on
  double startup_wait = 60;      ///< the same for the first tick (discovery, a controller starting)
  double sim_wait = 0.05;        ///< wall s a robot waits for the command of the last tick
  double command_timeout = 0.5;  ///< s: an older command is not applied (diff_drive's cmd_vel_timeout)
  // Faults.
  double noise = 0;      ///< m: uniform in [−noise, noise] on x and y of published poses
  double yaw_noise = 0;  ///< rad: uniform in [−yaw_noise, yaw_noise]
  double delay = 0;      ///< s: poses are published this long after they were measured
  double drop = 0;       ///< the fraction of poses not published, at random
  std::vector<Outage> outages;
  /// Changes of the world to announce on `events_topic` when their time
  /// comes (`block DoorB` ...: what the controller replans for).
  std::vector<sim::WorldEvent> events;
  std::string events_topic = "/ltl2cbf/events";
  std::uint64_t seed = 1;
};

class Fleet {
 public:
  /// The robots at the mission's start poses. `mission` and `node` outlive
  /// the fleet. Check ok(): unknown agents, bad topics, DDS errors.
  Fleet(const mission::Mission& mission, Node& node, const FleetOptions& options);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  /// Runs until `stop` or `duration` s (node time; 0: no limit).
  void run(const std::atomic<bool>& stop, double duration = 0);
  std::size_t poses_published() const { return published_; }
  std::size_t poses_dropped() const { return dropped_; }

 private:
  struct Robot {
    std::size_t agent;
    int command_reader, pose_writer, truth_writer;
    Command command;
    bool has_command = false;
    std::vector<PoseSample> in_flight;  // measured, waiting out the delay
    PoseSample last_truth, last_sent;
    bool has_truth = false, has_sent = false;
  };
  void republish();
  void take_commands();
  void advance(double from, double to);
  void publish(double t);
  bool down(const Robot& r, double t) const;
  double uniform(double half_width);

  const mission::Mission& mission_;
  Node& node_;
  FleetOptions options_;
  std::string error_;
  sim::Plant plant_;
  std::vector<Robot> robots_;
  int clock_writer_ = -1, clock_reader_ = -1, state_reader_ = -1, event_writer_ = -1;
  std::size_t next_event_ = 0;
  std::uint64_t rng_;
  std::size_t published_ = 0, dropped_ = 0;
};

}  // namespace ltl2cbf::dds
