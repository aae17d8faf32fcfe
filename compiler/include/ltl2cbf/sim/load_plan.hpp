// Reading a plan.json (schema ltl2cbf-plan v1, docs/plan-schema.md) back into
// a mission and its plan, for `ltl2cbf simulate plan.json`: the mission is
// rebuilt from the JSON's own data (numbers are kept as their exact text)
// and re-resolved, so that the plan runs against exactly what it was compiled for.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::sim {

struct LoadedPlan {
  std::unique_ptr<SourceBuffer> mission_text;  ///< the mission, rewritten as a .ltl file
  mission::Mission mission;
  plan::Plan plan;
};

/// Reads `json_text` (named `name` in diagnostics). Reports an unreadable
/// file, a wrong schema or version, and a mission that no longer resolves.
std::optional<LoadedPlan> load_plan_json(ltl::FormulaFactory& factory, const std::string& name,
                                         const std::string& json_text, Diagnostics& diagnostics);

}  // namespace ltl2cbf::sim
