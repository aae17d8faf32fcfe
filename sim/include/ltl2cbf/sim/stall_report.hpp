// The text that says why a run stalled: who is blocked, where, in which
// problem, by which rows, from which mission lines, and what a user can change.
// One home for simulate's report and a live controller's state (dds/).
#pragma once

#include <string>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::sim {

/// The report for `exec`'s last step with the agents as `plant` has them.
/// `source`: the mission's text, for line numbers (may be null).
std::string stall_report(const mission::Mission& mission, const HostPlan& plan, const HostExecutor& exec,
                         const Plant& plant, const SourceBuffer* source);

}  // namespace ltl2cbf::sim
