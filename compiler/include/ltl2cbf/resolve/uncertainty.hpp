// What a mission's declared uncertainty costs each agent, from the
// executor's own formula (ltl2cbf_rt/uncertainty.hpp), so that the planner's
// tightened sets and rates are the ones the robust rows keep.
#pragma once

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::mission {

/// Sets every agent's uncertainty_margin and uncertainty_rate from
/// mission.params.uncertainty (0 without it). The resolver and the plan
/// file reader call it once the parameters and agents are known.
void cost_uncertainty(Mission& mission);

/// The speed bound of the agent's controlled point that the executor uses
/// (rt::agent_speed_bound: the declared speed, for unicycles at most what
/// the GRITSbot wheel limits allow; 0 when none is known).
double executor_speed_bound(const Agent& agent);

/// The speed the executor's speed rows let the agent's point reach in every
/// direction (m/s): the octagon's inradius under a declared speed, for
/// unicycles at most the disc inside the wheel diamond; 0 when unbounded.
double isotropic_speed(const Agent& agent);

}  // namespace ltl2cbf::mission
