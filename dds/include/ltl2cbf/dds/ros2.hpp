// ROS 2's conventions for plain DDS programs (what rmw_cyclonedds does), in
// one place: topic names, topic-name patterns, the QoS profiles, the planar
// yaw of a quaternion, and a Cyclone DDS configuration that keeps traffic on
// the loopback interface. No DDS types here: the entities are in dds/src.
#pragma once

#include <optional>
#include <string>

namespace ltl2cbf::dds {

/// The DDS topic of ROS 2 topic `name` ("/r1/pose" → "rt/r1/pose"). Nothing
/// when `name` is not a valid fully qualified ROS 2 name: it must start with
/// '/', its tokens be [A-Za-z_][A-Za-z0-9_]* separated by single '/', and
/// it must not end with '/'.
std::optional<std::string> dds_topic(const std::string& name);

/// `pattern` with every "{agent}" replaced by `agent` (e.g. "/{agent}/pose").
std::string expand_topic(const std::string& pattern, const std::string& agent);

/// ROS 2's QoS profiles (rmw_qos_profile_*), as the controller uses them.
struct QosProfile {
  enum class Reliability { kReliable, kBestEffort } reliability;
  enum class Durability { kVolatile, kTransientLocal } durability;
  int depth;  ///< keep-last history depth
};
/// rmw_qos_profile_sensor_data: best effort, volatile, keep last 5 (poses).
QosProfile sensor_data_qos();
/// rmw_qos_profile_default: reliable, volatile, keep last 10 (commands, state).
QosProfile default_qos();
/// Where a controller publishes the plans it makes while running, and their
/// QoS: reliable, transient-local, keep last 1 (a monitor that joins late
/// still gets the plan running, as a latched topic would give it).
inline constexpr const char* kPlanTopic = "/ltl2cbf/plan";
inline QosProfile plan_qos() {
  return {QosProfile::Reliability::kReliable, QosProfile::Durability::kTransientLocal, 1};
}

/// The yaw (rotation about z, radians in (−π, π]) of the unit quaternion
/// (x, y, z, w), REP 103's convention (counter-clockwise from +x seen from
/// above); a quaternion that is not normalised is normalised first. Nothing
/// for a zero or non-finite quaternion.
std::optional<double> yaw_of(double x, double y, double z, double w);
/// The quaternion (x, y, z, w) of a rotation by `yaw` about z.
void quaternion_of(double yaw, double out[4]);

/// A Cyclone DDS configuration (the text of CYCLONEDDS_URI) that uses the
/// loopback interface only, with multicast off and 127.0.0.1 as the only
/// peer, for tests and examples on one machine.
std::string loopback_config();

}  // namespace ltl2cbf::dds
