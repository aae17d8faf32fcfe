#include "ltl2cbf/mission/expression.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace ltl2cbf::mission {

using Op = Expression::Op;

Expression Expression::constant(double v) {
  Expression e;
  e.op = Op::Constant;
  e.value = v;
  return e;
}

Expression Expression::variable_of(int index) {
  Expression e;
  e.op = Op::Variable;
  e.variable = index;
  return e;
}

Expression Expression::unary(Op op, Expression a) {
  if (a.is_constant()) {
    if (op == Op::Negate) return constant(-a.value);
    if (op == Op::Sqrt && a.value >= 0) return constant(std::sqrt(a.value));
  }
  if (op == Op::Negate && a.op == Op::Negate) return std::move(a.args[0]);
  Expression e;
  e.op = op;
  e.args.push_back(std::move(a));
  return e;
}

Expression Expression::binary(Op op, Expression a, Expression b) {
  const bool ca = a.is_constant(), cb = b.is_constant();
  if (ca && cb) {
    switch (op) {
      case Op::Add: return constant(a.value + b.value);
      case Op::Subtract: return constant(a.value - b.value);
      case Op::Multiply: return constant(a.value * b.value);
      case Op::Divide:
        if (b.value != 0) return constant(a.value / b.value);
        break;
      case Op::Power: return constant(std::pow(a.value, b.value));
      default: break;
    }
  }
  switch (op) {
    case Op::Add:
      if (ca && a.value == 0) return b;
      if (cb && b.value == 0) return a;
      break;
    case Op::Subtract:
      if (cb && b.value == 0) return a;
      if (ca && a.value == 0) return unary(Op::Negate, std::move(b));
      break;
    case Op::Multiply:
      if ((ca && a.value == 0) || (cb && b.value == 0)) return constant(0);
      if (ca && a.value == 1) return b;
      if (cb && b.value == 1) return a;
      break;
    case Op::Divide:
      if (cb && b.value == 1) return a;
      if (ca && a.value == 0) return constant(0);
      break;
    case Op::Power:
      if (cb && b.value == 1) return a;
      if (cb && b.value == 0) return constant(1);
      break;
    default: break;
  }
  Expression e;
  e.op = op;
  e.args.push_back(std::move(a));
  e.args.push_back(std::move(b));
  return e;
}

double Expression::evaluate(std::span<const double> x) const {
  switch (op) {
    case Op::Constant: return value;
    case Op::Variable: return x[static_cast<std::size_t>(variable)];
    case Op::Negate: return -args[0].evaluate(x);
    case Op::Add: return args[0].evaluate(x) + args[1].evaluate(x);
    case Op::Subtract: return args[0].evaluate(x) - args[1].evaluate(x);
    case Op::Multiply: return args[0].evaluate(x) * args[1].evaluate(x);
    case Op::Divide: return args[0].evaluate(x) / args[1].evaluate(x);
    case Op::Power: return std::pow(args[0].evaluate(x), args[1].evaluate(x));
    case Op::Sqrt: return std::sqrt(args[0].evaluate(x));
  }
  return 0;
}

bool Expression::depends_on(int v) const {
  if (op == Op::Variable) return variable == v;
  for (const Expression& a : args)
    if (a.depends_on(v)) return true;
  return false;
}

std::size_t Expression::size() const {
  std::size_t n = 1;
  for (const Expression& a : args) n += a.size();
  return n;
}

namespace {

/// Nodes that a differentiation may still create; nullptr: no limit.
struct NodeBudget {
  std::size_t left = 0;
  bool exceeded = false;
  bool spend(std::size_t n) {
    if (exceeded || n > left) return !(exceeded = true);
    left -= n;
    return true;
  }
};

// The derivative rules, charging every node they create (copies of operands
// included) to `budget`; once it is exceeded the result is meaningless and
// the recursion stops creating nodes.
Expression differentiate(const Expression& e, int v, NodeBudget* budget) {
  if (!e.depends_on(v)) return Expression::constant(0);
  auto afford = [&](std::size_t n) { return budget == nullptr || budget->spend(n); };
  auto d = [&](const Expression& a) { return differentiate(a, v, budget); };
  const auto& args = e.args;
  switch (e.op) {
    case Op::Constant: return Expression::constant(0);
    case Op::Variable: return Expression::constant(1);
    case Op::Negate:
      if (!afford(1)) return Expression::constant(0);
      return Expression::unary(Op::Negate, d(args[0]));
    case Op::Add:
    case Op::Subtract:
      if (!afford(1)) return Expression::constant(0);
      return Expression::binary(e.op, d(args[0]), d(args[1]));
    case Op::Multiply:  // (ab)' = a'b + ab'
      if (!afford(3 + args[0].size() + args[1].size())) return Expression::constant(0);
      return Expression::binary(Op::Add, Expression::binary(Op::Multiply, d(args[0]), args[1]),
                                Expression::binary(Op::Multiply, args[0], d(args[1])));
    case Op::Divide:  // (a/b)' = (a'b - ab') / b²
      if (!afford(5 + args[0].size() + 3 * args[1].size())) return Expression::constant(0);
      return Expression::binary(Op::Divide,
                                Expression::binary(Op::Subtract, Expression::binary(Op::Multiply, d(args[0]), args[1]),
                                                   Expression::binary(Op::Multiply, args[0], d(args[1]))),
                                Expression::binary(Op::Multiply, args[1], args[1]));
    case Op::Power: {  // (a^c)' = c·a^(c-1)·a'  (c constant)
      if (!afford(6 + args[0].size())) return Expression::constant(0);
      const double c = args[1].value;
      return Expression::binary(Op::Multiply,
                                Expression::binary(Op::Multiply, Expression::constant(c),
                                                   Expression::binary(Op::Power, args[0], Expression::constant(c - 1))),
                                d(args[0]));
    }
    case Op::Sqrt:  // (√a)' = a' / (2√a)
      if (!afford(3 + e.size())) return Expression::constant(0);
      return Expression::binary(Op::Divide, d(args[0]), Expression::binary(Op::Multiply, Expression::constant(2), e));
  }
  return Expression::constant(0);
}

/// The variables an expression mentions, in increasing order.
void collect_variables(const Expression& e, std::vector<int>& out) {
  if (e.op == Op::Variable) out.push_back(e.variable);
  for (const Expression& a : e.args) collect_variables(a, out);
}

}  // namespace

Expression Expression::derivative(int v) const { return differentiate(*this, v, nullptr); }

bool Expression::derivatives_within(std::size_t limit) const {
  std::vector<int> vars;
  collect_variables(*this, vars);
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  NodeBudget budget{limit};
  for (int v : vars) {
    const Expression first = differentiate(*this, v, &budget);
    for (int w : vars) {
      if (budget.exceeded) return false;
      differentiate(first, w, &budget);
    }
    if (budget.exceeded) return false;
  }
  return !budget.exceeded;
}

namespace {

int precedence(Op op) {
  switch (op) {
    case Op::Add:
    case Op::Subtract: return 1;
    case Op::Multiply:
    case Op::Divide: return 2;
    case Op::Negate: return 3;
    case Op::Power: return 4;
    default: return 5;
  }
}

std::string number_text(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A C++ double literal: shortest round-trip text, with a point or exponent.
std::string cpp_number(double v) {
  std::string s = number_text(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string Expression::to_string(std::span<const std::string> names) const {
  auto sub = [&](const Expression& e, int min_prec) {
    std::string s = e.to_string(names);
    return precedence(e.op) < min_prec ? "(" + s + ")" : s;
  };
  switch (op) {
    case Op::Constant: return value < 0 ? "(" + number_text(value) + ")" : number_text(value);
    case Op::Variable:
      return static_cast<std::size_t>(variable) < names.size() ? names[static_cast<std::size_t>(variable)]
                                                               : "x" + std::to_string(variable);
    case Op::Negate: return "-" + sub(args[0], 4);
    case Op::Add: return sub(args[0], 1) + " + " + sub(args[1], 2);
    case Op::Subtract: return sub(args[0], 1) + " - " + sub(args[1], 2);
    case Op::Multiply: return sub(args[0], 2) + " * " + sub(args[1], 3);
    case Op::Divide: return sub(args[0], 2) + " / " + sub(args[1], 3);
    case Op::Power: return sub(args[0], 5) + "^" + sub(args[1], 4);
    case Op::Sqrt: return "sqrt(" + args[0].to_string(names) + ")";
  }
  return "?";
}

std::string Expression::to_cpp() const {
  auto paren = [](const Expression& e) { return "(" + e.to_cpp() + ")"; };
  switch (op) {
    case Op::Constant: return "T(" + cpp_number(value) + ")";
    case Op::Variable: return "x[" + std::to_string(variable) + "]";
    case Op::Negate: return "-" + paren(args[0]);
    case Op::Add: return paren(args[0]) + " + " + paren(args[1]);
    case Op::Subtract: return paren(args[0]) + " - " + paren(args[1]);
    case Op::Multiply: return paren(args[0]) + " * " + paren(args[1]);
    case Op::Divide: return paren(args[0]) + " / " + paren(args[1]);
    case Op::Power:
      if (args[1].is_constant() && args[1].value == 2) return paren(args[0]) + " * " + paren(args[0]);
      return "std::pow(" + args[0].to_cpp() + ", " + args[1].to_cpp() + ")";
    case Op::Sqrt: return "std::sqrt(" + args[0].to_cpp() + ")";
  }
  return "0";
}

}  // namespace ltl2cbf::mission
