// Parsing LTL text into formulas. The grammar (Spot's syntax, next-free) is
// grammar/ltl.ebnf; errors become diagnostics at their source position.
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::ltl {

struct ApOccurrence {
  std::string name;
  SourceRange range;  ///< in the SourceBuffer that was parsed
};

struct ParsedFormula {
  Formula formula = nullptr;              ///< null when the text has an error
  std::vector<std::string> ap_names;      ///< distinct, in order of first occurrence
  std::vector<ApOccurrence> occurrences;  ///< every written proposition, in order
  explicit operator bool() const { return formula != nullptr; }
};

/// Parses `range` of `source` as one formula. On error adds one diagnostic to
/// `diagnostics` and returns a ParsedFormula whose formula is null. Inputs
/// nested deeper than grammar::kMaxLtlDepth are rejected with an error.
ParsedFormula parse_formula(FormulaFactory& factory, const SourceBuffer& source, SourceRange range,
                            Diagnostics& diagnostics);
/// The whole buffer.
ParsedFormula parse_formula(FormulaFactory& factory, const SourceBuffer& source, Diagnostics& diagnostics);

}  // namespace ltl2cbf::ltl
