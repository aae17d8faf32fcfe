// Syntax tree of a mission file (.ltl) as written, with source positions.
// The grammar is generic on purpose: a statement is a keyword, a name, a kind
// and clauses (`center (0.9, 0.7)`), so that the resolver (compiler/mission)
// can say precisely which clause is unknown, missing or repeated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ltl2cbf::grammar {

struct Span {
  std::size_t begin = 0;  ///< byte offsets in the parsed text
  std::size_t end = 0;
};

/// A smooth scalar expression over parameters and agent coordinates.
struct Expr {
  enum class Kind : std::uint8_t { Number, Name, Coordinate, Negate, Add, Subtract, Multiply, Divide, Power, Sqrt };
  Kind kind = Kind::Number;
  double value = 0;       ///< Number
  std::string name;       ///< Name: a parameter; Coordinate: the agent
  char coordinate = 'x';  ///< Coordinate: 'x' or 'y'
  std::vector<Expr> children;
  Span span;
  std::size_t depth = 1;
};

/// A clause value: a number, a point `(x, y)`, an interval `[a, b]`, a 2×2
/// matrix `[[a, b], [c, d]]` or a name.
struct Value {
  enum class Kind : std::uint8_t { Number, Point, Interval, Matrix, Name };
  Kind kind = Kind::Number;
  std::vector<double> numbers;  ///< 1, 2, 2 or 4 entries (row-major)
  std::string name;
  Span span;
};

struct Clause {
  std::string key;
  Span key_span;
  std::vector<Value> values;
  Span span;
};

struct Statement {
  enum class Kind : std::uint8_t { Workspace, Param, Agent, Region, Constraint, Spec };
  Kind kind = Kind::Workspace;
  Span keyword_span;
  std::string name;  ///< param, agent, region, constraint
  Span name_span;
  std::string type;  ///< agent dynamics or region shape
  Span type_span;
  std::vector<Clause> clauses;  ///< agent, region; workspace has one unnamed clause
  Expr expression;              ///< constraint (the left side of `>= 0`), param value
  Span formula;                 ///< spec: the formula's text
  Span span;
};

struct MissionAst {
  std::vector<Statement> statements;
};

}  // namespace ltl2cbf::grammar
