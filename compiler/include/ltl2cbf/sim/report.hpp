// A simulation as people and scripts read it: the text report `ltl2cbf
// simulate` prints, and the CSV of every step.
#pragma once

#include <string>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::sim {

/// The report: time and steps, each problem's duration against its bound,
/// the range of every h, QP statuses, the trace's verdicts and every violation.
std::string report_text(const mission::Mission& mission, const SimulationResult& result,
                        const SimulationOptions& options);
/// One line per step: t, the poses (x, y and θ for unicycles), the active
/// problem (1-based), every proposition's h and the executor's status.
std::string csv_text(const mission::Mission& mission, const SimulationResult& result);

}  // namespace ltl2cbf::sim
