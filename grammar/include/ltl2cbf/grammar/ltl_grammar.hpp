// The LTL parser's entry point. The Spirit X3 grammar itself lives in
// ltl_grammar_def.hpp and is instantiated once, in src/ltl_grammar.cpp; this
// header is all that other code includes. The reference grammar for people is
// grammar/ltl.ebnf.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ltl2cbf/grammar/ltl_ast.hpp"

namespace ltl2cbf::grammar {

struct LtlSyntaxError {
  std::size_t begin = 0;  ///< byte offsets into the parsed text
  std::size_t end = 0;
  std::string message;  ///< lowercase, no trailing period, quotes the token
};

/// Nesting limit: deeper formulas are rejected with an error instead of
/// exhausting the stack (parsing and every later pass recurse on the tree).
inline constexpr std::size_t kMaxLtlDepth = 1000;

/// Parses the whole of `text` as one formula in Spot's next-free LTL syntax.
/// Returns true and fills `out` on success; otherwise fills `error` (offsets
/// relative to `text`). Never throws, never prints.
bool parse_ltl(std::string_view text, LtlNode& out, LtlSyntaxError& error);

}  // namespace ltl2cbf::grammar
