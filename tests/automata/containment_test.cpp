#include "ltl2cbf/automata/containment.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "ltl2cbf/ltl/simplify.hpp"
#include "random_formula.hpp"

namespace ltl2cbf {
namespace {

ltl::Formula parse(ltl::FormulaFactory& m, const std::string& text) {
  SourceBuffer src("t", text);
  Diagnostics d;
  auto parsed = ltl::parse_formula(m, src, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  return ltl::to_nnf(m, parsed.formula);
}

TEST(Containment, EachRewriteWhereItsImplicationHolds) {
  struct Case {
    const char* formula;
    const char* expected;
  };
  const Case cases[] = {
      {"F a | G F a", "F a"},                      // G F a ⇒ F a
      {"G a & F a", "G a"},                        // G a ⇒ F a
      {"(G a) U (F a)", "F a"},                    // a U b = b when a ⇒ b
      {"(F a) W (G !a)", "1"},                     // ¬b ⇒ a
      {"(F b) U (G !a | F a)", "G !a | F a"},      // ¬b is unsatisfiable: it implies a ⇒ b too
      {"(a & G b) U (G a)", "(a & G b) U (G a)"},  // neither a ⇒ b nor ¬b ⇒ a

      {"(F a) R (G a)", "G a"},    // b ⇒ a
      {"(G !a) M (G a)", "0"},     // b ⇒ ¬a
      {"(F !a) R (G a)", "G a"},   // b ⇒ ¬a: G b
      {"F a | G b", "F a | G b"},  // nothing implied
  };
  for (const Case& c : cases) {
    ltl::FormulaFactory m;
    const ltl::Formula f = parse(m, c.formula);
    const ltl::Formula expected = ltl::simplify(m, parse(m, c.expected));
    const ltl::Formula got = automata::simplify_by_containment(m, f, {"a", "b"});
    EXPECT_EQ(got, expected) << c.formula << " gave " << ltl::to_string(got);
  }
}

TEST(Containment, NoChecksLeftNoRewrite) {
  ltl::FormulaFactory m;
  // F a & G((a -> F b) & !b) is unsatisfiable, which only the automaton
  // check shows.
  const ltl::Formula f = parse(m, "(F a & G((a -> F b) & !b)) U (G c)");
  EXPECT_EQ(automata::simplify_by_containment(m, f, {"a", "b", "c"}), parse(m, "G c"));
  automata::ContainmentOptions none;
  none.max_checks = 0;
  EXPECT_EQ(automata::simplify_by_containment(m, f, {"a", "b", "c"}, none), ltl::simplify(m, f));
  EXPECT_NE(ltl::simplify(m, f), parse(m, "G c"));
}

// Every rewrite is an equivalence: the result agrees with the formula on
// random ultimately periodic words.
TEST(Containment, RandomFormulasKeepTheirMeaning) {
  std::mt19937_64 rng(2000);
  const auto props = testing::prop_names(3);
  int changed = 0;
  for (int i = 0; i < 1500; ++i) {
    ltl::FormulaFactory m;
    // Unsimplified, so that the rewriting meets the redundancies the
    // syntactic simplifier would otherwise remove first.
    const ltl::Formula f = ltl::to_nnf(m, testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 20), 3));
    const ltl::Formula g = automata::simplify_by_containment(m, f, props);
    if (g == f) continue;
    ++changed;
    for (int k = 0; k < 40; ++k) {
      const auto w = testing::random_word(rng, 3);
      ASSERT_EQ(ltl::evaluate(f, w, props), ltl::evaluate(g, w, props))
          << ltl::to_string(f) << "  rewritten to  " << ltl::to_string(g);
    }
  }
  EXPECT_GT(changed, 50);
}

}  // namespace
}  // namespace ltl2cbf
