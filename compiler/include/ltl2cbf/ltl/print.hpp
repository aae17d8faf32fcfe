// Spot-compatible printing of formulas: unary operators stick to their
// operand (`GFa`, `G!p`), binary operands that are themselves binary get
// parentheses, and propositions that would not lex back as themselves are
// double-quoted.
#pragma once

#include <string>
#include <string_view>

#include "ltl2cbf/ltl/formula.hpp"

namespace ltl2cbf::ltl {

/// Spot-compatible text of a formula: `G(a -> F b)`, `"quoted ap"`, `p0 U (p1 R p2)`.
/// Parsing the text back yields the same formula.
std::string to_string(Formula f);

/// Operator spelling used by to_string ("U", "&", "F", ...).
std::string_view op_name(Op op);

}  // namespace ltl2cbf::ltl
