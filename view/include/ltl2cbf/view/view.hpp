// The plan viewer: one self-contained HTML page (inline SVG, script and
// style; no network) with the workspace (regions by role, robots with their
// bodies, routes), the formula's automata with the chosen lasso (laid out by
// Graphviz), the problem list (Γ_j, Σ_j, bounds, the mission line of each
// literal) and, with a run, a time slider and play button that move the
// robots along their trajectories, a timeline of problem switches and every
// barrier value over time with the executor's statuses marked.
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/build_plan.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/run/run.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::view {

struct ViewInput {
  const mission::Mission* mission = nullptr;
  const plan::Plan* plan = nullptr;
  /// The formula's automata (driver::Compilation::automata).
  const std::vector<automata::BuchiAutomaton>* automata = nullptr;
  /// The lassos as planned (compiled missions); without them the edges that
  /// some run of the plan's letters can take are highlighted.
  const std::vector<plan::PlanSearch>* searches = nullptr;
  /// A run (sim::simulate's, or sim::read_csv of `simulate --csv`); may be null.
  const std::vector<run::Sample>* run = nullptr;
  /// The plans made while it ran (run::RunResult::replans), marked on its
  /// timeline with the old and the new lasso; may be null.
  const std::vector<run::Replan>* replans = nullptr;
  /// The mission text, for the line of each literal; may be null (plan files).
  const SourceBuffer* source = nullptr;
};

/// Automata larger than this many edges are listed, not drawn.
inline constexpr std::size_t kMaxDrawnEdges = 400;
/// A run is shown at this many frames at most (evenly spaced; statuses other
/// than tracking are kept at every step where they happened).
inline constexpr std::size_t kMaxFrames = 1500;

/// The page. Preconditions: mission, plan and automata are set; every sample
/// of the run has this mission's pose and h sizes and a problem of the plan
/// (sim::read_csv checks the sizes; check_run the problems).
std::string viewer_html(const ViewInput& input);

/// Whether each sample of the compiled plan (Sample::plan 0) names one of its
/// problems; an error in `diagnostics` (naming `run_name`) otherwise.
bool check_run(const plan::Plan& plan, const std::vector<run::Sample>& run, const std::string& run_name,
               Diagnostics& diagnostics);

}  // namespace ltl2cbf::view
