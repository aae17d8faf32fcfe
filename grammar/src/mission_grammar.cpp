// The one translation unit that instantiates the mission grammar.
#include "ltl2cbf/grammar/mission_grammar.hpp"

#include "ltl2cbf/grammar/mission_grammar_def.hpp"

namespace ltl2cbf::grammar {

bool parse_mission(std::string_view text, MissionAst& out, LtlSyntaxError& error) {
  namespace x3 = boost::spirit::x3;
  using mission_x3::Iterator;
  const Iterator begin = text.data();
  const Iterator end = begin + text.size();
  Iterator first = begin;
  ltl_x3::ParseState state{begin, 0};
  auto const parser = x3::with<ltl_x3::state_tag>(std::ref(state))[mission_x3::mission];
  auto fail = [&](Iterator at, Iterator at_end, std::string message) {
    error.begin = static_cast<std::size_t>(at - begin);
    error.end = static_cast<std::size_t>(std::max(at_end, at) - begin);
    error.message = std::move(message);
    return false;
  };
  auto skip = [&](Iterator p) {
    x3::parse(p, end, *mission_x3::skipper);
    return p;
  };
  try {
    out = MissionAst{};
    x3::phrase_parse(first, end, parser, mission_x3::skipper, out);
    first = skip(first);
    if (first == end) return true;
    Iterator token_end = first;
    const std::string token = ltl_x3::describe_token(first, end, token_end);
    return fail(first, token_end,
                "expected a statement (workspace, param, agent, region, constraint or spec), found " + token);
  } catch (x3::expectation_failure<Iterator> const& e) {
    Iterator at = skip(e.where());
    Iterator token_end = at;
    const std::string token = ltl_x3::describe_token(at, end, token_end);
    return fail(at, token_end, "expected " + e.which() + ", found " + token);
  } catch (ltl_x3::SemanticError const& e) {
    return fail(e.begin, e.end, e.message);
  }
}

}  // namespace ltl2cbf::grammar
