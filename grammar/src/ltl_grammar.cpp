// The one translation unit that instantiates the LTL grammar.
#include "ltl2cbf/grammar/ltl_grammar.hpp"

#include "ltl_grammar_def.hpp"

namespace ltl2cbf::grammar {

bool parse_ltl(std::string_view text, LtlNode& out, LtlSyntaxError& error) {
  return ltl_x3::run_parser(
      text, ltl_x3::formula, boost::spirit::x3::ascii::space, out, error,
      [](const std::string& token) { return "expected formula, found " + token; },
      [](const std::string& token) {
        return "unexpected " + token + " after a complete formula; expected an operator";
      });
}

}  // namespace ltl2cbf::grammar
