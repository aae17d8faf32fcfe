// A DDS participant with ROS 2's names and QoS (what rmw_cyclonedds makes of
// a ROS 2 node), the messages ltl2cbf reads and writes as plain structs, and
// the time base they share: the system clock, or ROS 2's simulated /clock.
// Errors are results (DDS return codes as text), never exceptions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltl2cbf/dds/ros2.hpp"

namespace ltl2cbf::dds {

/// A planar pose as a robot reports it: `stamp` is when it was measured
/// (header.stamp, s on the sender's clock), `sent` when it was written (the
/// DDS source timestamp, s on the same clock).
struct PoseSample {
  double stamp = 0, sent = 0;
  double x = 0, y = 0, yaw = 0;
};
/// A velocity command: (v, ω) for unicycles as linear.x and angular.z,
/// (v_x, v_y) for single integrators as linear.x and linear.y.
struct Command {
  double sent = 0;  ///< the DDS source timestamp (s)
  double linear_x = 0, linear_y = 0, angular_z = 0;
};

/// The message types of a robot's topics.
enum class PoseType { kPoseStamped, kOdometry };
enum class CommandType { kTwist, kTwistStamped };

struct NodeOptions {
  int domain = 0;         ///< the DDS domain id (ROS_DOMAIN_ID)
  std::string config;     ///< Cyclone's configuration (XML or file://); empty: CYCLONEDDS_URI or Cyclone's default
  bool sim_time = false;  ///< use_sim_time: time is /clock's, and written samples carry it as source timestamps
};

/// One participant: readers and writers by ROS 2 topic name, a waitset over
/// the readers, and the clock. Not copyable; deleting it deletes its entities.
class Node {
 public:
  /// Check ok() before use: a domain that cannot be created (a bad
  /// configuration, an id outside 0–232) leaves error() saying why.
  explicit Node(const NodeOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool sim_time() const { return options_.sim_time; }

  /// Entities for ROS 2 topic `topic` ("/r1/pose"); a negative id with
  /// error() set when the name is not a ROS 2 name or DDS refuses.
  int pose_reader(const std::string& topic, PoseType type, QosProfile qos);
  int pose_writer(const std::string& topic, PoseType type, QosProfile qos);
  int command_reader(const std::string& topic, CommandType type, QosProfile qos);
  int command_writer(const std::string& topic, CommandType type, QosProfile qos);
  int string_reader(const std::string& topic, QosProfile qos);  ///< std_msgs/String
  int string_writer(const std::string& topic, QosProfile qos);
  /// /clock (rosgraph_msgs/Clock): read best effort, keep last 1 (rclcpp's
  /// ClockQoS, so that a simulator's clock matches); written reliable.
  int clock_reader();
  int clock_writer();

  /// Takes every pending sample (newest last); invalid samples (disposals) are skipped.
  std::vector<PoseSample> take_poses(int reader);
  std::vector<Command> take_commands(int reader);
  std::vector<std::string> take_strings(int reader);
  /// The newest /clock time taken so far (s), or nothing before the first.
  std::optional<double> take_clock(int reader);

  bool write_pose(int writer, const PoseSample& pose, const std::string& frame);
  bool write_command(int writer, const Command& command, const std::string& frame);
  bool write_string(int writer, const std::string& text);
  bool write_clock(int writer, double t);

  /// Now, in s: /clock's latest time with sim_time (0 before the first),
  /// else the system clock (ROS 2's time base for header stamps).
  double now() const;
  /// Sets the time samples written from now on carry (sim_time only; /clock's readers set it themselves).
  void set_sim_now(double t) { sim_now_ = t; }
  /// Waits until a sample arrives for one of the readers made here, or `seconds` (wall time) pass.
  void wait(double seconds);
  /// Readers/writers on `entity`'s topic matched so far.
  int matched_subscriptions(int writer) const;
  int matched_publications(int reader) const;

 private:
  int topic(const std::string& ros_name, const void* descriptor, std::string& dds_name);
  int reader(const std::string& topic, const void* descriptor, QosProfile qos);
  int writer(const std::string& topic, const void* descriptor, QosProfile qos);
  bool check(int ret, const std::string& what);
  std::int64_t source_time() const;
  NodeOptions options_;
  std::string error_;
  int domain_ = 0, participant_ = 0, waitset_ = 0;
  /// The type (descriptor) of a reader or writer made here, or null.
  const void* type_of(int entity) const;
  std::vector<int> conditions_;
  std::vector<std::pair<int, const void*>> types_;  // reader/writer → its type's descriptor
  double sim_now_ = 0;
  bool clock_seen_ = false;
};

/// Seconds of the system clock (CLOCK_REALTIME, ROS 2's wall time).
double system_seconds();

}  // namespace ltl2cbf::dds
