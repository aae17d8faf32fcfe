#include "ltl2cbf/ltl/evaluate.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::ltl {
namespace {

TEST(Evaluate, HandComputedWords) {
  FormulaFactory m;
  Formula a = m.ap("a"), b = m.ap("b");
  const std::vector<std::string> props{"a", "b"};
  // a a (b)^ω
  const LassoWord w{{1, 1}, {2}};
  EXPECT_TRUE(evaluate(m.U(a, b), w, props));
  EXPECT_TRUE(evaluate(m.F(m.G(b)), w, props));
  EXPECT_FALSE(evaluate(m.G(m.F(a)), w, props));
  EXPECT_TRUE(evaluate(a, w, props));
  EXPECT_FALSE(evaluate(b, w, props));
  // (a)(b) repeated: GFa & GFb, but not FGa.
  const LassoWord v{{}, {1, 2}};
  EXPECT_TRUE(evaluate(m.and_(m.G(m.F(a)), m.G(m.F(b))), v, props));
  EXPECT_FALSE(evaluate(m.F(m.G(a)), v, props));
  // a forever: a W b holds, a U b does not; b R a holds, b M a does not.
  const LassoWord u{{}, {1}};
  EXPECT_TRUE(evaluate(m.W(a, b), u, props));
  EXPECT_FALSE(evaluate(m.U(a, b), u, props));
  EXPECT_TRUE(evaluate(m.R(b, a), u, props));
  EXPECT_FALSE(evaluate(m.M(b, a), u, props));
  // An unlisted proposition is false.
  EXPECT_FALSE(evaluate(m.ap("c"), u, props));
}

}  // namespace
}  // namespace ltl2cbf::ltl
