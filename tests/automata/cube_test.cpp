#include "ltl2cbf/automata/cube.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

Cube lit(int i, bool positive = true) { return Cube::literal(static_cast<std::size_t>(i), positive); }

TEST(Cube, ImplicationAndConsistency) {
  const Cube a = lit(0), na = lit(0, false), b = lit(1);
  EXPECT_TRUE((a & b).implies(a));
  EXPECT_FALSE(a.implies(a & b));
  EXPECT_FALSE((a & na).satisfiable());
  EXPECT_TRUE(Cube{}.is_true());
  EXPECT_TRUE(a.contains(0b11));
  EXPECT_FALSE(na.contains(0b01));
}

TEST(Cube, ImpliesDnfNeedsCaseSplits) {
  const Cube a = lit(0), na = lit(0, false), b = lit(1), nb = lit(1, false);
  const std::vector<Cube> cover{a & b, na, nb};
  EXPECT_TRUE(is_tautology(cover));
  EXPECT_TRUE(implies(Cube{}, std::vector<Cube>{a, na}));
  EXPECT_FALSE(is_tautology(std::vector<Cube>{a & b, na}));
  EXPECT_TRUE(implies(a, std::vector<Cube>{a & b, a & nb}));
  EXPECT_FALSE(implies(Cube{}, std::vector<Cube>{}));
}

TEST(Cube, SimplifyDnfMergesAndSubsumes) {
  const Cube a = lit(0), na = lit(0, false), b = lit(1);
  EXPECT_EQ(simplify_dnf({a & b, na & b}), std::vector<Cube>{b});
  EXPECT_EQ(simplify_dnf({a & b, a}), std::vector<Cube>{a});
  EXPECT_EQ(simplify_dnf({a, na}), std::vector<Cube>{Cube{}});
}

TEST(Cube, Labels) {
  const Cube a = lit(0), nb = lit(1, false), c = lit(2);
  EXPECT_EQ(hoa_label(std::vector<Cube>{a & nb, c}), "0&!1 | 2");
  EXPECT_EQ(hoa_label(std::vector<Cube>{Cube{}}), "t");
  const std::vector<std::string> names{"r1.A", "link", "x"};
  EXPECT_EQ(named_label(std::vector<Cube>{a & nb}, names), "r1.A & !link");
}

// Cubes over propositions past one machine word behave as small ones.
TEST(Cube, PropositionsPast64) {
  const Cube a = lit(3), b = lit(70), c = lit(130, false);
  EXPECT_TRUE((a & b & c).implies(b & c));
  EXPECT_FALSE((b & c).implies(a));
  EXPECT_FALSE((b & lit(70, false)).satisfiable());
  Letter l;
  l.set(70);
  EXPECT_TRUE((b & c).contains(l));
  l.set(130);
  EXPECT_FALSE((b & c).contains(l));
  // b & c | b & !c | !b is valid; dropping a cube breaks it.
  EXPECT_TRUE(is_tautology(std::vector<Cube>{b & c, b & lit(130), lit(70, false)}));
  EXPECT_FALSE(is_tautology(std::vector<Cube>{b & c, lit(70, false)}));
  EXPECT_EQ(simplify_dnf({b & c, b & lit(130)}), std::vector<Cube>{b});
  // true minus b&c: !b | b&!!c, as disjoint cubes.
  const auto rest = subtract(Cube{}, {b & c});
  EXPECT_TRUE(pairwise_disjoint(rest));
  std::vector<Cube> all = rest;
  all.push_back(b & c);
  EXPECT_TRUE(is_tautology(all));
  for (const Cube& r : rest) EXPECT_FALSE((r & b & c).satisfiable());
  EXPECT_EQ(hoa_label(std::vector<Cube>{a & b & c}), "3&70&!130");
}

}  // namespace
}  // namespace ltl2cbf::automata
