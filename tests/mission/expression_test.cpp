#include "ltl2cbf/mission/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ltl2cbf::mission {
namespace {

using Op = Expression::Op;

Expression v(int i) { return Expression::variable_of(i); }
Expression c(double x) { return Expression::constant(x); }
Expression bin(Op op, Expression a, Expression b) { return Expression::binary(op, std::move(a), std::move(b)); }

TEST(Expression, DerivativesMatchFiniteDifferences) {
  // The paper's connectivity constraint plus a sqrt and a quotient.
  const Expression link = bin(Op::Subtract, bin(Op::Add, bin(Op::Power, bin(Op::Add, v(2), c(0.8)), c(2)), c(0.2)),
                              bin(Op::Add, bin(Op::Power, bin(Op::Subtract, v(2), v(0)), c(2)),
                                  bin(Op::Power, bin(Op::Subtract, v(3), v(1)), c(2))));
  const Expression odd = bin(Op::Divide, Expression::unary(Op::Sqrt, bin(Op::Add, bin(Op::Multiply, v(0), v(0)), c(1))),
                             bin(Op::Add, v(1), c(3)));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const Expression* e : {&link, &odd}) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> x{u(rng), u(rng), u(rng), u(rng)};
      for (int k = 0; k < 4; ++k) {
        const double h = 1e-6;
        std::vector<double> xp = x, xm = x;
        xp[static_cast<std::size_t>(k)] += h;
        xm[static_cast<std::size_t>(k)] -= h;
        const double fd = (e->evaluate(xp) - e->evaluate(xm)) / (2 * h);
        EXPECT_NEAR(e->derivative(k).evaluate(x), fd, 1e-6);
      }
    }
  }
}

TEST(Expression, ConstantsFoldAndPrint) {
  EXPECT_TRUE(bin(Op::Multiply, c(2), c(3)).is_constant());
  EXPECT_EQ(bin(Op::Multiply, c(0), v(1)).value, 0);
  const std::vector<std::string> names{"r1.x", "r1.y"};
  EXPECT_EQ(bin(Op::Subtract, v(0), bin(Op::Add, v(1), c(2))).to_string(names), "r1.x - (r1.y + 2)");
  EXPECT_EQ(bin(Op::Power, bin(Op::Add, v(0), c(1)), c(2)).to_string(names), "(r1.x + 1)^2");
  EXPECT_FALSE(v(0).depends_on(1));
}

}  // namespace
}  // namespace ltl2cbf::mission
