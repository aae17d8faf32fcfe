#include "ltl2cbf/mission/robotarium.hpp"

namespace ltl2cbf::mission {

Mission as_robotarium(const Mission& m) {
  Mission out = m;
  out.params.dt = kRobotariumPeriod;
  for (Agent& a : out.agents) {
    if (a.dynamics == Dynamics::Unicycle) continue;
    a.dynamics = Dynamics::Unicycle;
    a.heading = 0;
    a.projection_distance = 0.05;
    if (a.radius == 0) a.radius = kGritsbotRadius;
    a.body_offset = kGritsbotBodyOffset;
    if (!a.max_speed) a.max_speed = kGritsbotSpeed;
  }
  return out;
}

}  // namespace ltl2cbf::mission
