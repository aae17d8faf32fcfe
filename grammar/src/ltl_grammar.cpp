// The one translation unit that instantiates the LTL grammar.
#include "ltl2cbf/grammar/ltl_grammar.hpp"

#include "ltl2cbf/grammar/ltl_grammar_def.hpp"

namespace ltl2cbf::grammar {
namespace {

using ltl_x3::Iterator;

}  // namespace

bool parse_ltl(std::string_view text, LtlNode& out, LtlSyntaxError& error) {
  namespace x3 = boost::spirit::x3;
  const Iterator begin = text.data();
  const Iterator end = begin + text.size();
  Iterator first = begin;
  ltl_x3::ParseState state{begin, 0};
  auto const parser = x3::with<ltl_x3::state_tag>(std::ref(state))[ltl_x3::formula];
  auto fail = [&](Iterator at, Iterator at_end, std::string message) {
    error.begin = static_cast<std::size_t>(at - begin);
    error.end = static_cast<std::size_t>(std::max(at_end, at) - begin);
    error.message = std::move(message);
    return false;
  };
  try {
    out = LtlNode{};
    const bool ok = x3::phrase_parse(first, end, parser, x3::ascii::space, out);
    first = ltl_x3::skip_spaces(first, end);
    Iterator token_end = first;
    const std::string token = ltl_x3::describe_token(first, end, token_end);
    if (!ok) return fail(first, token_end, "expected formula, found " + token);
    if (first != end)
      return fail(first, token_end,
                  "unexpected " + token + " after a complete formula; expected an operator");
    return true;
  } catch (x3::expectation_failure<Iterator> const& e) {
    Iterator at = ltl_x3::skip_spaces(e.where(), end);
    Iterator token_end = at;
    const std::string token = ltl_x3::describe_token(at, end, token_end);
    return fail(at, token_end, "expected " + e.which() + ", found " + token);
  } catch (ltl_x3::SemanticError const& e) {
    return fail(e.begin, e.end, e.message);
  }
}

}  // namespace ltl2cbf::grammar
