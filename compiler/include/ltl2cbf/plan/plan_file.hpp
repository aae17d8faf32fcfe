// The plan file (schema "ltl2cbf-plan", version 2; docs/plan-schema.md): the
// one place that writes and reads plan.json, through nlohmann_json. Numbers
// are JSON numbers printed shortest round-trip, so they read back bit for bit.
// A plan file is untrusted input: reading checks the schema and version, every
// type, size and name, and names the JSON path of what is wrong.
#pragma once

#include <optional>
#include <string>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

inline constexpr const char* kPlanSchema = "ltl2cbf-plan";
inline constexpr int kPlanVersion = 4;

/// The plan file's text for `plan`, compiled from `mission`. Deterministic.
std::string write_plan_json(const mission::Mission& mission, const Plan& plan);

struct PlanFile {
  mission::Mission mission;  ///< as compiled; ranges point nowhere (there is no mission text)
  Plan plan;
};

/// Reads a plan file. The formula is parsed into `factory`. Reports (in
/// `diagnostics`, located in `source` for JSON syntax errors, by JSON path
/// otherwise) malformed JSON, a wrong schema or version, missing fields,
/// wrong types, mismatched sizes, unknown names and propositions that do not
/// match the formula's. Returns nothing on any error. Does not re-prove the
/// plan: the driver does (driver.hpp).
std::optional<PlanFile> read_plan_json(const SourceBuffer& source, ltl::FormulaFactory& factory,
                                       Diagnostics& diagnostics);

/// Whether every field of the plan file `source` that is derived — time
/// bounds, rates, levels, the problems' copies of the parameters, lengths,
/// curvatures, descriptions — agrees (numbers to 1e-9, relative) with what
/// write_plan_json makes of the plan read from it: derived fields are
/// recomputed, not read, so an edit to one is refused at its JSON path
/// instead of being silently ignored. Fields the writer does not write are
/// allowed. The driver calls it once the plan is proven (an edit that breaks
/// the proof is reported as such first).
bool check_derived_fields(const SourceBuffer& source, const mission::Mission& mission, const Plan& plan,
                          Diagnostics& diagnostics);

}  // namespace ltl2cbf::plan
