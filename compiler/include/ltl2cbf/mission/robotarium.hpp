// A mission as it runs on the Robotarium: every agent a GRITSbot.
#pragma once

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::mission {

/// The Robotarium's control period (rps TIME_STEP) and a GRITSbot's top speed.
inline constexpr double kRobotariumPeriod = 0.033, kGritsbotSpeed = 0.2;

/// `mission` with dt = 0.033 s and every single integrator made a GRITSbot
/// unicycle (projection 0.05 m, heading 0, the GRITSbot body, its declared
/// speed or 0.2 m/s; a declared radius is kept). Unicycles keep their clauses.
Mission as_robotarium(const Mission& mission);

}  // namespace ltl2cbf::mission
