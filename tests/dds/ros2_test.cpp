#include "ltl2cbf/dds/ros2.hpp"

#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "ros2_msgs.h"

namespace ltl2cbf::dds {
namespace {

TEST(Ros2Names, TopicsFollowRos2sDdsMapping) {
  EXPECT_EQ(dds_topic("/r1/pose"), "rt/r1/pose");
  EXPECT_EQ(dds_topic("/cmd_vel"), "rt/cmd_vel");
  EXPECT_EQ(dds_topic("/a/b_2/c"), "rt/a/b_2/c");
  for (const char* bad : {"", "/", "r1/pose", "/r1/", "//r1", "/r1//pose", "/1r/pose", "/r-1/pose", "/r1/pose x"})
    EXPECT_FALSE(dds_topic(bad)) << "'" << bad << "'";
}

TEST(Ros2Names, PatternsNameEachAgent) {
  EXPECT_EQ(expand_topic("/{agent}/pose", "r1"), "/r1/pose");
  EXPECT_EQ(expand_topic("/team/{agent}/cmd_vel", "robot_2"), "/team/robot_2/cmd_vel");
  EXPECT_EQ(expand_topic("/{agent}/{agent}", "a"), "/a/a");
  EXPECT_EQ(expand_topic("/state", "a"), "/state");
}

TEST(Ros2Qos, ProfilesAreRos2s) {
  EXPECT_EQ(sensor_data_qos().reliability, QosProfile::Reliability::kBestEffort);
  EXPECT_EQ(sensor_data_qos().depth, 5);
  EXPECT_EQ(default_qos().reliability, QosProfile::Reliability::kReliable);
  EXPECT_EQ(default_qos().durability, QosProfile::Durability::kVolatile);
  EXPECT_EQ(default_qos().depth, 10);
}

TEST(Ros2Yaw, QuaternionsRoundTripAndFollowRep103) {
  for (double yaw : {0.0, 0.3, 1.5707963267948966, 3.0, -3.0, -0.7}) {
    double q[4];
    quaternion_of(yaw, q);
    const auto back = yaw_of(q[0], q[1], q[2], q[3]);
    ASSERT_TRUE(back);
    EXPECT_NEAR(*back, yaw, 1e-12);
  }
  // A quarter turn counter-clockwise about +z, unnormalised: yaw π/2.
  EXPECT_NEAR(*yaw_of(0, 0, 2, 2), 1.5707963267948966, 1e-12);
  EXPECT_FALSE(yaw_of(0, 0, 0, 0));
  EXPECT_FALSE(yaw_of(std::nan(""), 0, 0, 1));
}

// A PoseStamped from one participant to another through Cyclone DDS, on a
// domain of its own configured by loopback_config() (127.0.0.1 only, no
// multicast): the DDS topic and type names are ROS 2's and the fields arrive
// as written. (Two participants of one process; robots in processes of
// their own come with the fleet.)
TEST(Ros2Dds, PoseStampedTravelsUnderRos2sNames) {
  const dds_domainid_t domain = 100 + static_cast<dds_domainid_t>(getpid() % 100);
  const dds_entity_t dom = dds_create_domain(domain, loopback_config().c_str());
  ASSERT_GT(dom, 0) << dds_strretcode(dom);
  const dds_entity_t writer_side = dds_create_participant(domain, nullptr, nullptr);
  const dds_entity_t reader_side = dds_create_participant(domain, nullptr, nullptr);
  ASSERT_GT(writer_side, 0);
  ASSERT_GT(reader_side, 0);
  const auto topic_name = dds_topic("/r1/pose");
  ASSERT_TRUE(topic_name);
  const dds_entity_t wt =
      dds_create_topic(writer_side, &geometry_msgs_msg_dds__PoseStamped__desc, topic_name->c_str(), nullptr, nullptr);
  const dds_entity_t rt =
      dds_create_topic(reader_side, &geometry_msgs_msg_dds__PoseStamped__desc, topic_name->c_str(), nullptr, nullptr);
  ASSERT_GT(wt, 0);
  ASSERT_GT(rt, 0);
  char type_name[128];
  ASSERT_GE(dds_get_type_name(wt, type_name, sizeof type_name), 0);  // (the length)
  EXPECT_STREQ(type_name, "geometry_msgs::msg::dds_::PoseStamped_");
  char name[128];
  ASSERT_GE(dds_get_name(wt, name, sizeof name), 0);
  EXPECT_STREQ(name, "rt/r1/pose");

  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t writer = dds_create_writer(writer_side, wt, qos, nullptr);
  const dds_entity_t reader = dds_create_reader(reader_side, rt, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(writer, 0);
  ASSERT_GT(reader, 0);
  // Discovery over loopback, bounded: the writer sees the reader.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  dds_publication_matched_status_t matched{};
  while (std::chrono::steady_clock::now() < deadline) {
    ASSERT_EQ(dds_get_publication_matched_status(writer, &matched), DDS_RETCODE_OK);
    if (matched.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(matched.current_count, 0u) << "no match within 10 s on loopback";

  geometry_msgs_msg_dds__PoseStamped_ out{};
  out.header.stamp.sec = 12;
  out.header.stamp.nanosec = 345;
  char frame[] = "world";
  out.header.frame_id = frame;
  out.pose.position.x = 0.25;
  out.pose.position.y = -0.5;
  double q[4];
  quaternion_of(0.75, q);
  out.pose.orientation = {q[0], q[1], q[2], q[3]};
  ASSERT_EQ(dds_write(writer, &out), DDS_RETCODE_OK);

  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  int got = 0;
  while (std::chrono::steady_clock::now() < deadline && got <= 0) {
    got = dds_take(reader, samples, info, 1, 1);
    if (got <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(got, 1) << "no sample within 10 s";
  ASSERT_TRUE(info[0].valid_data);
  const auto* in = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(samples[0]);
  EXPECT_EQ(in->header.stamp.sec, 12);
  EXPECT_EQ(in->header.stamp.nanosec, 345u);
  EXPECT_STREQ(in->header.frame_id, "world");
  EXPECT_EQ(in->pose.position.x, 0.25);
  EXPECT_EQ(in->pose.position.y, -0.5);
  EXPECT_NEAR(*yaw_of(in->pose.orientation.x, in->pose.orientation.y, in->pose.orientation.z, in->pose.orientation.w),
              0.75, 1e-12);
  dds_return_loan(reader, samples, got);
  dds_delete(writer_side);
  dds_delete(reader_side);
  dds_delete(dom);
}

}  // namespace
}  // namespace ltl2cbf::dds
