// The mission-file parser's entry point; the X3 grammar is in
// mission_grammar_def.hpp, instantiated once in src/mission_grammar.cpp.
// Reference grammar: grammar/mission.ebnf.
#pragma once

#include <string_view>

#include "ltl2cbf/grammar/ltl_grammar.hpp"
#include "ltl2cbf/grammar/mission_ast.hpp"

namespace ltl2cbf::grammar {

/// Parses a whole mission file. The spec's formula is captured as a source
/// range, not parsed (ltl/parse.hpp does that, with positions in this file).
/// Returns false and fills `error` on the first syntax error. Never throws.
bool parse_mission(std::string_view text, MissionAst& out, LtlSyntaxError& error);

}  // namespace ltl2cbf::grammar
