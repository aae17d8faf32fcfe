// Compiling a mission expression into the runtime's allocation-free postfix
// program (ltl2cbf_rt/expression_program.hpp).
#pragma once

#include "ltl2cbf/mission/expression.hpp"
#include "ltl2cbf_rt/expression_program.hpp"

namespace ltl2cbf::sim {

/// Appends `e` in postfix form; false when the program's capacity is exceeded.
template <class Program>
bool compile_expression(const mission::Expression& e, Program& program) {
  using Op = mission::Expression::Op;
  using rt::OpCode;
  for (const mission::Expression& a : e.args)
    if (!compile_expression(a, program)) return false;
  switch (e.op) {
    case Op::Constant: return program.push(OpCode::kConstant, e.value);
    case Op::Variable: return program.push(OpCode::kVariable, 0, e.variable);
    case Op::Negate: return program.push(OpCode::kNegate);
    case Op::Add: return program.push(OpCode::kAdd);
    case Op::Subtract: return program.push(OpCode::kSubtract);
    case Op::Multiply: return program.push(OpCode::kMultiply);
    case Op::Divide: return program.push(OpCode::kDivide);
    case Op::Power: return program.push(OpCode::kPower);
    case Op::Sqrt: return program.push(OpCode::kSqrt);
  }
  return false;
}

}  // namespace ltl2cbf::sim
