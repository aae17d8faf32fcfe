// The translation cache: formulas of one shape over different propositions
// are translated once and relabelled, ¬φ reuses φ's unreduced construction,
// and every automaton it gives accepts exactly the formula's words.
#include "ltl2cbf/automata/translation_cache.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "random_formula.hpp"

namespace ltl2cbf {
namespace {

ltl::Formula parse(ltl::FormulaFactory& m, const std::string& text) {
  SourceBuffer source("<test>", text);
  Diagnostics d;
  const auto parsed = ltl::parse_formula(m, source, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  return parsed.formula;
}

// The automaton agrees with the formula on random words over `props`.
void expect_exact(const automata::BuchiAutomaton& a, ltl::Formula f, const std::vector<std::string>& props,
                  std::mt19937_64& rng) {
  ASSERT_EQ(a.propositions, props);
  for (int k = 0; k < 300; ++k) {
    const ltl::LassoWord w = testing::random_word(rng, static_cast<int>(props.size()));
    ASSERT_EQ(automata::accepts(a, w), ltl::evaluate(f, w, props)) << "word " << k;
  }
}

TEST(TranslationCache, OneShapeTranslatedOnceAndRelabelled) {
  ltl::FormulaFactory m;
  const std::vector<std::string> props{"r1.A", "r2.A", "r1.B", "r2.B", "o"};
  automata::TranslationCache cache(m);
  std::mt19937_64 rng(7);
  Diagnostics d;
  const ltl::Formula first = parse(m, "G F r1.A & (!r1.B U r1.A) & G !o");
  const ltl::Formula second = parse(m, "G F r2.A & (!r2.B U r2.A) & G !o");
  const auto a = cache.translate(first, props, d);
  const auto b = cache.translate(second, props, d);
  ASSERT_TRUE(a && b) << format_diagnostics(d);
  EXPECT_EQ(cache.misses(), 1u);
  EXPECT_EQ(cache.hits(), 1u);
  expect_exact(*a, first, props, rng);
  expect_exact(*b, second, props, rng);
  const auto direct = automata::translate(m, second, props, d);
  ASSERT_TRUE(direct);
  EXPECT_EQ(b->num_states(), direct->num_states());
  EXPECT_EQ(b->num_edges(), direct->num_edges());
}

TEST(TranslationCache, NegationReusesTheUnreducedConstruction) {
  ltl::FormulaFactory m;
  const std::vector<std::string> props{"a", "b", "c"};
  automata::TranslationCache cache(m);
  std::mt19937_64 rng(11);
  Diagnostics d;
  const ltl::Formula f = parse(m, "G(a -> F b) & F c");
  ASSERT_TRUE(cache.translate(f, props, d));
  const auto negated = cache.translate(m.not_(f), props, d);
  ASSERT_TRUE(negated) << format_diagnostics(d);
  expect_exact(*negated, m.not_(f), props, rng);
  EXPECT_EQ(cache.misses(), 2u);
}

// Random formulas through one cache, each checked against the oracle: hits
// relabel automata made for other formulas of the same shape.
TEST(TranslationCache, RandomFormulasStayExact) {
  ltl::FormulaFactory m;
  const std::vector<std::string> props{"p0", "p1", "p2", "p3"};
  automata::TranslationCache cache(m);
  std::mt19937_64 rng(2026);
  for (int k = 0; k < 300; ++k) {
    const ltl::Formula f = testing::random_formula(m, rng, 12, 4);
    Diagnostics d;
    const auto a = cache.translate(f, props, d);
    ASSERT_TRUE(a) << format_diagnostics(d);
    expect_exact(*a, f, props, rng);
  }
  EXPECT_GT(cache.hits(), 0u);
}

TEST(TranslationCache, MissingPropositionIsTheTranslatorsError) {
  ltl::FormulaFactory m;
  automata::TranslationCache cache(m);
  Diagnostics d;
  EXPECT_FALSE(cache.translate(parse(m, "F x"), {"a"}, d));
  EXPECT_TRUE(d.has_errors());
}

}  // namespace
}  // namespace ltl2cbf
