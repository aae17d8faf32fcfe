#include "ltl2cbf_rt/expression_program.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ltl2cbf::rt {
namespace {

TEST(ExpressionProgram, EvaluatesPostfix) {
  // (x1 + 0.8)^2 + 0.2 - (x1 - x0)^2, the paper's link with one coordinate.
  ExpressionProgram<16, 8> p;
  EXPECT_TRUE(p.push(OpCode::kVariable, 0, 1));
  EXPECT_TRUE(p.push(OpCode::kConstant, 0.8));
  EXPECT_TRUE(p.push(OpCode::kAdd));
  EXPECT_TRUE(p.push(OpCode::kConstant, 2));
  EXPECT_TRUE(p.push(OpCode::kPower));
  EXPECT_TRUE(p.push(OpCode::kConstant, 0.2));
  EXPECT_TRUE(p.push(OpCode::kAdd));
  EXPECT_TRUE(p.push(OpCode::kVariable, 0, 1));
  EXPECT_TRUE(p.push(OpCode::kVariable, 0, 0));
  EXPECT_TRUE(p.push(OpCode::kSubtract));
  EXPECT_TRUE(p.push(OpCode::kConstant, 2));
  EXPECT_TRUE(p.push(OpCode::kPower));
  EXPECT_TRUE(p.push(OpCode::kSubtract));
  ASSERT_TRUE(p.valid());
  const double x[2] = {-1.3, -1.0};
  EXPECT_DOUBLE_EQ(p.evaluate(x), std::pow(-1.0 + 0.8, 2) + 0.2 - std::pow(-1.0 + 1.3, 2));
  ExpressionProgram<4, 4> q;
  q.push(OpCode::kConstant, 4);
  q.push(OpCode::kSqrt);
  q.push(OpCode::kNegate);
  ASSERT_TRUE(q.valid());
  EXPECT_DOUBLE_EQ(q.evaluate(x), -2);
}

TEST(ExpressionProgram, RejectsMalformedOrOversizedPrograms) {
  ExpressionProgram<4, 2> p;
  EXPECT_FALSE(p.push(OpCode::kAdd));  // no operands
  EXPECT_FALSE(p.valid());
  ExpressionProgram<2, 2> q;
  q.push(OpCode::kConstant, 1);
  q.push(OpCode::kConstant, 2);
  EXPECT_FALSE(q.valid());             // two values left
  EXPECT_FALSE(q.push(OpCode::kAdd));  // no room for a third instruction
  ExpressionProgram<8, 2> r;
  r.push(OpCode::kConstant, 1);
  r.push(OpCode::kConstant, 2);
  EXPECT_FALSE(r.push(OpCode::kConstant, 3));  // stack of 2 exceeded
}

}  // namespace
}  // namespace ltl2cbf::rt
