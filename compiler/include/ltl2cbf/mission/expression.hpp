// Smooth scalar expressions over the team's coordinates (global constraints),
// with exact symbolic derivatives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ltl2cbf::mission {

/// The most nodes an expression's first and second partial derivatives may
/// have together. The compiler bounds a constraint's curvature through its
/// Hessian, and symbolic derivatives of trees grow fast: a product of n
/// factors has second derivatives of the order of n³ nodes, a nest of n roots
/// or quotients too. Missions and plan files whose constraints need more are
/// refused (resolve/limits.hpp).
inline constexpr std::size_t kMaxDerivativeNodes = 200000;

/// An expression tree. Variables are numbered 2·agent + axis (axis 0 = x,
/// 1 = y), the layout of the team's stacked positions.
struct Expression {
  enum class Op : std::uint8_t { Constant, Variable, Negate, Add, Subtract, Multiply, Divide, Power, Sqrt };
  Op op = Op::Constant;
  double value = 0;  ///< Constant
  int variable = 0;  ///< Variable
  std::vector<Expression> args;

  static Expression constant(double v);
  static Expression variable_of(int index);
  static Expression unary(Op op, Expression a);
  static Expression binary(Op op, Expression a, Expression b);

  /// Value at `x` (x[2i], x[2i+1] = agent i's position). Precondition: every
  /// variable index is inside `x`.
  double evaluate(std::span<const double> x) const;
  /// ∂/∂x_variable, simplified (constants folded, 0 and 1 absorbed).
  /// Power needs a constant exponent (checked by the resolver).
  Expression derivative(int variable) const;
  /// Whether every first and second partial derivative, together, has at
  /// most `budget` nodes. Stops building them as soon as they exceed it, so
  /// its cost is bounded by the budget whatever the expression.
  bool derivatives_within(std::size_t budget) const;
  /// The number of nodes of the tree.
  std::size_t size() const;
  /// Whether the expression mentions the variable.
  bool depends_on(int variable) const;
  bool is_constant() const { return op == Op::Constant; }
  /// Infix text with `names[v]` for variable v ("r1.x").
  std::string to_string(std::span<const std::string> names) const;
  /// C++ expression text over `x[v]` of a scalar type named T (generated
  /// templates), each number a T(...) that round-trips exactly in double.
  std::string to_cpp() const;
};

}  // namespace ltl2cbf::mission
