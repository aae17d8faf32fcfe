// Parsing and resolving a mission file into a typed Mission.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::mission {

/// Parameters set from outside the file (the Python module's keyword
/// arguments): name → value as the file would write it ("0.033", "paper").
/// Each replaces the file's `param` of that name, or sets it when the file
/// has none; checked as the file's are, errors naming the override.
using ParameterOverrides = std::map<std::string, std::string>;

/// Parses `source` (a .ltl mission file) and resolves every name. Reports at
/// their source: syntax errors, unknown or repeated clauses, duplicate names,
/// unknown agents/regions/constraints/parameters, a P that is not positive
/// definite, regions and start positions outside the workspace, and names that
/// would not read back as propositions. Returns nothing when there is an
/// error. The formula is built in `factory`.
std::optional<Mission> parse_mission(ltl::FormulaFactory& factory, const SourceBuffer& source, Diagnostics& diagnostics,
                                     const ParameterOverrides& overrides = {});

/// A region declared while the team runs (an obstacle reported at run time,
/// sim/events.hpp), checked as a mission file's regions are, against
/// `mission`'s workspace and parameters; its name must be new. `statement`
/// is the text of one `region NAME SHAPE CLAUSES` statement at the offsets
/// it has in `source`, blank elsewhere, so that errors are located in
/// `source`; `range` is the statement's, where an error with no place of
/// its own is reported (not one statement). Nothing, with the errors
/// reported, when it is wrong.
std::optional<Region> resolve_region(const Mission& mission, const SourceBuffer& source, std::string_view statement,
                                     SourceRange range, Diagnostics& diagnostics);

/// The parameters the compiler reads (others a file declares are names for its expressions).
const std::vector<std::string>& known_parameters();

}  // namespace ltl2cbf::mission
