// Spirit X3 grammar of next-free LTL in Spot's syntax. Include only from
// src/ltl_grammar.cpp: it is slow to compile. Layout follows X3's rexpr
// example: rule IDs, rules, grammar, then the semantic actions they use.
//
// Precedence, lowest first (Spot's parsetl.yy): -> <-> (right-associative),
// |, xor, &, U W R M (right-associative), F G, !. Words beginning with F or G
// are split into operators unless a digit follows (GFa = G F a; F1 is an
// atomic proposition), as Spot's lexer does.
#pragma once

#include <algorithm>
#include <boost/spirit/home/x3.hpp>
#include <functional>
#include <string>

#include "ltl2cbf/grammar/ltl_ast.hpp"
#include "ltl2cbf/grammar/ltl_grammar.hpp"

namespace ltl2cbf::grammar::ltl_x3 {

namespace x3 = boost::spirit::x3;
namespace ascii = boost::spirit::x3::ascii;

using Iterator = const char*;

/// Per-parse state reached through the X3 context.
struct ParseState {
  Iterator base = nullptr;
  std::size_t guard_depth = 0;
};
struct state_tag;

/// Thrown by semantic actions for errors that are not a failed expectation
/// (X, nesting too deep); caught at the parse_ltl boundary.
struct SemanticError {
  Iterator begin;
  Iterator end;
  std::string message;
};

template <class Ctx>
ParseState& state(Ctx const& ctx) {
  return x3::get<state_tag>(ctx).get();
}

// --- Error messages ---------------------------------------------------------
inline bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
}

inline Iterator skip_spaces(Iterator p, Iterator end) {
  while (p != end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == '\f' || *p == '\v')) ++p;
  return p;
}

// The token at `p`, quoted for a message, and its extent.
inline std::string describe_token(Iterator p, Iterator end, Iterator& token_end) {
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

/// Runs `rule` over the whole of `text` with `skipper`, turning every way of
/// failing into `error`: a failed expectation ("expected X, found Y"), a
/// semantic error, no match (`no_match(token)`) or trailing input
/// (`trailing(token)`). Shared by the LTL and mission parsers.
template <class Rule, class Skipper, class Attribute, class NoMatch, class Trailing>
bool run_parser(std::string_view text, Rule const& rule, Skipper const& skipper, Attribute& out, LtlSyntaxError& error,
                NoMatch&& no_match, Trailing&& trailing) {
  namespace x3 = boost::spirit::x3;
  const Iterator begin = text.data();
  const Iterator end = begin + text.size();
  Iterator first = begin;
  ParseState state{begin, 0};
  auto const parser = x3::with<state_tag>(std::ref(state))[rule];
  auto skip = [&](Iterator p) {
    x3::parse(p, end, *skipper);
    return p;
  };
  auto fail = [&](Iterator at, Iterator at_end, std::string message) {
    error.begin = static_cast<std::size_t>(at - begin);
    error.end = static_cast<std::size_t>(std::max(at_end, at) - begin);
    error.message = std::move(message);
    return false;
  };
  try {
    out = Attribute{};
    const bool ok = x3::phrase_parse(first, end, parser, skipper, out);
    first = skip(first);
    Iterator token_end = first;
    const std::string token = describe_token(first, end, token_end);
    if (!ok) return fail(first, token_end, no_match(token));
    if (first != end) return fail(first, token_end, trailing(token));
    return true;
  } catch (x3::expectation_failure<Iterator> const& e) {
    Iterator at = skip(e.where());
    Iterator token_end = at;
    const std::string token = describe_token(at, end, token_end);
    return fail(at, token_end, "expected " + e.which() + ", found " + token);
  } catch (SemanticError const& e) {
    return fail(e.begin, e.end, e.message);
  }
}

// --- Recursion guard ---------------------------------------------------------
// Every recursive path of the grammar passes through a guarded rule, so the
// count of active guarded frames bounds the parser's stack depth.
inline constexpr std::size_t kGuardLimit = 3 * kMaxLtlDepth;

template <typename Subject>
struct guard_parser : x3::unary_parser<Subject, guard_parser<Subject>> {
  using base_type = x3::unary_parser<Subject, guard_parser<Subject>>;
  static bool const is_pass_through_unary = true;
  constexpr guard_parser(Subject const& subject) : base_type(subject) {}

  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    ParseState& s = state(ctx);
    if (++s.guard_depth > kGuardLimit)
      throw SemanticError{first, first + (first != last ? 1 : 0),
                          "formula is nested too deeply (the limit is " + std::to_string(kMaxLtlDepth) + " levels)"};
    const bool ok = this->subject.parse(first, last, ctx, rctx, attr);
    --s.guard_depth;
    return ok;
  }
};

struct guard_gen {
  template <typename Subject>
  constexpr guard_parser<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};
inline constexpr guard_gen guard{};

}  // namespace ltl2cbf::grammar::ltl_x3

// Readable names in "expected ..." messages: an action, a guard, raw[] or a
// lexeme is named by what it wraps; a number is "number".
namespace boost::spirit::x3 {
template <typename Subject, typename Action>
struct get_info<action<Subject, Action>> {
  typedef std::string result_type;
  std::string operator()(action<Subject, Action> const& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<ltl2cbf::grammar::ltl_x3::guard_parser<Subject>> {
  typedef std::string result_type;
  std::string operator()(ltl2cbf::grammar::ltl_x3::guard_parser<Subject> const& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<raw_directive<Subject>> {
  typedef std::string result_type;
  std::string operator()(raw_directive<Subject> const& p) const { return what(p.subject); }
};
template <typename T, typename Policies>
struct get_info<real_parser<T, Policies>> {
  typedef std::string result_type;
  std::string operator()(real_parser<T, Policies> const&) const { return "number"; }
};
}  // namespace boost::spirit::x3

namespace ltl2cbf::grammar::ltl_x3 {

// --- Semantic actions --------------------------------------------------------
inline void check_depth(const LtlNode& n, Iterator base) {
  if (n.depth > kMaxLtlDepth)
    throw SemanticError{base + n.begin, base + n.end,
                        "formula is nested too deeply (the limit is " + std::to_string(kMaxLtlDepth) + " levels)"};
}

inline auto const assign = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };

template <LtlOp op>
inline auto const make_binary = [](auto& ctx) {
  LtlNode& left = x3::_val(ctx);
  LtlNode& right = x3::_attr(ctx);
  LtlNode n;
  n.op = op;
  n.begin = left.begin;
  n.end = right.end;
  n.depth = std::max(left.depth, right.depth) + 1;
  check_depth(n, state(ctx).base);
  n.children.push_back(std::move(left));
  n.children.push_back(std::move(right));
  x3::_val(ctx) = std::move(n);
};

// And/Or chains become one n-ary node, so `a & b & ... & z` stays shallow.
template <LtlOp op>
inline auto const make_nary = [](auto& ctx) {
  LtlNode& left = x3::_val(ctx);
  LtlNode& right = x3::_attr(ctx);
  if (left.op == op) {
    left.end = right.end;
    left.depth = std::max(left.depth, right.depth + 1);
    check_depth(left, state(ctx).base);
    left.children.push_back(std::move(right));
    return;
  }
  make_binary<op>(ctx);
};

// Positions come from x3::raw[] ranges: they exclude the skipped spaces.
template <LtlOp op>
inline auto const make_unary = [](auto& ctx) {
  ParseState& s = state(ctx);
  auto& attr = x3::_attr(ctx);
  LtlNode& operand = boost::fusion::at_c<1>(attr);
  LtlNode n;
  n.op = op;
  n.begin = static_cast<std::size_t>(boost::fusion::at_c<0>(attr).begin() - s.base);
  n.end = operand.end;
  n.depth = operand.depth + 1;
  check_depth(n, s.base);
  n.children.push_back(std::move(operand));
  x3::_val(ctx) = std::move(n);
};

template <LtlOp op>
inline auto const make_constant = [](auto& ctx) {
  ParseState& s = state(ctx);
  LtlNode n;
  n.op = op;
  n.begin = static_cast<std::size_t>(x3::_attr(ctx).begin() - s.base);
  n.end = static_cast<std::size_t>(x3::_attr(ctx).end() - s.base);
  x3::_val(ctx) = std::move(n);
};

inline bool is_reserved_word(const std::string& w) {
  return w == "xor" || w == "U" || w == "W" || w == "R" || w == "V" || w == "M";
}

inline auto const make_ap = [](auto& ctx) {
  ParseState& s = state(ctx);
  auto const& range = x3::_attr(ctx);
  std::string name(range.begin(), range.end());
  if (is_reserved_word(name)) {
    x3::_pass(ctx) = false;
    return;
  }
  LtlNode n;
  n.op = LtlOp::Ap;
  n.name = std::move(name);
  n.begin = static_cast<std::size_t>(range.begin() - s.base);
  n.end = static_cast<std::size_t>(range.end() - s.base);
  x3::_val(ctx) = std::move(n);
};

inline auto const make_quoted_ap = [](auto& ctx) {
  ParseState& s = state(ctx);
  auto const& range = x3::_attr(ctx);
  LtlNode n;
  n.op = LtlOp::Ap;
  n.name.assign(range.begin() + 1, range.end() - 1);  // without the quotes
  n.begin = static_cast<std::size_t>(range.begin() - s.base);
  n.end = static_cast<std::size_t>(range.end() - s.base);
  x3::_val(ctx) = std::move(n);
};

inline auto const reject_next = [](auto& ctx) {
  throw SemanticError{x3::_attr(ctx).begin(), x3::_attr(ctx).begin() + 1,
                      "the next operator 'X' is not supported: ltl2cbf takes next-free LTL, "
                      "because the traces of continuous-time systems are stutter-invariant "
                      "(Srinivasan et al. 2018, Section II-B)"};
};

// --- Rule IDs ----------------------------------------------------------------
struct formula_class;
struct equiv_class;
struct or_class;
struct xor_class;
struct and_class;
struct until_class;
struct unary_class;
struct primary_class;
struct quoted_class;
struct rparen_class;
struct closing_quote_class;
struct true_class;
struct f_class;
struct g_class;
struct not_class;
struct false_class;

// --- Rules -------------------------------------------------------------------
x3::rule<formula_class, LtlNode> const formula = "formula";
x3::rule<equiv_class, LtlNode> const equiv_expr = "formula";
x3::rule<or_class, LtlNode> const or_expr = "formula";
x3::rule<xor_class, LtlNode> const xor_expr = "formula";
x3::rule<and_class, LtlNode> const and_expr = "formula";
x3::rule<until_class, LtlNode> const until_expr = "formula";
x3::rule<unary_class, LtlNode> const unary_expr = "formula";
x3::rule<primary_class, LtlNode> const primary = "formula";
x3::rule<quoted_class> const quoted = "quoted proposition";
x3::rule<rparen_class> const rparen = "')'";
x3::rule<closing_quote_class> const closing_quote = "closing '\"'";
using Range = boost::iterator_range<Iterator>;
x3::rule<true_class, Range> const true_token = "formula";
x3::rule<f_class, Range> const f_token = "formula";
x3::rule<g_class, Range> const g_token = "formula";
x3::rule<not_class, Range> const not_token = "formula";
x3::rule<false_class, Range> const false_token = "formula";

// --- Grammar -----------------------------------------------------------------
auto const word_char = ascii::alnum | x3::lit('_') | x3::lit('.');
auto const keyword = [](const char* word) { return x3::lexeme[x3::lit(word) >> !word_char]; };

auto const implies_op = x3::lit("-->") | x3::lit("->") | x3::lit("=>");
auto const equiv_op = x3::lit("<-->") | x3::lit("<->") | x3::lit("<=>");
auto const or_op = x3::lit("||") | x3::lit('|') | x3::lit("\\/");
auto const xor_op = keyword("xor") | x3::lit('^');
auto const and_op = x3::lit("&&") | x3::lit('&') | x3::lit("/\\");
auto const f_op = x3::lexeme[x3::lit('F') >> !ascii::digit] | x3::lit("<>");
auto const g_op = x3::lexeme[x3::lit('G') >> !ascii::digit] | x3::lit("[]");
auto const x_op = x3::lexeme[x3::lit('X') >> !ascii::digit];
auto const not_op = x3::lit('!') | x3::lit('~');

auto const identifier = x3::raw[x3::lexeme[(ascii::alpha | x3::lit('_')) >> *word_char]];

auto const formula_def = equiv_expr[assign];

auto const equiv_expr_def = guard[or_expr[assign] >> -((implies_op > equiv_expr)[make_binary<LtlOp::Implies>] |
                                                       (equiv_op > equiv_expr)[make_binary<LtlOp::Equiv>])];

auto const or_expr_def = xor_expr[assign] >> *((or_op > xor_expr)[make_nary<LtlOp::Or>]);

auto const xor_expr_def = and_expr[assign] >> *((xor_op > and_expr)[make_binary<LtlOp::Xor>]);

auto const and_expr_def = until_expr[assign] >> *((and_op > until_expr)[make_nary<LtlOp::And>]);

auto const until_expr_def =
    guard[unary_expr[assign] >>
          -((keyword("U") > until_expr)[make_binary<LtlOp::U>] | (keyword("W") > until_expr)[make_binary<LtlOp::W>] |
            ((keyword("R") | keyword("V")) > until_expr)[make_binary<LtlOp::R>] |
            (keyword("M") > until_expr)[make_binary<LtlOp::M>])];

auto const unary_expr_def =
    guard[(f_token > unary_expr)[make_unary<LtlOp::F>] | (g_token > unary_expr)[make_unary<LtlOp::G>] |
          (not_token > unary_expr)[make_unary<LtlOp::Not>] | x3::raw[x_op][reject_next] | primary[assign]];

auto const quoted_def = x3::lexeme['"' >> *(x3::char_ - '"') > closing_quote];
auto const rparen_def = x3::lit(')');
auto const f_token_def = x3::raw[f_op];
auto const g_token_def = x3::raw[g_op];
auto const not_token_def = x3::raw[not_op];
auto const true_token_def = x3::raw[keyword("true") | x3::lexeme[x3::lit('1') >> !word_char]];
auto const false_token_def = x3::raw[keyword("false") | x3::lexeme[x3::lit('0') >> !word_char]];
auto const closing_quote_def = x3::lit('"');

auto const primary_def = true_token[make_constant<LtlOp::True>] | false_token[make_constant<LtlOp::False>] |
                         x3::raw[quoted][make_quoted_ap] | identifier[make_ap] |
                         (x3::lit('(') > formula > rparen)[assign];

BOOST_SPIRIT_DEFINE(formula, equiv_expr, or_expr, xor_expr, and_expr, until_expr, unary_expr, primary, quoted, rparen,
                    closing_quote, true_token, false_token, f_token, g_token, not_token);

}  // namespace ltl2cbf::grammar::ltl_x3
