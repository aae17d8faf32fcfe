// Parsing and resolving a mission file into a typed Mission.
#pragma once

#include <optional>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::mission {

/// Parses `source` (a .ltl mission file) and resolves every name. Reports at
/// their source: syntax errors, unknown or repeated clauses, duplicate names,
/// unknown agents/regions/constraints/parameters, a P that is not positive
/// definite, regions and start positions outside the workspace, and names that
/// would not read back as propositions. Returns nothing when there is an
/// error. The formula is built in `factory`.
std::optional<Mission> parse_mission(ltl::FormulaFactory& factory, const SourceBuffer& source,
                                     Diagnostics& diagnostics);

}  // namespace ltl2cbf::mission
