#include "ltl2cbf/automata/wdba.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ltl2cbf/automata/postprocess.hpp"
#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "random_formula.hpp"

namespace ltl2cbf {
namespace {

struct Pair {
  automata::BuchiAutomaton a, not_a;
  std::vector<std::string> props;
  ltl::Formula formula = nullptr;
};

// The formula's automaton without the obligation step.
std::optional<automata::BuchiAutomaton> without_obligations(ltl::FormulaFactory& m, ltl::Formula f,
                                                            const std::vector<std::string>& props) {
  Diagnostics d;
  automata::TranslateOptions options;
  options.minimize_obligations = false;
  return automata::translate(m, f, props, d, options);
}

// The formula's automaton and its negation's, without the obligation step.
Pair translate_both(ltl::FormulaFactory& m, const std::string& text) {
  SourceBuffer src("t", text);
  Diagnostics d;
  auto parsed = ltl::parse_formula(m, src, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  Pair p;
  p.props = parsed.ap_names;
  p.formula = parsed.formula;
  p.a = *without_obligations(m, parsed.formula, p.props);
  p.not_a = *without_obligations(m, m.not_(parsed.formula), p.props);
  return p;
}

TEST(Wdba, ObligationsBecomeMinimalWeakDeterministicAutomata) {
  struct Case {
    const char* formula;
    std::size_t states;
  };  // states with the rejecting sink
  const Case cases[] = {
      {"F a | G b", 3},   // {start (accepting), waiting for a, done}
      {"!F a W F a", 1},  // valid: one accepting state
      {"a U b", 3},      {"G(a -> G b)", 3}, {"F a -> (!b U a)", 4},
  };
  for (const Case& c : cases) {
    ltl::FormulaFactory m;
    const Pair p = translate_both(m, c.formula);
    const auto w = automata::minimize_wdba(p.a);
    ASSERT_TRUE(w) << c.formula;
    EXPECT_EQ(w->num_states(), c.states) << c.formula;
    EXPECT_TRUE(w->is_deterministic()) << c.formula;
    EXPECT_TRUE(w->is_complete()) << c.formula;
    EXPECT_EQ(automata::wdba_equivalent(*w, p.a, p.not_a), true) << c.formula;
  }
}

// Recurrence and persistence properties have no weak deterministic
// automaton: the powerset construction gets them wrong, and either its own
// cycles or the check say so.
TEST(Wdba, TheCheckRejectsWhatIsNoObligation) {
  int refuted_by_cycles = 0;
  for (const char* text : {"G F a", "F G a", "G F a -> G F b", "G(a -> F b)", "F G a | G F b", "G F(a & F b)"}) {
    ltl::FormulaFactory m;
    const Pair p = translate_both(m, text);
    const auto w = automata::minimize_wdba(p.a);
    if (!w) {
      ++refuted_by_cycles;
      continue;
    }
    EXPECT_EQ(automata::wdba_equivalent(*w, p.a, p.not_a), false) << text;
  }
  EXPECT_GE(refuted_by_cycles, 1);  // G F a's self-loops disagree
}

// The two halves of the check: wdba_includes() needs no automaton of the
// negation, so the translator asks it first; on these formulas some
// refutations come from it alone, some only from the negation's side.
TEST(Wdba, EachHalfOfTheCheckRefutesSomeFormulas) {
  int refuted_without_negation = 0, refuted_by_negation = 0;
  for (const char* text : {"G F a", "F G a", "G F a -> G F b", "G(a -> F b)", "F G a | G F b", "G F(a & F b)",
                           "G(F a & F b)", "G F a & G F !a", "F G a & F G b", "F(!a W G a)"}) {
    ltl::FormulaFactory m;
    const Pair p = translate_both(m, text);
    const auto w = automata::minimize_wdba(p.a);
    if (!w) continue;
    const auto includes = automata::wdba_includes(*w, p.a);
    const auto excludes = automata::wdba_excludes(*w, p.not_a);
    ASSERT_TRUE(includes && excludes) << text;
    EXPECT_FALSE(*includes && *excludes) << text;
    EXPECT_EQ(automata::wdba_equivalent(*w, p.a, p.not_a), *includes && *excludes) << text;
    if (!*includes) ++refuted_without_negation;
    if (*includes && !*excludes) ++refuted_by_negation;
  }
  EXPECT_GE(refuted_without_negation, 1);
  EXPECT_GE(refuted_by_negation, 1);  // F(!a W G a)
}

TEST(Wdba, LimitsGiveNothing) {
  ltl::FormulaFactory m;
  const Pair p = translate_both(m, "F(a & b & c) | G d");
  automata::WdbaLimits tight;
  tight.max_variables = 3;
  EXPECT_FALSE(automata::minimize_wdba(p.a, tight));
  tight.max_variables = 1;  // the products may take two more: 3 < 4
  EXPECT_FALSE(automata::wdba_equivalent(*automata::minimize_wdba(p.a), p.a, p.not_a, tight));
  tight = {};
  tight.max_subsets = 2;
  EXPECT_FALSE(automata::minimize_wdba(p.a, tight));
  tight = {};
  tight.max_work = 10;  // edge visits: the powerset and the products give up
  EXPECT_FALSE(automata::minimize_wdba(p.a, tight));
  EXPECT_FALSE(automata::wdba_equivalent(*automata::minimize_wdba(p.a), p.a, p.not_a, tight));
}

// Whenever the check accepts, the automaton agrees with the formula on words.
TEST(Wdba, AcceptedResultsAgreeWithTheFormula) {
  std::mt19937_64 rng(2007);
  const auto props = testing::prop_names(3);
  int accepted = 0;
  for (int i = 0; i < 1500; ++i) {
    ltl::FormulaFactory m;
    const ltl::Formula f = testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 15), 3);
    const auto a = without_obligations(m, f, props);
    const auto not_a = without_obligations(m, m.not_(f), props);
    ASSERT_TRUE(a && not_a);
    const auto w = automata::minimize_wdba(*a);
    if (!w || !automata::wdba_equivalent(*w, *a, *not_a).value_or(false)) continue;
    ++accepted;
    for (int k = 0; k < 30; ++k) {
      const auto word = testing::random_word(rng, 3);
      ASSERT_EQ(automata::accepts(*w, word), ltl::evaluate(f, word, props)) << ltl::to_string(f);
    }
  }
  EXPECT_GT(accepted, 300);  // most small random formulas are obligations
}

// The automaton is built only below the size asked for, counted without the
// rejecting sink (what remove_useless_states() keeps).
TEST(Wdba, BuiltOnlyWhenSmallerThanAsked) {
  for (const char* formula : {"F a | G b", "a U b", "G(a -> G b)", "F a -> (!b U a)", "G a"}) {
    ltl::FormulaFactory m;
    const Pair p = translate_both(m, formula);
    const auto w = automata::minimize_wdba(p.a);
    ASSERT_TRUE(w) << formula;
    const std::size_t useful = automata::remove_useless_states(*w).num_states();
    automata::WdbaLimits limits;
    limits.fewer_useful_states_than = useful;
    EXPECT_FALSE(automata::minimize_wdba(p.a, limits)) << formula;
    limits.fewer_useful_states_than = useful + 1;
    const auto built = automata::minimize_wdba(p.a, limits);
    ASSERT_TRUE(built) << formula;
    EXPECT_EQ(*built, *w) << formula;
  }
}

// Fewer than 64 states take subsets as words, more take them as Bits: the
// same automaton with 64 unreachable states added (which no subset
// reaches) must give the same result either way.
TEST(Wdba, SubsetsAsWordsAndAsBitsAgree) {
  std::mt19937_64 rng(64);
  const auto props = testing::prop_names(3);
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    ltl::FormulaFactory m;
    const ltl::Formula f = testing::random_formula(m, rng, 2 + static_cast<int>(rng() % 8), 3);
    const auto a = without_obligations(m, f, props);
    ASSERT_TRUE(a) << ltl::to_string(f);
    automata::BuchiAutomaton padded = *a;
    for (int k = 0; k < 64; ++k) {
      padded.accepting.push_back(k % 2 == 0);
      padded.edges.push_back({{static_cast<std::uint32_t>(padded.num_states() - 1), automata::Cube{}}});
    }
    const auto small = automata::minimize_wdba(*a), large = automata::minimize_wdba(padded);
    ASSERT_EQ(small.has_value(), large.has_value()) << ltl::to_string(f);
    if (!small) continue;
    EXPECT_EQ(*small, *large) << ltl::to_string(f);
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

}  // namespace
}  // namespace ltl2cbf
