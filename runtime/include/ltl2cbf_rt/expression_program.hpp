// An allocation-free evaluator for the smooth expressions of global
// constraints (h and its gradient), for plans loaded at run time rather than
// generated as code: a postfix program over a fixed-size stack.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace ltl2cbf::rt {

enum class OpCode : std::uint8_t { kConstant, kVariable, kNegate, kAdd, kSubtract, kMultiply, kDivide, kPower, kSqrt };

/// Up to MaxOps instructions; evaluation needs at most MaxStack values.
template <int MaxOps = 128, int MaxStack = 32>
class ExpressionProgram {
 public:
  struct Instruction {
    OpCode op;
    int variable;
    double value;
  };

  void clear() {
    size_ = 0;
    depth_ = max_depth_ = 0;
  }
  /// Appends an instruction; false (and the program unusable) when a
  /// capacity would be exceeded or an operator lacks operands.
  bool push(OpCode op, double value = 0, int variable = 0) {
    if (size_ >= MaxOps) return ok_ = false;
    const int pops = op == OpCode::kConstant || op == OpCode::kVariable ? 0
                     : op == OpCode::kNegate || op == OpCode::kSqrt     ? 1
                                                                        : 2;
    if (depth_ < pops) return ok_ = false;
    depth_ += 1 - pops;
    if (depth_ > max_depth_) max_depth_ = depth_;
    if (max_depth_ > MaxStack) return ok_ = false;
    code_[size_++] = Instruction{op, variable, value};
    return ok_;
  }
  /// A complete program leaves exactly one value.
  bool valid() const { return ok_ && size_ > 0 && depth_ == 1; }

  /// Value at x (x[v] is variable v). Precondition: valid().
  double evaluate(const double* x) const {
    double stack[MaxStack];
    int top = 0;
    for (int i = 0; i < size_; ++i) {
      const Instruction& in = code_[i];
      switch (in.op) {
        case OpCode::kConstant: stack[top++] = in.value; break;
        case OpCode::kVariable: stack[top++] = x[in.variable]; break;
        case OpCode::kNegate: stack[top - 1] = -stack[top - 1]; break;
        case OpCode::kSqrt: stack[top - 1] = std::sqrt(stack[top - 1]); break;
        default: {
          const double b = stack[--top], a = stack[top - 1];
          double r = 0;
          switch (in.op) {
            case OpCode::kAdd: r = a + b; break;
            case OpCode::kSubtract: r = a - b; break;
            case OpCode::kMultiply: r = a * b; break;
            case OpCode::kDivide: r = a / b; break;
            case OpCode::kPower: r = b == 2 ? a * a : std::pow(a, b); break;
            default: break;
          }
          stack[top - 1] = r;
        }
      }
    }
    return stack[0];
  }
  int size() const { return size_; }

 private:
  Instruction code_[MaxOps]{};
  int size_ = 0;
  int depth_ = 0;
  int max_depth_ = 0;
  bool ok_ = true;
};

}  // namespace ltl2cbf::rt
