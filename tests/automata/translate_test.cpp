// The translator against an oracle of its own: the formula evaluated directly
// on ultimately periodic words (ltl::evaluate, exact fixpoints on the lasso)
// must agree with acceptance by the automaton (product with the lasso and an
// accepting-cycle search) on every word tried.
#include "ltl2cbf/automata/translate.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "ltl2cbf/ltl/simplify.hpp"
#include "ltl_patterns.hpp"
#include "random_formula.hpp"

namespace ltl2cbf {
namespace {

using automata::TranslateOptions;

using testing::Pattern;

std::vector<Pattern> load_patterns() { return testing::load_patterns(LTL2CBF_TEST_DATA); }

// Compares automaton and oracle on `words` random words plus a few fixed ones;
// returns the first disagreement, if any, as a readable message.
std::string check_against_oracle(ltl::FormulaFactory& m, ltl::Formula f, const std::vector<std::string>& props,
                                 std::mt19937_64& rng, int words, const TranslateOptions& options) {
  Diagnostics diagnostics;
  const auto result = automata::translate(m, f, props, diagnostics, options);
  if (!result) return "translation failed: " + format_diagnostics(diagnostics);
  const auto& a = *result;
  for (int k = 0; k < words; ++k) {
    const ltl::LassoWord w = testing::random_word(rng, static_cast<int>(props.size()));
    const bool expected = ltl::evaluate(f, w, props);
    if (automata::accepts(a, w) != expected) {
      std::ostringstream msg;
      msg << "formula " << ltl::to_string(f) << ": word prefix [";
      for (const auto& l : w.prefix) msg << l.hex() << ' ';
      msg << "] cycle [";
      for (const auto& l : w.cycle) msg << l.hex() << ' ';
      msg << "] satisfies=" << expected << " accepted=" << !expected;
      return msg.str();
    }
  }
  return {};
}

TEST(TranslateOracle, EveryPatternFormula) {
  const auto patterns = load_patterns();
  ASSERT_EQ(patterns.size(), 146u);
  std::mt19937_64 rng(20181217);
  for (const Pattern& p : patterns) {
    ltl::FormulaFactory m;
    SourceBuffer src(p.id, p.formula);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    ASSERT_TRUE(parsed) << p.id << ": " << format_diagnostics(d);
    // Words over the formula's own propositions, in their order.
    const std::string error = check_against_oracle(m, parsed.formula, parsed.ap_names, rng, 400, {});
    EXPECT_EQ(error, "") << p.id;
  }
}

TEST(TranslateOracle, FiveThousandRandomFormulasPerConfiguration) {
  // Eight configurations, so that each stage is checked on its own: the
  // default pipeline, no formula rewriting, no reduction at all, the
  // obligation minimisation alone, the containment rewriting alone and the
  // state merging alone on the unreduced automaton, both simulations without
  // those three, and direct simulation alone.
  TranslateOptions plain;
  plain.simplify_formula = false;
  TranslateOptions unreduced;
  unreduced.postprocess = false;
  unreduced.minimize_obligations = false;
  unreduced.containment = false;
  unreduced.merge_states = false;
  TranslateOptions obligations_only = unreduced;
  obligations_only.minimize_obligations = true;
  TranslateOptions containment_only = unreduced;
  containment_only.containment = true;
  TranslateOptions merge_only = unreduced;
  merge_only.merge_states = true;
  TranslateOptions simulation_only;
  simulation_only.minimize_obligations = false;
  simulation_only.containment = false;
  simulation_only.merge_states = false;
  TranslateOptions direct_only = simulation_only;
  direct_only.reverse_simulation = false;
  const TranslateOptions configs[] = {TranslateOptions{}, plain,      unreduced,       obligations_only,
                                      containment_only,   merge_only, simulation_only, direct_only};
  const auto props = testing::prop_names(4);
  int failures = 0;
  for (int c = 0; c < 8; ++c) {
    std::mt19937_64 rng(1000 + static_cast<unsigned>(c));
    for (int i = 0; i < 5000 && failures < 5; ++i) {
      ltl::FormulaFactory m;
      const int size = 1 + static_cast<int>(rng() % 25);
      const ltl::Formula f = testing::random_formula(m, rng, size, 4);
      const std::string error = check_against_oracle(m, f, props, rng, 40, configs[c]);
      if (!error.empty()) {
        ++failures;
        ADD_FAILURE() << "configuration " << c << ": " << error;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

// random500's formulas whose automata the removal of loops other states take
// over changes (edges fewer, or a state: rand-298; rand-227's, of 32 states,
// without the 16-state bound), against the oracle.
TEST(TranslateOracle, LoopsTakenOverKeepTheLanguage) {
  const char* formulas[] = {
      "(F(((F((true <-> c)) U c) xor !(!(G(b))))) U (c <-> a))",
      "!((b M F a) U (G b <-> F b))",
      "G(G((a W F(((F(b) <-> F(a)) <-> F(((a U (!(d) xor d)) <-> c)))))))",
      "G(b | (a xor ((a <-> F(!b -> b)) R F!a)))",
      "((F(F(b)) & (((a U b) R G(c)) <-> (!(a) U !(a)))) R F(a))",
  };
  std::mt19937_64 rng(500);
  for (const char* text : formulas) {
    ltl::FormulaFactory m;
    SourceBuffer src("random500", text);
    Diagnostics d;
    const auto parsed = ltl::parse_formula(m, src, d);
    ASSERT_TRUE(parsed.formula) << text;
    EXPECT_EQ(check_against_oracle(m, parsed.formula, parsed.ap_names, rng, 3000, {}), "") << text;
  }
}

TEST(TranslateOracle, SimplifiedFormulaIsEquivalent) {
  const auto props = testing::prop_names(3);
  std::mt19937_64 rng(77);
  for (int i = 0; i < 3000; ++i) {
    ltl::FormulaFactory m;
    const ltl::Formula f = testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 25), 3);
    const ltl::Formula s = ltl::simplify(m, f);
    for (int k = 0; k < 30; ++k) {
      const auto w = testing::random_word(rng, 3);
      ASSERT_EQ(ltl::evaluate(f, w, props), ltl::evaluate(s, w, props))
          << ltl::to_string(f) << "  simplified to  " << ltl::to_string(s);
    }
  }
}

TEST(TranslateSize, PatternTotalsStayBelowLtl2ba) {
  int ours = 0, ltl2ba = 0;
  for (const Pattern& p : load_patterns()) {
    ltl::FormulaFactory m;
    SourceBuffer src(p.id, p.formula);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    auto r = automata::translate(m, parsed.formula, parsed.ap_names, d);
    ASSERT_TRUE(r) << p.id;
    ours += static_cast<int>(r->num_states());
    ltl2ba += p.ltl2ba_states;
  }
  EXPECT_EQ(ltl2ba, 657);
  EXPECT_LE(ours, ltl2ba);
}

TEST(Translate, KnownSmallAutomata) {
  struct Case {
    const char* formula;
    std::size_t states;
  };
  const Case cases[] = {{"G!p0", 1},    {"Fp0", 2}, {"GFp0", 2}, {"FGp0", 2},
                        {"p0 U p1", 2}, {"1", 1},   {"0", 1},    {"GFp0 & GFp1", 3}};
  for (const Case& c : cases) {
    ltl::FormulaFactory m;
    SourceBuffer src("t", c.formula);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    auto r = automata::translate(m, parsed.formula, parsed.ap_names, d);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->num_states(), c.states) << c.formula;
  }
}

// The number of states of `text`'s automaton, after checking it against the
// oracle on 4 000 words (a failure says why).
std::size_t states_checked(const char* id, const char* text, std::uint64_t seed) {
  ltl::FormulaFactory m;
  SourceBuffer src(id, text);
  Diagnostics d;
  const auto parsed = ltl::parse_formula(m, src, d);
  const auto r = automata::translate(m, parsed.formula, parsed.ap_names, d);
  if (!r) {
    ADD_FAILURE() << id << ": " << format_diagnostics(d);
    return 0;
  }
  std::mt19937_64 rng(seed);
  EXPECT_EQ(check_against_oracle(m, parsed.formula, parsed.ap_names, rng, 4000, {}), "") << id;
  return r->num_states();
}

// random500's rand-124, (G F b ∧ G F ¬b) ∨ F ψ after simplification: the
// initial state waits on `true` beside the loops that count G F b ∧ G F ¬b.
// With that loop kept, every level of the count loops on every letter and the
// automaton has 6 states; without it, Spot's 5, and the same language.
TEST(Translate, AWaitingLoopBesideCountingLoopsCostsNoState) {
  EXPECT_EQ(states_checked("rand-124", "!((b M F a) U (G b <-> F b))", 124), 5u);
}

// random500's rand-298: the state "no b from here" (¬a ∧ ¬b loops, then
// a ∧ ¬b forever) loops as the state "a ¬a ∧ ¬b not yet followed by a ∧ b"
// does, which every state entering it could enter instead; without its loop
// it merges with "a ∧ ¬b forever": 5 states (Spot's), the same language.
TEST(Translate, ALoopAnotherStateTakesOverCostsNoState) {
  EXPECT_EQ(states_checked("rand-298", "G(b | (a xor ((a <-> F(!b -> b)) R F!a)))", 298), 5u);
}

// Which stages run, from the profile: an obligation is left to the weak
// deterministic automaton (no merging, no negation); the same formula with
// that stage off is merged, against the negation's automaton.
TEST(Translate, ObligationsAreNotMerged) {
  const auto runs = [](const char* text, bool obligations) {
    ltl::FormulaFactory m;
    SourceBuffer src("t", text);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    automata::TranslationProfile profile;
    TranslateOptions options;
    options.profile = &profile;
    options.minimize_obligations = obligations;
    EXPECT_TRUE(automata::translate(m, parsed.formula, parsed.ap_names, d, options)) << text;
    return profile.runs;
  };
  const auto stage = [](automata::TranslationStage s) { return static_cast<std::size_t>(s); };
  using automata::TranslationStage;
  const auto obligation = runs("F p1 xor p0", true);  // 4 states, a syntactic obligation
  EXPECT_EQ(obligation[stage(TranslationStage::Obligation)], 1u);
  EXPECT_EQ(obligation[stage(TranslationStage::Merge)], 0u);
  EXPECT_EQ(obligation[stage(TranslationStage::Negation)], 0u);
  const auto without = runs("F p1 xor p0", false);
  EXPECT_EQ(without[stage(TranslationStage::Merge)], 1u);
  const auto recurrence = runs("G F p0 -> G F p1", true);  // merged 5 states into 3
  EXPECT_EQ(recurrence[stage(TranslationStage::Merge)], 1u);
  EXPECT_EQ(recurrence[stage(TranslationStage::Negation)], 1u);
}

// The multi-robot patrol form: G F p0 & ... & G F p(n-1) has an (n+1)-state
// Büchi automaton; absorbing each pending F p_i into its G F p_i keeps the
// construction linear (it was exponential: 2^n generalized states).
TEST(Translate, GFConjunctionsStayLinear) {
  for (int n : {1, 2, 8, 16, 32, 100}) {
    std::string text;
    for (int i = 0; i < n; ++i) text += (i ? " & G F p" : "G F p") + std::to_string(i);
    for (const std::string& form : {text, "G(" + [&] {
                                      std::string inner;
                                      for (int i = 0; i < n; ++i) inner += (i ? " & F p" : "F p") + std::to_string(i);
                                      return inner;
                                    }() + ")"}) {
      ltl::FormulaFactory m;
      SourceBuffer src("t", form);
      Diagnostics d;
      auto parsed = ltl::parse_formula(m, src, d);
      TranslateOptions options;
      options.max_work = 2'000'000;  // linear work; the plain construction needs 4^n
      auto r = automata::translate(m, parsed.formula, parsed.ap_names, d, options);
      ASSERT_TRUE(r) << form << "\n" << format_diagnostics(d);
      EXPECT_EQ(r->num_states(), static_cast<std::size_t>(n + 1)) << form;
      // Accepts exactly the words where every p_i recurs.
      ltl::LassoWord all;  // every p_i at once, forever; then each one in turn
      all.cycle = {Bits::first(static_cast<std::size_t>(n))};
      EXPECT_TRUE(automata::accepts(*r, all)) << form;
      ltl::LassoWord turns;
      for (int i = 0; i < n; ++i) turns.cycle.push_back(Bits::single(static_cast<std::size_t>(i)));
      EXPECT_TRUE(automata::accepts(*r, turns)) << form;
      turns.cycle.pop_back();  // p(n-1) never again
      if (n > 1) {
        EXPECT_FALSE(automata::accepts(*r, turns)) << form;
      }
      std::mt19937_64 rng(static_cast<unsigned>(n));
      for (int k = 0; k < 200; ++k) {
        const auto w = testing::random_word(rng, n);
        EXPECT_EQ(automata::accepts(*r, w), ltl::evaluate(parsed.formula, w, parsed.ap_names)) << form;
      }
    }
  }
}

TEST(Translate, FalseGivesTheEmptyAutomaton) {
  ltl::FormulaFactory m;
  Diagnostics d;
  auto r = automata::translate(m, m.and_(m.ap("a"), m.not_(m.ap("a"))), {"a"}, d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->num_states(), 1u);
  EXPECT_FALSE(r->accepting[0]);
  EXPECT_TRUE(r->edges[0].empty());
}

// No limit on propositions or temporal subformulas: 130 of each, past the
// 64 of one machine word.
TEST(Translate, ManyPropositionsAndSubformulas) {
  ltl::FormulaFactory m;
  std::vector<ltl::Formula> ops;
  std::vector<std::string> names;
  for (int i = 0; i < 130; ++i) {
    names.push_back("q" + std::to_string(i));
    ops.push_back(i < 129 ? m.G(m.not_(m.ap(names.back()))) : m.G(m.F(m.ap(names.back()))));
  }
  Diagnostics d;
  auto r = automata::translate(m, m.and_(ops), names, d);
  ASSERT_TRUE(r) << format_diagnostics(d);
  EXPECT_EQ(r->propositions.size(), 130u);
  EXPECT_LE(r->num_states(), 2u);
  ltl::LassoWord w;
  w.cycle = {Bits::single(129), Bits{}};
  EXPECT_TRUE(automata::accepts(*r, w));
  w.cycle[1].set(100);  // q100 once per cycle
  EXPECT_FALSE(automata::accepts(*r, w));
  w.cycle = {Bits{}};  // q129 never
  EXPECT_FALSE(automata::accepts(*r, w));
  // Labels name propositions past 64 in HOA.
  std::string labels;
  for (std::uint32_t s = 0; s < r->num_states(); ++s)
    for (const auto& [t, l] : r->merged_edges(s)) labels += automata::hoa_label(l) + " ";
  EXPECT_NE(labels.find("!100"), std::string::npos) << labels;
  EXPECT_NE(labels.find("129"), std::string::npos) << labels;
}

// Exponential formulas over many propositions end at the work budget, with an error.
TEST(Translate, ManyEventualitiesHitTheWorkBudget) {
  ltl::FormulaFactory m;
  std::vector<ltl::Formula> ops;
  std::vector<std::string> names;
  for (int i = 0; i < 65; ++i) {
    names.push_back("q" + std::to_string(i));
    ops.push_back(m.F(m.and_(m.ap(names.back()), m.F(m.not_(m.ap(names.back()))))));
  }
  TranslateOptions options;
  options.max_work = 5'000'000;
  Diagnostics d;
  auto r = automata::translate(m, m.and_(ops), names, d, options);
  EXPECT_FALSE(r);
  EXPECT_NE(format_diagnostics(d).find("work limit"), std::string::npos) << format_diagnostics(d);
}

TEST(Translate, StateLimitStopsBlowUp) {
  // F(q0 & F !q0) & ... & F(q11 & F !q11) needs thousands of generalized states.
  ltl::FormulaFactory m;
  std::vector<ltl::Formula> ops;
  std::vector<std::string> names;
  for (int i = 0; i < 12; ++i) {
    names.push_back("q" + std::to_string(i));
    ops.push_back(m.F(m.and_(m.ap(names.back()), m.F(m.not_(m.ap(names.back()))))));
  }
  TranslateOptions options;
  options.max_states = 2000;
  Diagnostics d;
  auto r = automata::translate(m, m.and_(ops), names, d, options);
  EXPECT_FALSE(r);
  EXPECT_NE(format_diagnostics(d).find("exceeds 2000 states"), std::string::npos);
}

// Formulas whose automata grow exponentially end with an error, not a hang
// (the work limit is deterministic: the same formula fails on every machine).
TEST(Translate, WorkLimitStopsExponentialFormulas) {
  auto chain = [](const char* op, int n, bool nested) {
    std::string s = "p0";
    for (int i = 1; i < n; ++i)
      s = nested ? "(p" + std::to_string(i) + " " + op + " " + s + ")" : s + " " + op + " p" + std::to_string(i);
    return s;
  };
  std::string fs, fgs;
  for (int i = 0; i < 20; ++i) fs += (i ? " & F p" : "F p") + std::to_string(i);
  // F(p_i & F !p_i) for 16 i: 3^16 generalized states, whatever the construction.
  for (int i = 0; i < 16; ++i) fgs += (i ? " & F(p" : "F(p") + std::to_string(i) + " & F !p" + std::to_string(i) + ")";
  for (const std::string& text : {fs, fgs, chain("xor", 30, false), chain("<->", 26, true)}) {
    ltl::FormulaFactory m;
    SourceBuffer src("t", text);
    Diagnostics d;
    auto parsed = ltl::parse_formula(m, src, d);
    ASSERT_TRUE(parsed) << text;
    auto r = automata::translate(m, parsed.formula, parsed.ap_names, d);
    EXPECT_FALSE(r) << text;
    EXPECT_NE(format_diagnostics(d).find("exceeds the work limit"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace ltl2cbf

namespace ltl2cbf {
namespace {

// satisfiable() decides emptiness on the generalized automaton: it agrees
// with the full translation on random formulas.
TEST(Satisfiable, AgreesWithTheTranslation) {
  ltl::FormulaFactory m;
  const auto a = m.ap("a");
  EXPECT_EQ(automata::satisfiable(m, m.and_(m.F(a), m.G(m.not_(a))), {"a"}, 100000), false);
  EXPECT_EQ(automata::satisfiable(m, m.and_(m.G(m.F(a)), m.F(m.G(m.not_(a)))), {"a"}, 100000), false);
  EXPECT_EQ(automata::satisfiable(m, m.and_(m.G(m.F(a)), m.G(m.F(m.not_(a)))), {"a"}, 100000), true);
  EXPECT_EQ(automata::satisfiable(m, m.and_(m.G(m.F(a)), m.G(m.F(m.not_(a)))), {"a"}, 1), std::nullopt);
  std::mt19937_64 rng(31);
  const auto props = testing::prop_names(3);
  for (int i = 0; i < 2000; ++i) {
    ltl::FormulaFactory f;
    const ltl::Formula g = testing::random_formula(f, rng, 1 + static_cast<int>(rng() % 20), 3);
    Diagnostics d;
    const auto aut = automata::translate(f, g, props, d);
    ASSERT_TRUE(aut);
    const bool empty = aut->num_states() == 1 && !aut->accepting[0] && aut->edges[0].empty();
    EXPECT_EQ(automata::satisfiable(f, g, props, 10'000'000), !empty) << ltl::to_string(g);
  }
}

}  // namespace
}  // namespace ltl2cbf
