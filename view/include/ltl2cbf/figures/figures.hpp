// Figures of a simulation, like the paper's (drawn with Cairo, as SVG and PNG):
//   <prefix>_trajectories.{svg,png}  Fig. 1 — workspace, regions, trajectories, start and end marks
//   <prefix>_barriers.{svg,png}      Fig. 2 — the goal functions h over time and the composite
//                                    progress Σα·ℓ of the active problem, problem switches marked
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/run/run.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::figures {

/// Writes the four files; returns their paths, or an empty list and an error in `diagnostics`.
std::vector<std::string> write_figures(const mission::Mission& mission, const plan::Plan& plan,
                                       const run::RunResult& result, const std::string& prefix,
                                       Diagnostics& diagnostics);

}  // namespace ltl2cbf::figures
