#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/ltl/print.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::ltl {
namespace {

TEST(Formula, HashConsingMakesEqualityAPointerCompare) {
  FormulaFactory m;
  Formula a = m.U(m.ap("a"), m.G(m.ap("b")));
  Formula b = m.U(m.ap("a"), m.G(m.ap("b")));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, m.U(m.ap("b"), m.G(m.ap("a"))));
  const std::size_t nodes = m.node_count();
  m.U(m.ap("a"), m.G(m.ap("b")));
  EXPECT_EQ(m.node_count(), nodes);
}

TEST(Formula, NaryOperatorsAreFlatSortedAndDuplicateFree) {
  FormulaFactory m;
  Formula a = m.ap("a"), b = m.ap("b"), c = m.ap("c");
  EXPECT_EQ(m.and_({a, m.and_(b, c)}), m.and_({c, b, a}));
  EXPECT_EQ(m.and_({a, a, b})->size(), 2u);
  EXPECT_EQ(m.and_({a, m.tt()}), a);
  EXPECT_EQ(m.and_({a, m.ff()}), m.ff());
  EXPECT_EQ(m.or_({a, m.not_(a)}), m.tt());
  EXPECT_EQ(m.and_({a, m.not_(a), b}), m.ff());
  EXPECT_EQ(m.and_(std::vector<Formula>{}), m.tt());
}

TEST(Formula, TrivialIdentities) {
  FormulaFactory m;
  Formula a = m.ap("a"), b = m.ap("b");
  EXPECT_EQ(m.not_(m.not_(a)), a);
  EXPECT_EQ(m.F(m.F(a)), m.F(a));
  EXPECT_EQ(m.G(m.G(a)), m.G(a));
  EXPECT_EQ(m.U(m.tt(), a), m.F(a));
  EXPECT_EQ(m.R(m.ff(), a), m.G(a));
  EXPECT_EQ(m.U(a, a), a);
  EXPECT_EQ(m.W(a, m.ff()), m.G(a));
  EXPECT_EQ(m.M(a, m.tt()), m.F(a));
  EXPECT_EQ(m.implies(m.ff(), b), m.tt());
  EXPECT_EQ(m.xor_(a, a), m.ff());
  EXPECT_EQ(m.equiv(a, b), m.equiv(b, a));
}

TEST(Formula, EventualAndUniversalClasses) {
  FormulaFactory m;
  Formula a = m.ap("a");
  EXPECT_TRUE(m.F(a)->is_eventual());
  EXPECT_FALSE(m.F(a)->is_universal());
  EXPECT_TRUE(m.G(a)->is_universal());
  EXPECT_TRUE(m.G(m.F(a))->is_eventual());
  EXPECT_TRUE(m.G(m.F(a))->is_universal());
  EXPECT_FALSE(a->is_eventual());
  EXPECT_TRUE(m.U(a, m.F(a))->is_eventual());
}

TEST(Formula, PrintsInSpotSyntax) {
  FormulaFactory m;
  Formula a = m.ap("a"), b = m.ap("b");
  EXPECT_EQ(to_string(m.G(m.F(a))), "GFa");
  EXPECT_EQ(to_string(m.G(m.not_(a))), "G!a");
  EXPECT_EQ(to_string(m.F(m.and_(a, m.not_(b)))), "F(a & !b)");
  EXPECT_EQ(to_string(m.U(m.U(a, b), b)), "(a U b) U b");
  EXPECT_EQ(to_string(m.ap("Foo")), "\"Foo\"");
  EXPECT_EQ(to_string(m.ap("F1")), "F1");
  EXPECT_EQ(to_string(m.ap("r1.A")), "r1.A");
  EXPECT_EQ(to_string(m.ap("U")), "\"U\"");
}

TEST(Formula, AtomicPropositionsInOrder) {
  FormulaFactory m;
  Formula f = m.U(m.ap("b"), m.and_(m.ap("a"), m.ap("b")));
  auto aps = atomic_propositions(f);
  ASSERT_EQ(aps.size(), 2u);
  EXPECT_EQ(aps[0]->name(), "b");
}

}  // namespace
}  // namespace ltl2cbf::ltl
