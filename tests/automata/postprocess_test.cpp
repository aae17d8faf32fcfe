#include "ltl2cbf/automata/postprocess.hpp"
#include "ltl2cbf/automata/merge.hpp"
#include "ltl2cbf/automata/merge_refutation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "random_formula.hpp"

namespace ltl2cbf::automata {
namespace {

TEST(Postprocess, RemovesStatesThatCannotAccept) {
  BuchiAutomaton a;
  a.propositions = {"a"};
  // 0 -> 1 (accepting loop), 0 -> 2 (dead end), 3 unreachable.
  a.accepting = {false, true, true, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{0, 1}}}, {{1, Cube{}}}, {}, {{3, Cube{}}}};
  const BuchiAutomaton b = remove_useless_states(a);
  EXPECT_EQ(b.num_states(), 2u);
  EXPECT_TRUE(accepts(b, {{1}, {0}}));
  EXPECT_FALSE(accepts(b, {{0}, {0}}));
}

TEST(Postprocess, NothingAcceptedGivesTheEmptyAutomaton) {
  BuchiAutomaton a;
  a.accepting = {false, false};
  a.edges = {{{1, Cube{}}}, {{1, Cube{}}}};
  const BuchiAutomaton b = remove_useless_states(a);
  EXPECT_EQ(b.num_states(), 1u);
  EXPECT_TRUE(b.edges[0].empty());
}

TEST(Postprocess, MergesSimulationEquivalentStates) {
  // Two copies of an accepting true-loop behind a and !a: one state suffices.
  BuchiAutomaton a;
  a.propositions = {"a"};
  a.accepting = {false, true, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{0, 1}}}, {{1, Cube{}}}, {{2, Cube{}}}};
  const auto sim = direct_simulation(a);
  EXPECT_TRUE(sim[1][2] && sim[2][1]);
  const BuchiAutomaton b = reduce(a);
  EXPECT_EQ(b.num_states(), 1u);  // the initial state becomes the accepting loop
  EXPECT_TRUE(accepts(b, {{}, {0}}));
}

TEST(Postprocess, PrunesEdgesToSimulatedSiblings) {
  // 0 -a-> 1 where 1 only loops on a (non-accepting), and 0 -a-> 2 accepting
  // true-loop: 2 simulates 1, so the edge into 1 goes.
  BuchiAutomaton a;
  a.propositions = {"a"};
  a.accepting = {false, false, true};
  a.edges = {{{1, Cube{1, 0}}, {2, Cube{1, 0}}, {0, Cube{0, 1}}}, {{1, Cube{1, 0}}, {2, Cube{}}}, {{2, Cube{}}}};
  const BuchiAutomaton b = reduce(a);
  EXPECT_EQ(b.num_states(), 2u);
  EXPECT_TRUE(accepts(b, {{0, 1}, {0}}));
  EXPECT_FALSE(accepts(b, {{}, {0}}));
}

TEST(Postprocess, MergesReverseSimulationEquivalentStates) {
  // Props a, b. 0 -a-> 1 and 0 -a-> 2; 1 -b-> 3 and 2 -!b-> 4, 3 and 4
  // accepting loops on true. 1 and 2 are reached the same way but neither
  // simulates the other forwards: only reverse simulation merges them (and
  // then 3 and 4, reached from the merged state, merge both ways).
  BuchiAutomaton a;
  a.propositions = {"a", "b"};
  a.accepting = {false, false, false, true, true};
  const Cube pa = Cube::literal(0, true), pb = Cube::literal(1, true), nb = Cube::literal(1, false);
  a.edges = {{{1, pa}, {2, pa}}, {{3, pb}}, {{4, nb}}, {{3, Cube{}}}, {{4, Cube{}}}};
  std::uint64_t work = ~std::uint64_t{0};
  const auto direct = direct_simulation(a, work);
  EXPECT_FALSE(direct[1][2] || direct[2][1]);
  const auto reverse = reverse_simulation(a, work);
  EXPECT_TRUE(reverse[1][2] && reverse[2][1]);
  EXPECT_FALSE(reverse[1][0]);  // only the initial state reverse-simulates the initial state
  const BuchiAutomaton without = reduce(a, 1500, 1'000'000, false);
  const BuchiAutomaton with = reduce(a);
  EXPECT_LT(with.num_states(), without.num_states());
  for (const BuchiAutomaton* r : {&with, &without}) {
    EXPECT_TRUE(accepts(*r, {{1, 2}, {0}}));  // a, then b
    EXPECT_TRUE(accepts(*r, {{1, 0}, {0}}));  // a, then !b
    EXPECT_FALSE(accepts(*r, {{0}, {0}}));    // no a first
  }
}

TEST(Postprocess, TransientStatesMarkedNonAcceptingMergeWithTheirTwin) {
  // G b & F G !a, as G(b xor G F a) becomes: the initial state 0 (on no cycle) has the edges
  // of the non-accepting loop state 1. Marked accepting (the default, which
  // lets transient states be simulated more often), 0 and 1 differ; marked
  // non-accepting they merge.
  BuchiAutomaton a;
  a.propositions = {"b", "a"};
  a.accepting = {false, false, true};
  const Cube b{0b01, 0}, b_not_a{0b01, 0b10};
  a.edges = {{{1, b}, {2, b_not_a}}, {{1, b}, {2, b_not_a}}, {{2, b_not_a}}};
  const BuchiAutomaton marked = reduce(a, 1500, 1'000'000, false);
  const BuchiAutomaton unmarked = reduce(a, 1500, 1'000'000, false, false);
  EXPECT_EQ(marked.num_states(), 3u);
  EXPECT_EQ(unmarked.num_states(), 2u);
  EXPECT_TRUE(has_transient_states(a));
  EXPECT_TRUE(has_transient_states(marked));     // the translator reduces once more for those
  EXPECT_FALSE(has_transient_states(unmarked));  // 0 merged into the loop
  for (const BuchiAutomaton* r : {&marked, &unmarked}) {
    EXPECT_TRUE(accepts(*r, {{1}, {1}}));      // b & !a forever
    EXPECT_TRUE(accepts(*r, {{3}, {1}}));      // a & b, then b & !a forever
    EXPECT_FALSE(accepts(*r, {{1}, {1, 3}}));  // a infinitely often
    EXPECT_FALSE(accepts(*r, {{1}, {3}}));     // a from some point
    EXPECT_FALSE(accepts(*r, {{0}, {1}}));     // no b first
  }
}

// The automaton of `text` with the given reductions (over p0, p1, ...).
BuchiAutomaton automaton_of(ltl::FormulaFactory& m, const std::string& text, const std::vector<std::string>& props,
                            const TranslateOptions& options) {
  SourceBuffer src("f", text);
  Diagnostics d;
  const auto parsed = ltl::parse_formula(m, src, d);
  EXPECT_TRUE(parsed) << text;
  auto a = translate(m, parsed.formula, props, d, options);
  EXPECT_TRUE(a.has_value()) << text;
  return a ? *a : empty_automaton(props);
}

TranslateOptions without_merging() {
  TranslateOptions o;
  o.merge_states = false;
  return o;
}

TranslateOptions unreduced() {
  TranslateOptions o;
  o.postprocess = false;
  o.minimize_obligations = false;
  o.containment = false;
  o.merge_states = false;
  return o;
}

TEST(LanguagesDisjoint, ProductHasNoCycleAcceptingForBoth) {
  ltl::FormulaFactory m;
  const auto props = testing::prop_names(2);
  const auto always = automaton_of(m, "G p0", props, unreduced());
  const auto eventually_not = automaton_of(m, "F !p0", props, unreduced());
  const auto infinitely_p1 = automaton_of(m, "G F p1", props, unreduced());
  const auto finitely_p1 = automaton_of(m, "F G !p1", props, unreduced());
  std::uint64_t work = 1'000'000;
  EXPECT_EQ(languages_disjoint(always, eventually_not, work), std::optional<bool>(true));
  EXPECT_EQ(languages_disjoint(always, infinitely_p1, work), std::optional<bool>(false));  // G p0 & G F p1
  // Both sides have accepting cycles, on different letters, in one product graph.
  EXPECT_EQ(languages_disjoint(infinitely_p1, finitely_p1, work), std::optional<bool>(true));
  std::uint64_t none = 1;
  EXPECT_EQ(languages_disjoint(infinitely_p1, finitely_p1, none), std::nullopt);  // the budget ran out
  EXPECT_EQ(none, 0u);
}

TEST(MergeStates, PostponedBranchingKeepsTheLanguage) {
  // G F !b | F !a: the initial state chooses between the G F part and waiting
  // for !a; merged into the waiting state (the G F part can start later) and
  // reduced, 3 states (Spot's ltl2tgba -B: 4).
  ltl::FormulaFactory m;
  const std::vector<std::string> props{"a", "b"};
  const std::string text = "G F !b | F !a";
  const auto a = automaton_of(m, text, props, without_merging());
  const auto negation = automaton_of(m, "!(" + text + ")", props, unreduced());
  const BuchiAutomaton merged = reduce(merge_states(a, negation));
  EXPECT_EQ(a.num_states(), 5u);
  EXPECT_EQ(merged.num_states(), 3u);
  EXPECT_EQ(automaton_of(m, text, props, {}).num_states(), 3u);  // the translator's default does it
  SourceBuffer src("f", text);
  Diagnostics d;
  const auto f = ltl::parse_formula(m, src, d).formula;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const auto w = testing::random_word(rng, 2);
    ASSERT_EQ(accepts(merged, w), ltl::evaluate(f, w, props));
  }
}

TEST(MergeStates, RefusesMergesThatAddWords) {
  // F p0: merging the waiting state into the accepting sink (or the other
  // way) would accept G !p0, which the negation's automaton accepts too.
  ltl::FormulaFactory m;
  const auto props = testing::prop_names(1);
  const auto a = automaton_of(m, "F p0", props, {});
  const auto negation = automaton_of(m, "G !p0", props, unreduced());
  EXPECT_EQ(a.num_states(), 2u);
  EXPECT_EQ(merge_states(a, negation).num_states(), 2u);
  // With no work allowed, nothing is merged either.
  const auto b = automaton_of(m, "G F !p1 | F !p0", testing::prop_names(2), without_merging());
  const auto negation_b = automaton_of(m, "!(G F !p1 | F !p0)", testing::prop_names(2), unreduced());
  EXPECT_EQ(merge_states(b, negation_b, 0).num_states(), b.num_states());
}

// A refuted merge is one the product walk would refuse: on random
// formulas, merging with the refuted pairs marked gives the automaton that
// merging without them gives, and where every pair is refuted nothing merges.
TEST(MergeRefutation, RefutesOnlyMergesThatAddWords) {
  std::mt19937_64 rng(38);
  const auto props = testing::prop_names(3);
  int all = 0, some = 0;
  for (int i = 0; i < 600; ++i) {
    ltl::FormulaFactory m;
    const ltl::Formula f = testing::random_formula(m, rng, 2 + static_cast<int>(rng() % 14), 3);
    Diagnostics d;
    const auto a = translate(m, f, props, d, without_merging());
    const auto negation = translate(m, m.not_(f), props, d, unreduced());
    ASSERT_TRUE(a && negation);
    if (a->num_states() < 2 || a->num_states() > 16) continue;
    const MergeRefutations words = refute_merges_by_words(*a);
    ASSERT_EQ(words.refuted.size(), a->num_states() * a->num_states());
    const BuchiAutomaton plain = merge_states(*a, *negation);
    EXPECT_EQ(merge_states(*a, *negation, 100'000, words.refuted), plain) << ltl::to_string(f);
    if (words.all) {
      ++all;
      EXPECT_EQ(plain.num_states(), a->num_states()) << ltl::to_string(f);
    } else if (std::count(words.refuted.begin(), words.refuted.end(), 1) > 0) {
      ++some;
    }
  }
  EXPECT_GE(all, 100);
  EXPECT_GE(some, 30);
}

TEST(MergeRefutation, WordsShowTheFailingMergesOfAPattern) {
  // G(p0 -> (p1 U (G p2 | G p3))): 4 states no merge keeps, each pair refuted
  // by a word (so no negation is built); G F p0 -> G F p1 merges 5 states
  // into 3, so some pair is left to the product walk.
  ltl::FormulaFactory m;
  const auto props = testing::prop_names(4);
  const auto eh12 = automaton_of(m, "G(p0 -> (p1 U (G p2 | G p3)))", props, without_merging());
  EXPECT_EQ(eh12.num_states(), 4u);
  EXPECT_TRUE(refute_merges_by_words(eh12).all);
  const auto p19 = automaton_of(m, "G F p0 -> G F p1", props, without_merging());
  EXPECT_EQ(p19.num_states(), 5u);
  EXPECT_FALSE(refute_merges_by_words(p19).all);
  EXPECT_EQ(automaton_of(m, "G F p0 -> G F p1", props, {}).num_states(), 3u);
  EXPECT_FALSE(refute_merges_by_words(empty_automaton(props)).all);  // fewer than two states: nothing to refute
}

}  // namespace
}  // namespace ltl2cbf::automata
