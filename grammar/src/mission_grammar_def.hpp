// Spirit X3 grammar of mission files. Include only from src/mission_grammar.cpp.
// Layout as ltl_grammar_def.hpp: helpers, semantic actions, rule IDs, rules,
// grammar. Comments run from '#' to the end of the line.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <cstdlib>
#include <string>

#include "ltl2cbf/grammar/mission_ast.hpp"
#include "ltl_grammar_def.hpp"

namespace ltl2cbf::grammar::mission_x3 {

namespace x3 = boost::spirit::x3;
namespace ascii = boost::spirit::x3::ascii;
using ltl_x3::guard;
using ltl_x3::Iterator;
using ltl_x3::ParseState;
using ltl_x3::SemanticError;
using ltl_x3::state;
using Range = boost::iterator_range<Iterator>;

template <class Ctx>
Span span_of(Ctx const& ctx, Range const& r) {
  const Iterator base = state(ctx).base;
  return Span{static_cast<std::size_t>(r.begin() - base), static_cast<std::size_t>(r.end() - base)};
}

inline void check_depth(const Expr& e, Iterator base) {
  if (e.depth > kMaxLtlDepth)
    throw SemanticError{base + e.span.begin, base + e.span.end,
                        "expression is nested too deeply (the limit is " + std::to_string(kMaxLtlDepth) + " levels)"};
}

// --- Semantic actions --------------------------------------------------------
inline auto const assign = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };

template <Expr::Kind kind>
inline auto const make_binary = [](auto& ctx) {
  Expr& left = x3::_val(ctx);
  Expr& right = x3::_attr(ctx);
  Expr e;
  e.kind = kind;
  e.span = {left.span.begin, right.span.end};
  e.depth = std::max(left.depth, right.depth) + 1;
  check_depth(e, state(ctx).base);
  e.children.push_back(std::move(left));
  e.children.push_back(std::move(right));
  x3::_val(ctx) = std::move(e);
};

// Unary: the attribute is (operator range, operand).
template <Expr::Kind kind>
inline auto const make_unary = [](auto& ctx) {
  auto& attr = x3::_attr(ctx);
  Expr& operand = boost::fusion::at_c<1>(attr);
  Expr e;
  e.kind = kind;
  e.span = {span_of(ctx, boost::fusion::at_c<0>(attr)).begin, operand.span.end};
  if (kind == Expr::Kind::Sqrt) e.span.end += 1;  // the closing parenthesis
  e.depth = operand.depth + 1;
  check_depth(e, state(ctx).base);
  e.children.push_back(std::move(operand));
  x3::_val(ctx) = std::move(e);
};

// The syntax of a number, whatever its magnitude: x3::double_ refuses
// literals that overflow (1e999), which would be reported as a syntax error
// far from the cause; read with strtod, they become ±inf and the resolver
// says "expected a finite number". inf and nan are read too, to be refused there.
inline auto const real_sign = -(x3::lit('+') | x3::lit('-'));
inline auto const real_syntax =
    x3::lexeme[real_sign >> ((+ascii::digit >> -('.' >> *ascii::digit) | '.' >> +ascii::digit) >>
                                 -((x3::lit('e') | x3::lit('E')) >> real_sign >> +ascii::digit) |
                             x3::no_case[x3::lit("infinity") | x3::lit("inf") | x3::lit("nan")])];

inline double read_real(Iterator first, Iterator last) {
  const std::string text(first, last);
  return std::strtod(text.c_str(), nullptr);
}

inline auto const make_number = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  Expr e;
  e.kind = Expr::Kind::Number;
  e.value = read_real(r.begin(), r.end());
  e.span = span_of(ctx, r);
  x3::_val(ctx) = std::move(e);
};

inline auto const make_name = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  Expr e;
  e.kind = Expr::Kind::Name;
  e.name.assign(r.begin(), r.end());
  e.span = span_of(ctx, r);
  x3::_val(ctx) = std::move(e);
};

inline auto const make_coordinate = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  Expr e;
  e.kind = Expr::Kind::Coordinate;
  e.name.assign(r.begin(), r.end() - 2);
  e.coordinate = *(r.end() - 1);
  e.span = span_of(ctx, r);
  x3::_val(ctx) = std::move(e);
};

// Values: the numbers are read back from the matched text (the grammar has
// already checked its shape), so one action serves every kind.
template <Value::Kind kind>
inline auto const make_value = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  Value v;
  v.kind = kind;
  v.span = span_of(ctx, r);
  Iterator p = r.begin();
  while (p != r.end()) {
    Iterator q = p;
    if (x3::parse(q, r.end(), real_syntax) && q != p) {
      v.numbers.push_back(read_real(p, q));
      p = q;
    } else {
      ++p;
    }
  }
  x3::_val(ctx) = std::move(v);
};

inline auto const set_clause_key = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  x3::_val(ctx).key.assign(r.begin(), r.end());
  x3::_val(ctx).key_span = span_of(ctx, r);
  x3::_val(ctx).span = x3::_val(ctx).key_span;
};
inline auto const add_clause_value = [](auto& ctx) {
  x3::_val(ctx).span.end = x3::_attr(ctx).span.end;
  x3::_val(ctx).values.push_back(std::move(x3::_attr(ctx)));
};

template <Statement::Kind kind>
inline auto const begin_statement = [](auto& ctx) {
  x3::_val(ctx).kind = kind;
  x3::_val(ctx).keyword_span = span_of(ctx, x3::_attr(ctx));
  x3::_val(ctx).span = x3::_val(ctx).keyword_span;
};
inline auto const set_name = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  x3::_val(ctx).name.assign(r.begin(), r.end());
  x3::_val(ctx).name_span = span_of(ctx, r);
  x3::_val(ctx).span.end = x3::_val(ctx).name_span.end;
};
inline auto const set_type = [](auto& ctx) {
  const Range& r = x3::_attr(ctx);
  x3::_val(ctx).type.assign(r.begin(), r.end());
  x3::_val(ctx).type_span = span_of(ctx, r);
  x3::_val(ctx).span.end = x3::_val(ctx).type_span.end;
};
inline auto const add_clause = [](auto& ctx) {
  x3::_val(ctx).span.end = x3::_attr(ctx).span.end;
  x3::_val(ctx).clauses.push_back(std::move(x3::_attr(ctx)));
};
inline auto const set_expression = [](auto& ctx) {
  x3::_val(ctx).span.end = x3::_attr(ctx).span.end;
  x3::_val(ctx).expression = std::move(x3::_attr(ctx));
};
// `lhs >= rhs` is kept as lhs - rhs.
inline auto const subtract_rhs = [](auto& ctx) {
  Statement& st = x3::_val(ctx);
  Expr rhs = std::move(x3::_attr(ctx));
  Expr e;
  e.kind = Expr::Kind::Subtract;
  e.span = {st.expression.span.begin, rhs.span.end};
  e.depth = std::max(st.expression.depth, rhs.depth) + 1;
  e.children.push_back(std::move(st.expression));
  e.children.push_back(std::move(rhs));
  st.expression = std::move(e);
  st.span.end = st.expression.span.end;
};
inline auto const set_formula = [](auto& ctx) {
  x3::_val(ctx).formula = span_of(ctx, x3::_attr(ctx));
  x3::_val(ctx).span.end = x3::_val(ctx).formula.end;
};
inline auto const add_statement = [](auto& ctx) { x3::_val(ctx).statements.push_back(std::move(x3::_attr(ctx))); };

// --- Rule IDs and rules ------------------------------------------------------
struct mission_class;
struct statement_class;
struct expr_class;
struct term_class;
struct factor_class;
struct power_class;
struct primary_class;
struct number_class;
struct value_class;
struct clause_class;
struct ident_class;
struct key_class;
struct coord_class;
struct spec_text_class;
struct op_class;
struct numbers_class;
struct ws_class;
struct param_class;
struct agent_class;
struct region_class;
struct constraint_class;
struct spec_class;
struct minus_class;
struct interval_value_class;

x3::rule<mission_class, MissionAst> const mission = "mission";
x3::rule<statement_class, Statement> const statement =
    "statement (workspace, param, agent, region, constraint or spec)";
x3::rule<expr_class, Expr> const expr = "expression";
x3::rule<term_class, Expr> const term = "expression";
x3::rule<factor_class, Expr> const factor = "expression";
x3::rule<power_class, Expr> const power = "expression";
x3::rule<primary_class, Expr> const primary = "expression";
x3::rule<value_class, Value> const value = "value";
x3::rule<clause_class, Clause> const clause = "clause";
x3::rule<ident_class, Range> const ident = "name";
x3::rule<key_class, Range> const key = "clause name";
x3::rule<coord_class, Range> const coordinate = "coordinate";
x3::rule<spec_text_class, Range> const spec_text = "formula";
x3::rule<op_class, Range> const sqrt_kw = "sqrt";
x3::rule<numbers_class, Range> const number_text = "number";
x3::rule<ws_class, Statement> const workspace_stmt = "workspace";
x3::rule<param_class, Statement> const param_stmt = "param";
x3::rule<agent_class, Statement> const agent_stmt = "agent";
x3::rule<region_class, Statement> const region_stmt = "region";
x3::rule<constraint_class, Statement> const constraint_stmt = "constraint";
x3::rule<spec_class, Statement> const spec_stmt = "spec";
x3::rule<minus_class, Range> const minus_tok = "'-'";
x3::rule<interval_value_class, Value> const interval_value = "interval '[min, max]'";

// --- Grammar -----------------------------------------------------------------
auto const word_char = ascii::alnum | x3::lit('_');
auto const keyword = [](const char* w) { return x3::lexeme[x3::lit(w) >> !word_char]; };
auto const reserved = keyword("workspace") | keyword("param") | keyword("agent") | keyword("region") |
                      keyword("constraint") | keyword("spec");
auto const identifier = x3::lexeme[(ascii::alpha | x3::lit('_')) >> *word_char];

auto const ident_def = x3::raw[identifier];
auto const key_def = x3::raw[!reserved >> identifier];
auto const coordinate_def = x3::raw[x3::lexeme[identifier >> '.' >> (x3::lit('x') | x3::lit('y')) >> !word_char]];
auto const sqrt_kw_def = x3::raw[keyword("sqrt")];
auto const minus_tok_def = x3::raw[x3::lit('-')];
// Whitespace and comments (from '#' to the end of the line).
auto const skipper = ascii::space | x3::lexeme['#' >> *(x3::char_ - x3::eol) >> (x3::eol | x3::eoi)];

// Expressions: + - (left), * / (left), unary minus, ^ (right), primary.
auto const expr_def = guard[term[assign] >> *(('+' > term)[make_binary<Expr::Kind::Add>] |
                                              ('-' > term)[make_binary<Expr::Kind::Subtract>])];
auto const term_def = factor[assign] >> *(('*' > factor)[make_binary<Expr::Kind::Multiply>] |
                                          ('/' > factor)[make_binary<Expr::Kind::Divide>]);
auto const factor_def = guard[(minus_tok > factor)[make_unary<Expr::Kind::Negate>] | power[assign]];
auto const power_def = primary[assign] >> -(('^' > factor)[make_binary<Expr::Kind::Power>]);
auto const primary_def = number_text[make_number] | (sqrt_kw >> ('(' > expr > ')'))[make_unary<Expr::Kind::Sqrt>] |
                         coordinate[make_coordinate] | ident[make_name] | ('(' > expr > ')')[assign];

auto const real = x3::rule<struct real_class>{"number"} = x3::lexeme[real_syntax >> !word_char];
auto const point = '(' > real > ',' > real > ')';
auto const interval = '[' > real > ',' > real > ']';
auto const matrix = x3::lit('[') >> '[' > real > ',' > real > ']' > ',' > '[' > real > ',' > real > ']' > ']';
auto const number_text_def = x3::raw[real];
auto const value_def = x3::raw[matrix][make_value<Value::Kind::Matrix>] |
                       x3::raw[interval][make_value<Value::Kind::Interval>] |
                       x3::raw[point][make_value<Value::Kind::Point>] | number_text[make_value<Value::Kind::Number>];
auto const interval_value_def = x3::raw[interval][make_value<Value::Kind::Interval>];
auto const clause_def = key[set_clause_key] >> *(value[add_clause_value]);

auto const spec_text_def = x3::raw[x3::lexeme[+(~x3::char_("\r\n#")) % (x3::eol >> +x3::blank >> !x3::lit('#'))]];

inline auto const add_box_value = [](auto& ctx) {
  Statement& st = x3::_val(ctx);
  if (st.clauses.empty()) {
    st.clauses.emplace_back();
    st.clauses[0].key = "box";
    st.clauses[0].key_span = x3::_attr(ctx).span;
    st.clauses[0].span = x3::_attr(ctx).span;
  }
  st.clauses[0].span.end = x3::_attr(ctx).span.end;
  st.span.end = x3::_attr(ctx).span.end;
  st.clauses[0].values.push_back(std::move(x3::_attr(ctx)));
};
auto const workspace_stmt_def = x3::raw[keyword("workspace")][begin_statement<Statement::Kind::Workspace>] >
                                interval_value[add_box_value] > 'x' > interval_value[add_box_value];
auto const param_stmt_def =
    x3::raw[keyword("param")][begin_statement<Statement::Kind::Param>] > ident[set_name] > '=' > expr[set_expression];
auto const agent_stmt_def = x3::raw[keyword("agent")][begin_statement<Statement::Kind::Agent>] > ident[set_name] >
                            ident[set_type] > *(clause[add_clause]);
auto const region_stmt_def = x3::raw[keyword("region")][begin_statement<Statement::Kind::Region>] > ident[set_name] >
                             ident[set_type] > *(clause[add_clause]);
auto const constraint_stmt_def = x3::raw[keyword("constraint")][begin_statement<Statement::Kind::Constraint>] >
                                 ident[set_name] > ':' > expr[set_expression] > ">=" > expr[subtract_rhs];
auto const spec_stmt_def =
    x3::raw[keyword("spec")][begin_statement<Statement::Kind::Spec>] > ':' > spec_text[set_formula];
auto const statement_def = workspace_stmt[assign] | param_stmt[assign] | agent_stmt[assign] | region_stmt[assign] |
                           constraint_stmt[assign] | spec_stmt[assign];
auto const mission_def = *(statement[add_statement]);

BOOST_SPIRIT_DEFINE(mission, statement, expr, term, factor, power, primary, value, clause, ident, key, coordinate,
                    spec_text, sqrt_kw, number_text, workspace_stmt, param_stmt, agent_stmt, region_stmt,
                    constraint_stmt, spec_stmt, minus_tok, interval_value);

}  // namespace ltl2cbf::grammar::mission_x3
