#include "ltl2cbf/automata/cube.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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

// Two ways of writing one label (patrol's, over p0 … p3) give the same primes.
TEST(Cube, PrimeImplicantsAreTheSameHoweverTheLabelIsWritten) {
  const Cube p0 = lit(0), p1 = lit(1), n2 = lit(2, false), p3 = lit(3), n3 = lit(3, false);
  std::vector<Cube> primes{n3, n2};
  std::sort(primes.begin(), primes.end());
  EXPECT_EQ(prime_implicants({n3, p0 & n2, p1 & n2, n2 & p3}, 100), primes);
  EXPECT_EQ(prime_implicants({n2, n3}, 100), primes);
  // a&b | !a&c has the third prime b&c (consensus on a).
  const Cube a = lit(0), na = lit(0, false), b = lit(1), c = lit(2);
  std::vector<Cube> three{a & b, na & c, b & c};
  std::sort(three.begin(), three.end());
  EXPECT_EQ(prime_implicants({a & b, na & c}, 100), three);
  EXPECT_EQ(prime_implicants({a, na}, 100), std::vector<Cube>{Cube{}});
  EXPECT_EQ(prime_implicants({}, 100), std::vector<Cube>{});
  // Past `most` cubes on the way: nothing.
  EXPECT_EQ(prime_implicants({a & b, na & c}, 2), std::nullopt);
}

// The primes of random labels over four propositions: the same letters, no
// cube implied by another, and every cube that has only the label's letters
// implied by one of them (so each is prime and none is missing).
TEST(Cube, PrimeImplicantsOfRandomLabels) {
  std::mt19937_64 rng(5);
  for (int round = 0; round < 300; ++round) {
    std::vector<Cube> dnf;
    for (int k = 1 + static_cast<int>(rng() % 5); k > 0; --k) {
      Cube c;
      for (int v = 0; v < 4; ++v)
        if (const auto r = rng() % 3; r < 2) c = c & lit(v, r == 0);
      dnf.push_back(c);
    }
    const auto primes = prime_implicants(dnf, 1000);
    ASSERT_TRUE(primes);
    for (std::uint64_t letter = 0; letter < 16; ++letter) {
      const auto has = [&](const std::vector<Cube>& d) {
        return std::any_of(d.begin(), d.end(), [&](const Cube& c) { return c.contains(Letter(letter)); });
      };
      ASSERT_EQ(has(dnf), has(*primes));
    }
    for (std::size_t i = 0; i < primes->size(); ++i)
      for (std::size_t j = 0; j < primes->size(); ++j) ASSERT_TRUE(i == j || !(*primes)[i].implies((*primes)[j]));
    // Every cube over the four propositions (3^4) within the label is in a prime.
    for (int code = 0; code < 81; ++code) {
      Cube c;
      for (int v = 0, x = code; v < 4; ++v, x /= 3)
        if (x % 3 < 2) c = c & lit(v, x % 3 == 0);
      if (!implies(c, dnf)) continue;
      ASSERT_TRUE(std::any_of(primes->begin(), primes->end(), [&](const Cube& p) { return c.implies(p); }));
    }
  }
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
