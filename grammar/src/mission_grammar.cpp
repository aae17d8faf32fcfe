// The one translation unit that instantiates the mission grammar.
#include "ltl2cbf/grammar/mission_grammar.hpp"

#include "mission_grammar_def.hpp"

namespace ltl2cbf::grammar {

bool parse_mission(std::string_view text, MissionAst& out, LtlSyntaxError& error) {
  auto const expected_statement = [](const std::string& token) {
    return "expected a statement (workspace, param, agent, region, constraint or spec), found " + token;
  };
  return ltl_x3::run_parser(text, mission_x3::mission, mission_x3::skipper, out, error, expected_statement,
                            expected_statement);
}

}  // namespace ltl2cbf::grammar
