// A simulation as people and scripts read it: the text report `ltl2cbf
// simulate` prints, and the CSV of every step.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::sim {

/// The report: time and steps, each problem's duration against its bound,
/// the range of every h, QP statuses, the trace's verdicts and every violation.
std::string report_text(const mission::Mission& mission, const SimulationResult& result,
                        const SimulationOptions& options);
/// One line per step: t, the poses (x, y and θ for unicycles), the active
/// problem (1-based) and its plan (0: the compiled one; k: the k-th made
/// while running), every h of the mission's propositions, the executor's
/// status, and `replan`: empty, or at the first step on from a replan
/// "3.000 s (26.4 ms): EVENT | OLD LASSO => NEW LASSO" (plan::lasso_text; "(no plan)"
/// when none was made; several at one step joined by " || "), quoted.
std::string csv_text(const mission::Mission& mission, const SimulationResult& result);
/// Reads csv_text's output back (a run for the viewer): the header must name
/// this mission's agents and propositions in csv_text's order. Errors (a
/// header of another mission, a short row, a field that is not a number, a
/// status or a replan) go to `diagnostics` at the line and column, and
/// nothing is returned. The replans are added to `replans` when it is given.
std::optional<std::vector<Sample>> read_csv(const mission::Mission& mission, const SourceBuffer& csv,
                                            Diagnostics& diagnostics, std::vector<run::Replan>* replans = nullptr);

}  // namespace ltl2cbf::sim
