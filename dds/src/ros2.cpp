#include "ltl2cbf/dds/ros2.hpp"

#include <cmath>

namespace ltl2cbf::dds {
namespace {

bool token_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool token_char(char c) { return token_start(c) || (c >= '0' && c <= '9'); }

}  // namespace

std::optional<std::string> dds_topic(const std::string& name) {
  if (name.size() < 2 || name[0] != '/' || name.back() == '/') return std::nullopt;
  bool at_token_start = true;
  for (std::size_t i = 1; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (at_token_start) return std::nullopt;  // "//"
      at_token_start = true;
      continue;
    }
    if (at_token_start ? !token_start(c) : !token_char(c)) return std::nullopt;
    at_token_start = false;
  }
  return "rt" + name;
}

std::string expand_topic(const std::string& pattern, const std::string& agent) {
  static const std::string kKey = "{agent}";
  std::string out;
  std::size_t at = 0;
  for (std::size_t k; (k = pattern.find(kKey, at)) != std::string::npos; at = k + kKey.size())
    out += pattern.substr(at, k - at) + agent;
  return out + pattern.substr(at);
}

QosProfile sensor_data_qos() { return {QosProfile::Reliability::kBestEffort, QosProfile::Durability::kVolatile, 5}; }
QosProfile default_qos() { return {QosProfile::Reliability::kReliable, QosProfile::Durability::kVolatile, 10}; }

std::optional<double> yaw_of(double x, double y, double z, double w) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(n > 0) || !std::isfinite(n)) return std::nullopt;
  x /= n, y /= n, z /= n, w /= n;
  // The z-axis rotation of the ZYX (yaw-pitch-roll) decomposition.
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

void quaternion_of(double yaw, double out[4]) {
  out[0] = 0;
  out[1] = 0;
  out[2] = std::sin(yaw / 2);
  out[3] = std::cos(yaw / 2);
}

std::string loopback_config() {
  return "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
         "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
}

}  // namespace ltl2cbf::dds
