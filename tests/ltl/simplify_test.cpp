#include "ltl2cbf/ltl/simplify.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"

namespace ltl2cbf::ltl {
namespace {

Formula parse(FormulaFactory& m, const std::string& text) {
  SourceBuffer src("t", text);
  Diagnostics d;
  return parse_formula(m, src, d).formula;
}

void expect_simplifies(const std::string& from, const std::string& to) {
  FormulaFactory m;
  EXPECT_EQ(to_string(simplify(m, parse(m, from))), to_string(parse(m, to))) << from;
}

bool is_nnf(Formula f) {
  switch (f->op()) {
    case Op::Not: return f->child(0)->op() == Op::Ap;
    case Op::Xor:
    case Op::Implies:
    case Op::Equiv: return false;
    default:
      for (Formula c : f->children())
        if (!is_nnf(c)) return false;
      return true;
  }
}

TEST(Nnf, PushesNegationsToPropositions) {
  FormulaFactory m;
  for (const char* text : {"!(a U b)", "!G(a -> F b)", "a <-> (b xor G c)", "!(a W b) | !(a M b)", "!!a"}) {
    Formula n = to_nnf(m, parse(m, text));
    EXPECT_TRUE(is_nnf(n)) << text << " -> " << to_string(n);
  }
  EXPECT_EQ(to_string(to_nnf(m, parse(m, "!(a U b)"))), "!a R !b");
  EXPECT_EQ(to_string(to_nnf(m, parse(m, "!(a W b)"))), "!a M !b");
  EXPECT_EQ(to_string(to_nnf(m, parse(m, "!F a"))), "G!a");
}

TEST(Simplify, TemporalIdentities) {
  expect_simplifies("F F a", "F a");
  expect_simplifies("G F G a", "F G a");
  expect_simplifies("F G F a", "G F a");
  expect_simplifies("a U F b", "F b");
  expect_simplifies("a R G b", "G b");
  expect_simplifies("F a | F b", "F(a | b)");
  expect_simplifies("G a & G b", "G(a & b)");
  expect_simplifies("F(a & G F b)", "F a & G F b");
  expect_simplifies("(a U c) & (b U c)", "(a & b) U c");
  expect_simplifies("(a U b) | (a U c)", "a U (b | c)");
  expect_simplifies("G F a | G F b", "G F(a | b)");
  expect_simplifies("F G a & F G b", "F G(a & b)");
  expect_simplifies("a & (a | b)", "a");
}

// Spot's rules for F over U, M and | and G over R, W and & (random500's
// rand-462, G F(G F a U b) <-> ..., needs the first and the fifth).
TEST(Simplify, EventuallyAndAlwaysOverTheirDuals) {
  expect_simplifies("F(a U b)", "F b");
  expect_simplifies("F(a M b)", "F(a & b)");
  expect_simplifies("G(a R b)", "G b");
  expect_simplifies("G(a W b)", "G(a | b)");
  expect_simplifies("F(a | G F b)", "F a | G F b");
  expect_simplifies("G(a & G F b)", "G(a & F b)");  // G a & G F b, merged again
  expect_simplifies("G F(G F a U b)", "G F b");
}

TEST(Simplify, ResultIsInNegationNormalForm) {
  FormulaFactory m;
  EXPECT_TRUE(is_nnf(simplify(m, parse(m, "!(G(a -> F b) <-> (c xor d))"))));
}

}  // namespace
}  // namespace ltl2cbf::ltl
