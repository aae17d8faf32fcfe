// Pose-to-command latency through DDS: stands in for a team's robots, writes
// every robot's pose (PoseStamped on /{agent}/pose, stamped now) and waits
// for every robot's command back from `ltl2cbf run --step-on-poses`, then
// moves the robots by those commands for one control period (so that the
// mission runs as it would); each round trip's wall time is one sample.
// Prints p50, p99 and the maximum in µs.
//   dds_roundtrip MISSION.ltl DOMAIN ROUNDS [--robotarium]
// Keeps DDS on 127.0.0.1 (dds::loopback_config()). A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "ltl2cbf/dds/node.hpp"
#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/plant.hpp"

using namespace ltl2cbf;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: dds_roundtrip MISSION.ltl DOMAIN ROUNDS [--robotarium]\n");
    return 1;
  }
  driver::CompileOptions co;
  co.robotarium = argc > 4 && std::string(argv[4]) == "--robotarium";
  const driver::Compilation c = driver::open_file(argv[1], co);
  if (!c.ok()) {
    std::fprintf(stderr, "dds_roundtrip: %s does not compile\n", argv[1]);
    return 1;
  }
  dds::NodeOptions no;
  no.domain = std::atoi(argv[2]);
  no.config = dds::loopback_config();
  dds::Node node(no);
  std::vector<int> poses, commands;
  for (const auto& a : c.mission->agents) {
    poses.push_back(node.pose_writer("/" + a.name + "/pose", dds::PoseType::kPoseStamped, dds::sensor_data_qos()));
    commands.push_back(node.command_reader("/" + a.name + "/cmd_vel", dds::CommandType::kTwist, dds::default_qos()));
  }
  if (!node.ok()) {
    std::fprintf(stderr, "dds_roundtrip: %s\n", node.error().c_str());
    return 1;
  }
  // Discovery first (bounded): poses are best effort, lost until matched.
  const auto matched_by = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (bool all = false; !all && std::chrono::steady_clock::now() < matched_by;) {
    all = true;
    for (std::size_t a = 0; a < poses.size(); ++a)
      all = all && node.matched_subscriptions(poses[a]) > 0 && node.matched_publications(commands[a]) > 0;
    if (!all) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const int rounds = std::atoi(argv[3]);
  int written = 0, answered = 0;
  sim::Plant plant(*c.mission);
  std::vector<double> dxu(2 * c.mission->agents.size(), 0.0);
  std::vector<double> rtt;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int k = 0; k < rounds + 50 && std::chrono::steady_clock::now() < give_up; ++k) {
    const double stamp = dds::system_seconds();
    ++written;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double>& pose = plant.poses();
    for (std::size_t a = 0; a < poses.size(); ++a)
      node.write_pose(poses[a], {stamp, stamp, pose[3 * a], pose[3 * a + 1], pose[3 * a + 2]}, "world");
    std::vector<bool> back(commands.size(), false);
    std::size_t got = 0;
    while (got < commands.size() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1)) {
      node.wait(0.1);
      for (std::size_t a = 0; a < commands.size(); ++a)
        for (const auto& cmd : node.take_commands(commands[a]))
          if (!back[a] && cmd.sent >= stamp) {
            back[a] = true;
            ++got;
            const bool unicycle = c.mission->agents[a].dynamics == mission::Dynamics::Unicycle;
            dxu[2 * a] = cmd.linear_x;
            dxu[2 * a + 1] = unicycle ? cmd.angular_z : cmd.linear_y;
          }
    }
    answered += got == commands.size();
    plant.advance(dxu.data(), c.mission->params.dt);
    if (got == commands.size() && k >= 50)  // the first 50: discovery and warm-up
      rtt.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (rtt.size() < static_cast<std::size_t>(rounds) / 2) {
    std::fprintf(stderr, "dds_roundtrip: only %zu of %d rounds came back (is `ltl2cbf run --step-on-poses` up?)\n",
                 rtt.size(), rounds);
    return 1;
  }
  std::sort(rtt.begin(), rtt.end());
  auto at = [&](double q) { return rtt[static_cast<std::size_t>(q * static_cast<double>(rtt.size() - 1))] * 1e6; };
  std::printf("pose-to-command round trip, %zu robots, %zu rounds: p50 %.0f us, p99 %.0f us, max %.0f us\n",
              commands.size(), rtt.size(), at(0.5), at(0.99), rtt.back() * 1e6);
  std::printf("answered %d of %d rounds\n", answered, written);
  return 0;
}
