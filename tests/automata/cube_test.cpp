#include "ltl2cbf/automata/cube.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf::automata {
namespace {

constexpr Cube lit(int i, bool positive = true) {
  return positive ? Cube{std::uint64_t{1} << i, 0} : Cube{0, std::uint64_t{1} << i};
}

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

}  // namespace
}  // namespace ltl2cbf::automata
