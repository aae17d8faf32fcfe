// ltl2cbf::dds: a user's own process hosts the mission controller on ROS 2's
// DDS (127.0.0.1 only, a domain of its own) and steps it from its own loop.
#include <cstdio>

#include "ltl2cbf/dds/controller.hpp"
#include "ltl2cbf/driver.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const ltl2cbf::driver::Compilation c = ltl2cbf::driver::compile_mission_file(argv[1]);
  if (!c.ok()) return 1;
  ltl2cbf::dds::NodeOptions no;
  no.domain = 208;
  no.config = ltl2cbf::dds::loopback_config();
  ltl2cbf::dds::Node node(no);
  ltl2cbf::dds::Controller controller(*c.mission, *c.plan, node, {});
  if (!controller.ok()) {
    std::fprintf(stderr, "host_controller: %s\n", controller.error().c_str());
    return 1;
  }
  for (int k = 0; k < 3; ++k) controller.step();  // no robot yet: zero commands, state "waiting"
  std::printf("host_controller: %s\n", controller.state_json().c_str());
  return controller.stats().waiting_steps == 3 ? 0 : 1;
}
