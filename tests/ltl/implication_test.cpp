#include "ltl2cbf/ltl/implication.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "ltl2cbf/ltl/simplify.hpp"
#include "random_formula.hpp"

namespace ltl2cbf::ltl {
namespace {

Formula parse(FormulaFactory& m, const std::string& text) {
  SourceBuffer src("t", text);
  Diagnostics d;
  auto parsed = parse_formula(m, src, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  return to_nnf(m, parsed.formula);
}

TEST(SyntacticImplication, ShownAndNotShown) {
  struct Case {
    const char* a;
    const char* b;
    bool shown;
  };
  const Case cases[] = {
      {"a & b", "a | c", true},  // truth tables
      {"a", "(a | b) & (a | !b)", true},
      {"a", "b", false},
      {"a | b", "a", false},
      {"a", "F a", true},  // b's operator
      {"G a", "a", true},  // a's operator
      {"F a", "a", false},
      {"a U b", "F b", true},  // b eventual: what a guarantees some time
      {"a M b", "F a", true},
      {"a M b", "a", false},  // a only holds later
      {"a M b", "b", true},
      {"a U b", "(a | c) U (b | c)", true},  // monotone in both operands
      {"G a", "a W b", true},                // G b₁ ⇒ b₁ W b₂
      {"G b", "a R b", true},
      {"a & b", "a M b", true},
      {"G (a & b)", "G a", true},
      {"G a & F b", "F (b | c)", true},
      {"F a", "G F a", false},
  };
  for (const Case& c : cases) {
    FormulaFactory m;
    SyntacticImplication implies;
    EXPECT_EQ(implies(parse(m, c.a), parse(m, c.b)), c.shown) << c.a << " => " << c.b;
  }
}

TEST(SyntacticImplication, TooManyPropositionsForATableIsNotShown) {
  FormulaFactory m;
  SyntacticImplication implies;
  // Valid, but over nine propositions.
  const Formula a = parse(m, "p0 & p1 & p2 & p3 & p4 & p5 & p6 & p7 & p8");
  EXPECT_FALSE(implies(a, parse(m, "(p0 & p1 & p2 & p3 & p4 & p5 & p6 & p7 & p8) | (p0 & !p8)")));
  EXPECT_TRUE(implies(parse(m, "p0 & p1 & p2 & p3"), parse(m, "(p0 & p1 & p2) | (p0 & !p3)")));
}

// A hash-consed xor chain is linear as a DAG and exponential as a tree: the
// truth tables walk the DAG (a walk of the tree would not end).
TEST(SyntacticImplication, XorChainsAreWalkedAsDags) {
  FormulaFactory m;
  Formula chain = m.ap("p0"), small = m.ap("p0");
  for (int i = 1; i < 40; ++i) chain = m.xor_(chain, m.ap("p" + std::to_string(i)));
  for (int i = 1; i < 4; ++i) small = m.xor_(small, m.ap("p" + std::to_string(i % 3)));
  SyntacticImplication implies;
  const Formula nnf = to_nnf(m, chain);
  EXPECT_FALSE(implies(nnf, to_nnf(m, m.not_(chain))));                               // over 8 propositions: not shown
  EXPECT_TRUE(implies(to_nnf(m, small), to_nnf(m, m.xor_(m.ap("p1"), m.ap("p2")))));  // p0 ^ p1 ^ p2 ^ p0 = p1 ^ p2
  EXPECT_EQ(simplify(m, chain)->op(), Op::Or);
}

// Boolean sides are decided exactly by truth tables up to eight propositions
// (one word up to six, small trees walked without memo; larger ones over the
// DAG): against every valuation.
TEST(SyntacticImplication, BooleanSidesDecidedExactly) {
  std::mt19937_64 rng(1618);
  std::uniform_int_distribution<int> props_of(1, 8);
  int holds = 0;
  for (int i = 0; i < 3000; ++i) {
    const int n = props_of(rng);
    const auto names = testing::prop_names(n);
    FormulaFactory m;
    // Random Boolean formulas: literals joined by and, or, xor, <->, ->.
    std::function<Formula(int)> random_boolean = [&](int size) -> Formula {
      if (size <= 1) {
        const Formula p = m.ap(names[rng() % names.size()]);
        return rng() % 2 ? p : m.not_(p);
      }
      const int left = 1 + static_cast<int>(rng() % static_cast<unsigned>(size - 1));
      const Formula x = random_boolean(left), y = random_boolean(size - left);
      switch (rng() % 5) {
        case 0: return m.and_(x, y);
        case 1: return m.or_(x, y);
        case 2: return m.xor_(x, y);
        case 3: return m.equiv(x, y);
        default: return m.implies(x, y);
      }
    };
    const Formula a = to_nnf(m, random_boolean(1 + static_cast<int>(rng() % 40)));
    // b often a weakening of a, so that implications that hold are common.
    Formula b = to_nnf(m, random_boolean(1 + static_cast<int>(rng() % 40)));
    if (rng() % 2) b = to_nnf(m, m.or_(a, b));
    if (!a->is_boolean() || !b->is_boolean()) continue;
    bool truth = true;
    for (std::uint64_t v = 0; v < (std::uint64_t{1} << n) && truth; ++v) {
      const LassoWord w{{}, {Bits(v)}};
      truth = !evaluate(a, w, names) || evaluate(b, w, names);
    }
    holds += truth;
    SyntacticImplication implies;
    ASSERT_EQ(implies(a, b), truth) << n << " propositions: " << to_string(a) << "  =>  " << to_string(b);
  }
  EXPECT_GT(holds, 1000);
}

TEST(RewriteByImplication, EachRule) {
  struct Case {
    const char* formula;
    const char* expected;
  };
  const Case cases[] = {
      {"(a | b) M a", "a"},                                     // b ⇒ a
      {"a R (a & b)", "a & b"}, {"(a & b) U a", "a"},           // a ⇒ b
      {"a W (a | b)", "a | b"}, {"(!a | b) U a", "F a"},        // ¬b ⇒ a
      {"(!a | b) W a", "1"},    {"!a R (a & b)", "G (a & b)"},  // b ⇒ ¬a
      {"!a M (a & b)", "0"},    {"F a | a", "F a"},             // a ⇒ F a
      {"G a & a", "G a"},       {"(a U b) U F b", "F b"},
      {"F b U b", "F b"},      // F b ⇒ a
      {"G a R F a", "G F a"},  // a ⇒ G b
  };
  for (const Case& c : cases) {
    FormulaFactory m;
    SyntacticImplication implies;
    const Formula f = parse(m, c.formula);
    const Formula got = rewrite_by_implication(
        m, f, [&](Formula x, Formula y) { return implies(x, y); }, [&](Formula x) { return to_nnf(m, m.not_(x)); });
    EXPECT_EQ(got, parse(m, c.expected)) << c.formula << " gave " << to_string(got);
  }
}

// Soundness: every implication shown holds on random ultimately periodic
// words. Half of the pairs are built so that the implication is likely
// (b a weakening of a), so that many are shown.
TEST(SyntacticImplication, ShownImplicationsHoldOnWords) {
  std::mt19937_64 rng(2018);
  const auto props = testing::prop_names(3);
  int shown = 0;
  for (int i = 0; i < 4000; ++i) {
    FormulaFactory m;
    const Formula a = simplify(m, testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 12), 3));
    Formula b = simplify(m, testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 12), 3));
    switch (rng() % 6) {
      case 0: b = to_nnf(m, m.F(a)); break;
      case 1: b = to_nnf(m, m.or_(a, b)); break;
      case 2: b = to_nnf(m, m.U(b, a)); break;
      case 3: b = to_nnf(m, m.W(a, b)); break;
      default: break;
    }
    SyntacticImplication implies;
    if (!implies(a, b)) continue;
    ++shown;
    for (int k = 0; k < 30; ++k) {
      const auto w = testing::random_word(rng, 3);
      ASSERT_TRUE(!evaluate(a, w, props) || evaluate(b, w, props)) << to_string(a) << "  =>  " << to_string(b);
    }
  }
  EXPECT_GT(shown, 1000);
}

}  // namespace
}  // namespace ltl2cbf::ltl
