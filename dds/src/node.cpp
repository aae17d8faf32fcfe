#include "ltl2cbf/dds/node.hpp"

#include <dds/dds.h>

#include <chrono>
#include <cmath>

#include "ros2_msgs.h"

namespace ltl2cbf::dds {
namespace {

constexpr double kNano = 1e-9;

dds_qos_t* make_qos(QosProfile p) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(
      q, p.reliability == QosProfile::Reliability::kReliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      DDS_MSECS(100));
  dds_qset_durability(
      q, p.durability == QosProfile::Durability::kVolatile ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, p.depth);
  return q;
}

const dds_topic_descriptor_t* pose_type(PoseType t) {
  return t == PoseType::kPoseStamped ? &geometry_msgs_msg_dds__PoseStamped__desc : &nav_msgs_msg_dds__Odometry__desc;
}
const dds_topic_descriptor_t* command_type(CommandType t) {
  return t == CommandType::kTwist ? &geometry_msgs_msg_dds__Twist__desc : &geometry_msgs_msg_dds__TwistStamped__desc;
}

double seconds_of(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + t.nanosec * kNano; }
builtin_interfaces_msg_dds__Time_ time_of(double s) {
  double whole = std::floor(s);
  auto nanos = static_cast<std::uint32_t>(std::llround((s - whole) * 1e9));
  if (nanos >= 1000000000u) {
    nanos -= 1000000000u;
    whole += 1;
  }
  return {static_cast<std::int32_t>(whole), nanos};
}

PoseSample pose_from(const geometry_msgs_msg_dds__Pose_& p, double stamp, double sent) {
  const auto& q = p.orientation;
  const auto yaw = yaw_of(q.x, q.y, q.z, q.w);
  return {stamp, sent, p.position.x, p.position.y, yaw ? *yaw : std::nan("")};
}

geometry_msgs_msg_dds__Pose_ pose_to(const PoseSample& s) {
  double q[4];
  quaternion_of(s.yaw, q);
  return {{s.x, s.y, 0}, {q[0], q[1], q[2], q[3]}};
}

template <class F>
void take_all(int reader, F&& each) {
  constexpr int kBatch = 16;
  void* samples[kBatch] = {};
  dds_sample_info_t info[kBatch];
  for (;;) {
    const int n = dds_take(reader, samples, info, kBatch, kBatch);
    if (n <= 0) return;
    for (int k = 0; k < n; ++k)
      if (info[k].valid_data) each(samples[k], static_cast<double>(info[k].source_timestamp) * kNano);
    dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

}  // namespace

double system_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

Node::Node(const NodeOptions& options) : options_(options) {
  if (options.domain < 0 || options.domain > 232) {
    error_ = "the DDS domain id must be in [0, 232], not " + std::to_string(options.domain);
    return;
  }
  const auto id = static_cast<dds_domainid_t>(options.domain);
  if (!options.config.empty()) {
    domain_ = dds_create_domain(id, options.config.c_str());
    if (!check(domain_, "creating DDS domain " + std::to_string(options.domain) + " with the configuration given"))
      return;
  }
  participant_ = dds_create_participant(id, nullptr, nullptr);
  if (!check(participant_, "creating a participant on DDS domain " + std::to_string(options.domain))) return;
  waitset_ = dds_create_waitset(participant_);
  check(waitset_, "creating a waitset");
}

Node::~Node() {
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

bool Node::check(int ret, const std::string& what) {
  if (ret >= 0) return true;
  if (error_.empty()) error_ = what + ": " + dds_strretcode(ret);
  return false;
}

int Node::topic(const std::string& ros_name, const void* descriptor, std::string& dds_name) {
  const auto name = dds_topic(ros_name);
  if (!name) {
    if (error_.empty())
      error_ = "'" + ros_name + "' is not a ROS 2 topic name (/name/name, tokens [A-Za-z_][A-Za-z0-9_]*)";
    return -1;
  }
  dds_name = *name;
  const dds_entity_t t = dds_create_topic(participant_, static_cast<const dds_topic_descriptor_t*>(descriptor),
                                          name->c_str(), nullptr, nullptr);
  return check(t, "creating topic " + *name) ? t : -1;
}

int Node::reader(const std::string& ros_name, const void* descriptor, QosProfile qos) {
  std::string name;
  const int t = topic(ros_name, descriptor, name);
  if (t < 0) return -1;
  dds_qos_t* q = make_qos(qos);
  const dds_entity_t r = dds_create_reader(participant_, t, q, nullptr);
  dds_delete_qos(q);
  if (!check(r, "creating a reader of " + name)) return -1;
  const dds_entity_t c = dds_create_readcondition(r, DDS_ANY_STATE);
  if (!check(c, "creating a read condition on " + name)) return -1;
  if (!check(dds_waitset_attach(waitset_, c, c), "attaching " + name + " to the waitset")) return -1;
  conditions_.push_back(c);
  types_.emplace_back(r, descriptor);
  return r;
}

int Node::writer(const std::string& ros_name, const void* descriptor, QosProfile qos) {
  std::string name;
  const int t = topic(ros_name, descriptor, name);
  if (t < 0) return -1;
  dds_qos_t* q = make_qos(qos);
  const dds_entity_t w = dds_create_writer(participant_, t, q, nullptr);
  dds_delete_qos(q);
  if (!check(w, "creating a writer of " + name)) return -1;
  types_.emplace_back(w, descriptor);
  return w;
}

int Node::pose_reader(const std::string& topic, PoseType type, QosProfile qos) {
  return reader(topic, pose_type(type), qos);
}
int Node::pose_writer(const std::string& topic, PoseType type, QosProfile qos) {
  return writer(topic, pose_type(type), qos);
}
int Node::command_reader(const std::string& topic, CommandType type, QosProfile qos) {
  return reader(topic, command_type(type), qos);
}
int Node::command_writer(const std::string& topic, CommandType type, QosProfile qos) {
  return writer(topic, command_type(type), qos);
}
int Node::string_reader(const std::string& topic, QosProfile qos) {
  return reader(topic, &std_msgs_msg_dds__String__desc, qos);
}
int Node::string_writer(const std::string& topic, QosProfile qos) {
  return writer(topic, &std_msgs_msg_dds__String__desc, qos);
}
int Node::clock_reader() {
  return reader("/clock", &rosgraph_msgs_msg_dds__Clock__desc,
                {QosProfile::Reliability::kBestEffort, QosProfile::Durability::kVolatile, 1});
}
int Node::clock_writer() {
  return writer("/clock", &rosgraph_msgs_msg_dds__Clock__desc,
                {QosProfile::Reliability::kReliable, QosProfile::Durability::kVolatile, 1});
}

const void* Node::type_of(int entity) const {
  for (const auto& [e, type] : types_)
    if (e == entity) return type;
  return nullptr;
}

std::vector<PoseSample> Node::take_poses(int reader) {
  std::vector<PoseSample> out;
  const bool odometry = type_of(reader) == &nav_msgs_msg_dds__Odometry__desc;
  take_all(reader, [&](const void* s, double sent) {
    if (odometry) {
      const auto* m = static_cast<const nav_msgs_msg_dds__Odometry_*>(s);
      out.push_back(pose_from(m->pose.pose, seconds_of(m->header.stamp), sent));
    } else {
      const auto* m = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(s);
      out.push_back(pose_from(m->pose, seconds_of(m->header.stamp), sent));
    }
  });
  return out;
}

std::vector<Command> Node::take_commands(int reader) {
  std::vector<Command> out;
  const bool stamped = type_of(reader) == &geometry_msgs_msg_dds__TwistStamped__desc;
  take_all(reader, [&](const void* s, double sent) {
    const auto& t = stamped ? static_cast<const geometry_msgs_msg_dds__TwistStamped_*>(s)->twist
                            : *static_cast<const geometry_msgs_msg_dds__Twist_*>(s);
    out.push_back({sent, t.linear.x, t.linear.y, t.angular.z});
  });
  return out;
}

std::vector<std::string> Node::take_strings(int reader) {
  std::vector<std::string> out;
  take_all(reader, [&](const void* s, double) {
    const char* d = static_cast<const std_msgs_msg_dds__String_*>(s)->data;
    out.emplace_back(d ? d : "");
  });
  return out;
}

std::optional<double> Node::take_clock(int reader) {
  take_all(reader, [&](const void* s, double) {
    const double t = seconds_of(static_cast<const rosgraph_msgs_msg_dds__Clock_*>(s)->clock);
    if (!clock_seen_ || t > sim_now_) sim_now_ = t;  // a late tick never turns time back
    clock_seen_ = true;
  });
  if (!clock_seen_) return std::nullopt;
  return sim_now_;
}

std::int64_t Node::source_time() const {
  return options_.sim_time ? static_cast<std::int64_t>(std::llround(sim_now_ * 1e9)) : dds_time();
}

bool Node::write_pose(int writer, const PoseSample& pose, const std::string& frame) {
  std::string frame_id = frame;
  const std_msgs_msg_dds__Header_ header{time_of(pose.stamp), frame_id.data()};
  if (type_of(writer) == &nav_msgs_msg_dds__Odometry__desc) {
    nav_msgs_msg_dds__Odometry_ m{};
    m.header = header;
    char child[] = "base_link";
    m.child_frame_id = child;
    m.pose.pose = pose_to(pose);
    return dds_write_ts(writer, &m, source_time()) == DDS_RETCODE_OK;
  }
  geometry_msgs_msg_dds__PoseStamped_ m{header, pose_to(pose)};
  return dds_write_ts(writer, &m, source_time()) == DDS_RETCODE_OK;
}

bool Node::write_command(int writer, const Command& c, const std::string& frame) {
  const geometry_msgs_msg_dds__Twist_ twist{{c.linear_x, c.linear_y, 0}, {0, 0, c.angular_z}};
  if (type_of(writer) == &geometry_msgs_msg_dds__TwistStamped__desc) {
    std::string frame_id = frame;
    geometry_msgs_msg_dds__TwistStamped_ m{{time_of(now()), frame_id.data()}, twist};
    return dds_write_ts(writer, &m, source_time()) == DDS_RETCODE_OK;
  }
  return dds_write_ts(writer, &twist, source_time()) == DDS_RETCODE_OK;
}

bool Node::write_string(int writer, const std::string& text) {
  std::string copy = text;
  std_msgs_msg_dds__String_ m{copy.data()};
  return dds_write_ts(writer, &m, source_time()) == DDS_RETCODE_OK;
}

bool Node::write_clock(int writer, double t) {
  sim_now_ = t;
  clock_seen_ = true;
  rosgraph_msgs_msg_dds__Clock_ m{time_of(t)};
  return dds_write_ts(writer, &m, source_time()) == DDS_RETCODE_OK;
}

double Node::now() const { return options_.sim_time ? sim_now_ : system_seconds(); }

void Node::wait(double seconds) {
  if (conditions_.empty() || !(seconds > 0)) return;
  dds_attach_t triggered[8];
  dds_waitset_wait(waitset_, triggered, 8, static_cast<dds_duration_t>(seconds * 1e9));
}

int Node::matched_subscriptions(int writer) const {
  dds_publication_matched_status_t s{};
  return dds_get_publication_matched_status(writer, &s) == DDS_RETCODE_OK ? static_cast<int>(s.current_count) : 0;
}
int Node::matched_publications(int reader) const {
  dds_subscription_matched_status_t s{};
  return dds_get_subscription_matched_status(reader, &s) == DDS_RETCODE_OK ? static_cast<int>(s.current_count) : 0;
}

}  // namespace ltl2cbf::dds
