// The one translation unit that instantiates the LTL grammar.
#include "ltl2cbf/grammar/ltl_grammar.hpp"

#include "ltl2cbf/grammar/ltl_grammar_def.hpp"

namespace ltl2cbf::grammar {
namespace {

using ltl_x3::Iterator;

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}

Iterator skip_spaces(Iterator p, Iterator end) {
  while (p != end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == '\f' || *p == '\v'))
    ++p;
  return p;
}

// The token at `p`, quoted for a message, and its extent.
std::string describe_token(Iterator p, Iterator end, Iterator& token_end) {
  if (p == end) {
    token_end = p;
    return "end of formula";
  }
  const auto c = static_cast<unsigned char>(*p);
  if (is_word_char(*p)) {
    Iterator q = p;
    while (q != end && is_word_char(*q) && q - p < 40) ++q;
    token_end = q;
    return "'" + std::string(p, q) + "'";
  }
  if (c >= 0x20 && c < 0x7F) {
    token_end = p + 1;
    return "'" + std::string(1, *p) + "'";
  }
  std::size_t length = 0;
  if (c >= 0xC2 && c <= 0xF4) {
    length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    if (static_cast<std::size_t>(end - p) < length) length = 0;
    for (std::size_t k = 1; length != 0 && k < length; ++k)
      if ((static_cast<unsigned char>(p[k]) & 0xC0) != 0x80) length = 0;
  }
  if (length != 0) {
    token_end = p + length;
    return "'" + std::string(p, p + length) + "'";
  }
  token_end = p + 1;
  static const char* hex = "0123456789abcdef";
  return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
}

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
    first = skip_spaces(first, end);
    Iterator token_end = first;
    const std::string token = describe_token(first, end, token_end);
    if (!ok) return fail(first, token_end, "expected formula, found " + token);
    if (first != end)
      return fail(first, token_end,
                  "unexpected " + token + " after a complete formula; expected an operator");
    return true;
  } catch (x3::expectation_failure<Iterator> const& e) {
    Iterator at = skip_spaces(e.where(), end);
    Iterator token_end = at;
    const std::string token = describe_token(at, end, token_end);
    return fail(at, token_end, "expected " + e.which() + ", found " + token);
  } catch (ltl_x3::SemanticError const& e) {
    return fail(e.begin, e.end, e.message);
  }
}

}  // namespace ltl2cbf::grammar
