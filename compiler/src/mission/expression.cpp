#include "ltl2cbf/mission/expression.hpp"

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
      case Op::Divide: if (b.value != 0) return constant(a.value / b.value); break;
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

Expression Expression::derivative(int v) const {
  if (!depends_on(v)) return constant(0);
  switch (op) {
    case Op::Constant: return constant(0);
    case Op::Variable: return constant(1);
    case Op::Negate: return unary(Op::Negate, args[0].derivative(v));
    case Op::Add:
    case Op::Subtract: return binary(op, args[0].derivative(v), args[1].derivative(v));
    case Op::Multiply:  // (ab)' = a'b + ab'
      return binary(Op::Add, binary(Op::Multiply, args[0].derivative(v), args[1]),
                    binary(Op::Multiply, args[0], args[1].derivative(v)));
    case Op::Divide:  // (a/b)' = (a'b - ab') / b²
      return binary(Op::Divide,
                    binary(Op::Subtract, binary(Op::Multiply, args[0].derivative(v), args[1]),
                           binary(Op::Multiply, args[0], args[1].derivative(v))),
                    binary(Op::Multiply, args[1], args[1]));
    case Op::Power: {  // (a^c)' = c·a^(c-1)·a'  (c constant)
      const double c = args[1].value;
      return binary(Op::Multiply, binary(Op::Multiply, constant(c), binary(Op::Power, args[0], constant(c - 1))),
                    args[0].derivative(v));
    }
    case Op::Sqrt:  // (√a)' = a' / (2√a)
      return binary(Op::Divide, args[0].derivative(v), binary(Op::Multiply, constant(2), *this));
  }
  return constant(0);
}

namespace {

int precedence(Op op) {
  switch (op) {
    case Op::Add: case Op::Subtract: return 1;
    case Op::Multiply: case Op::Divide: return 2;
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
    case Op::Variable: return static_cast<std::size_t>(variable) < names.size() ? names[static_cast<std::size_t>(variable)] : "x" + std::to_string(variable);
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
